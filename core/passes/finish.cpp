#include "core/passes/finish.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <queue>

#include "core/detail/corner_scratch.h"
#include "core/passes/node_search.h"
#include "core/planar/sso.h"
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

bool element_valid(const Mesh& mesh, size_t e) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  CornerScratch p;
  for (int i = 0; i < n; ++i) p[i] = xy(mesh.points[v[i]]);
  return polygon_is_valid(p, n);
}

// The minimum of an array under point updates: a complete binary tree of minima over the leaves.
class MinTree {
 public:
  explicit MinTree(const std::vector<double>& values) {
    while (leaves_ < values.size()) leaves_ *= 2;
    tree_.assign(2 * leaves_, 2.0);  // above every quality
    std::copy(values.begin(), values.end(), tree_.begin() + long(leaves_));
    for (size_t k = leaves_ - 1; k >= 1; --k) tree_[k] = std::min(tree_[2 * k], tree_[2 * k + 1]);
  }
  double min() const { return tree_[1]; }
  void set(size_t i, double value) {
    size_t k = leaves_ + i;
    tree_[k] = value;
    for (k /= 2; k >= 1; k /= 2) tree_[k] = std::min(tree_[2 * k], tree_[2 * k + 1]);
  }

 private:
  size_t leaves_ = 1;
  std::vector<double> tree_;
};

}  // namespace

