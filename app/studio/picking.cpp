#include "app/studio/picking.h"

#include <algorithm>
#include <cmath>

namespace meshsmooth::studio {

std::optional<size_t> nearest_node(const Mesh& mesh, Vec2 p, double radius) {
  std::optional<size_t> best;
  double best_d2 = radius * radius;
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    // Nodes used by no element are not drawn, so they are not picked either.
    const uint32_t* v = mesh.element(e);
    for (int k = 0; k < mesh.element_size(e); ++k) {
      Vec2 d = xy(mesh.points[v[k]]) - p;
      double d2 = dot(d, d);
      if (d2 <= best_d2) {
        best_d2 = d2;
        best = v[k];
      }
    }
  }
  return best;
}

bool polygon_contains(const Vec2* poly, int n, Vec2 p) {
  bool inside = false;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      inside = !inside;
  }
  return inside;
}

std::optional<size_t> element_at(const Mesh& mesh, Vec2 p) {
  Vec2 poly[kMaxElementSize];
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    double lx = 1e300, ly = 1e300, hx = -1e300, hy = -1e300;
    for (int k = 0; k < n; ++k) {
      poly[k] = xy(mesh.points[v[k]]);
      lx = std::min(lx, poly[k].x);
      hx = std::max(hx, poly[k].x);
      ly = std::min(ly, poly[k].y);
      hy = std::max(hy, poly[k].y);
    }
    if (p.x < lx || p.x > hx || p.y < ly || p.y > hy) continue;
    if (polygon_contains(poly, n, p)) return e;
  }
  return std::nullopt;
}

namespace {
// Moller-Trumbore: the ray parameter where it crosses triangle (a, b, c), if it does (t > 0).
std::optional<double> ray_triangle(const Ray& r, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = cross(r.dir, e2);
  const double det = dot(e1, p);
  const double scale = norm(e1) * norm(e2);
  if (!(std::abs(det) > 1e-14 * scale)) return std::nullopt;  // parallel or degenerate
  const double inv = 1.0 / det;
  const Vec3 s = r.origin - a;
  const double u = dot(s, p) * inv;
  if (u < 0 || u > 1) return std::nullopt;
  const Vec3 q = cross(s, e1);
  const double v = dot(r.dir, q) * inv;
  if (v < 0 || u + v > 1) return std::nullopt;
  const double t = dot(e2, q) * inv;
  if (!(t > 0)) return std::nullopt;
  return t;
}
}  // namespace

std::optional<RayHit> ray_cast(const Mesh& mesh, const Ray& ray) {
  std::optional<RayHit> best;
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int k = 1; k + 1 < n; ++k) {
      auto t = ray_triangle(ray, mesh.points[v[0]], mesh.points[v[k]], mesh.points[v[k + 1]]);
      if (t && (!best || *t < best->t)) best = RayHit{e, *t};
    }
  }
  return best;
}

std::optional<size_t> nearest_node_3d(const Mesh& mesh, const Camera3D& camera, Viewport vp,
                                      Vec2 screen, double radius_px, double surface_depth,
                                      double tolerance) {
  Vec3 forward, right, up;
  camera.basis(&forward, &right, &up);
  // The ray parameter t of the surface hit is a distance along the ray; the node test compares
  // view depths, so convert: depth = t * cos(angle between the ray and the view direction).
  const double max_depth =
      std::isfinite(surface_depth)
          ? surface_depth * dot(camera.ray(screen, vp).dir, forward) + tolerance
          : 1e300;
  std::optional<size_t> best;
  double best_d2 = radius_px * radius_px;
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    for (int k = 0; k < mesh.element_size(e); ++k) {
      const ScreenPoint s = camera.to_screen(mesh.points[v[k]], vp);
      if (!(s.depth > 0) || s.depth > max_depth) continue;
      const double dx = s.x - screen.x, dy = s.y - screen.y, d2 = dx * dx + dy * dy;
      if (d2 <= best_d2) {
        best_d2 = d2;
        best = v[k];
      }
    }
  }
  return best;
}

std::vector<size_t> visible_nodes_in_box(const Mesh& mesh, const Camera3D& camera, Viewport vp,
                                         Vec2 a, Vec2 b, double tolerance) {
  std::vector<size_t> out;
  // Pixels (x0..x1, y0..y1) whose centres (x + 0.5, y + 0.5) are sampled.
  const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x))));
  const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y))));
  const int x1 = std::min(int(vp.width) - 1, int(std::floor(std::max(a.x, b.x))));
  const int y1 = std::min(int(vp.height) - 1, int(std::floor(std::max(a.y, b.y))));
  if (x1 < x0 || y1 < y0) return out;
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  std::vector<double> inv_depth(size_t(w) * size_t(h), 0.0);  // 0: no surface (infinitely far)
  std::vector<ScreenPoint> s(mesh.num_nodes());
  std::vector<uint8_t> used(mesh.num_nodes(), 0);
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    for (int k = 0; k < mesh.element_size(e); ++k) used[v[k]] = 1;
  }
  for (size_t i = 0; i < s.size(); ++i)
    if (used[i]) s[i] = camera.to_screen(mesh.points[i], vp);
  auto raster = [&](const ScreenPoint& p, const ScreenPoint& q, const ScreenPoint& r) {
    // Triangles reaching behind the eye are left out (they do not hide what lies in front).
    if (!(p.depth > 0 && q.depth > 0 && r.depth > 0)) return;
    const double area = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    if (!(std::abs(area) > 0)) return;
    const int lx = std::max(x0, int(std::floor(std::min({p.x, q.x, r.x}) - 0.5)));
    const int hx = std::min(x1, int(std::ceil(std::max({p.x, q.x, r.x}) - 0.5)));
    const int ly = std::max(y0, int(std::floor(std::min({p.y, q.y, r.y}) - 0.5)));
    const int hy = std::min(y1, int(std::ceil(std::max({p.y, q.y, r.y}) - 0.5)));
    for (int y = ly; y <= hy; ++y)
      for (int x = lx; x <= hx; ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        // Barycentric weights from the edge functions (either orientation).
        const double w0 = ((q.x - cx) * (r.y - cy) - (q.y - cy) * (r.x - cx)) / area;
        const double w1 = ((r.x - cx) * (p.y - cy) - (r.y - cy) * (p.x - cx)) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        // 1/depth is affine in screen space under perspective.
        const double id = w0 / p.depth + w1 / q.depth + w2 / r.depth;
        double& cell = inv_depth[size_t(y - y0) * size_t(w) + size_t(x - x0)];
        cell = std::max(cell, id);
      }
  };
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    for (int k = 1; k + 1 < mesh.element_size(e); ++k) raster(s[v[0]], s[v[k]], s[v[k + 1]]);
  }
  const double bx0 = std::min(a.x, b.x), bx1 = std::max(a.x, b.x);
  const double by0 = std::min(a.y, b.y), by1 = std::max(a.y, b.y);
  for (size_t i = 0; i < s.size(); ++i) {
    if (!used[i] || !(s[i].depth > 0)) continue;
    if (s[i].x < bx0 || s[i].x > bx1 || s[i].y < by0 || s[i].y > by1) continue;
    const int px = std::clamp(int(std::floor(s[i].x)), x0, x1);
    const int py = std::clamp(int(std::floor(s[i].y)), y0, y1);
    const double id = inv_depth[size_t(py - y0) * size_t(w) + size_t(px - x0)];
    if (id == 0 || s[i].depth <= 1.0 / id + tolerance) out.push_back(i);
  }
  return out;
}

}  // namespace meshsmooth::studio
