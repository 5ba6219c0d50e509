#include "core/surface/surface_polish.h"

#include <chrono>

#include "core/quality/stats.h"

namespace ms {

namespace {

// The tangential neighbour mean: the uniform average of the node's neighbours minus its component
// along the area-weighted normal of the node's elements. Each element adds the node's two
// neighbours along its boundary: on a closed ring every neighbour counts twice.
Vec3 tangential_neighbour_mean(const Mesh& mesh, uint32_t node) {
  Vec3 sum{}, normal{};
  int count = 0;
  for (uint32_t j = mesh.node_elem_offsets[node]; j < mesh.node_elem_offsets[node + 1]; ++j) {
    const uint32_t e = mesh.node_elems[j];
    normal += newell_normal(mesh, e);
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i)
      if (v[i] == node) {
        sum += mesh.points[v[(i + 1) % n]] + mesh.points[v[(i + n - 1) % n]];
        count += 2;
      }
  }
  const Vec3 x = mesh.points[node];
  if (count == 0) return x;
  const Vec3 d = (1.0 / count) * sum - x;
  normal = normalized(normal);
  return x + (d - dot(d, normal) * normal);
}

}  // namespace

PolishReport surface_polish_mean(Mesh& mesh, const SurfaceSso& sso, Metric metric,
                                 const SurfacePolishOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  PolishReport r;
  const size_t ne = mesh.num_elements(), nn = mesh.num_nodes();
  std::vector<double> q(ne);
  bool valid = true;
  for (size_t e = 0; e < ne; ++e) {
    q[e] = element_quality(mesh, e, metric);
    valid = valid && surface_element_is_valid(mesh, e);
  }
  mean_and_min(q, &r.mean_before, &r.min_before);
  r.mean_after = r.mean_before;
  r.min_after = r.min_before;
  if (!valid || ne == 0) return r;
  const double floor = r.min_before;
  const std::vector<uint8_t>& movable = sso.movable();
  std::vector<uint8_t> dirty(nn, 1);
  std::vector<uint32_t> star;
  std::vector<double> excess_before, excess_after;
  double sum = 0;
  for (double x : q) sum += x;
  for (int sweep = 0; sweep < options.max_sweeps; ++sweep) {
    const double sum_before = sum;
    r.sweeps++;
    for (uint32_t i = 0; i < nn; ++i) {
      if (!movable[i] || !dirty[i]) continue;
      dirty[i] = 0;
      const uint32_t b = mesh.node_elem_offsets[i], end = mesh.node_elem_offsets[i + 1];
      if (b == end) continue;
      star.assign(mesh.node_elems.begin() + b, mesh.node_elems.begin() + end);
      double old_sum = 0;
      for (uint32_t e : star) old_sum += q[e];
      const Vec3 x = mesh.points[i];
      const Vec3 target = tangential_neighbour_mean(mesh, i);
      Vec3 best = x;
      double best_sum = old_sum;
      for (double s : options.steps) {
        const Vec3 trial = sso.constrain_from(i, x + s * (target - x), x);
        mesh.points[i] = trial;
        double trial_sum = 0;
        bool ok = true;
        for (size_t k = 0; k < star.size() && ok; ++k) {
          const double qe = element_quality(mesh, star[k], metric);
          ok = qe >= floor;
          trial_sum += qe;
        }
        // Validity (orientation, convexity in the element's plane) costs more than quality:
        // tested only for a position that would be taken.
        ok = ok && trial_sum > best_sum + options.min_gain;
        for (size_t k = 0; k < star.size() && ok; ++k) ok = surface_element_is_valid(mesh, star[k]);
        if (ok) best = trial, best_sum = trial_sum;
      }
      mesh.points[i] = x;
      if (best_sum <= old_sum) continue;
      // The geometric guard: no sample leaves the tolerance, none outside moves farther out
      // (the samples before the move are needed only when one is outside after it).
      mesh.points[i] = best;
      sso.local_deviation(mesh, star, &excess_after);
      bool within = true;
      for (size_t k = 0; k < excess_after.size() && within; ++k) within = excess_after[k] == 0;
      if (!within) {
        mesh.points[i] = x;
        sso.local_deviation(mesh, star, &excess_before);
        mesh.points[i] = best;
        within = true;
        for (size_t k = 0; k < excess_after.size() && within; ++k)
          within = excess_after[k] <= excess_before[k];
      }
      if (!within) {
        mesh.points[i] = x;
        continue;
      }
      r.moves++;
      for (uint32_t e : star) {
        sum -= q[e];
        q[e] = element_quality(mesh, e, metric);
        sum += q[e];
        const uint32_t* v = mesh.element(e);
        for (int k = 0; k < mesh.element_size(e); ++k) dirty[v[k]] = 1;
      }
    }
    if ((sum - sum_before) / double(ne) < options.tol) break;
  }
  mean_and_min(q, &r.mean_after, &r.min_after);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ms
