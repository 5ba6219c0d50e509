#include "app/studio/history.h"

#include <algorithm>

namespace meshsmooth::studio {

CycleSnapshots CycleSnapshots::for_mesh(size_t num_nodes) {
  CycleSnapshots s;
  s.max_keep = History::kBytes / 2 / std::max<size_t>(1, num_nodes * sizeof(Vec3));
  return s;
}

void CycleSnapshots::keep(const std::vector<Vec3>& p, int c) {
  if (max_keep == 0) return;
  if (points.size() == max_keep) {
    points.pop_front();
    cycle.pop_front();
  }
  points.push_back(p);
  cycle.push_back(c);
}

void CycleSnapshots::drop_from(int cycles) {
  while (!cycle.empty() && cycle.back() >= cycles) {
    cycle.pop_back();
    points.pop_back();
  }
}

void History::clear() {
  undo_.clear();
  redo_.clear();
}

void History::push(Snapshot before) {
  undo_.push_back(std::move(before));
  redo_.clear();
  trim();
}

void History::push_cycles(CycleSnapshots run, const std::vector<uint8_t>& pinned, long first) {
  for (size_t i = 0; i < run.points.size(); ++i) {
    const long at = first + run.cycle[i];
    undo_.push_back(
        Snapshot{std::move(run.points[i]), pinned, at, "cycle " + std::to_string(at + 1)});
  }
  trim();
}

Snapshot History::undo(Snapshot now) {
  Snapshot back = std::move(undo_.back());
  undo_.pop_back();
  now.label = back.label;
  redo_.push_back(std::move(now));
  return back;
}

Snapshot History::redo(Snapshot now) {
  Snapshot forward = std::move(redo_.back());
  redo_.pop_back();
  now.label = forward.label;
  undo_.push_back(std::move(now));
  return forward;
}

void History::trim() {
  if (undo_.empty()) return;
  // Every snapshot is of the same mesh: its positions, its pins, a little bookkeeping.
  const size_t per = undo_.back().points.size() * (sizeof(Vec3) + 1) + 64;
  while (undo_.size() > 1 && undo_.size() * per > kBytes) undo_.pop_front();
}

}  // namespace meshsmooth::studio
