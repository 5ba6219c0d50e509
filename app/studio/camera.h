// The 2D view: which world point is at the viewport's centre and how many pixels a world unit
// spans. Screen coordinates are pixels from the viewport's top-left corner, y down; world y is up.
// GL-free so that tests can check zoom and fit.
#pragma once
#include "core/mesh/geometry.h"

namespace meshsmooth::studio {

struct Viewport {
  double width = 1, height = 1;  ///< pixels
};

struct Camera2D {
  Vec2 center;         ///< world point at the viewport's centre
  double scale = 1.0;  ///< pixels per world unit

  Vec2 to_screen(Vec2 world, Viewport vp) const {
    return {vp.width / 2 + (world.x - center.x) * scale,
            vp.height / 2 - (world.y - center.y) * scale};
  }
  Vec2 to_world(Vec2 screen, Viewport vp) const {
    return {center.x + (screen.x - vp.width / 2) / scale,
            center.y - (screen.y - vp.height / 2) / scale};
  }
  /// Moves the view with the cursor: a drag of (dx, dy) pixels drags the world along.
  void pan(double dx, double dy) {
    center.x -= dx / scale;
    center.y += dy / scale;
  }
  /// Zooms by `factor` keeping the world point under `screen` fixed on screen.
  void zoom_at(Vec2 screen, double factor, Viewport vp) {
    Vec2 before = to_world(screen, vp);
    scale *= factor;
    Vec2 after = to_world(screen, vp);
    center += before - after;
  }
  /// Shows the box [lo, hi] whole and centred, with `margin` (a fraction) left around it.
  void fit(Vec2 lo, Vec2 hi, Viewport vp, double margin = 0.05) {
    center = 0.5 * (lo + hi);
    double w = hi.x - lo.x, h = hi.y - lo.y;
    double sx = w > 0 ? vp.width / w : 1e300, sy = h > 0 ? vp.height / h : 1e300;
    double s = sx < sy ? sx : sy;
    scale = s < 1e300 ? s * (1 - 2 * margin) : 1.0;
  }
};

}  // namespace meshsmooth::studio
