// The mesh layers of a frame: the renderers kept in step with the document, and the picture
// drawn from the frame cache, as the coarse stand-in while the camera moves over a big mesh, or
// as the full picture built up over frames (the progressive redraw). Also the --timing figures.
#pragma once
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "app/studio/document.h"
#include "app/studio/view_layout.h"
#include "render/frame_cache.h"
#include "render/mesh_renderer.h"
#include "render/progressive_redraw.h"

namespace meshsmooth::studio {

/// The window's framebuffer: its size in pixels, and its pixels per window unit.
struct Framebuffer {
  int width = 1, height = 1;
  double sx = 1, sy = 1;
};

/// How a frame drew the mesh layers: from the cache, the coarse stand-in, the last chunks of a
/// full picture (complete), or chunks of one still in progress.
enum class FrameKind { Cached, Coarse, Full, Building };

class FrameDrawer {
 public:
  /// Above this many display triangles in view, camera frames draw the coarse stand-in.
  static constexpr size_t kCoarseAbove = 400000;

  /// `scripted`: never the coarse stand-in, and the redraw never hurried by camera motion (a
  /// script's screenshots show the mesh as it is). `timing`: keep the --timing figures.
  FrameDrawer(bool scripted, bool timing);
  ~FrameDrawer();

  /// Re-uploads what changed in the document since the last call (everything for a new mesh),
  /// and the split view's original; its time comes off this frame's budget of chunks.
  void sync(const Document& doc);
  /// Draws the mesh layers of `views` into the window's framebuffer, then ImGui's draw data.
  void draw(const Document& doc, const std::vector<Region>& views, const Framebuffer& fb);
  /// The last frame drew a complete picture (a screenshot may be taken).
  bool complete() const { return last_kind_ != FrameKind::Building; }
  /// A full picture is being built up: the next frame should come at once.
  bool building() const { return progressive_.in_progress(); }
  /// The camera changed less than kStillAfter ago.
  bool camera_moving() const {
    return std::chrono::steady_clock::now() - camera_changed_ < kStillAfter;
  }
  /// The mesh has more display triangles than kCoarseAbove.
  bool big_mesh() const { return renderer_->num_triangles() > kCoarseAbove; }

  /// --timing: the frame's wall time `ms` (frame number `frame`), by how it drew the mesh; with
  /// MESHSMOOTH_STUDIO_FRAME_LOG set, one line per frame with `document_ms` (the commands and
  /// the adoption of a finished job, on the UI thread) and `note` (a job started or adopted).
  void record_frame(int frame, double ms, double document_ms, const char* note);
  void print_timing(const Document& doc) const;

 private:
  struct ViewDraw {
    render::ViewTransform v;
    render::DrawStyle style;
    bool before;  ///< the split view's original
  };
  /// The views' transforms and styles, and everything the mesh layers' pixels depend on: the
  /// camera part of the key, then style and data.
  struct Plan {
    std::vector<ViewDraw> draws;
    std::vector<double> camera_key, key;
  };
  Plan plan(const Document& doc, const std::vector<Region>& views, const Framebuffer& fb) const;
  render::MeshRenderer& renderer_for(const ViewDraw& d) const {
    return d.before ? *original_renderer_ : *renderer_;
  }
  void note_camera(const std::vector<double>& camera_key, uint64_t topology);
  void show_coarse(const Plan& p, const Framebuffer& fb);
  /// The full picture, `max_chunks` a frame (render::ProgressiveRedraw::advance()).
  void draw_full(const Plan& p, const Framebuffer& fb, size_t max_chunks);

  bool scripted_, timing_;
  std::unique_ptr<render::MeshRenderer> renderer_;
  std::unique_ptr<render::MeshRenderer> original_renderer_;  ///< the split view's "before"
  uint64_t original_topology_ = ~uint64_t(0);
  Metric original_metric_ = Metric::Auto;
  Document::Revisions seen_;
  bool synced_once_ = false;
  bool uploaded_ = false;  ///< this frame re-uploaded positions
  double upload_ms_ = 0;   ///< sync()'s time in the frame being drawn
  /// The last complete full drawing of the mesh layers, and the one being drawn over several
  /// frames (swapped when it is complete); the camera part of cache_'s key.
  std::unique_ptr<render::FrameCache> cache_ = std::make_unique<render::FrameCache>();
  std::unique_ptr<render::FrameCache> building_ = std::make_unique<render::FrameCache>();
  std::vector<double> cache_camera_key_;
  render::ProgressiveRedraw progressive_;
  render::ProgressiveStep last_step_;  ///< the last frame's chunks of a full redraw
  render::FrameCache coarse_;  ///< a coarse frame, at kCoarseResolution of the window's size
  static constexpr double kCoarseResolution = 0.5;
  // The camera part of the last frame's drawing key, and when it last changed: the camera is
  // "moving" for kStillAfter after its last change, and a big mesh is then drawn coarse.
  std::vector<double> last_camera_key_;
  uint64_t camera_topology_ = 0;  ///< the mesh (topology revision) last_camera_key_ was taken on
  std::chrono::steady_clock::time_point camera_changed_{};
  static constexpr std::chrono::milliseconds kStillAfter{250};
  FrameKind last_kind_ = FrameKind::Full;
  // --timing: per-frame wall time (ms) of frames without a re-upload, by how they drew the mesh;
  // of frames with a re-upload; upload times; each full picture's time from its first chunk to
  // its completion, and its frames.
  std::vector<double> frame_ms_[4], upload_frame_ms_, upload_ms_list_, pass_ms_, pass_frames_;
};

}  // namespace meshsmooth::studio
