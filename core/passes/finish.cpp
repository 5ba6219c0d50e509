#include "core/passes/finish.h"

#include <algorithm>
#include <chrono>

#include "core/detail/corner_scratch.h"
#include "core/passes/detail/worst_first.h"
#include "core/passes/node_search.h"
#include "core/planar/sso.h"
#include "core/quality/stats.h"

namespace meshsmooth {

namespace {

bool element_valid(const Mesh& mesh, size_t e) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  CornerScratch p;
  for (int i = 0; i < n; ++i) p[i] = xy(mesh.points[v[i]]);
  return polygon_is_valid(p, n);
}

// The positions a phase moved since its best state, so that state comes back in O(moved) rather
// than by copying every point at each new best (a copy per round of 100 steps cost 10 s of the
// relaxation's 12 on a 10^5-quad grid).
class UndoLog {
 public:
  void begin(size_t nodes) {
    mark_.assign(nodes, 0);
    epoch_ = 1;
    nodes_.clear();
    positions_.clear();
  }
  /// Node `node`, about to move from `at`: remembered if it has not moved since the best state.
  void record(uint32_t node, Vec3 at) {
    if (mark_[node] == epoch_) return;
    mark_[node] = epoch_;
    nodes_.push_back(node);
    positions_.push_back(at);
  }
  /// The current state is the new best.
  void keep() {
    ++epoch_;
    nodes_.clear();
    positions_.clear();
  }
  /// Back to the best state.
  void restore(std::vector<Vec3>& points) const {
    for (size_t k = 0; k < nodes_.size(); ++k) points[nodes_[k]] = positions_[k];
  }

 private:
  std::vector<uint32_t> mark_;
  uint32_t epoch_ = 1;
  std::vector<uint32_t> nodes_;
  std::vector<Vec3> positions_;
};

// The pass, step by step: climb() tries the worst element's candidate moves (try_sso_blends,
// try_node_search) and accept()s the best; relax() then moves whole plateaus in small steps, and
// a second climb takes back what the relaxation gave away.
class FinishPass {
 public:
  FinishPass(Mesh& mesh, const std::vector<uint8_t>& movable, const BoundarySlide* slide,
             Metric metric, double stretch, const FinishOptions& options)
      : mesh_(mesh),
        movable_(movable),
        slide_(slide),
        metric_(metric),
        stretch_(stretch),
        options_(options) {}

  FinishReport run() {
    const auto t0 = std::chrono::steady_clock::now();
    if (!rate_all()) return report_;
    climb();
    report_.min_after_climb = lowest_.min();
    if (options_.relax && !options_.relax_rhos.empty()) {
      for (const double rho : options_.relax_rhos)
        if (rho > 0) relax(rho);
      climb();
    }
    mean_and_min(q_, &report_.mean_after, &report_.min_after);
    report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return report_;
  }

 private:
  enum class Candidate { None, SsoBlend, NodeSearch };

  // Every element's quality and the summary before; false (the pass skipped) on an invalid mesh.
  bool rate_all() {
    const size_t ne = mesh_.num_elements();
    q_.resize(ne);
    bool valid = true;
    for (size_t e = 0; e < ne; ++e) {
      q_[e] = element_quality(mesh_, e, metric_);
      valid = valid && element_valid(mesh_, e);
    }
    mean_and_min(q_, &report_.mean_before, &report_.min_before);
    if (!valid) {
      report_.skipped = true;
      report_.stop_reason = "mesh has invalid elements";
      report_.mean_after = report_.mean_before;
      report_.min_after = report_.min_before;
      return false;
    }
    set_aside_.assign(ne, 0);
    touched_mark_.assign(ne, 0);
    pushed_mark_.assign(ne, 0);
    // Every element's current quality in a min tree: its root is the mesh's minimum, which is
    // what the stopping rules watch.
    lowest_ = detail::MinTree(q_);
    return true;
  }

