#include "core/surface/tolerance.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "core/quality/stats.h"
#include "core/surface/surface_distance.h"
#include "core/surface/surface_finish.h"
#include "core/surface/surface_polish.h"

namespace meshsmooth {

namespace detail {

// One triangle W of the other surface as a test that needs no closest-point search: a point x
// whose orthogonal projection onto W's plane falls inside W lies |h(x)| from W, h the signed
// distance from the plane; the barycentric coordinates of that projection and h are affine in x.
// Where the test applies it bounds x's distance from the whole surface from above.
struct PrismTest {
  Vec3 g[3];
  double g0[3] = {0, 0, 0};
  Vec3 n;
  /// W's first corner: x is taken relative to it, since on absolute coordinates the affine terms
  /// cancel far from the origin (h = n.x - n.u0 subtracts two numbers of 1e9 at 1e9).
  Vec3 origin;
  bool usable = false;  ///< false for a degenerate triangle

  PrismTest() = default;
  PrismTest(Vec3 u0, Vec3 u1, Vec3 u2) : origin(u0) {
    const Vec3 u[3] = {Vec3{0, 0, 0}, u1 - u0, u2 - u0};
    const Vec3 normal = cross(u[1], u[2]);
    // |N| rather than |N|^2, which over- or underflows at 1e+-77 scale (N is an area).
    const double length = norm(normal);
    if (!(length > 0)) return;
    n = (1.0 / length) * normal;
    for (int i = 0; i < 3; ++i) {
      // lambda_i(x) = ((x - u_{i+1}) . (N x (u_{i+2} - u_{i+1}))) / |N|^2: the share of corner i,
      // blind to x's normal part since N x e is perpendicular to N.
      const Vec3 a = u[(i + 1) % 3], b = u[(i + 2) % 3];
      g[i] = (1.0 / length) * cross(n, b - a);
      g0[i] = dot(g[i], a);
    }
    usable = true;
  }
  /// x's squared distance from W when x lies over W, else a negative number.
  double distance2_over(Vec3 x) const {
    const Vec3 y = x - origin;
    if (!(dot(g[0], y) >= g0[0] && dot(g[1], y) >= g0[1] && dot(g[2], y) >= g0[2])) return -1;
    const double h = dot(n, y);
    return h * h;
  }
};

}  // namespace detail

using detail::PrismTest;

namespace {

// The fan triangles of every element (as compare and TriangleBvh::from_mesh take them) and the
// element each belongs to.
void fan_triangles(const Mesh& mesh, std::vector<uint32_t>& tris, std::vector<uint32_t>& element) {
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    for (int i = 1; i + 1 < mesh.element_size(e); ++i) {
      tris.insert(tris.end(), {v[0], v[i], v[i + 1]});
      element.push_back(uint32_t(e));
    }
  }
}

// True when every sample of triangle (a, b, c) lies within `limit` of the surface `to` (whose
// triangles' corners are `points`). Each sample first tries the prism tests of the triangles
// `near` (ring_fan_triangles of the sampled element, in the other mesh; the last one that held
// first, as neighbouring samples share it), with a margin of a billionth of the limit that keeps
// the answer clear of their rounding; then, as where no prism holds it (over a convex edge, or
// farther), the triangles' exact closest points, and the BVH for a sample none of them holds, so
// the answer is exact. Without a BVH (null `to`) only `near` counts: a true answer is still
// exact, a false one may overstate a distance.
bool within(const TriangleBvh* to, const std::vector<Vec3>& points,
            const std::vector<uint32_t>& near, std::vector<PrismTest>& prisms, Vec3 a, Vec3 b,
            Vec3 c, double spacing, double limit) {
  const double limit2 = limit * limit, safe2 = limit2 * (1 - 2e-9);
  const size_t nt = near.size() / 3;
  prisms.resize(nt);
  for (size_t t = 0; t < nt; ++t)
    prisms[t] = PrismTest(points[near[3 * t]], points[near[3 * t + 1]], points[near[3 * t + 2]]);
  bool ok = true;
  ClosestPoint cp;
  size_t last = 0, last_prism = 0;
  for_each_triangle_sample(a, b, c, spacing, [&](Vec3 p) {
    if (!ok) return;
    for (size_t k = 0; k < nt; ++k) {
      const size_t t = (last_prism + k) % nt;
      if (!prisms[t].usable) continue;
      const double d2 = prisms[t].distance2_over(p);
      if (d2 >= 0 && d2 < safe2) {
        last_prism = t;
        return;
      }
    }
    ok = any_triangle_below(p, points, near, limit2, &last) ||
         (to && to->closest_point_below(p, limit, &cp));
  });
  return ok;
}

bool same(Vec3 a, Vec3 b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

}  // namespace

ToleranceReport enforce_tolerance(Mesh& mesh, const SurfaceSso& sso, Metric metric,
                                  const ToleranceOptions& options) {
  ToleranceReport r;
  const Mesh& original = sso.original();
  if (!(options.max_deviation > 0) || original.num_elements() == 0) return r;
  const auto t0 = std::chrono::steady_clock::now();
  r.ran = true;
  const double edge = mean_edge_length(original);
  const double limit = options.max_deviation * edge;
  const double spacing = SurfaceDistanceOptions{}.spacing_fraction * edge;
  std::vector<uint32_t> tris, tri_element;
  fan_triangles(original, tris, tri_element);
  const long nt = long(tri_element.size());
  const size_t ne = mesh.num_elements();
  std::vector<double> q0(ne);
  for (size_t e = 0; e < ne; ++e) q0[e] = element_quality(original, e, metric);
  const double floor = ne ? *std::min_element(q0.begin(), q0.end()) : 0.0;
  const std::vector<uint8_t>& movable = sso.movable();
  std::vector<uint8_t> tri_over(static_cast<size_t>(nt)), over(ne), moved(mesh.num_nodes());

  for (int round = 0;; ++round) {
    // Measure: both sides, every sample of every triangle, as compare does.
    const TriangleBvh result = TriangleBvh::from_mesh(mesh);
#pragma omp parallel
    {
      std::vector<uint32_t> near;
      std::vector<PrismTest> prisms;
#pragma omp for schedule(dynamic, 64)
      for (long t = 0; t < nt; ++t) {
        const uint32_t* v = &tris[3 * size_t(t)];
        ring_fan_triangles(original, tri_element[size_t(t)], near);
        tri_over[size_t(t)] =
            !within(&sso.surface(), original.points, near, prisms, mesh.points[v[0]],
                    mesh.points[v[1]], mesh.points[v[2]], spacing, limit) ||
            !within(&result, mesh.points, near, prisms, original.points[v[0]],
                    original.points[v[1]], original.points[v[2]], spacing, limit);
      }
    }
    std::fill(over.begin(), over.end(), 0);
    size_t count = 0;
    for (long t = 0; t < nt; ++t)
      if (tri_over[size_t(t)] && !over[tri_element[size_t(t)]])
        over[tri_element[size_t(t)]] = 1, count++;
    r.rounds++;
    if (round == 0) r.elements_over = count;
    if (count == 0) break;

    // Pull back: halfway (put back on the surface) for the first rounds, then as loaded. An
    // element whose nodes are all as loaded is the original element, within any limit, so every
    // round puts at least one node back for good and the loop ends.
    const bool all_the_way = round >= options.partial_rounds;
    std::fill(moved.begin(), moved.end(), 0);
    std::vector<uint32_t> changed;
    for (size_t e = 0; e < ne; ++e) {
      if (!over[e]) continue;
      const uint32_t* v = mesh.element(e);
      for (int i = 0; i < mesh.element_size(e); ++i) {
        const uint32_t n = v[i];
        if (!movable[n] || moved[n] || same(mesh.points[n], original.points[n])) continue;
        moved[n] = 1;
        changed.push_back(n);
        const Vec3 x = mesh.points[n];
        mesh.points[n] = all_the_way ? original.points[n]
                                     : sso.constrain_from(n, 0.5 * (x + original.points[n]), x);
        r.nodes_pulled_back++;
      }
    }
    if (changed.empty()) {  // over only through nodes that may not move (pinned elsewhere)
      r.elements_left = count;
      break;
    }
    // Keep every element valid and at or above the input's minimum: the nodes of one that is
    // not go back as loaded, until none is (all as loaded is the original element).
    while (!changed.empty()) {
      std::vector<uint32_t> next;
      for (uint32_t n : changed)
        for (uint32_t j = mesh.node_elem_offsets[n]; j < mesh.node_elem_offsets[n + 1]; ++j) {
          const uint32_t e = mesh.node_elems[j];
          if (surface_element_is_valid(mesh, e) && element_quality(mesh, e, metric) >= floor)
            continue;
          const uint32_t* v = mesh.element(e);
          for (int i = 0; i < mesh.element_size(e); ++i)
            if (movable[v[i]] && !same(mesh.points[v[i]], original.points[v[i]])) {
              mesh.points[v[i]] = original.points[v[i]];
              next.push_back(v[i]);
            }
        }
      changed.swap(next);
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

ToleranceReport enforce_tolerance_keeping_minimum(Mesh& mesh, SurfaceSso& sso, Metric metric,
                                                  double stretch, const ToleranceOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  double mean = 0, min_before = 0, min_after = 0;
  mean_and_min(element_qualities(mesh, metric), &mean, &min_before);
  ToleranceReport r = enforce_tolerance(mesh, sso, metric, options);
  if (r.nodes_pulled_back == 0) return r;
  mean_and_min(element_qualities(mesh, metric), &mean, &min_after);
  LocalTolerance local(sso, options.max_deviation);
  const auto within = [&local](const Mesh& m, const std::vector<uint32_t>& elements) {
    return local.holds(m, elements);
  };
  if (min_after < min_before - 1e-4) {
    SurfaceFinishOptions repair;
    repair.within_tolerance = within;
    r.repair_moves = surface_finish_worst_elements(mesh, sso, metric, stretch, repair).accepted;
  }
  // The pull-backs lowered the mean too: Gauss-Seidel sweeps of the polish, held the same way.
  SurfacePolishOptions sweeps;
  sweeps.max_rounds = 0;
  sweeps.within_tolerance = within;
  r.repair_moves += surface_polish_mean(mesh, sso, metric, sweeps).moves;
  const ToleranceReport again = enforce_tolerance(mesh, sso, metric, options);
  r.rounds += again.rounds;
  r.nodes_pulled_back += again.nodes_pulled_back;
  r.elements_left = again.elements_left;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

LocalTolerance::LocalTolerance(const SurfaceSso& sso, double max_deviation) : sso_(sso) {
  const double edge = mean_edge_length(sso.original());
  limit_ = max_deviation * edge;
  spacing_ = SurfaceDistanceOptions{}.spacing_fraction * edge;
}

LocalTolerance::~LocalTolerance() = default;

bool LocalTolerance::holds(const Mesh& mesh, const std::vector<uint32_t>& elements) {
  const Mesh& original = sso_.original();
  for (uint32_t e : elements) {
    ring_fan_triangles(original, e, near_);
    const uint32_t* v = mesh.element(e);
    for (int i = 1; i + 1 < mesh.element_size(e); ++i) {
      const uint32_t a = v[0], b = v[i], c = v[i + 1];
      if (!within(&sso_.surface(), original.points, near_, prisms_, mesh.points[a], mesh.points[b],
                  mesh.points[c], spacing_, limit_) ||
          !within(nullptr, mesh.points, near_, prisms_, original.points[a], original.points[b],
                  original.points[c], spacing_, limit_))
        return false;
    }
  }
  return true;
}

}  // namespace meshsmooth
