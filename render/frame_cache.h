// The last full drawing of the mesh layers, kept in an offscreen framebuffer (colour texture and
// depth renderbuffer) of the window's size. While nothing that the drawing depends on changed
// (positions, qualities, flags, camera, style, window size), a frame copies it to the window
// (one glBlitFramebuffer) and draws only the panels on top, so idle and UI-only frames cost no
// mesh drawing however big the mesh is.
#pragma once
#include <vector>

namespace meshsmooth::render {

class FrameCache {
 public:
  FrameCache() = default;
  ~FrameCache();
  FrameCache(const FrameCache&) = delete;
  FrameCache& operator=(const FrameCache&) = delete;

  /// True when the cached picture was drawn for `key` (whatever identifies the drawing) at this
  /// size.
  bool holds(const std::vector<double>& key, int width, int height) const {
    return valid_ && key == key_ && width == width_ && height == height_;
  }
  /// Binds the offscreen framebuffer (created or resized to width x height) for the drawing of
  /// `key`; the caller clears and draws, then calls end().
  void begin(const std::vector<double>& key, int width, int height) {
    bind(width, height);
    assign(key);
  }
  /// True when it holds a complete picture (of whatever key) of this size.
  bool holds_size(int width, int height) const {
    return valid_ && width == width_ && height == height_;
  }
  /// Binds the offscreen framebuffer (created or resized to width x height; a resize loses the
  /// picture) without claiming a picture: for a drawing that takes several frames, which calls
  /// assign() once it is complete.
  void bind(int width, int height);
  /// The framebuffer now holds the complete drawing of `key`.
  void assign(const std::vector<double>& key) {
    key_ = key;
    valid_ = true;
  }
  /// Rebinds the window's framebuffer.
  void end();
  /// Forgets the picture (the next frame redraws).
  void invalidate() { valid_ = false; }
  /// Copies the picture into the window's framebuffer (bound afterwards).
  void blit() const;
  /// Copies it stretched to dst_width x dst_height with linear filtering (the coarse frames are
  /// drawn at reduced resolution: under a software rasteriser their cost is mostly per pixel).
  void blit_scaled(int dst_width, int dst_height) const;

 private:
  unsigned fbo_ = 0, color_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
  bool valid_ = false;
  std::vector<double> key_;
};

}  // namespace meshsmooth::render
