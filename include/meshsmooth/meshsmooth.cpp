// The parts of the public API that only the installed library has (meshsmooth.h).
#include "meshsmooth/meshsmooth.h"

#include <cstdint>
#include <stdexcept>

namespace meshsmooth {

const char* version() {
  return MESHSMOOTH_VERSION;
}

namespace {

/// mesh_from_arrays for either index type. The Mesh holds 32-bit indices: a 64-bit node index is
/// checked against the node count first (a negative one would otherwise wrap into range).
template <class Index>
Mesh from_arrays(const double* points, size_t num_points, int point_dim, const Index* offsets,
                 size_t num_elements, const Index* nodes, const std::string& source,
                 ValidationReport* report) {
  if (point_dim != 2 && point_dim != 3)
    throw std::invalid_argument("mesh_from_arrays: point_dim must be 2 or 3, not " +
                                std::to_string(point_dim));
  if (offsets[0] != 0) throw file_error(source, 0, "element offsets must start at 0");
  for (size_t e = 0; e < num_elements; ++e)
    if (offsets[e + 1] < offsets[e])
      throw file_error(source, 0,
                       "element " + std::to_string(e) + ": offsets decrease (" +
                           std::to_string(offsets[e]) + " then " + std::to_string(offsets[e + 1]) +
                           ")");
  if constexpr (sizeof(Index) > sizeof(uint32_t)) {
    if (uint64_t(offsets[num_elements]) > UINT32_MAX)
      throw file_error(source, 0, "more than 2^32 - 1 element corners");
    for (size_t e = 0; e < num_elements; ++e)
      for (Index k = offsets[e]; k < offsets[e + 1]; ++k)
        if (nodes[k] < 0 || uint64_t(nodes[k]) >= num_points)
          throw file_error(source, 0,
                           "element " + std::to_string(e) + ": node index " +
                               std::to_string(nodes[k]) + " out of range (mesh has " +
                               std::to_string(num_points) + " nodes)");
  }
  Mesh mesh;
  mesh.points.resize(num_points);
  for (size_t i = 0; i < num_points; ++i) {
    const double* p = points + i * size_t(point_dim);
    mesh.points[i] = {p[0], p[1], point_dim == 3 ? p[2] : 0.0};
  }
  mesh.elem_offsets.assign(offsets, offsets + num_elements + 1);
  mesh.elem_nodes.assign(nodes, nodes + offsets[num_elements]);
  ValidationReport validation = validate_mesh(mesh, source);
  if (report) *report = std::move(validation);
  return mesh;
}

}  // namespace

Mesh mesh_from_arrays(const double* points, size_t num_points, int point_dim,
                      const uint32_t* offsets, size_t num_elements, const uint32_t* nodes,
                      const std::string& source, ValidationReport* report) {
  return from_arrays(points, num_points, point_dim, offsets, num_elements, nodes, source, report);
}

Mesh mesh_from_arrays(const double* points, size_t num_points, int point_dim,
                      const int64_t* offsets, size_t num_elements, const int64_t* nodes,
                      const std::string& source, ValidationReport* report) {
  return from_arrays(points, num_points, point_dim, offsets, num_elements, nodes, source, report);
}

}  // namespace meshsmooth