  // The climb: worst element first, keep a move only when the touched qualities rise (leximin).
  void climb() {
    budget_ = report_.evaluations + work_for(options_.max_evaluations_per_element);
    std::fill(set_aside_.begin(), set_aside_.end(), 0);
    queue_.fill(q_);
    global_min_ = lowest_.min();
    int failures_in_row = 0;
    report_.stop_reason = "no element left that can improve";
    uint32_t e = 0;
    size_t in_window = 0;
    double window_start_min = lowest_.min();
    size_t window_start_work = report_.evaluations;
    const size_t window_work = work_for(options_.window_evaluations_per_element);
    for (;;) {
      if (out_of_work()) break;
      if (failures_in_row >= options_.max_failures_in_row) {
        report_.stop_reason = "attempts without gain";
        break;
      }
      if (++in_window > size_t(options_.window_attempts) ||
          report_.evaluations - window_start_work > window_work) {
        // The minimum creeps (every attempt a little, as on a near-regular grid) too slowly to
        // show: the rest of the climb would cost the mesh's size for nothing visible.
        if (!(lowest_.min() > window_start_min + options_.window_gain)) {
          report_.stop_reason = "minimum rising too slowly";
          break;
        }
        in_window = 1;
        window_start_min = lowest_.min();
        window_start_work = report_.evaluations;
      }
      if (!pick_worst(&e)) break;
      report_.attempts++;
      if (!take_free_nodes(e)) {
        set_aside_[e] = 1;
        failures_in_row++;
        continue;
      }
      mark_touched();
      try_sso_blends(e);
      if (options_.node_search) try_node_search();
      if (best_kind_ == Candidate::None) {
        set_aside_[e] = 1;
        failures_in_row++;
        continue;
      }
      failures_in_row = accept() ? 0 : failures_in_row + 1;
    }
    queue_.clear();
  }

  // A phase's evaluations: `per_element` for each element of the mesh.
  size_t work_for(double per_element) const { return size_t(per_element * double(q_.size())) + 1; }

  // True once the phase has spent its evaluations (the stop reason says so).
  bool out_of_work() {
    if (report_.evaluations < budget_) return false;
    report_.stop_reason = "work limit";
    return true;
  }

  // The worst element that is current and not set aside; false when none is left.
  bool pick_worst(uint32_t* e) {
    while (!queue_.empty())
      if (!set_aside_[*e = queue_.pop()]) return true;
    return false;
  }

  // The free nodes of element e into moving_ and their positions into saved_; false when none.
  bool take_free_nodes(uint32_t e) {
    const uint32_t* v = mesh_.element(e);
    const int n = mesh_.element_size(e);
    moving_.clear();
    for (int i = 0; i < n; ++i)
      if (movable_[v[i]]) moving_.push_back(v[i]);
    saved_.clear();
    for (uint32_t node : moving_) saved_.push_back(mesh_.points[node]);
    return !moving_.empty();
  }

  // Every element around a node that may move: the set whose qualities must rise (touched_,
  // marked under a new mark_), with their sorted qualities as the best candidate so far.
  void mark_touched() {
    ++mark_;
    touched_.clear();
    for (uint32_t node : moving_)
      for (uint32_t j = mesh_.node_elem_offsets[node]; j < mesh_.node_elem_offsets[node + 1]; ++j) {
        const uint32_t t = mesh_.node_elems[j];
        if (touched_mark_[t] != mark_) {
          touched_mark_[t] = mark_;
          touched_.push_back(t);
        }
      }
    best_sorted_.clear();
    for (uint32_t t : touched_) best_sorted_.push_back(q_[t]);
    std::sort(best_sorted_.begin(), best_sorted_.end());
    best_kind_ = Candidate::None;
  }

  void restore() {
    for (size_t m = 0; m < moving_.size(); ++m) mesh_.points[moving_[m]] = saved_[m];
  }

  // Whether the current trial positions beat the best so far, scored into `trial_sorted_`
  // (false as well when a touched element is invalid). An element below the best minimum
  // loses in either order at once; validity is tested only for a winner (it costs as much as
  // the quality, and most trials lose).
  bool trial_wins() {
    trial_sorted_.clear();
    const double reject_below = best_sorted_.front() - options_.min_gain;
    // Work counted as if every touched element were evaluated: the early rejection's savings
    // depend on the order of the elements, and the bound must not (a renumbered mesh gives the
    // same result).
    report_.evaluations += touched_.size();
    for (uint32_t t : touched_) {
      const double qt = element_quality(mesh_, t, metric_);
      if (!(qt >= reject_below)) return false;
      trial_sorted_.push_back(qt);
    }
    std::sort(trial_sorted_.begin(), trial_sorted_.end());
    const bool beats_best = options_.search.leximin
                                ? leximin_better(trial_sorted_, best_sorted_, options_.min_gain)
                                : trial_sorted_.front() > best_sorted_.front() + options_.min_gain;
    if (!beats_best) return false;
    for (uint32_t t : touched_)
      if (!element_valid(mesh_, t)) return false;
    return true;
  }

  // The SSO shape of element e alone (eq. 3-5) into shrunk_.
  void deform(uint32_t e) {
    const uint32_t* v = mesh_.element(e);
    const int n = mesh_.element_size(e);
    for (int i = 0; i < n; ++i) corners_[i] = xy(mesh_.points[v[i]]);
    sso_deform(corners_, n, metric_, metric_, stretch_, shrunk_);
  }

