#include "generate/generate_volume.h"

#include <algorithm>
#include <stdexcept>

#include "core/volume/volume_quality.h"
#include "generate/random.h"

namespace meshsmooth {

const char* volume_grid_kind_name(VolumeGridKind k) {
  switch (k) {
    case VolumeGridKind::Tetrahedra:
      return "tet-box";
    case VolumeGridKind::Hexahedra:
      return "hex-grid";
    case VolumeGridKind::PrismTet:
      return "prism-tet";
  }
  return "?";
}

std::optional<VolumeGridKind> parse_volume_grid_kind(const std::string& name) {
  for (VolumeGridKind k :
       {VolumeGridKind::Tetrahedra, VolumeGridKind::Hexahedra, VolumeGridKind::PrismTet})
    if (name == volume_grid_kind_name(k)) return k;
  return std::nullopt;
}

namespace {

// A cell of the lattice, positively oriented: a tetrahedron or prism that came out negative (the
// cutting pattern does not fix orientation) has two corners of each triangle swapped.
void add_oriented(VolumeMesh& mesh, CellType type, uint32_t* nodes) {
  Vec3 p[8];
  for (int i = 0; i < cell_type_nodes(type); ++i) p[i] = mesh.points[nodes[i]];
  if (!cell_is_valid(type, p)) {
    std::swap(nodes[1], nodes[2]);
    if (type == CellType::Prism) std::swap(nodes[4], nodes[5]);
  }
  mesh.add_cell(type, nodes);
}

double min_quality_around(const VolumeMesh& mesh, size_t node) {
  double q = 1;
  for (uint32_t j = mesh.node_cell_offsets[node]; j < mesh.node_cell_offsets[node + 1]; ++j)
    q = std::min(q, cell_quality(mesh, mesh.node_cells[j], VolumeMetric::MeanRatio));
  return q;
}

}  // namespace

VolumeMesh generate_volume_grid(const VolumeGridOptions& o) {
  if (o.nx < 1 || o.ny < 1 || o.nz < 1 || !(o.size > 0))
    throw std::invalid_argument("volume grid needs at least one cube and a positive size");
  VolumeMesh mesh;
  const int nx = o.nx, ny = o.ny, nz = o.nz;
  const double h = o.size / std::max({nx, ny, nz});
  auto id = [&](int i, int j, int k) { return uint32_t((k * (ny + 1) + j) * (nx + 1) + i); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) mesh.points.push_back({i * h, j * h, k * h});
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        // The cube's corners, Gmsh hexahedron order.
        uint32_t c[8] = {
            id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
            id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        const bool prisms = o.kind == VolumeGridKind::PrismTet && 2 * k < nz;
        if (o.kind == VolumeGridKind::Hexahedra) {
          mesh.add_cell(CellType::Hexahedron, c);
        } else if (prisms) {
          // Cut along the bottom diagonal c0-c2: the same diagonal the Kuhn tetrahedra above
          // put on their bottom face, so the faces conform.
          uint32_t a[6] = {c[0], c[1], c[2], c[4], c[5], c[6]};
          uint32_t b[6] = {c[0], c[2], c[3], c[4], c[6], c[7]};
          add_oriented(mesh, CellType::Prism, a);
          add_oriented(mesh, CellType::Prism, b);
        } else {
          // Kuhn: the six monotone paths from corner (0,0,0) = c0 to (1,1,1) = c6.
          static const int paths[6][2] = {{1, 2}, {1, 5}, {3, 2}, {3, 7}, {4, 5}, {4, 7}};
          for (const auto& path : paths) {
            uint32_t t[4] = {c[0], c[path[0]], c[path[1]], c[6]};
            add_oriented(mesh, CellType::Tetrahedron, t);
          }
        }
      }
  validate_volume_mesh(mesh, volume_grid_kind_name(o.kind));
  SeededRandom rng(o.seed);
  for (size_t i = 0; i < mesh.num_nodes(); ++i) {
    const Vec3 d{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
    if (mesh.boundary[i]) continue;
    const Vec3 home = mesh.points[i];
    for (double scale = o.jitter * h; scale > 1e-3 * h; scale *= 0.5) {
      mesh.points[i] = home + scale * d;
      if (min_quality_around(mesh, i) >= o.min_quality) break;
      mesh.points[i] = home;
    }
  }
  return mesh;
}

}  // namespace meshsmooth
