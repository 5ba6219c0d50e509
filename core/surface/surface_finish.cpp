#include "core/surface/surface_finish.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/passes/detail/worst_first.h"
#include "core/passes/surface_node_search.h"
#include "core/quality/stats.h"

namespace meshsmooth {

namespace {

// The pass, step by step: pick_worst() takes the worst element, deform() gives its SSO shape in
// its own plane, try_sso_blends() looks for a blend the guards allow, accept() re-rates.
class SurfaceFinishPass {
 public:
  SurfaceFinishPass(Mesh& mesh, const SurfaceSso& sso, Metric metric, double stretch,
                    const SurfaceFinishOptions& options)
      : mesh_(mesh), sso_(sso), movable_(sso.movable()), options_(options) {
    params_.metric = metric;
    params_.lambda_metric = metric;
    params_.stretch = stretch;
  }

  FinishReport run() {
    t0_ = std::chrono::steady_clock::now();
    const size_t ne = mesh_.num_elements();
    q_.resize(ne);
    bool valid = true;
    for (size_t e = 0; e < ne; ++e) {
      q_[e] = element_quality(mesh_, e, params_.metric);
      valid = valid && surface_element_is_valid(mesh_, e);
    }
    mean_and_min(q_, &report_.mean_before, &report_.min_before);
    if (!valid) {
      report_.skipped = true;
      return done("mesh has invalid elements");
    }
    queue_.fill(q_);
    const size_t max_attempts = std::max(std::min(options_.min_attempts, size_t(0.5 * double(ne))),
                                         size_t(options_.max_attempts_per_element * double(ne)));
    int failures = 0;
    uint32_t e = 0;
    for (;;) {
      if (report_.attempts >= max_attempts) return done("attempt cap");
      if (failures >= options_.max_failures_in_row)
        return done("too many refused attempts in a row");
      if (!pick_worst(&e)) return done("no element left to improve");
      report_.attempts++;
      if (deform(e)) {
        collect_touched(e);
        if (try_sso_blends(e)) {
          failures = 0;
          accept(touched_);
          report_.sso_moves++;
          continue;
        }
      }
      if (try_node_search(e)) {
        failures = 0;
        report_.node_moves++;
        continue;
      }
      // Set aside until a neighbour's move touches it again (it is re-queued then).
      failures++;
    }
  }

 private:
  FinishReport done(const char* reason) {
    mean_and_min(q_, &report_.mean_after, &report_.min_after);
    report_.min_after_climb = report_.min_after;
    report_.stop_reason = reason;
    report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    return report_;
  }

  // The worst element still queued; false when none is left.
  bool pick_worst(uint32_t* e) {
    if (queue_.empty()) return false;
    *e = queue_.pop();
    return true;
  }

  // The element's SSO in its own plane (eq. 3-6) into shrunk_, from its corners p_; a flat
  // tolerance above any curvature gives eq. 5's k, as the default cycles. A triangle with one
  // free node aims that node at the apex of the equilateral triangle on the opposite edge (in
  // the element's plane): SSO's shrunk corner, meant to be averaged with the fixed corners'
  // copies, falls short of it. False when the element has no free node or nothing to do.
  bool deform(uint32_t e) {
    const uint32_t* v = mesh_.element(e);
    const int n = mesh_.element_size(e);
    const Quadric* qs[kMaxElementSize];
    bool any_free = false;
    for (int i = 0; i < n; ++i) {
      p_[i] = mesh_.points[v[i]];
      qs[i] = &sso_.quadrics()[v[i]];
      any_free = any_free || movable_[v[i]];
    }
    const SsoFactors f =
        sso_surface_deform(p_, n, sso_.original().ref_normals[e], qs, params_, 2.0, 2.0, shrunk_);
    if (!any_free || (f.lambda == 0 && f.k == 1)) return false;
    int free_count = 0, free_corner = 0;
    for (int i = 0; i < n; ++i)
      if (movable_[v[i]]) free_count++, free_corner = i;
    if (n == 3 && free_count == 1) {
      const Vec3 a = p_[(free_corner + 1) % 3], b = p_[(free_corner + 2) % 3];
      const Vec3 normal = normalized(cross(p_[1] - p_[0], p_[2] - p_[0]));
      const Vec3 mid = 0.5 * (a + b);
      // Perpendicular to ab in the element's plane, on the side of the free corner (which is
      // the side of n x (b - a) for a counter-clockwise element).
      const Vec3 up = normalized(cross(normal, b - a));
      shrunk_[free_corner] = mid + (std::sqrt(3.0) / 2 * norm(b - a)) * up;
    }
    return true;
  }

  // The elements around the free nodes of e (sorted: local_deviation's sample order follows
  // them) and their minimum quality now.
  void collect_touched(uint32_t e) {
    const uint32_t* v = mesh_.element(e);
    touched_.clear();
    for (int i = 0; i < mesh_.element_size(e); ++i)
      if (movable_[v[i]])
        touched_.insert(touched_.end(), mesh_.node_elems.begin() + mesh_.node_elem_offsets[v[i]],
                        mesh_.node_elems.begin() + mesh_.node_elem_offsets[v[i] + 1]);
    std::sort(touched_.begin(), touched_.end());
    touched_.erase(std::unique(touched_.begin(), touched_.end()), touched_.end());
    old_min_ = 2.0;
    for (uint32_t t : touched_) old_min_ = std::min(old_min_, q_[t]);
  }

