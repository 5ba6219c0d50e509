// The full picture of the mesh layers drawn into an offscreen framebuffer over several frames:
// each frame draws the next chunks of the drawing (render/progressive_schedule.h) within a
// budget that adapts to the measured drawing time, and the caller shows something else (the
// previous picture, the coarse stand-in) until the pass is complete. The finished picture is
// the one a single-frame drawing makes: the same draw calls' primitives in the same order.
#pragma once
#include <chrono>
#include <cstddef>
#include <vector>

#include "render/frame_cache.h"
#include "render/mesh_renderer.h"
#include "render/progressive_schedule.h"

namespace meshsmooth::render {

/// One view of a picture: the renderer that draws it, where, and how.
struct ViewDraw {
  MeshRenderer* renderer = nullptr;
  ViewTransform view;
  DrawStyle style;
};

/// What one advance() did.
struct ProgressiveStep {
  size_t chunks = 0;       ///< chunks drawn this frame
  double draw_ms = 0;      ///< their drawing time, until glFinish returned
  bool restarted = false;  ///< a new pass began this frame
  bool complete = false;   ///< the picture is complete (the target holds it)
};

class ProgressiveRedraw {
 public:
  /// Chunk budget per frame "all of them": one frame draws the whole picture.
  static constexpr size_t kAll = ~size_t(0);

  explicit ProgressiveRedraw(FrameBudgetOptions options = {}) : budget_(options) {}

  /// Draws the next chunks of the full picture of `views` for `key` into `target`, which must be
  /// the same framebuffer on every frame of a pass. A new pass (target resized and cleared)
  /// begins when key or size differ from the pass in progress, or none is in progress.
  /// `max_chunks`: 0 the adaptive budget (less what `spent_ms`, other work of this frame such as
  /// a re-upload, took of it), kAll everything, else that many. Leaves the window's framebuffer
  /// bound; on completion target holds the picture for key.
  ProgressiveStep advance(FrameCache& target, const std::vector<double>& key, int width, int height,
                          const std::vector<ViewDraw>& views, size_t max_chunks,
                          double spent_ms = 0);
  /// Forgets the pass in progress (the next advance() starts over).
  void cancel() { active_ = false; }
  bool in_progress() const { return active_; }
  /// Wall time since the pass in progress began (or the last complete pass's, from its start
  /// to its completion), and its frames so far.
  double pass_ms() const;
  size_t pass_frames() const { return pass_frames_; }
  const ProgressiveSchedule& schedule() const { return schedule_; }
  const FrameBudget& budget() const { return budget_; }

 private:
  ProgressiveSchedule schedule_;
  FrameBudget budget_;
  std::vector<size_t> part_view_;   ///< view index of each part of the schedule
  std::vector<Layer> part_layer_;   ///< and its layer
  std::vector<bool> view_started_;  ///< a piece of that view was drawn in this pass
  std::vector<double> key_;
  int width_ = 0, height_ = 0;
  bool active_ = false;
  std::chrono::steady_clock::time_point pass_start_{};
  size_t pass_frames_ = 0;
  double pass_ms_ = 0;  ///< the last complete pass's wall time
};

}  // namespace meshsmooth::render
