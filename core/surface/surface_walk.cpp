#include "core/surface/surface_walk.h"

#include <algorithm>
#include <cmath>

namespace meshsmooth {

namespace {

// Below this many triangles the clearances are computed on one thread.
constexpr long kParallelMin = 4096;

// Squared distance between the segments [p1, q1] and [p2, q2] (Ericson, Real-Time Collision
// Detection, 5.1.9).
double segment_distance2(Vec3 p1, Vec3 q1, Vec3 p2, Vec3 q2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  double s = 0, t = 0;
  if (a <= 0 && e <= 0) return dot(r, r);
  if (a <= 0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, r);
    if (e <= 0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2), den = a * e - b * b;
      s = den > 0 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  const Vec3 x = p1 + s * d1 - (p2 + t * d2);
  return dot(x, x);
}

// Whether the segment [p, q] meets the triangle (a, b, c): the signs of the segment's ends
// against the plane and of the crossing against the three edges (orientation tests).
bool segment_meets_triangle(Vec3 p, Vec3 q, Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 n = cross(b - a, c - a);
  const double sp = dot(p - a, n), sq = dot(q - a, n);
  if ((sp > 0 && sq > 0) || (sp < 0 && sq < 0) || sp == sq) return false;
  const Vec3 x = p + (sp / (sp - sq)) * (q - p);
  return dot(cross(b - a, x - a), n) >= 0 && dot(cross(c - b, x - b), n) >= 0 &&
         dot(cross(a - c, x - c), n) >= 0;
}

// Distance between two triangles: 0 when an edge of one meets the other, else the closest of
// their corner-to-triangle and edge-to-edge distances (for disjoint triangles the closest pair
// of points has one of those forms).
double triangle_distance(const Vec3* t, const Vec3* u) {
  for (int i = 0; i < 3; ++i)
    if (segment_meets_triangle(t[i], t[(i + 1) % 3], u[0], u[1], u[2]) ||
        segment_meets_triangle(u[i], u[(i + 1) % 3], t[0], t[1], t[2]))
      return 0;
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const Vec3 x = closest_point_on_triangle(t[i], u[0], u[1], u[2]);
    const Vec3 y = closest_point_on_triangle(u[i], t[0], t[1], t[2]);
    best = std::min({best, dot(x - t[i], x - t[i]), dot(y - u[i], y - u[i])});
    for (int j = 0; j < 3; ++j)
      best = std::min(best, segment_distance2(t[i], t[(i + 1) % 3], u[j], u[(j + 1) % 3]));
  }
  return std::sqrt(best);
}

}  // namespace

SurfaceWalk::SurfaceWalk(const Mesh& mesh, const TriangleBvh& bvh,
                         const SurfaceWalkOptions& options)
    : options_(options) {
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    for (int i = 1; i + 1 < mesh.element_size(e); ++i)
      corners_.insert(corners_.end(), {v[0], v[i], v[i + 1]});
  }
  corner_points_.resize(corners_.size());
  for (size_t k = 0; k < corners_.size(); ++k) corner_points_[k] = mesh.points[corners_[k]];
  const long nt = long(corners_.size() / 3);
  node_offsets_.assign(mesh.num_nodes() + 1, 0);
  for (uint32_t c : corners_) node_offsets_[c + 1]++;
  for (size_t i = 0; i < mesh.num_nodes(); ++i) node_offsets_[i + 1] += node_offsets_[i];
  node_triangles_.resize(corners_.size());
  std::vector<uint32_t> fill(node_offsets_.begin(), node_offsets_.end() - 1);
  for (long t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) node_triangles_[fill[corners_[3 * size_t(t) + k]]++] = uint32_t(t);
  // Clearances: t lies in the ball B(m, rho) about its centroid, so the BVH's triangles within
  // rho + R of m hold every triangle nearer than R to t; those outside t's ring are measured.
  clearance_.resize(size_t(nt));
#pragma omp parallel for schedule(static) if (nt > kParallelMin)
  for (long t = 0; t < nt; ++t) {
    const uint32_t* c = &corners_[3 * size_t(t)];
    const Vec3 a = corner_points_[3 * size_t(t)], b = corner_points_[3 * size_t(t) + 1],
               d = corner_points_[3 * size_t(t) + 2];
    const Vec3 m = (1.0 / 3.0) * (a + b + d);
    const double rho = std::max({norm(a - m), norm(b - m), norm(d - m)});
    double clear = options_.clearance * std::max({norm(b - a), norm(d - b), norm(a - d)});
    const Vec3 tri[3] = {a, b, d};
    bvh.for_each_within(m, rho + clear, [&](uint32_t u, double distance) {
      if (distance - rho >= clear) return;  // no nearer than the clearance already found
      const uint32_t* w = &corners_[3 * size_t(u)];
      for (int i = 0; i < 3; ++i)
        if (w[i] == c[0] || w[i] == c[1] || w[i] == c[2]) return;  // in t's ring
      clear = std::min(clear, triangle_distance(tri, &corner_points_[3 * size_t(u)]));
    });
    clearance_[size_t(t)] = clear;
  }
}

SurfaceWalkResult SurfaceWalk::walk(Vec3 p, uint32_t start) const {
  uint32_t at = start;
  const Vec3* t = &corner_points_[3 * size_t(at)];
  Vec3 q = closest_point_on_triangle(p, t[0], t[1], t[2]);
  double d2 = dot(q - p, q - p);
  SurfaceWalkResult r;
  for (int step = 0;; ++step) {
    // The closest triangle of the ring that is strictly closer: a triangle whose box is not
    // closer than the best so far cannot be, and most of the ring is skipped on that test.
    const uint32_t scanned = at;
    const double scanned_distance = std::sqrt(d2);
    for (int k = 0; k < 3; ++k) {
      const uint32_t node = corners_[3 * size_t(scanned) + size_t(k)];
      for (uint32_t j = node_offsets_[node]; j < node_offsets_[node + 1]; ++j) {
        const uint32_t u = node_triangles_[j];
        const Vec3* c = &corner_points_[3 * size_t(u)];
        if (u == scanned || triangle_box_distance2(p, c[0], c[1], c[2]) >= d2) continue;
        const Vec3 x = closest_point_on_triangle(p, c[0], c[1], c[2]);
        const double e2 = dot(x - p, x - p);
        if (e2 < d2) {
          at = u;
          q = x;
          d2 = e2;
        }
      }
    }
    // The scanned triangle s lies within scanned_distance of p and every triangle outside its
    // ring at least clearance(s) from s, so those are at least clearance(s) - scanned_distance
    // from p: nearer than that, the best of the ring is the closest point of the surface.
    r.closest.point = q;
    r.closest.distance = std::sqrt(d2);
    r.closest.triangle = at;
    r.exact = r.closest.distance < clearance_[scanned] - scanned_distance;
    if (r.exact || at == scanned || step + 1 >= options_.max_steps) return r;
  }
}

}  // namespace meshsmooth
