#include "core/surface/tangential_laplace.h"

#include <algorithm>

namespace meshsmooth {

namespace {

// Below this many nodes or elements a loop runs on one thread: starting an OpenMP team costs
// more than the work (as in core/surface/sso_surface.cpp).
constexpr long kParallelMin = 4096;

// The node's vertex normal at `points`: the sum of its elements' Newell normals, each as long as
// twice the element's area, so larger elements weigh more. Unit length, or zero when degenerate.
// Each Newell sum is taken relative to the element's first corner (on absolute points its
// products cancel far from the origin); the first and last edge add nothing relative to it.
Vec3 vertex_normal(const Mesh& mesh, size_t node, const std::vector<Vec3>& points) {
  Vec3 sum{};
  for (uint32_t j = mesh.node_elem_offsets[node]; j < mesh.node_elem_offsets[node + 1]; ++j) {
    const size_t e = mesh.node_elems[j];
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    const Vec3 o = points[v[0]];
    for (int c = 1; c + 1 < n; ++c) sum += cross(points[v[c]] - o, points[v[c + 1]] - o);
  }
  const double len = norm(sum);
  return len > 0 ? (1.0 / len) * sum : Vec3{};
}

class LaplaceGuard final : public GuardedCycle<Vec3> {
 public:
  LaplaceGuard(Mesh& mesh, const SurfaceSso& constraints)
      : mesh_(mesh), constraints_(constraints) {}
  bool accepts(size_t e) const override { return surface_element_is_valid(mesh_, e); }
  Vec3 constrain(size_t node, Vec3 x, Vec3 previous) const override {
    return constraints_.constrain_from(node, x, previous);
  }
  void place(size_t node, Vec3 x) override { mesh_.points[node] = x; }

 private:
  Mesh& mesh_;
  const SurfaceSso& constraints_;
};

}  // namespace

TangentialLaplaceReport tangential_laplace_cycle(Mesh& mesh, const std::vector<uint8_t>& movable,
                                                 const NodeNeighbours& neighbours,
                                                 const SurfaceSso& constraints,
                                                 const TangentialLaplaceOptions& options,
                                                 TangentialLaplaceBuffers& buffers) {
  TangentialLaplaceReport r;
  r.guarded = options.guard && count_invalid_surface_elements(mesh) == 0;
  std::vector<Vec3>& previous = buffers.previous;
  previous = mesh.points;
  const long nn = long(mesh.num_nodes());
#pragma omp parallel for schedule(static) if (nn > kParallelMin)
  for (long i = 0; i < nn; ++i) {
    const size_t node = size_t(i);
    if (!movable[node] || neighbours.count(node) == 0) continue;
    Vec3 sum{};
    for (uint32_t k = neighbours.offsets[node]; k < neighbours.offsets[node + 1]; ++k)
      sum += previous[neighbours.nodes[k]];
    const Vec3 p = previous[node];
    const Vec3 move = (1.0 / double(neighbours.count(node))) * sum - p;
    const Vec3 normal = vertex_normal(mesh, node, previous);
    mesh.points[node] = constraints.constrain_from(node, p + move - dot(move, normal) * normal, p);
  }
  if (r.guarded) {
    LaplaceGuard guard(mesh, constraints);
    const long ne = long(mesh.num_elements());
    buffers.accepted.resize(size_t(ne));
    size_t rejected = 0;
#pragma omp parallel for schedule(static) reduction(+ : rejected) if (ne > kParallelMin)
    for (long e = 0; e < ne; ++e) {
      buffers.accepted[size_t(e)] = guard.accepts(size_t(e)) ? 1 : 0;
      rejected += buffers.accepted[size_t(e)] ? 0 : 1;
    }
    const GuardReport g =
        pull_back_rejected(mesh, movable, previous, mesh.points, buffers.accepted, rejected,
                           options.guard_partial_rounds, guard, buffers.guard);
    r.guard_rounds = g.rounds;
    r.nodes_reset = g.nodes_reset;
  }
  movable_moves(movable, previous, mesh.points, &r.max_move, &r.mean_move);
  return r;
}

}  // namespace meshsmooth