  // Candidate 1: SSO on this element alone, blended: x <- (1 - rho) x + rho x'' for each blend.
  void try_sso_blends(uint32_t e) {
    const uint32_t* v = mesh_.element(e);
    const int n = mesh_.element_size(e);
    deform(e);
    target_.assign(moving_.size(), Vec2{});
    for (size_t m = 0, i = 0; i < size_t(n); ++i)
      if (movable_[v[i]]) target_[m++] = shrunk_[i];
    best_positions_.assign(moving_.size(), Vec2{});
    for (double rho : options_.blends) {
      for (size_t m = 0; m < moving_.size(); ++m) {
        const uint32_t node = moving_[m];
        Vec2 x = (1.0 - rho) * xy(saved_[m]) + rho * target_[m];
        if (slide_ && slide_->slides(node)) x = slide_->project(node, x);
        mesh_.points[node].x = x.x;
        mesh_.points[node].y = x.y;
      }
      if (trial_wins()) {
        best_sorted_ = trial_sorted_;
        best_kind_ = Candidate::SsoBlend;
        for (size_t k = 0; k < moving_.size(); ++k)
          best_positions_[k] = xy(mesh_.points[moving_[k]]);
      }
      restore();
    }
  }

  // Candidate 2: one free interior node to its own best place (core/passes/node_search.h).
  void try_node_search() {
    for (size_t m = 0; m < moving_.size(); ++m) {
      const uint32_t node = moving_[m];
      if (slide_ && slide_->slides(node)) continue;
      const NodeSearchResult r = best_position_for_node(mesh_, node, metric_, options_.search);
      report_.evaluations += size_t(r.evaluations) *
                             (mesh_.node_elem_offsets[node + 1] - mesh_.node_elem_offsets[node]);
      if (r.min_quality < best_sorted_.front()) continue;
      mesh_.points[node].x = r.position.x;
      mesh_.points[node].y = r.position.y;
      const bool better = trial_wins();
      restore();
      if (better) {
        best_sorted_ = trial_sorted_;
        best_kind_ = Candidate::NodeSearch;
        best_node_index_ = m;
        best_node_position_ = r.position;
      }
    }
  }

  // Applies the best candidate, re-rates the touched elements and queues their neighbours again.
  // True when the mesh's minimum rose by more than progress_gain: only that counts as progress
  // for the stopping rule (local gains elsewhere are welcome but are not what this pass is for).
  bool accept() {
    if (best_kind_ == Candidate::SsoBlend) {
      for (size_t m = 0; m < moving_.size(); ++m) {
        mesh_.points[moving_[m]].x = best_positions_[m].x;
        mesh_.points[moving_[m]].y = best_positions_[m].y;
      }
      report_.sso_moves++;
    } else {
      mesh_.points[moving_[best_node_index_]].x = best_node_position_.x;
      mesh_.points[moving_[best_node_index_]].y = best_node_position_.y;
      report_.node_moves++;
    }
    report_.accepted++;
    for (uint32_t t : touched_) {
      q_[t] = element_quality(mesh_, t, metric_);
      lowest_.set(t, q_[t]);
    }
    const bool progress = lowest_.min() > global_min_ + options_.progress_gain;
    if (progress) global_min_ = lowest_.min();
    requeue_around_touched();
    return progress;
  }

  // Every element next to a touched one (sharing a node) gets another chance: its room to
  // improve has changed. The touched ones are re-rated too.
  void requeue_around_touched() {
    for (uint32_t t : touched_) {
      const uint32_t* tv = mesh_.element(t);
      for (int i = 0; i < mesh_.element_size(t); ++i)
        for (uint32_t j = mesh_.node_elem_offsets[tv[i]]; j < mesh_.node_elem_offsets[tv[i] + 1];
             ++j) {
          const uint32_t nb = mesh_.node_elems[j];
          if ((set_aside_[nb] || touched_mark_[nb] == mark_) && pushed_mark_[nb] != mark_) {
            pushed_mark_[nb] = mark_;
            set_aside_[nb] = 0;
            queue_.push(nb, q_[nb]);
          }
        }
    }
  }

