#include "core/surface/surface_polish.h"

#include <chrono>
#include <vector>

#include "core/quality/stats.h"

namespace meshsmooth {

namespace {

constexpr long kParallelMin = 4096;  // as core/surface/sso_surface.cpp

void measure(const Mesh& mesh, Metric metric, std::vector<double>& q, double* mean, double* min) {
  const long ne = long(mesh.num_elements());
  q.resize(size_t(ne));
#pragma omp parallel for schedule(static) if (ne > kParallelMin)
  for (long e = 0; e < ne; ++e) q[size_t(e)] = element_quality(mesh, size_t(e), metric);
  mean_and_min(q, mean, min);
}

// Stage 1: Jacobi rounds through the cycle's guards. Marks in `held` the nodes the guard held
// back from their proposal in the last round kept: where the sweeps start.
void jacobi_rounds(Mesh& mesh, SurfaceSso& sso, Metric metric, double floor,
                   const SurfacePolishOptions& options, std::vector<double>& q,
                   std::vector<uint8_t>& held, PolishReport& r) {
  std::vector<Vec3> kept;
  std::vector<uint8_t> last_held;
  for (int round = 0; round < options.max_rounds; ++round) {
    kept = mesh.points;
    sso.laplace_cycle(mesh, metric, floor, options.min_gain, &last_held);
    double mean = 0, min = 0;
    measure(mesh, metric, q, &mean, &min);
    if (mean < r.mean_after) {  // the round lost more than it gained: keep the one before
      mesh.points.swap(kept);
      measure(mesh, metric, q, &mean, &min);
      break;
    }
    r.sweeps++;
    held.swap(last_held);
    for (size_t i = 0; i < mesh.num_nodes(); ++i) r.moves += norm(mesh.points[i] - kept[i]) > 0;
    const double gain = mean - r.mean_after;
    r.mean_after = mean;
    r.min_after = min;
    if (gain < options.tol) break;
  }
}

// Stage 2: Gauss-Seidel sweeps, one node at a time; q holds the element qualities on entry.
// `dirty`: the nodes to try first (the rest only once a neighbour moves).
void gauss_seidel_sweeps(Mesh& mesh, const SurfaceSso& sso, Metric metric, double floor,
                         const SurfacePolishOptions& options, std::vector<double>& q,
                         std::vector<uint8_t>& dirty, PolishReport& r) {
  const size_t ne = mesh.num_elements();
  const std::vector<uint8_t>& movable = sso.movable();
  std::vector<uint32_t> star;
  std::vector<double> excess_before, excess_after;
  double sum = 0;
  for (double x : q) sum += x;
  for (int sweep = 0; sweep < options.max_sweeps; ++sweep) {
    const double sum_before = sum;
    r.sweeps++;
    for (uint32_t i = 0; i < mesh.num_nodes(); ++i) {
      if (!movable[i] || !dirty[i]) continue;
      dirty[i] = 0;
      const uint32_t b = mesh.node_elem_offsets[i], end = mesh.node_elem_offsets[i + 1];
      if (b == end) continue;
      star.assign(mesh.node_elems.begin() + b, mesh.node_elems.begin() + end);
      double old_sum = 0;
      for (uint32_t e : star) old_sum += q[e];
      const Vec3 x = mesh.points[i];
      Vec3 normal{};
      for (uint32_t e : star) normal += newell_normal(mesh, e);
      const Vec3 target = tangential_neighbour_mean(mesh, i, mesh.points, normalized(normal));
      Vec3 best = x;
      double best_sum = old_sum;
      for (double s : {1.0, 0.5}) {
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
      bool within = true;
      if (options.within_tolerance) {
        within = options.within_tolerance(mesh, star);
      } else {
        sso.local_deviation(mesh, star, &excess_after);
        for (size_t k = 0; k < excess_after.size() && within; ++k) within = excess_after[k] == 0;
      }
      if (!within && !options.within_tolerance) {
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
}

}  // namespace

PolishReport surface_polish_mean(Mesh& mesh, SurfaceSso& sso, Metric metric,
                                 const SurfacePolishOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  PolishReport r;
  std::vector<double> q;
  measure(mesh, metric, q, &r.mean_before, &r.min_before);
  r.mean_after = r.mean_before;
  r.min_after = r.min_before;
  if (mesh.num_elements() == 0 || count_invalid_surface_elements(mesh) != 0) return r;
  const double floor = r.min_before;
  // Before any round every node is held (the sweeps alone try them all).
  std::vector<uint8_t> held(mesh.num_nodes(), 1);
  jacobi_rounds(mesh, sso, metric, floor, options, q, held, r);
  gauss_seidel_sweeps(mesh, sso, metric, floor, options, q, held, r);
  mean_and_min(q, &r.mean_after, &r.min_after);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace meshsmooth
