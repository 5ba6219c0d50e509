#include "render/progressive_redraw.h"

#include "render/gl.h"

namespace meshsmooth::render {

ProgressiveStep ProgressiveRedraw::advance(FrameCache& target, const std::vector<double>& key,
                                           int width, int height,
                                           const std::vector<ViewDraw>& views, size_t max_chunks,
                                           double spent_ms) {
  ProgressiveStep step;
  target.bind(width, height);
  if (!active_ || key != key_ || width != width_ || height != height_) {
    std::vector<PrimitiveRuns> parts;
    part_view_.clear();
    part_layer_.clear();
    for (size_t i = 0; i < views.size(); ++i)
      for (LayerRuns& l : views[i].renderer->plan(views[i].view, views[i].style)) {
        parts.push_back(std::move(l.runs));
        part_view_.push_back(i);
        part_layer_.push_back(l.layer);
      }
    schedule_.restart(std::move(parts), MeshRenderer::kChunkTriangles);
    view_started_.assign(views.size(), false);
    key_ = key;
    width_ = width;
    height_ = height;
    active_ = true;
    pass_start_ = std::chrono::steady_clock::now();
    pass_frames_ = 0;
    step.restarted = true;
    glViewport(0, 0, width, height);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const size_t before = schedule_.chunks_handed_out();
  for (const DrawPiece& d :
       schedule_.next(max_chunks == 0 ? budget_.chunks(spent_ms) : max_chunks)) {
    const size_t i = part_view_[d.part];
    // A view's first piece clears its depth (3D), as a one-frame draw() does.
    views[i].renderer->draw_part(views[i].view, views[i].style, part_layer_[d.part],
                                 {{d.first, d.count}}, !view_started_[i]);
    view_started_[i] = true;
  }
  step.chunks = schedule_.chunks_handed_out() - before;
  // The wall time of the drawing itself: GL queues the commands, glFinish waits for the pixels.
  glFinish();
  step.draw_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (max_chunks == 0) budget_.record(step.chunks, step.draw_ms);
  ++pass_frames_;
  target.end();
  if (schedule_.complete()) {
    target.assign(key);
    pass_ms_ = pass_ms();
    active_ = false;
    step.complete = true;
  }
  return step;
}

double ProgressiveRedraw::pass_ms() const {
  if (!active_) return pass_ms_;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - pass_start_)
      .count();
}

}  // namespace meshsmooth::render