  // Relaxation (the sequential scheme of GETMe [33], with SSO as the element transformation) at
  // step size rho: the worst element's free nodes step a little towards its SSO shape, kept
  // whenever every touched element stays valid, even if a neighbour gets a little worse; the
  // state of the best minimum seen at the end of a round is kept. Where the climb stalls on a
  // plateau of equally bad elements, these small steps move the whole plateau up together.
  void relax(double rho) {
    const size_t ne = q_.size();
    budget_ = report_.evaluations + work_for(options_.relax_max_evaluations_per_element);
    double best_global = lowest_.min();
    undo_.begin(mesh_.num_nodes());
    std::fill(set_aside_.begin(), set_aside_.end(), 0);
    queue_.fill(q_);
    int rounds_without_gain = 0;
    size_t steps_in_round = 0;
    uint32_t e = 0;
    while (!queue_.empty() && rounds_without_gain < options_.relax_rounds_without_gain &&
           !out_of_work()) {
      if (set_aside_[e = queue_.pop()]) continue;
      report_.relax_steps++;
      relax_step(e, rho);
      if (++steps_in_round == size_t(options_.relax_steps_per_round)) {
        steps_in_round = 0;
        // The best state is always kept; only a rise above progress_gain resets the count.
        const double now = lowest_.min();
        if (now > best_global + options_.progress_gain)
          rounds_without_gain = 0;
        else
          rounds_without_gain++;
        if (now > best_global) {
          best_global = now;
          undo_.keep();
        }
      }
    }
    if (!(lowest_.min() > best_global)) undo_.restore(mesh_.points);
    for (size_t t = 0; t < ne; ++t) q_[t] = element_quality(mesh_, t, metric_);
    lowest_ = detail::MinTree(q_);
  }

  // One relaxation step on element e: kept when every touched element stays valid, else undone
  // and e set aside until a neighbour moves.
  void relax_step(uint32_t e, double rho) {
    if (!take_free_nodes(e)) {
      set_aside_[e] = 1;
      return;
    }
    const uint32_t* v = mesh_.element(e);
    const int n = mesh_.element_size(e);
    deform(e);
    for (int i = 0, m = 0; i < n; ++i) {
      if (!movable_[v[i]]) continue;
      undo_.record(v[i], mesh_.points[v[i]]);
      Vec2 x = (1.0 - rho) * xy(saved_[size_t(m)]) + rho * shrunk_[i];
      if (slide_ && slide_->slides(v[i])) x = slide_->project(v[i], x);
      mesh_.points[v[i]].x = x.x;
      mesh_.points[v[i]].y = x.y;
      ++m;
    }
    ++mark_;
    touched_.clear();
    bool ok = true;
    for (uint32_t node : moving_)
      for (uint32_t j = mesh_.node_elem_offsets[node]; j < mesh_.node_elem_offsets[node + 1]; ++j) {
        const uint32_t t = mesh_.node_elems[j];
        if (touched_mark_[t] == mark_) continue;
        touched_mark_[t] = mark_;
        touched_.push_back(t);
        ok = ok && element_valid(mesh_, t);
        report_.evaluations += 2;  // its validity now, its quality when kept
      }
    if (!ok) {
      restore();
      set_aside_[e] = 1;
      return;
    }
    report_.relax_accepted++;
    for (uint32_t t : touched_) {
      q_[t] = element_quality(mesh_, t, metric_);
      lowest_.set(t, q_[t]);
      set_aside_[t] = 0;
      queue_.push(t, q_[t]);
    }
  }

  Mesh& mesh_;
  const std::vector<uint8_t>& movable_;
  const BoundarySlide* slide_;
  const Metric metric_;   ///< the quality whose minimum is raised
  const double stretch_;  ///< the single-element SSO's sigma (eq. 4)
  const FinishOptions& options_;
  FinishReport report_;
  std::vector<double> q_;  ///< every element's current quality
  detail::WorstFirstQueue queue_;
  detail::MinTree lowest_;
  double global_min_ = 0;           ///< the mesh's minimum at the last progress (the climb's rule)
  size_t budget_ = 0;               ///< the count of evaluations at which this phase stops
  std::vector<uint8_t> set_aside_;  ///< refused: not tried again until a neighbour moves
  // The attempt on one element: its free nodes and their positions, the elements around them.
  std::vector<uint32_t> moving_, touched_;
  std::vector<Vec3> saved_;
  std::vector<uint32_t> touched_mark_, pushed_mark_;
  UndoLog undo_;  ///< the relaxation's way back to its best state
  uint32_t mark_ = 0;
  CornerScratch corners_, shrunk_;
  std::vector<Vec2> target_;
  // The best candidate of the attempt so far (initially: the current state).
  Candidate best_kind_ = Candidate::None;
  std::vector<double> best_sorted_, trial_sorted_;
  std::vector<Vec2> best_positions_;  ///< SSO blend: the free nodes' positions
  size_t best_node_index_ = 0;        ///< node search: which free node, and where
  Vec2 best_node_position_{};
};

}  // namespace

FinishReport finish_worst_elements(Mesh& mesh, const std::vector<uint8_t>& movable,
                                   const BoundarySlide* slide, Metric metric, double stretch,
                                   const FinishOptions& options) {
  return FinishPass(mesh, movable, slide, metric, stretch, options).run();
}

}  // namespace meshsmooth
