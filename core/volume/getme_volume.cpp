#include "core/volume/getme_volume.h"

#include <algorithm>
#include <cmath>

namespace meshsmooth {

namespace {

constexpr long kParallelMinItems = 4096;

// For each corner row of cell_corner_table (k; a, b, c), the faces holding the edge pairs
// (k-a, k-b), (k-b, k-c) and (k-c, k-a): the dual face's corners, in the corner's handedness.
struct DualFaces {
  int face[4][8][3];
  DualFaces() {
    for (int t = 0; t < 4; ++t) {
      const CornerTable& corners = cell_corner_table(CellType(t));
      const FaceTable& faces = cell_face_table(CellType(t));
      for (int r = 0; r < corners.count; ++r) {
        const int* row = corners.corner[r];
        for (int e = 0; e < 3; ++e) {
          const int u = row[1 + e], v = row[1 + (e + 1) % 3];
          for (int f = 0; f < faces.count; ++f) {
            int hits = 0;
            for (int j = 0; j < faces.size[f]; ++j)
              hits += faces.node[f][j] == row[0] || faces.node[f][j] == u || faces.node[f][j] == v;
            if (hits == 3) face[t][r][e] = f;
          }
        }
      }
    }
  }
};

const DualFaces& dual_faces() {
  static const DualFaces d;
  return d;
}

Vec3 centroid_relative(const Vec3* p, int n, Vec3 origin) {
  Vec3 c{};
  for (int i = 0; i < n; ++i) c += p[i] - origin;
  return (1.0 / n) * c;
}

}  // namespace

void getme_transform_cell(CellType t, const Vec3* in, double sigma, Vec3* out) {
  const int n = cell_type_nodes(t);
  if (t == CellType::Prism || t == CellType::Pyramid) {
    // The dual construction does not map a regular prism or pyramid to a similar one (their
    // triangle and quad faces lift by different heights), so it has no regular fixed point:
    // these cells keep their corners.
    for (int i = 0; i < n; ++i) out[i] = in[i];
    return;
  }
  const Vec3 origin = in[0];  // relative coordinates: exact far from the origin
  Vec3 p[8];
  for (int i = 0; i < n; ++i) p[i] = in[i] - origin;
  const FaceTable& faces = cell_face_table(t);
  Vec3 centroid[6];
  for (int f = 0; f < faces.count; ++f) {
    Vec3 c{};
    for (int j = 0; j < faces.size[f]; ++j) c += p[faces.node[f][j]];
    centroid[f] = (1.0 / faces.size[f]) * c;
  }
  auto lift = [&](Vec3 d, Vec3 normal) {  // d + sigma n / sqrt|n|
    const double len = norm(normal);
    return len > 0 ? d + (sigma / std::sqrt(len)) * normal : d;
  };
  const CornerTable& corners = cell_corner_table(t);
  for (int r = 0; r < corners.count; ++r) {
    const int* f = dual_faces().face[int(t)][r];
    const Vec3 a = centroid[f[0]], b = centroid[f[1]], c = centroid[f[2]];
    // (b - a) x (c - a) points away from the corner (the dual face runs with the corner's frame),
    // so the lift goes along its negative, to the corner's side.
    out[corners.corner[r][0]] = lift((1.0 / 3.0) * (a + b + c), cross(c - a, b - a));
  }
  // Scale about the original centroid back to the original mean edge length.
  const Vec3 c0 = centroid_relative(p, n, {}), c1 = centroid_relative(out, n, {});
  const double l0 = cell_mean_edge_length(t, p), l1 = cell_mean_edge_length(t, out);
  const double k = l1 > 0 ? l0 / l1 : 1.0;
  for (int i = 0; i < n; ++i) out[i] = origin + (c0 + k * (out[i] - c1));
}

VolumeGuardReport getme_volume_cycle(const VolumeMesh& mesh, const VolumeGetmeParams& params,
                                     const std::vector<uint8_t>& movable,
                                     const std::vector<Vec3>& current, VolumeSsoBuffers& buffers,
                                     std::vector<Vec3>& next) {
  buffers.corners.resize(mesh.cell_nodes.size());
  const long nc = long(mesh.num_cells()), nn = long(mesh.num_nodes());
#pragma omp parallel for schedule(static) \
    num_threads(params.threads > 0 ? params.threads : 0) if (nc > kParallelMinItems)
  for (long c = 0; c < nc; ++c) {
    Vec3 p[8];
    const uint32_t* v = mesh.cell(size_t(c));
    const CellType t = mesh.cell_types[size_t(c)];
    for (int i = 0; i < cell_type_nodes(t); ++i) p[i] = current[v[i]];
    getme_transform_cell(t, p, params.sigma, buffers.corners.data() + mesh.cell_offsets[c]);
  }
  next.resize(size_t(nn));
#pragma omp parallel for schedule(static) \
    num_threads(params.threads > 0 ? params.threads : 0) if (nn > kParallelMinItems)
  for (long i = 0; i < nn; ++i) {
    const Vec3 x = current[size_t(i)];
    const uint32_t begin = mesh.node_cell_offsets[size_t(i)];
    const uint32_t end = mesh.node_cell_offsets[size_t(i) + 1];
    if (!movable[size_t(i)] || begin == end) {
      next[size_t(i)] = x;
      continue;
    }
    // The plain mean of the transformed copies (GETMe's simultaneous step, eta = 0).
    Vec3 sum{};
    for (uint32_t j = begin; j < end; ++j) {
      const uint32_t c = mesh.node_cells[j];
      const uint32_t* v = mesh.cell(c);
      int local = 0;
      while (v[local] != uint32_t(i)) ++local;
      sum += buffers.corners[mesh.cell_offsets[c] + uint32_t(local)] - x;
    }
    next[size_t(i)] = x + (1.0 / double(end - begin)) * sum;
  }
  return guard_volume_cycle(mesh, movable, current, params.metric, params.guard_partial_rounds,
                            params.threads, buffers, next);
}

size_t getme_volume_sequential_pass(const VolumeMesh& mesh, const VolumeGetmeParams& params,
                                    const std::vector<uint8_t>& movable, std::vector<Vec3>& x) {
  std::vector<std::pair<double, uint32_t>> order(mesh.num_cells());
  for (size_t c = 0; c < mesh.num_cells(); ++c) {
    Vec3 p[8];
    const uint32_t* v = mesh.cell(c);
    for (int i = 0; i < mesh.cell_size(c); ++i) p[i] = x[v[i]];
    order[c] = {cell_quality(params.metric, mesh.cell_types[c], p), uint32_t(c)};
  }
  const size_t count = std::max<size_t>(1, mesh.num_cells() / 10);
  std::partial_sort(order.begin(), order.begin() + std::min(count, order.size()), order.end());
  size_t improved = 0;
  std::vector<uint32_t> around;
  for (size_t k = 0; k < std::min(count, order.size()); ++k) {
    const uint32_t c = order[k].second;
    const uint32_t* v = mesh.cell(c);
    const int n = mesh.cell_size(c);
    Vec3 p[8], q[8], old[8];
    for (int i = 0; i < n; ++i) p[i] = old[i] = x[v[i]];
    getme_transform_cell(mesh.cell_types[c], p, params.sigma, q);
    around.clear();
    for (int i = 0; i < n; ++i)
      for (uint32_t j = mesh.node_cell_offsets[v[i]]; j < mesh.node_cell_offsets[v[i] + 1]; ++j)
        around.push_back(mesh.node_cells[j]);
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    const double before = min_cell_quality(mesh, around.data(), around.size(), params.metric, x);
    for (int i = 0; i < n; ++i)
      if (movable[v[i]]) x[v[i]] = p[i] + params.relax * (q[i] - p[i]);
    if (min_cell_quality(mesh, around.data(), around.size(), params.metric, x) < before) {
      for (int i = 0; i < n; ++i) x[v[i]] = old[i];
    } else {
      ++improved;
    }
  }
  return improved;
}

}  // namespace meshsmooth
