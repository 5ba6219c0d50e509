#include "core/baselines/laplace.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace meshsmooth {

NodeNeighbours build_node_neighbours(const Mesh& mesh) {
  const size_t nn = mesh.num_nodes();
  if (mesh.node_elem_offsets.size() != nn + 1)
    throw std::invalid_argument("build_node_neighbours: topology not built (call build_topology)");
  NodeNeighbours nb;
  nb.offsets.assign(nn + 1, 0);
  std::vector<uint32_t> ring;
  for (size_t i = 0; i < nn; ++i) {
    ring.clear();
    for (uint32_t k = mesh.node_elem_offsets[i]; k < mesh.node_elem_offsets[i + 1]; ++k) {
      const size_t e = mesh.node_elems[k];
      const uint32_t* v = mesh.element(e);
      const int n = mesh.element_size(e);
      for (int c = 0; c < n; ++c) {
        if (v[c] != i) continue;
        ring.push_back(v[(c + 1) % n]);
        ring.push_back(v[(c + n - 1) % n]);
      }
    }
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    nb.nodes.insert(nb.nodes.end(), ring.begin(), ring.end());
    nb.offsets[i + 1] = uint32_t(nb.nodes.size());
  }
  return nb;
}

bool is_free_node(const Mesh& mesh, size_t node) {
  return !mesh.boundary[node] && !mesh.pinned[node] &&
         mesh.node_elem_offsets[node + 1] > mesh.node_elem_offsets[node];
}

namespace {

void check_preconditions(const Mesh& mesh, const NodeNeighbours& nb, const char* who) {
  if (mesh.dim != 2)
    throw std::invalid_argument(std::string(who) + ": planar meshes only (mesh.dim == 2)");
  const size_t nn = mesh.num_nodes();
  if (nb.offsets.size() != nn + 1 || mesh.node_elem_offsets.size() != nn + 1 ||
      mesh.boundary.size() != nn || mesh.pinned.size() != nn)
    throw std::invalid_argument(std::string(who) +
                                ": topology or neighbour table does not match the mesh");
}

Vec2 neighbour_mean(const std::vector<Vec3>& points, const NodeNeighbours& nb, size_t i) {
  Vec2 sum{};
  for (uint32_t k = nb.offsets[i]; k < nb.offsets[i + 1]; ++k) sum += xy(points[nb.nodes[k]]);
  return (1.0 / double(nb.count(i))) * sum;
}

// Minimum quality over the elements incident to `node`, with the mesh as it is.
double incident_min_quality(const Mesh& mesh, size_t node, Metric metric) {
  double qmin = 2.0;
  for (uint32_t k = mesh.node_elem_offsets[node]; k < mesh.node_elem_offsets[node + 1]; ++k)
    qmin = std::min(qmin, element_quality(mesh, mesh.node_elems[k], metric));
  return qmin;
}

}  // namespace

LaplaceCycleReport laplace_cycle(Mesh& mesh, const NodeNeighbours& nb) {
  check_preconditions(mesh, nb, "laplace_cycle");
  const size_t nn = mesh.num_nodes();
  // Jacobi update: every new position is computed from the old ones, then all are written.
  std::vector<Vec2> next(nn);
  for (size_t i = 0; i < nn; ++i)
    next[i] = is_free_node(mesh, i) && nb.count(i) ? neighbour_mean(mesh.points, nb, i)
                                                   : xy(mesh.points[i]);
  LaplaceCycleReport report;
  double move_sum = 0;
  size_t free_nodes = 0;
  for (size_t i = 0; i < nn; ++i) {
    if (!is_free_node(mesh, i)) continue;
    ++free_nodes;
    const double d = norm(next[i] - xy(mesh.points[i]));
    if (d > 0) {
      mesh.points[i].x = next[i].x;
      mesh.points[i].y = next[i].y;
      ++report.nodes_moved;
    }
    move_sum += d;
    report.max_move = std::max(report.max_move, d);
  }
  report.mean_move = free_nodes ? move_sum / double(free_nodes) : 0.0;
  return report;
}

LaplaceCycleReport smart_laplace_cycle(Mesh& mesh, const NodeNeighbours& nb,
                                       const SmartLaplaceOptions& options) {
  check_preconditions(mesh, nb, "smart_laplace_cycle");
  LaplaceCycleReport report;
  double move_sum = 0;
  size_t free_nodes = 0;
  for (size_t i = 0; i < mesh.num_nodes(); ++i) {
    if (!is_free_node(mesh, i)) continue;
    ++free_nodes;
    const Vec2 target = neighbour_mean(mesh.points, nb, i);
    const Vec3 old = mesh.points[i];
    if (target.x == old.x && target.y == old.y) continue;
    const double before = incident_min_quality(mesh, i, options.metric);
    mesh.points[i].x = target.x;
    mesh.points[i].y = target.y;
    const double after = incident_min_quality(mesh, i, options.metric);
    if (!(after >= before)) {  // also refuses a NaN quality
      mesh.points[i] = old;
      ++report.nodes_rejected;
      continue;
    }
    const double d = norm(target - xy(old));
    ++report.nodes_moved;
    move_sum += d;
    report.max_move = std::max(report.max_move, d);
  }
  report.mean_move = free_nodes ? move_sum / double(free_nodes) : 0.0;
  return report;
}

}  // namespace meshsmooth
