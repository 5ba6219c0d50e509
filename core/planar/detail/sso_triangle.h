// The SSO of one triangle under the radius ratio (the paper's q = 2r/R, the Auto metric for
// triangles), specialised for the cycle's hot loop: no loop over n, no modulo, no metric
// dispatch, and 6 square roots instead of 15 (the three side lengths serve the radius ratio,
// the mean edge length and the three stretch directions alike; the stretched triangle's three
// serve its mean edge length; the shrunk triangle's three are needed only for the quality-gain
// weights). Every operation is the one sso_deform performs, in the same order, so the result is
// bit-identical to sso_deform(p, 3, RadiusRatio, RadiusRatio, sigma, ...);
// tests/planar/test_sso_triangle.cpp checks this on random and degenerate triangles.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/mesh/geometry.h"

namespace meshsmooth {

/// The radius ratio of triangle (a, b, c) from its side lengths la = |c - b|, lb = |a - c|,
/// lc = |b - a| and twice its signed area: exactly core/quality/quality.cpp's radius_ratio.
inline double radius_ratio_from_sides(double la, double lb, double lc, double area2) {
  const double prod = la * lb * lc;
  if (!(prod > 0)) return 0.0;
  if (area2 == 0) return 0.0;
  const double q = std::max(0.0, (lb + lc - la)) * std::max(0.0, (lc + la - lb)) *
                   std::max(0.0, (la + lb - lc)) / prod;
  const double s = area2 > 0 ? q : -q;
  if (std::isnan(s)) return -1.0;  // clamp1: a NaN scores -1, never +1
  return std::max(-1.0, std::min(1.0, s));
}

/// One SSO (eq. 3-6) of the counter-clockwise triangle p[0..3) with lambda driven by its radius
/// ratio: writes the shrunk corners to `shrunk`, the input's radius ratio to *q_before and, when
/// q_after is not null, the shrunk triangle's radius ratio to *q_after.
inline void sso_deform_triangle(const Vec2* p, double sigma, Vec2* shrunk, double* q_before,
                                double* q_after) {
  const Vec2 d0 = p[2] - p[1], d1 = p[0] - p[2], d2 = p[1] - p[0];  // opposite corners 0, 1, 2
  const double la = std::sqrt(d0.x * d0.x + d0.y * d0.y);
  const double lb = std::sqrt(d1.x * d1.x + d1.y * d1.y);
  const double lc = std::sqrt(d2.x * d2.x + d2.y * d2.y);
  const double q = radius_ratio_from_sides(la, lb, lc, cross(d2, p[2] - p[0]));
  *q_before = q;
  // polygon_mean_edge_length sums |p1 - p0|, |p2 - p1|, |p0 - p2| in that order.
  const double l_mean = (((0.0 + lc) + la) + lb) / 3.0;
  if (!(l_mean > 0)) {
    shrunk[0] = p[0], shrunk[1] = p[1], shrunk[2] = p[2];
    if (q_after) *q_after = q;
    return;
  }
  const double lambda = sigma * (1.0 - q) * l_mean;  // eq. 4
  // Eq. 3, 6: corner i moves by lambda along unit(rot90ccw(p[i-1] - p[i+1])); |p[i-1] - p[i+1]|
  // is the side opposite corner i (negating a difference or swapping a sum is exact).
  auto stretch = [lambda](Vec2 pi, Vec2 a, double len) {
    const Vec2 dir = len > 0 ? (1.0 / len) * rot90ccw(a) : Vec2{};
    return pi + lambda * dir;
  };
  const Vec2 s0 = stretch(p[0], p[2] - p[1], la);
  const Vec2 s1 = stretch(p[1], p[0] - p[2], lb);
  const Vec2 s2 = stretch(p[2], p[1] - p[0], lc);
  // Eq. 5: shrink about the input's vertex centroid c to the input's mean edge length.
  const double third = 1.0 / 3;
  const Vec2 c = third * (((Vec2{} + p[0]) + p[1]) + p[2]);
  const Vec2 cs = third * (((Vec2{} + s0) + s1) + s2);
  const double l_stretched = (((0.0 + norm(s1 - s0)) + norm(s2 - s1)) + norm(s0 - s2)) / 3.0;
  const double k = l_stretched > 0 ? l_mean / l_stretched : 1.0;
  shrunk[0] = c + k * (s0 - cs);
  shrunk[1] = c + k * (s1 - cs);
  shrunk[2] = c + k * (s2 - cs);
  if (q_after) {
    const Vec2 e0 = shrunk[2] - shrunk[1], e1 = shrunk[0] - shrunk[2], e2 = shrunk[1] - shrunk[0];
    *q_after =
        radius_ratio_from_sides(norm(e0), norm(e1), norm(e2), cross(e2, shrunk[2] - shrunk[0]));
  }
}

}  // namespace meshsmooth
