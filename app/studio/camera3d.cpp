#include "app/studio/camera3d.h"

#include <algorithm>
#include <cmath>

namespace meshsmooth::studio {

Vec3 Camera3D::eye() const {
  const Vec3 back{std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                  std::cos(pitch) * std::cos(yaw)};
  return center + distance * back;
}

void Camera3D::basis(Vec3* forward, Vec3* right, Vec3* up) const {
  const Vec3 f = normalized(center - eye());
  // |pitch| < pi/2, so forward is never parallel to +y and the cross product is well defined.
  const Vec3 r = normalized(cross(f, Vec3{0, 1, 0}));
  *forward = f;
  *right = r;
  *up = cross(r, f);
}

void Camera3D::orbit(double dx, double dy) {
  yaw -= 0.01 * dx;
  pitch = std::clamp(pitch + 0.01 * dy, -kMaxPitch, kMaxPitch);
}

double Camera3D::pixels_per_unit(Viewport vp) const {
  return vp.height / (2.0 * distance * std::tan(0.5 * fov_y));
}

void Camera3D::pan(double dx, double dy, Viewport vp) {
  Vec3 f, r, u;
  basis(&f, &r, &u);
  const double s = 1.0 / pixels_per_unit(vp);
  center += (-dx * s) * r + (dy * s) * u;
}

namespace {
// The point under `screen` on the plane through the centre facing the eye.
Vec3 focal_point(const Camera3D& cam, Vec2 screen, Viewport vp) {
  Vec3 f, r, u;
  cam.basis(&f, &r, &u);
  const double s = 1.0 / cam.pixels_per_unit(vp);
  return cam.center + ((screen.x - vp.width / 2) * s) * r + ((vp.height / 2 - screen.y) * s) * u;
}
}  // namespace

void Camera3D::zoom_at(Vec2 screen, double factor, Viewport vp) {
  const Vec3 before = focal_point(*this, screen, vp);
  distance /= factor;
  const Vec3 after = focal_point(*this, screen, vp);
  center += before - after;
}

void Camera3D::fit(Vec3 c, double r, Viewport vp, double margin) {
  center = c;
  scene_radius = r > 0 ? r : 1.0;
  // The sphere fits in the narrower of the two fields of view; a sphere of radius R seen from
  // distance d fills the half-angle asin(R / d).
  const double half_y = 0.5 * fov_y;
  const double half_x = std::atan(std::tan(half_y) * vp.width / std::max(vp.height, 1.0));
  const double half = std::min(half_x, half_y) * (1 - 2 * margin);
  distance = scene_radius / std::sin(half);
}

ScreenPoint Camera3D::to_screen(Vec3 world, Viewport vp) const {
  Vec3 f, r, u;
  basis(&f, &r, &u);
  const Vec3 d = world - eye();
  const double depth = dot(d, f);
  const double focal = vp.height / (2.0 * std::tan(0.5 * fov_y));  // pixels at depth 1
  const double inv = depth > 0 ? focal / depth : 0.0;
  return {vp.width / 2 + dot(d, r) * inv, vp.height / 2 - dot(d, u) * inv, depth};
}

Ray Camera3D::ray(Vec2 screen, Viewport vp) const {
  Vec3 f, r, u;
  basis(&f, &r, &u);
  const double focal = vp.height / (2.0 * std::tan(0.5 * fov_y));
  const Vec3 dir =
      f + ((screen.x - vp.width / 2) / focal) * r + ((vp.height / 2 - screen.y) / focal) * u;
  return {eye(), normalized(dir)};
}

std::array<double, 16> Camera3D::view_matrix() const {
  Vec3 f, r, u;
  basis(&f, &r, &u);
  const Vec3 e = eye();
  // Rows r, u, -f; translation -R e (column-major: element (row i, col j) at [4 j + i]).
  return {r.x, u.x, -f.x, 0, r.y,        u.y,        -f.y,      0,
          r.z, u.z, -f.z, 0, -dot(r, e), -dot(u, e), dot(f, e), 1};
}

std::array<double, 16> Camera3D::projection_matrix(Viewport vp) const {
  const double aspect = vp.width / std::max(vp.height, 1.0);
  const double t = 1.0 / std::tan(0.5 * fov_y);
  // Everything framed lies within scene_radius of the centre (more after a pan: 2x to spare).
  const double far_plane = distance + 2.0 * scene_radius;
  const double near_plane = std::max(distance - 2.0 * scene_radius, 1e-3 * far_plane);
  const double a = (far_plane + near_plane) / (near_plane - far_plane);
  const double b = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  return {t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, a, -1, 0, 0, b, 0};
}

}  // namespace meshsmooth::studio