FinishReport finish_worst_elements(Mesh& mesh, const std::vector<uint8_t>& movable,
                                   const BoundarySlide* slide, Metric metric, double stretch,
                                   const FinishOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  FinishReport report;
  const size_t ne = mesh.num_elements();
  std::vector<double> q(ne);
  bool valid = true;
  for (size_t e = 0; e < ne; ++e) {
    q[e] = element_quality(mesh, e, metric);
    valid = valid && element_valid(mesh, e);
  }
  auto summarize = [&](double* mean, double* mn) { mean_and_min(q, mean, mn); };
  summarize(&report.mean_before, &report.min_before);
  if (!valid) {
    report.skipped = true;
    report.stop_reason = "mesh has invalid elements";
    report.mean_after = report.mean_before;
    report.min_after = report.min_before;
    return report;
  }

  std::vector<uint32_t> version(ne, 0);
  std::vector<uint8_t> set_aside(ne, 0);
  using Heap = std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>>;
  Heap heap;
  // Every element once, built in O(E) into storage sized for the pushes that follow (a quarter
  // more), not grown by doubling: 16 bytes an entry is the pass's largest array. The pop order
  // does not depend on how the heap was built: entries are ordered by (quality, element), and
  // of two entries for one element only the current version is acted on.
  auto fill_heap = [&]() {
    heap = Heap();
    std::vector<HeapEntry> entries;
    entries.reserve(ne + ne / 4 + 16);
    for (size_t e = 0; e < ne; ++e) entries.push_back({q[e], uint32_t(e), ++version[e]});
    heap = Heap(std::greater<HeapEntry>(), std::move(entries));
  };
  // Every element's current quality in a min tree: its root is the mesh's minimum, which is
  // what the stopping rule watches (O(log E) per changed element, 16 bytes per element; an
  // ordered set of (quality, element) cost 48 and most of the pass's time on 10^6 elements).
  MinTree lowest(q);
  double global_min = lowest.min();

  // Per-attempt scratch, reused.
  std::vector<uint32_t> moving, touched;
  std::vector<uint32_t> touched_mark(ne, 0), pushed_mark(ne, 0);
  uint32_t mark = 0;
  std::vector<Vec3> saved;
  std::vector<Vec2> target, best_positions;
  std::vector<double> old_sorted, trial_sorted, best_sorted;
  CornerScratch corners, shrunk;

  // The climb: worst element first, keep a move only when the touched qualities rise (leximin).
  auto climb = [&]() {
  std::fill(set_aside.begin(), set_aside.end(), 0);
  fill_heap();
  global_min = lowest.min();
  const size_t max_attempts = report.attempts + size_t(options.max_attempts_per_element * double(ne)) + 1;
  int failures_in_row = 0;
  report.stop_reason = "no element left that can improve";
  while (!heap.empty()) {
    if (report.attempts >= max_attempts) {
      report.stop_reason = "attempt limit";
      break;
    }
    if (failures_in_row >= options.max_failures_in_row) {
      report.stop_reason = "attempts without gain";
      break;
    }
    const HeapEntry top = heap.top();
    heap.pop();
    const uint32_t e = top.element;
    if (top.version != version[e] || set_aside[e]) continue;
    report.attempts++;

    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    moving.clear();
    for (int i = 0; i < n; ++i)
      if (movable[v[i]]) moving.push_back(v[i]);
    if (moving.empty()) {
      set_aside[e] = 1;
      failures_in_row++;
      continue;
    }
    // Every element around a node that may move: the set whose minimum must rise.
    ++mark;
    touched.clear();
    for (uint32_t node : moving)
      for (uint32_t j = mesh.node_elem_offsets[node]; j < mesh.node_elem_offsets[node + 1]; ++j) {
        const uint32_t t = mesh.node_elems[j];
        if (touched_mark[t] != mark) {
          touched_mark[t] = mark;
          touched.push_back(t);
        }
      }
    double old_min = 2.0;
    for (uint32_t t : touched) old_min = std::min(old_min, q[t]);
    old_sorted.clear();
    for (uint32_t t : touched) old_sorted.push_back(q[t]);
    std::sort(old_sorted.begin(), old_sorted.end());

    saved.clear();
    for (uint32_t node : moving) saved.push_back(mesh.points[node]);
    auto restore = [&] {
      for (size_t m = 0; m < moving.size(); ++m) mesh.points[moving[m]] = saved[m];
    };
    // Better than the best candidate so far (initially: the current state).
    best_sorted = old_sorted;
    auto beats_best = [&]() {
      return options.search.leximin ? leximin_better(trial_sorted, best_sorted, options.min_gain)
                                    : trial_sorted.front() > best_sorted.front() + options.min_gain;
    };
    // Whether the current trial positions beat the best so far, scored into `trial_sorted`
    // (false as well when a touched element is invalid). An element below the best minimum
    // loses in either order at once; validity is tested only for a winner (it costs as much as
    // the quality, and most trials lose).
    auto trial_wins = [&]() {
      trial_sorted.clear();
      const double reject_below = best_sorted.front() - options.min_gain;
      for (uint32_t t : touched) {
        const double qt = element_quality(mesh, t, metric);
        if (!(qt >= reject_below)) return false;
        trial_sorted.push_back(qt);
      }
      std::sort(trial_sorted.begin(), trial_sorted.end());
      if (!beats_best()) return false;
      for (uint32_t t : touched)
        if (!element_valid(mesh, t)) return false;
      return true;
    };

    double best_min = old_min;
    int best_kind = 0;  // 0 none, 1 SSO blend, 2 node search
    best_positions.assign(moving.size(), Vec2{});

    // Candidate 1: SSO on this element alone (eq. 3-5), blended.
    for (int i = 0; i < n; ++i) corners[i] = xy(mesh.points[v[i]]);
    sso_deform(corners, n, metric, metric, stretch, shrunk);
    target.assign(moving.size(), Vec2{});
    for (size_t m = 0, i = 0; i < size_t(n); ++i)
      if (movable[v[i]]) target[m++] = shrunk[i];
    for (double rho : options.blends) {
      for (size_t m = 0; m < moving.size(); ++m) {
        const uint32_t node = moving[m];
        Vec2 x = (1.0 - rho) * xy(saved[m]) + rho * target[m];
        if (slide && slide->slides(node)) x = slide->project(node, x);
        mesh.points[node].x = x.x;
        mesh.points[node].y = x.y;
      }
      if (trial_wins()) {
        best_sorted = trial_sorted;
        best_min = best_sorted.front();
        best_kind = 1;
        for (size_t k = 0; k < moving.size(); ++k) best_positions[k] = xy(mesh.points[moving[k]]);
      }
      restore();
    }

    // Candidate 2: one free interior node to its own best place.
    size_t best_node_index = 0;
    Vec2 best_node_position{};
    if (options.node_search) {
      for (size_t m = 0; m < moving.size(); ++m) {
        const uint32_t node = moving[m];
        if (slide && slide->slides(node)) continue;
        NodeSearchResult r = best_position_for_node(mesh, node, metric, options.search);
        if (r.min_quality < best_min) continue;
        mesh.points[node].x = r.position.x;
        mesh.points[node].y = r.position.y;
        const bool better = trial_wins();
        restore();
        if (better) {
          best_sorted = trial_sorted;
          best_min = best_sorted.front();
          best_kind = 2;
          best_node_index = m;
          best_node_position = r.position;
        }
      }
    }

    if (best_kind == 0) {
      set_aside[e] = 1;
      failures_in_row++;
      continue;
    }
    if (best_kind == 1) {
      for (size_t m = 0; m < moving.size(); ++m) {
        mesh.points[moving[m]].x = best_positions[m].x;
        mesh.points[moving[m]].y = best_positions[m].y;
      }
      report.sso_moves++;
    } else {
      mesh.points[moving[best_node_index]].x = best_node_position.x;
      mesh.points[moving[best_node_index]].y = best_node_position.y;
      report.node_moves++;
    }
    report.accepted++;
    for (uint32_t t : touched) {
      q[t] = element_quality(mesh, t, metric);
      lowest.set(t, q[t]);
    }
    // Only a rise of the mesh's minimum counts as progress for the stopping rule: local gains
    // elsewhere are welcome but are not what this pass is for.
    if (lowest.min() > global_min + options.progress_gain) {
      global_min = lowest.min();
      failures_in_row = 0;
    } else {
      failures_in_row++;
    }
    // Re-rate the touched elements, and give every element next to them (sharing a node) another
    // chance: their room to improve has changed.
    for (uint32_t t : touched) {
      const uint32_t* tv = mesh.element(t);
      for (int i = 0; i < mesh.element_size(t); ++i)
        for (uint32_t j = mesh.node_elem_offsets[tv[i]]; j < mesh.node_elem_offsets[tv[i] + 1];
             ++j) {
          const uint32_t nb = mesh.node_elems[j];
          if ((set_aside[nb] || touched_mark[nb] == mark) && pushed_mark[nb] != mark) {
            pushed_mark[nb] = mark;
            set_aside[nb] = 0;
            heap.push({q[nb], nb, ++version[nb]});
          }
        }
    }
  }
  heap = decltype(heap)();
  };
  climb();
  report.min_after_climb = lowest.min();

  // Relaxation (the sequential scheme of GETMe [33], with SSO as the element transformation), once
  // for each step size in turn, largest first: the
  // worst element's free nodes step a little (rho) towards its SSO shape, kept whenever every
  // touched element stays valid, even if a neighbour gets a little worse; the state of the best
  // minimum seen at the end of a round is returned. Where the climb above stalls on a plateau of
  // equally bad elements, these small steps move the whole plateau up together.
  const std::vector<double> no_phases;
  for (const double rho : options.relax ? options.relax_rhos : no_phases) {
    if (!(rho > 0)) continue;
    std::vector<Vec3> best_points = mesh.points;
    double best_global = lowest.min();
    std::fill(set_aside.begin(), set_aside.end(), 0);
    fill_heap();
    int rounds_without_gain = 0;
    size_t steps_in_round = 0;
    const size_t max_steps = size_t(options.relax_max_steps_per_element * double(ne)) + 1;
    size_t steps = 0;
    while (!heap.empty() && rounds_without_gain < options.relax_rounds_without_gain &&
           steps++ < max_steps) {
      const HeapEntry top = heap.top();
      heap.pop();
      const uint32_t e = top.element;
      if (top.version != version[e] || set_aside[e]) continue;
      report.relax_steps++;
      const uint32_t* v = mesh.element(e);
      const int n = mesh.element_size(e);
      moving.clear();
      for (int i = 0; i < n; ++i)
        if (movable[v[i]]) moving.push_back(v[i]);
      if (!moving.empty()) {
        for (int i = 0; i < n; ++i) corners[i] = xy(mesh.points[v[i]]);
        sso_deform(corners, n, metric, metric, stretch, shrunk);
        saved.clear();
        for (uint32_t node : moving) saved.push_back(mesh.points[node]);
        for (int i = 0, m = 0; i < n; ++i) {
          if (!movable[v[i]]) continue;
          Vec2 x = (1.0 - rho) * xy(saved[size_t(m)]) + rho * shrunk[i];
          if (slide && slide->slides(v[i])) x = slide->project(v[i], x);
          mesh.points[v[i]].x = x.x;
          mesh.points[v[i]].y = x.y;
          ++m;
        }
        ++mark;
        touched.clear();
        bool ok = true;
        for (uint32_t node : moving)
          for (uint32_t j = mesh.node_elem_offsets[node]; j < mesh.node_elem_offsets[node + 1]; ++j) {
            const uint32_t t = mesh.node_elems[j];
            if (touched_mark[t] == mark) continue;
            touched_mark[t] = mark;
            touched.push_back(t);
            ok = ok && element_valid(mesh, t);
          }
        if (ok) {
          report.relax_accepted++;
          for (uint32_t t : touched) {
            q[t] = element_quality(mesh, t, metric);
            lowest.set(t, q[t]);
            set_aside[t] = 0;
            heap.push({q[t], t, ++version[t]});
          }
        } else {
          for (size_t m = 0; m < moving.size(); ++m) mesh.points[moving[m]] = saved[m];
          set_aside[e] = 1;
        }
      } else {
        set_aside[e] = 1;
      }
      if (++steps_in_round == size_t(options.relax_steps_per_round)) {
        steps_in_round = 0;
        // The best state is always kept; only a rise above progress_gain resets the count.
        const double now = lowest.min();
        if (now > best_global + options.progress_gain)
          rounds_without_gain = 0;
        else
          rounds_without_gain++;
        if (now > best_global) {
          best_global = now;
          best_points = mesh.points;
        }
      }
    }
    if (lowest.min() > best_global) best_points = mesh.points;
    mesh.points = best_points;
    for (size_t e = 0; e < ne; ++e) q[e] = element_quality(mesh, e, metric);
    lowest = MinTree(q);
  }
  // The relaxation lets elements above the minimum get worse; a second climb takes them back up.
  if (options.relax && !options.relax_rhos.empty()) climb();
  summarize(&report.mean_after, &report.min_after);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace ms
