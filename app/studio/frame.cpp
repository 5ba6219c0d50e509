#include "app/studio/frame.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/quality/stats.h"
#include "render/gl.h"

namespace meshsmooth::studio {

namespace {

// Where view `r` lies in the framebuffer, and how the cameras map the mesh into it.
render::ViewTransform transform_for(const Document& doc, const Region& r, const Framebuffer& fb) {
  render::ViewTransform v;
  v.x = int(std::lround(r.x * fb.sx));
  v.width = std::max(1, int(std::lround(r.w * fb.sx)));
  v.height = std::max(1, int(std::lround(r.h * fb.sy)));
  v.y = fb.height - v.height - int(std::lround(r.y * fb.sy));
  v.center_x = doc.view.camera.center.x;
  v.center_y = doc.view.camera.center.y;
  v.scale = doc.view.camera.scale * fb.sx;
  if (doc.mesh().dim == 3) {
    v.perspective = true;
    v.view_matrix = doc.view.camera3d.view_matrix();
    v.projection_matrix = doc.view.camera3d.projection_matrix(r.viewport());
  }
  return v;
}

render::DrawStyle style_for(const Document& doc, const Region& r, bool before) {
  const double pixels_per_unit =
      doc.mesh().dim == 3 ? doc.view.camera3d.pixels_per_unit(r.viewport()) : doc.view.camera.scale;
  render::DrawStyle style;
  style.colormap = doc.view.colormap;
  style.reversed = doc.view.reversed;
  style.range = doc.color_range();
  // Each edge fades out below a few pixels on screen (render::kEdgeFadeStart); when the mean
  // edge is under a pixel almost all would, and the layer (the costliest) is not drawn at all.
  style.edges = doc.view.show_edges && doc.mean_edge() * pixels_per_unit >= 1.0;
  style.nodes = int(doc.view.nodes);
  style.ghost = doc.view.ghost && !before;
  style.lines = doc.view.show_features && doc.mesh().dim == 3 && !before;
  if (doc.view.highlight) {
    style.highlight = true;
    style.highlight_range = *doc.view.highlight;
  }
  return style;
}

void summary(const char* what, std::vector<double> v) {
  if (v.empty()) return;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  std::fprintf(stderr, "timing: %-22s n=%-5zu mean %8.2f ms  median %8.2f  p95 %8.2f  max %8.2f\n",
               what, v.size(), sum / double(v.size()), v[v.size() / 2],
               v[std::min(v.size() - 1, size_t(double(v.size()) * 0.95))], v.back());
}

}  // namespace

FrameDrawer::FrameDrawer(bool scripted, bool timing)
    : scripted_(scripted), timing_(timing), renderer_(std::make_unique<render::MeshRenderer>()) {}

FrameDrawer::~FrameDrawer() = default;

void FrameDrawer::sync(const Document& doc) {
  const auto start = std::chrono::steady_clock::now();
  const uint64_t points_before = seen_.points;
  if (doc.has_mesh()) {
    const Document::Revisions& rev = doc.revisions();
    const Mesh& mesh = doc.mesh();
    const bool all = !synced_once_ || rev.topology != seen_.topology;
    if (all) {
      renderer_->set_mesh(mesh);
      renderer_->set_ghost_points(doc.original_points());
    } else if (rev.points != seen_.points) {
      renderer_->update_points(mesh);
    }
    if (all || rev.quality != seen_.quality) renderer_->update_quality(doc.quality());
    if (all || rev.flags != seen_.flags) renderer_->update_node_flags(doc.node_flags());
    if (all || rev.features != seen_.features) {
      const FeatureLineView& f = doc.feature_lines();
      renderer_->set_marked_lines(f.edges, f.corners, f.line_nodes);
    }
    seen_ = rev;
    synced_once_ = true;
    if (doc.view.split && (original_topology_ != rev.topology || original_metric_ != doc.metric() ||
                           !original_renderer_)) {
      if (!original_renderer_) original_renderer_ = std::make_unique<render::MeshRenderer>();
      Mesh before = mesh;
      before.points = doc.original_points();
      original_renderer_->set_mesh(before);
      original_renderer_->update_quality(element_qualities(before, doc.metric()));
      original_renderer_->update_node_flags(doc.node_flags());
      original_topology_ = rev.topology;
      original_metric_ = doc.metric();
    }
  }
  uploaded_ = seen_.points != points_before;
  if (timing_ && uploaded_) glFinish();
  upload_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (timing_ && uploaded_) upload_ms_list_.push_back(upload_ms_);
}

FrameDrawer::Plan FrameDrawer::plan(const Document& doc, const std::vector<Region>& views,
                                    const Framebuffer& fb) const {
  Plan p;
  if (!doc.has_mesh()) return p;
  for (size_t i = 0; i < views.size(); ++i) {
    const bool before = views.size() == 2 && i == 0;
    const render::ViewTransform v = transform_for(doc, views[i], fb);
    const render::DrawStyle style = style_for(doc, views[i], before);
    p.draws.push_back({v, style, before});
    p.camera_key.insert(p.camera_key.end(), {double(v.x), double(v.y), double(v.width),
                                             double(v.height), v.center_x, v.center_y, v.scale});
    if (v.perspective) {
      p.camera_key.insert(p.camera_key.end(), v.view_matrix.begin(), v.view_matrix.end());
      p.camera_key.insert(p.camera_key.end(), v.projection_matrix.begin(),
                          v.projection_matrix.end());
    }
    p.key.insert(p.key.end(), {double(style.colormap), double(style.reversed), style.range[0],
                               style.range[1], double(style.edges), double(style.nodes),
                               double(style.ghost), double(style.lines), double(style.highlight),
                               style.highlight_range[0], style.highlight_range[1], double(before)});
  }
  const Document::Revisions& rev = doc.revisions();
  p.key.insert(p.key.end(),
               {double(rev.points), double(rev.quality), double(rev.flags), double(rev.features),
                double(rev.topology), double(original_topology_), double(int(original_metric_))});
  p.key.insert(p.key.begin(), p.camera_key.begin(), p.camera_key.end());
  return p;
}

void FrameDrawer::note_camera(const std::vector<double>& camera_key, uint64_t topology) {
  if (camera_key != last_camera_key_) {
    // The first drawing of a mesh (and its fit) is no camera motion.
    if (!last_camera_key_.empty() && topology == camera_topology_)
      camera_changed_ = std::chrono::steady_clock::now();
    last_camera_key_ = camera_key;
  }
  camera_topology_ = topology;
}

// The coarse stand-in for this drawing key, drawn at most once per key.
void FrameDrawer::show_coarse(const Plan& p, const Framebuffer& fb) {
  const int coarse_w = std::max(1, int(fb.width * kCoarseResolution));
  const int coarse_h = std::max(1, int(fb.height * kCoarseResolution));
  if (!coarse_.holds(p.key, coarse_w, coarse_h)) {
    coarse_.begin(p.key, coarse_w, coarse_h);
    glViewport(0, 0, coarse_w, coarse_h);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (const ViewDraw& d : p.draws)
      renderer_for(d).draw_coarse(render::scaled(d.v, kCoarseResolution), d.style);
    coarse_.end();
  }
  coarse_.blit_scaled(fb.width, fb.height);
}

void FrameDrawer::draw_full(const Plan& p, const Framebuffer& fb, size_t max_chunks) {
  std::vector<render::ViewDraw> views_drawn;
  for (const ViewDraw& d : p.draws) views_drawn.push_back({&renderer_for(d), d.v, d.style});
  last_step_ = progressive_.advance(*building_, p.key, fb.width, fb.height, views_drawn, max_chunks,
                                    upload_ms_);
  if (last_step_.complete) {
    std::swap(cache_, building_);
    cache_camera_key_ = p.camera_key;
    cache_->blit();
    last_kind_ = FrameKind::Full;
    if (timing_) {
      pass_ms_.push_back(progressive_.pass_ms());
      pass_frames_.push_back(double(progressive_.pass_frames()));
    }
    return;
  }
  // Until it is complete: the previous picture where only the data changed (same camera), else
  // the stand-in if it is built (drawing it costs ~30 ms; building it 0.15-0.3 s, too long for
  // one frame), else the chunks drawn so far.
  bool coarse_ready = true;
  for (const render::ViewDraw& d : views_drawn) coarse_ready &= d.renderer->coarse_ready();
  const int coarse_w = std::max(1, int(fb.width * kCoarseResolution));
  const int coarse_h = std::max(1, int(fb.height * kCoarseResolution));
  if (cache_->holds_size(fb.width, fb.height) && cache_camera_key_ == p.camera_key)
    cache_->blit();
  else if (coarse_.holds(p.key, coarse_w, coarse_h) || coarse_ready)
    show_coarse(p, fb);
  else
    building_->blit();
  last_kind_ = FrameKind::Building;
}

void FrameDrawer::draw(const Document& doc, const std::vector<Region>& views,
                       const Framebuffer& fb) {
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  const Plan p = plan(doc, views, fb);
  note_camera(p.camera_key, doc.has_mesh() ? doc.revisions().topology : 0);
  const bool changing = !scripted_ && (camera_moving() || doc.playing);
  if (cache_->holds(p.key, fb.width, fb.height)) {
    progressive_.cancel();  // a pass for another key (the view went back to the cached one)
    cache_->blit();
    last_kind_ = FrameKind::Cached;
  } else {
    size_t in_view = 0;
    for (const ViewDraw& d : p.draws) in_view += renderer_for(d).visible_triangles(d.v);
    // Coarse while the camera moves, and while Play runs (a new picture after every cycle: the
    // full one would hold the window for a second each time on a big mesh). A script never
    // draws coarse, nor a frame that is screenshot: they show the mesh as it is.
    if (changing && in_view > kCoarseAbove && !doc.pending_screenshot) {
      show_coarse(p, fb);
      progressive_.cancel();
      last_kind_ = FrameKind::Coarse;
    } else {
      // The full picture, a budget of chunks a frame; all at once while the camera moves or
      // Play runs over a mesh small enough to go without the stand-in (a pass would restart on
      // every change and the picture would wait for the changes to stop).
      const long setting = doc.view.progressive_chunks;
      draw_full(p, fb, setting < 0 || changing ? render::ProgressiveRedraw::kAll : size_t(setting));
    }
  }
  glViewport(0, 0, fb.width, fb.height);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void FrameDrawer::record_frame(int frame, double ms, double document_ms, const char* note) {
  (uploaded_ ? upload_frame_ms_ : frame_ms_[int(last_kind_)]).push_back(ms);
  if (!std::getenv("MESHSMOOTH_STUDIO_FRAME_LOG")) return;
  std::fprintf(stderr, "frame %d: %.1f ms (document %.1f ms", frame, ms, document_ms);
  if (uploaded_) std::fprintf(stderr, ", upload %.1f ms", upload_ms_);
  if (last_kind_ == FrameKind::Building || last_kind_ == FrameKind::Full)
    std::fprintf(stderr, ", %zu chunks drawn in %.1f ms", last_step_.chunks, last_step_.draw_ms);
  std::fprintf(stderr, ")%s%s\n", *note ? " " : "", note);
}

void FrameDrawer::print_timing(const Document& doc) const {
  if (doc.has_mesh())
    std::fprintf(stderr, "timing: %zu nodes, %zu elements, %zu display triangles\n",
                 doc.mesh().num_nodes(), doc.mesh().num_elements(), renderer_->num_triangles());
  summary("frame, cached mesh", frame_ms_[int(FrameKind::Cached)]);
  summary("frame, coarse mesh", frame_ms_[int(FrameKind::Coarse)]);
  // The first full frames build fonts and upload the mesh: not steady-state.
  const std::vector<double>& full = frame_ms_[int(FrameKind::Full)];
  summary("frame, full redraw",
          full.size() > 3 ? std::vector<double>(full.begin() + 3, full.end()) : full);
  summary("frame, full building up", frame_ms_[int(FrameKind::Building)]);
  summary("frame with upload", upload_frame_ms_);
  summary("full picture complete", pass_ms_);
  if (!pass_frames_.empty()) {
    std::vector<double> f = pass_frames_;
    std::sort(f.begin(), f.end());
    std::fprintf(stderr, "timing: full picture frames    n=%-5zu median %.0f  max %.0f\n", f.size(),
                 f[f.size() / 2], f.back());
  }
  summary("upload after change", upload_ms_list_);
}

}  // namespace meshsmooth::studio
