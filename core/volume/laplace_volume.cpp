#include "core/volume/laplace_volume.h"

#include <algorithm>

namespace meshsmooth {

namespace {

constexpr long kParallelMinItems = 4096;

double min_quality_around(const VolumeMesh& mesh, size_t node, VolumeMetric metric,
                          const std::vector<Vec3>& x) {
  const uint32_t begin = mesh.node_cell_offsets[node], end = mesh.node_cell_offsets[node + 1];
  return min_cell_quality(mesh, mesh.node_cells.data() + begin, end - begin, metric, x);
}

}  // namespace

VolumeNeighbours build_volume_neighbours(const VolumeMesh& mesh) {
  VolumeNeighbours n;
  std::vector<uint32_t> around;
  for (size_t i = 0; i < mesh.num_nodes(); ++i) {
    around.clear();
    for (uint32_t j = mesh.node_cell_offsets[i]; j < mesh.node_cell_offsets[i + 1]; ++j) {
      const uint32_t c = mesh.node_cells[j];
      const uint32_t* v = mesh.cell(c);
      const EdgeTable& edges = cell_edge_table(mesh.cell_types[c]);
      for (int k = 0; k < edges.count; ++k) {
        const uint32_t a = v[edges.edge[k][0]], b = v[edges.edge[k][1]];
        if (a == i) around.push_back(b);
        if (b == i) around.push_back(a);
      }
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    n.nodes.insert(n.nodes.end(), around.begin(), around.end());
    n.offsets.push_back(uint32_t(n.nodes.size()));
  }
  return n;
}

void laplace_volume_cycle(const VolumeMesh& mesh, const VolumeNeighbours& neighbours,
                          const std::vector<uint8_t>& movable, const std::vector<Vec3>& current,
                          std::vector<Vec3>& next, int threads) {
  const long nn = long(mesh.num_nodes());
  next.resize(size_t(nn));
#pragma omp parallel for schedule(static) \
    num_threads(threads > 0 ? threads : 0) if (nn > kParallelMinItems)
  for (long i = 0; i < nn; ++i) {
    const Vec3 x = current[size_t(i)];
    const uint32_t begin = neighbours.offsets[size_t(i)], end = neighbours.offsets[size_t(i) + 1];
    if (!movable[size_t(i)] || begin == end) {
      next[size_t(i)] = x;
      continue;
    }
    Vec3 sum{};
    for (uint32_t j = begin; j < end; ++j) sum += current[neighbours.nodes[j]] - x;
    next[size_t(i)] = x + (1.0 / double(end - begin)) * sum;
  }
}

size_t smart_laplace_volume_cycle(const VolumeMesh& mesh, const VolumeNeighbours& neighbours,
                                  const std::vector<uint8_t>& movable, VolumeMetric metric,
                                  std::vector<Vec3>& x) {
  size_t refused = 0;
  for (size_t i = 0; i < mesh.num_nodes(); ++i) {
    const uint32_t begin = neighbours.offsets[i], end = neighbours.offsets[i + 1];
    if (!movable[i] || begin == end) continue;
    Vec3 sum{};
    for (uint32_t j = begin; j < end; ++j) sum += x[neighbours.nodes[j]] - x[i];
    const Vec3 old = x[i];
    const double q_before = min_quality_around(mesh, i, metric, x);
    x[i] = old + (1.0 / double(end - begin)) * sum;
    if (min_quality_around(mesh, i, metric, x) < q_before) {
      x[i] = old;
      ++refused;
    }
  }
  return refused;
}

}  // namespace meshsmooth
