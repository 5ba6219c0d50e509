// The undo history: snapshots of the positions and pins to go back and forward through, within a
// memory budget (the oldest go first). GL-free.
#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "core/mesh/geometry.h"

namespace meshsmooth::studio {

/// One entry of the undo history: the positions and pins at a moment, and what led there.
struct Snapshot {
  std::vector<Vec3> points;
  std::vector<uint8_t> pinned;
  long cycle = 0;
  std::string label;  ///< what the step that left this state did ("step 3", "pin 17")
};

/// Positions after intermediate cycles of one run of n cycles (cycles 1..n-1 of it, the latest
/// ones that fit in half the history budget), so that every cycle is its own undo step.
struct CycleSnapshots {
  std::deque<std::vector<Vec3>> points;
  std::deque<int> cycle;  ///< cycles done in the run when points was taken
  size_t max_keep = 0;

  /// Room for as many as half the history budget holds on a mesh of `num_nodes` nodes.
  static CycleSnapshots for_mesh(size_t num_nodes);
  void keep(const std::vector<Vec3>& p, int c);
  /// Drops the states kept at `cycles` cycles or later (a cancelled run may end on one).
  void drop_from(int cycles);
};

class History {
 public:
  /// At most this many bytes of snapshots are kept; the oldest go first.
  static constexpr size_t kBytes = size_t(1) << 30;

  void clear();
  /// Records `before` as the state to go back to, before an undoable change; the states undone
  /// so far can no longer be redone.
  void push(Snapshot before);
  /// After push() of the state before a run of cycles: the states the run passed through, each
  /// its own undo step (`pinned` unchanged during the run, `first` the cycle the run started at).
  void push_cycles(CycleSnapshots run, const std::vector<uint8_t>& pinned, long first);
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  /// Steps back: returns the state to restore, and keeps `now` (labelled as the step undone) to
  /// redo. Only when can_undo().
  Snapshot undo(Snapshot now);
  /// Steps forward, the mirror of undo(). Only when can_redo().
  Snapshot redo(Snapshot now);
  size_t undo_depth() const { return undo_.size(); }
  size_t redo_depth() const { return redo_.size(); }
  const std::deque<Snapshot>& undo_stack() const { return undo_; }

 private:
  void trim();
  std::deque<Snapshot> undo_, redo_;
};

}  // namespace meshsmooth::studio
