// The 3D view of a surface mesh: a perspective camera orbiting a centre point (turntable: yaw about
// the world's y axis, pitch clamped short of the poles, so "up" never flips). Screen coordinates
// are pixels from the viewport's top-left corner, y down, as for Camera2D. GL-free so that tests
// can check orbit, fit and picking rays; the matrices it builds are column-major for OpenGL.
#pragma once
#include <array>

#include "app/studio/camera.h"
#include "core/mesh/geometry.h"

namespace meshsmooth::studio {

/// A ray from `origin` along the unit vector `dir`.
struct Ray {
  Vec3 origin, dir;
};

/// A point on screen: pixels (x right, y down) and its depth along the view direction (world
/// units in front of the eye; <= 0 behind it).
struct ScreenPoint {
  double x = 0, y = 0, depth = 0;
};

struct Camera3D {
  Vec3 center;              ///< the orbit centre, at the viewport's centre
  double distance = 1.0;    ///< eye to centre (> 0)
  double yaw = 0.0;         ///< radians about +y; 0 looks along -z (the eye on +z)
  double pitch = 0.0;       ///< radians above the xz-plane, |pitch| <= kMaxPitch
  double fov_y = 0.7854;    ///< vertical field of view, radians (45 degrees)
  double scene_radius = 1;  ///< radius of the framed bounding sphere: sets near and far planes

  static constexpr double kMaxPitch = 1.55;  ///< ~89 degrees: the turntable never flips over

  Vec3 eye() const;
  /// Unit vectors of the view: forward (eye to centre), right, up (on screen).
  void basis(Vec3* forward, Vec3* right, Vec3* up) const;

  /// Turns the eye about the centre by a drag of (dx, dy) pixels: 0.01 rad a pixel. The distance
  /// to the centre is unchanged.
  void orbit(double dx, double dy);
  /// Moves the centre (and eye) in the view plane so that the point at the centre's depth follows
  /// the cursor.
  void pan(double dx, double dy, Viewport vp);
  /// Moves the eye towards the point under `screen` on the plane through the centre facing the
  /// eye, by `factor` (> 1 closer): that point stays under the cursor.
  void zoom_at(Vec2 screen, double factor, Viewport vp);
  /// Frames the sphere (c, r) whole in the viewport with `margin` (a fraction) to spare, keeping
  /// the view direction.
  void fit(Vec3 c, double r, Viewport vp, double margin = 0.05);

  /// Pixels a world unit spans at the centre's depth.
  double pixels_per_unit(Viewport vp) const;
  ScreenPoint to_screen(Vec3 world, Viewport vp) const;
  /// The ray from the eye through the pixel `screen`.
  Ray ray(Vec2 screen, Viewport vp) const;

  /// World -> eye coordinates (column-major 4x4), eye at the origin looking down -z.
  std::array<double, 16> view_matrix() const;
  /// Eye -> clip coordinates (column-major 4x4, OpenGL's depth range), near and far planes from
  /// the distance and the scene radius.
  std::array<double, 16> projection_matrix(Viewport vp) const;
};

}  // namespace meshsmooth::studio