  // Blends x <- (1 - rho) x + rho x'', largest first, each put back on its feature line or the
  // surface; the first one that keeps every touched element valid, raises their minimum and
  // passes the geometric guard per sample (within the limit, or no farther out than before) is
  // kept. False, the element as it was, when none is.
  bool try_sso_blends(uint32_t e) {
    const uint32_t* v = mesh_.element(e);
    const int n = mesh_.element_size(e);
    for (double rho : options_.blends) {
      for (int i = 0; i < n; ++i)
        if (movable_[v[i]])
          mesh_.points[v[i]] =
              sso_.constrain_from(v[i], (1 - rho) * p_[i] + rho * shrunk_[i], p_[i]);
      if (blend_allowed() && deviation_allows(touched_, v, p_, n)) return true;
      for (int i = 0; i < n; ++i) mesh_.points[v[i]] = p_[i];
    }
    return false;
  }

  bool blend_allowed() {
    double new_min = 2.0;
    for (uint32_t t : touched_) {
      if (!surface_element_is_valid(mesh_, t)) return false;
      new_min = std::min(new_min, element_quality(mesh_, t, params_.metric));
    }
    return new_min > old_min_ + options_.min_gain;
  }

  // The geometric guard after `count` nodes moved from `from` to where they are: no sample may
  // leave the limit, none already outside may move farther out. The samples before the move are
  // measured only when one is outside after it (most moves stay well inside).
  bool deviation_allows(const std::vector<uint32_t>& elements, const uint32_t* nodes,
                        const Vec3* from, int count) {
    if (options_.within_tolerance) return options_.within_tolerance(mesh_, elements);
    sso_.local_deviation(mesh_, elements, &excess_after_);
    bool outside = false;
    for (double x : excess_after_) outside = outside || x > 0;
    if (!outside) return true;
    Vec3 to[kMaxElementSize];
    for (int i = 0; i < count; ++i) {
      to[i] = mesh_.points[nodes[i]];
      mesh_.points[nodes[i]] = from[i];
    }
    sso_.local_deviation(mesh_, elements, &excess_before_);
    for (int i = 0; i < count; ++i) mesh_.points[nodes[i]] = to[i];
    for (size_t k = 0; k < excess_after_.size(); ++k)
      if (!(excess_after_[k] <= excess_before_[k])) return false;
    return true;
  }

  // When no SSO blend helps, each free node of e in turn is optimised on its own on the surface
  // (core/surface/surface_node_search.h); the first whose elements' minimum rises and that the
  // geometric guard allows is kept.
  bool try_node_search(uint32_t e) {
    const uint32_t* v = mesh_.element(e);
    for (int i = 0; i < mesh_.element_size(e); ++i) {
      const uint32_t node = v[i];
      if (!movable_[node]) continue;
      star_.assign(mesh_.node_elems.begin() + mesh_.node_elem_offsets[node],
                   mesh_.node_elems.begin() + mesh_.node_elem_offsets[node + 1]);
      std::sort(star_.begin(), star_.end());
      double old_min = 2.0;
      for (uint32_t t : star_) old_min = std::min(old_min, q_[t]);
      // Every probe where the node may go: its feature line or the surface as loaded (the
      // node's own position is on it, so the query is bounded by the probe's step).
      const auto place = [&](uint32_t n, Vec3 p) {
        return sso_.constrain_from(n, p, mesh_.points[n]);
      };
      const SurfaceNodeSearchResult best =
          best_surface_position_for_node(mesh_, node, params_.metric, place, options_.node_search);
      if (!(best.min_quality > old_min + options_.min_gain)) continue;
      const Vec3 x = mesh_.points[node];
      mesh_.points[node] = best.position;
      bool within = true;
      for (size_t k = 0; k < star_.size() && within; ++k)
        within = surface_element_is_valid(mesh_, star_[k]);
      if (!within || !deviation_allows(star_, &node, &x, 1)) {
        mesh_.points[node] = x;
        continue;
      }
      accept(star_);
      return true;
    }
    return false;
  }

  void accept(const std::vector<uint32_t>& touched) {
    report_.accepted++;
    for (uint32_t t : touched) {
      q_[t] = element_quality(mesh_, t, params_.metric);
      queue_.push(t, q_[t]);
    }
  }

  Mesh& mesh_;
  const SurfaceSso& sso_;
  const std::vector<uint8_t>& movable_;
  const SurfaceFinishOptions& options_;
  SsoCycleParams params_;  ///< metric and stretch of the single-element SSO
  std::chrono::steady_clock::time_point t0_;
  FinishReport report_;
  std::vector<double> q_;  ///< every element's current quality
  detail::WorstFirstQueue queue_;
  // The attempt on one element: its corners, their SSO targets, the elements around its free
  // nodes, their minimum before and the geometric guard's samples before and after.
  Vec3 p_[kMaxElementSize], shrunk_[kMaxElementSize];
  std::vector<uint32_t> touched_, star_;
  double old_min_ = 2.0;
  std::vector<double> excess_before_, excess_after_;
};

}  // namespace

FinishReport surface_finish_worst_elements(Mesh& mesh, const SurfaceSso& sso, Metric metric,
                                           double stretch, const SurfaceFinishOptions& options) {
  return SurfaceFinishPass(mesh, sso, metric, stretch, options).run();
}

}  // namespace meshsmooth
