#include "core/surface/surface_finish.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <queue>

#include "core/quality/stats.h"

namespace ms {

namespace {

struct HeapEntry {
  double quality;
  uint32_t element;
  uint32_t version;
  bool operator>(const HeapEntry& o) const {
    return quality != o.quality ? quality > o.quality : element > o.element;
  }
};

}  // namespace

FinishReport surface_finish_worst_elements(Mesh& mesh, const SurfaceSso& sso, Metric metric,
                                           double stretch, const SurfaceFinishOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  FinishReport report;
  const size_t ne = mesh.num_elements();
  std::vector<double> q(ne);
  bool valid = true;
  for (size_t e = 0; e < ne; ++e) {
    q[e] = element_quality(mesh, e, metric);
    valid = valid && surface_element_is_valid(mesh, e);
  }
  auto summarize = [&](double* mean, double* mn) { mean_and_min(q, mean, mn); };
  summarize(&report.mean_before, &report.min_before);
  auto done = [&](const char* reason) {
    summarize(&report.mean_after, &report.min_after);
    report.min_after_climb = report.min_after;
    report.stop_reason = reason;
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return report;
  };
  if (!valid) {
    report.skipped = true;
    return done("mesh has invalid elements");
  }

  SsoCycleParams params;
  params.metric = metric;
  params.lambda_metric = metric;
  params.stretch = stretch;
  const std::vector<uint8_t>& movable = sso.movable();
  const std::vector<Quadric>& quadrics = sso.quadrics();
  const Mesh& original = sso.original();

  std::vector<uint32_t> version(ne, 0);
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>> heap;
  for (size_t e = 0; e < ne; ++e) heap.push({q[e], uint32_t(e), 0});

  const size_t max_attempts = size_t(options.max_attempts_per_element * double(ne));
  int failures = 0;
  std::vector<uint32_t> touched;
  std::vector<double> excess_before, excess_after;
  const char* reason = "no element left to improve";
  while (!heap.empty()) {
    if (report.attempts >= max_attempts) {
      reason = "attempt cap";
      break;
    }
    if (failures >= options.max_failures_in_row) {
      reason = "too many refused attempts in a row";
      break;
    }
    const HeapEntry top = heap.top();
    heap.pop();
    const uint32_t e = top.element;
    if (top.version != version[e]) continue;  // stale: the element moved since
    report.attempts++;
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    Vec3 p[kMaxElementSize], shrunk[kMaxElementSize];
    const Quadric* qs[kMaxElementSize];
    bool any_free = false;
    for (int i = 0; i < n; ++i) {
      p[i] = mesh.points[v[i]];
      qs[i] = &quadrics[v[i]];
      any_free = any_free || movable[v[i]];
    }
    // The element's SSO in its own plane (eq. 3-6); a flat tolerance above any curvature gives
    // eq. 5's k, as the default cycles.
    const SsoFactors f =
        sso_surface_deform(p, n, original.ref_normals[e], qs, params, 2.0, 2.0, shrunk);
    if (!any_free || (f.lambda == 0 && f.k == 1)) {
      failures++;
      continue;
    }
    touched.clear();
    for (int i = 0; i < n; ++i)
      if (movable[v[i]])
        touched.insert(touched.end(), mesh.node_elems.begin() + mesh.node_elem_offsets[v[i]],
                       mesh.node_elems.begin() + mesh.node_elem_offsets[v[i] + 1]);
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    double old_min = 2.0;
    for (uint32_t t : touched) old_min = std::min(old_min, q[t]);

    // A triangle with one free node: its best place for this element is the apex of the
    // equilateral triangle on the opposite edge (in the element's plane); SSO's shrunk corner,
    // meant to be averaged with the fixed corners' copies, falls short of it.
    int free_count = 0, free_corner = 0;
    for (int i = 0; i < n; ++i)
      if (movable[v[i]]) free_count++, free_corner = i;
    if (n == 3 && free_count == 1) {
      const Vec3 a = p[(free_corner + 1) % 3], b = p[(free_corner + 2) % 3];
      const Vec3 normal = normalized(cross(p[1] - p[0], p[2] - p[0]));
      const Vec3 mid = 0.5 * (a + b);
      // Perpendicular to ab in the element's plane, on the side of the free corner (which is
      // the side of n x (b - a) for a counter-clockwise element).
      const Vec3 up = normalized(cross(normal, b - a));
      shrunk[free_corner] = mid + (std::sqrt(3.0) / 2 * norm(b - a)) * up;
    }
    // The geometric guard, per sample: within the limit, or no farther out than before.
    sso.local_deviation(mesh, touched, &excess_before);
    bool accepted = false;
    for (double rho : options.blends) {
      for (int i = 0; i < n; ++i)
        if (movable[v[i]])
          mesh.points[v[i]] = sso.constrain_from(v[i], (1 - rho) * p[i] + rho * shrunk[i], p[i]);
      bool ok = true;
      double new_min = 2.0;
      for (uint32_t t : touched) {
        if (!surface_element_is_valid(mesh, t)) {
          ok = false;
          break;
        }
        new_min = std::min(new_min, element_quality(mesh, t, metric));
      }
      if (ok && new_min > old_min + options.min_gain) {
        // No sample may leave the limit, none already outside may move farther out.
        sso.local_deviation(mesh, touched, &excess_after);
        for (size_t k = 0; k < excess_after.size() && ok; ++k)
          ok = excess_after[k] <= excess_before[k];
      } else {
        ok = false;
      }
      if (ok) {
        accepted = true;
        break;
      }
      for (int i = 0; i < n; ++i) mesh.points[v[i]] = p[i];
    }
    if (!accepted) {
      // Set aside until a neighbour's move touches it again (it is re-queued then).
      failures++;
      continue;
    }
    failures = 0;
    report.accepted++;
    report.sso_moves++;
    for (uint32_t t : touched) {
      q[t] = element_quality(mesh, t, metric);
      heap.push({q[t], t, ++version[t]});
    }
  }
  return done(reason);
}

}  // namespace ms
