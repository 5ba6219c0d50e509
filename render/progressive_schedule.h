// The full drawing of the mesh layers cut into chunks drawn over several frames, so that no frame
// holds the window for the whole drawing of a big mesh (under a software rasteriser a million
// elements take 0.6-1.4 s). GL-free: the renderer says which primitive runs each part of the
// drawing sends (MeshRenderer::plan), ProgressiveSchedule hands them out a few chunks a frame in
// the order a one-frame drawing sends them (so the finished picture is the same, pixel for
// pixel), and FrameBudget sizes the chunks per frame from the measured drawing time.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace meshsmooth::render {

/// Runs of primitives (first, count), in drawing order.
using PrimitiveRuns = std::vector<std::array<uint32_t, 2>>;

/// A piece of one frame's drawing: primitives [first, first + count) of part `part`.
struct DrawPiece {
  size_t part = 0;
  uint32_t first = 0, count = 0;
};

/// One pass over the parts of a drawing (each part a list of primitive runs, parts drawn one
/// after the other), cut into chunks of at most `chunk` primitives: a run is cut at multiples of
/// `chunk` from its start, so runs made of whole culling chunks are cut at the culling chunks.
/// Every chunk is handed out exactly once per pass, in order; restart() begins a new pass.
class ProgressiveSchedule {
 public:
  /// Begins a pass over `parts`. Cost O(runs).
  void restart(std::vector<PrimitiveRuns> parts, size_t chunk);
  /// The next at most `max_chunks` chunks (at least one while any remain), consecutive chunks of
  /// one run merged into one piece (one draw call). Empty when the pass is done.
  std::vector<DrawPiece> next(size_t max_chunks);
  /// Ends the pass without drawing the rest (done() is true, complete() false).
  void cancel();
  /// No chunk left to hand out.
  bool done() const { return part_ >= parts_.size(); }
  /// The pass handed out every chunk (false after cancel() or before the first restart()).
  bool complete() const { return done() && !cancelled_ && started_; }
  size_t total_chunks() const { return total_chunks_; }
  size_t chunks_handed_out() const { return handed_out_; }

 private:
  std::vector<PrimitiveRuns> parts_;
  size_t chunk_ = 1;
  size_t part_ = 0, run_ = 0;  ///< the next chunk: part, run within it,
  uint32_t offset_ = 0;        ///< and primitives of that run already handed out
  size_t total_chunks_ = 0, handed_out_ = 0;
  bool cancelled_ = false, started_ = false;
  void skip_empty();
};

struct FrameBudgetOptions {
  /// Drawing time aimed at per frame (ms). With the rest of a frame (blit, panels, swap: 8-30 ms
  /// under llvmpipe) it keeps a frame under ~100 ms.
  double target_ms = 50;
  /// Chunks drawn in the first frame, before any measurement: 16 x 4,096 triangles take 10-25
  /// ms under llvmpipe on two cores.
  size_t initial_chunks = 16;
  /// The budget at most doubles from one frame to the next, so that a cheap layer (nodes, a
  /// culled-away part) followed by an expensive one cannot make one frame very long.
  double max_growth = 2.0;
};

/// Chunks per frame from the measured cost of the chunks drawn: the estimate of ms per chunk
/// follows a slower measurement at once (one long frame, then back within the target) and a
/// faster one by halves (so one unusually quick frame does not overshoot the next).
class FrameBudget {
 public:
  explicit FrameBudget(FrameBudgetOptions options = {}) : options_(options) {}
  /// Chunks to draw in the next frame (>= 1).
  size_t chunks() const { return chunks_; }
  /// The same in a frame that has already spent `spent_ms` of the target on other work (the
  /// re-upload after a cycle): only the chunks that fit the rest, at least one.
  size_t chunks(double spent_ms) const;
  /// `chunks` chunks took `ms` to draw (ignored when chunks is 0).
  void record(size_t chunks, double ms);
  /// The current estimate of one chunk's drawing time (ms; negative before any measurement).
  double ms_per_chunk() const { return ms_per_chunk_; }
  const FrameBudgetOptions& options() const { return options_; }

 private:
  FrameBudgetOptions options_;
  size_t chunks_ = options_.initial_chunks > 0 ? options_.initial_chunks : 1;
  double ms_per_chunk_ = -1;
};

}  // namespace meshsmooth::render
