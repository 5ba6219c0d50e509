#include "core/passes/polish.h"

#include <algorithm>
#include <chrono>

#include "core/detail/corner_scratch.h"
#include "core/passes/node_search.h"
#include "core/planar/detail/sso_triangle.h"
#include "core/planar/sso.h"
#include "core/quality/stats.h"

namespace ms {

namespace {

bool valid_with(const Mesh& mesh, size_t e, uint32_t node, Vec2 at) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  CornerScratch p;
  for (int i = 0; i < n; ++i) p[i] = v[i] == node ? at : xy(mesh.points[v[i]]);
  return polygon_is_valid(p, n);
}

void mean_min(const Mesh& mesh, Metric metric, double* mean, double* mn, bool* valid) {
  double s = 0, m = 2.0;
  *valid = true;
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const double q = element_quality(mesh, e, metric);
    s += q;
    m = std::min(m, q);
    const uint32_t* v = mesh.element(e);
    *valid = *valid && valid_with(mesh, e, v[0], xy(mesh.points[v[0]]));
  }
  *mean = s / double(mesh.num_elements());
  *mn = m;
}

}  // namespace

PolishReport polish_mean(Mesh& mesh, const std::vector<uint8_t>& movable,
                         const BoundarySlide* slide, Metric metric, double stretch,
                         const PolishOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  PolishReport r;
  bool valid = true;
  mean_min(mesh, metric, &r.mean_before, &r.min_before, &valid);
  r.mean_after = r.mean_before;
  r.min_after = r.min_before;
  if (!valid) return r;
  const double floor = r.min_before;
  const double protect = r.min_before + options.protect_band;
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  // Current quality of every element, updated when a node moves: a candidate is compared against
  // these instead of re-evaluating the node's elements at the old position.
  std::vector<double> q(ne);
  for (size_t e = 0; e < ne; ++e) q[e] = element_quality(mesh, e, metric);
  // A node's candidates and their scores depend only on the corners of its elements. A node that
  // found no better candidate, and none of whose element corners moved since, finds none again:
  // skip it. changed[i] = stamp of the last move in i's elements, tried[i] = stamp when i was last
  // tried; identical results, most nodes skipped in later sweeps.
  std::vector<uint64_t> changed(nn, 1), tried(nn, 0);
  uint64_t stamp = 1;
  CornerScratch corners, shrunk;
  std::vector<double> trial, best_q;
  double previous_mean = r.mean_before;
  const bool triangle_kernel = metric == Metric::Auto || metric == Metric::RadiusRatio;
  for (int sweep = 0; sweep < options.max_sweeps; ++sweep) {
    r.sweeps++;
    for (uint32_t i = 0; i < nn; ++i) {
      if (!movable[i] || changed[i] <= tried[i]) continue;
      const uint32_t begin = mesh.node_elem_offsets[i], end = mesh.node_elem_offsets[i + 1];
      if (begin == end) continue;
      tried[i] = stamp;
      const Vec2 x = xy(mesh.points[i]);
      // Candidates: this node's eq. 7 update with equal weights, and its edge-neighbour mean.
      Vec2 sso{}, ring{};
      int ring_count = 0;
      for (uint32_t j = begin; j < end; ++j) {
        const uint32_t e = mesh.node_elems[j];
        const uint32_t* v = mesh.element(e);
        const int n = mesh.element_size(e);
        int local = 0;
        for (int k = 0; k < n; ++k) {
          corners[k] = xy(mesh.points[v[k]]);
          if (v[k] == i) local = k;
        }
        if (n == 3 && triangle_kernel) {  // bit-identical to sso_deform, a third of its cost
          double q_before = 0;
          sso_deform_triangle(corners, stretch, shrunk, &q_before, nullptr);
        } else {
          sso_deform(corners, n, metric, metric, stretch, shrunk);
        }
        sso += shrunk[local];
        ring += corners[(local + 1) % n];
        ring += corners[(local + n - 1) % n];
        ring_count += 2;
      }
      sso = (1.0 / double(end - begin)) * sso;
      ring = (1.0 / ring_count) * ring;
      // Also three times as far (over-relaxation, as in SOR): a Gauss-Seidel node update creeps
      // towards the optimum in ever smaller steps; on the mixed mesh the longer steps reached a
      // higher mean in half the sweeps (0.9309 in 31 sweeps against 0.9306 in 112, measured;
      // factor 1.6 and 2 gained less).
      const Vec2 candidates[6] = {
          sso, ring, 0.5 * (x + sso), 0.5 * (x + ring), x + 3.0 * (sso - x), x + 3.0 * (ring - x)};
      double base = 0;
      for (uint32_t j = begin; j < end; ++j) base += q[mesh.node_elems[j]];
      double best = base;
      Vec2 best_x = x;
      for (Vec2 c : candidates) {
        if (slide && slide->slides(i)) c = slide->project(i, c);
        double sum = 0;
        bool ok = true;
        trial.clear();
        for (uint32_t j = begin; j < end && ok; ++j) {
          const uint32_t e = mesh.node_elems[j];
          const double qe = element_quality_with(mesh, e, i, c, metric);
          // Elements near the minimum may only improve; the others may give way down to the band.
          // A floor at the mesh minimum alone let the sum trade elements just above it away.
          ok = qe >= floor && qe >= std::min(q[e], protect);
          sum += qe;
          trial.push_back(qe);
        }
        // Validity last, and only for a candidate that would win: most lose on the sum, and the
        // validity test costs as much as the quality.
        for (uint32_t j = begin; j < end && ok && sum > best; ++j)
          ok = valid_with(mesh, mesh.node_elems[j], i, c);
        if (ok && sum > best) {
          best = sum;
          best_x = c;
          best_q = trial;
        }
      }
      if (best > base) {
        mesh.points[i].x = best_x.x;
        mesh.points[i].y = best_x.y;
        r.moves++;
        ++stamp;
        for (uint32_t j = begin; j < end; ++j) {
          const uint32_t e = mesh.node_elems[j];
          q[e] = best_q[j - begin];
          const uint32_t* v = mesh.element(e);
          for (int k = 0; k < mesh.element_size(e); ++k) changed[v[k]] = stamp;
        }
      }
    }
    // Every move kept every element valid: only the mean and minimum need measuring.
    mean_and_min(element_qualities(mesh, metric), &r.mean_after, &r.min_after);
    if (r.mean_after - previous_mean < options.tol) break;
    previous_mean = r.mean_after;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ms
