// The SSO element deformation (eq. 3-6) on single polygons: hand-derived values, the invariants
// eq. 5 promises, the regular polygon as a fixed point, and convergence of repeated SSO.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/planar/sso.h"

namespace meshsmooth {
namespace {

std::vector<Vec2> regular_polygon(int n, double radius, Vec2 centre, double phase) {
  std::vector<Vec2> p(n);
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2 * kPi * i / n;
    p[i] = {centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)};
  }
  return p;
}

/// A random star-shaped counter-clockwise polygon: sorted random angles, random radii. Often
/// non-convex (invalid), which SSO must handle too.
std::vector<Vec2> random_polygon(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> angles(n);
  for (double& a : angles) a = 2 * kPi * u(rng);
  std::sort(angles.begin(), angles.end());
  std::vector<Vec2> p(n);
  for (int i = 0; i < n; ++i) {
    const double r = 0.2 + u(rng);
    p[i] = {r * std::cos(angles[i]), r * std::sin(angles[i])};
  }
  return p;
}

TEST(SsoElement, HandDerivedRightTriangle) {
  // The 3-4-5 triangle p0 = (0,0), p1 = (4,0), p2 = (0,3).
  // Radius ratio: r = (3 + 4 - 5) / 2 = 1, R = 5 / 2, q = 2r / R = 0.8.
  // Mean edge length l = (4 + 5 + 3) / 3 = 4; eq. 4: lambda = (1 - 0.8) * 4 = 0.8.
  // Eq. 3 directions unit(rot90ccw(p_{i-1} - p_{i+1})), rot90ccw(x, y) = (-y, x):
  //   n0 = unit(rot90ccw(p2 - p1)) = unit(rot90ccw(-4, 3)) = unit(-3, -4) = (-0.6, -0.8)
  //   n1 = unit(rot90ccw(p0 - p2)) = unit(rot90ccw(0, -3)) = (1, 0)
  //   n2 = unit(rot90ccw(p1 - p0)) = unit(rot90ccw(4, 0)) = (0, 1)
  // Stretched: p0' = (-0.48, -0.64), p1' = (4.8, 0), p2' = (0, 3.8).
  // Edges of p': |p1'-p0'|^2 = 5.28^2 + 0.64^2 = 28.288, |p2'-p1'|^2 = 4.8^2 + 3.8^2 = 37.48,
  //   |p0'-p2'|^2 = 0.48^2 + 4.44^2 = 19.944; eq. 5: k = 4 / mean = 12 / (sum of the roots).
  // Centroids: c = (4/3, 1), c' = (4.32/3, 3.16/3) = (1.44, 1.05333...).
  const std::vector<Vec2> p = {{0, 0}, {4, 0}, {0, 3}};
  ElementDeformation d = deform_element(p, Metric::RadiusRatio, 1.0);
  EXPECT_NEAR(d.factors.q_before, 0.8, 1e-14);
  EXPECT_NEAR(d.factors.lambda, 0.8, 1e-14);
  EXPECT_NEAR(d.directions[0].x, -0.6, 1e-15);
  EXPECT_NEAR(d.directions[0].y, -0.8, 1e-15);
  EXPECT_NEAR(d.directions[1].x, 1.0, 1e-15);
  EXPECT_NEAR(d.directions[1].y, 0.0, 1e-15);
  EXPECT_NEAR(d.directions[2].x, 0.0, 1e-15);
  EXPECT_NEAR(d.directions[2].y, 1.0, 1e-15);
  EXPECT_NEAR(d.stretched[0].x, -0.48, 1e-14);
  EXPECT_NEAR(d.stretched[0].y, -0.64, 1e-14);
  EXPECT_NEAR(d.stretched[1].x, 4.8, 1e-14);
  EXPECT_NEAR(d.stretched[2].y, 3.8, 1e-14);
  const double k = 12.0 / (std::sqrt(28.288) + std::sqrt(37.48) + std::sqrt(19.944));
  EXPECT_NEAR(d.factors.k, k, 1e-14);
  const Vec2 c{4.0 / 3, 1.0}, cs{1.44, 3.16 / 3};
  EXPECT_NEAR(d.shrunk[0].x, c.x + k * (-0.48 - cs.x), 1e-13);
  EXPECT_NEAR(d.shrunk[0].y, c.y + k * (-0.64 - cs.y), 1e-13);
  EXPECT_NEAR(d.shrunk[1].x, c.x + k * (4.8 - cs.x), 1e-13);
  EXPECT_NEAR(d.shrunk[2].y, c.y + k * (3.8 - cs.y), 1e-13);
  EXPECT_GT(d.factors.q_after, d.factors.q_before);
}

TEST(SsoElement, RegularPolygonIsFixedPoint) {
  for (int n = 3; n <= 8; ++n)
    for (double radius : {1e-3, 1.0, 250.0}) {
      const std::vector<Vec2> p = regular_polygon(n, radius, {3.5, -7.25}, 0.3 * n);
      for (Metric m : {Metric::Auto, Metric::MeanRatio, Metric::ScaledJacobian}) {
        ElementDeformation d = deform_element(p, m, 1.0);
        EXPECT_NEAR(d.factors.lambda, 0.0, 1e-12 * radius) << n;
        for (int i = 0; i < n; ++i) {
          EXPECT_NEAR(d.shrunk[i].x, p[i].x, 1e-12 * (radius + 8)) << "n " << n << " corner " << i;
          EXPECT_NEAR(d.shrunk[i].y, p[i].y, 1e-12 * (radius + 8)) << "n " << n << " corner " << i;
        }
      }
    }
}

TEST(SsoElement, KeepsCentroidAndMeanEdgeLength) {
  std::mt19937 rng(7);
  for (int n = 3; n <= 8; ++n)
    for (int trial = 0; trial < 300; ++trial) {
      const std::vector<Vec2> p = random_polygon(n, rng);
      for (double sigma : {0.5, 1.0, 2.0}) {
        ElementDeformation d = deform_element(p, Metric::Auto, sigma);
        const Vec2 c0 = vertex_centroid(p.data(), n), c1 = vertex_centroid(d.shrunk.data(), n);
        EXPECT_NEAR(c0.x, c1.x, 1e-12);
        EXPECT_NEAR(c0.y, c1.y, 1e-12);
        EXPECT_NEAR(polygon_mean_edge_length(p.data(), n),
                    polygon_mean_edge_length(d.shrunk.data(), n), 1e-12);
      }
    }
}

TEST(SsoElement, RepeatedSsoReachesRegularShape) {
  // Random valid polygons of 3 to 6 corners; report the iterations needed for q > 0.999. With the
  // paper's eq. 4 the stretch shrinks like (1 - q), i.e. like the square of the shape error, so
  // the last decimals come slowly (sublinear convergence): hundreds of iterations for quads and
  // beyond, measured and bounded here (1 - q halves roughly every doubling of iterations).
  std::mt19937 rng(11);
  for (int n = 3; n <= 6; ++n) {
    int worst = 0, tested = 0;
    long total = 0;
    for (int trial = 0; tested < 100 && trial < 10000; ++trial) {
      std::vector<Vec2> p = random_polygon(n, rng);
      if (!polygon_is_valid(p.data(), n)) continue;
      tested++;
      int it = 0;
      std::vector<Vec2> next(n);
      while (polygon_quality(Metric::Auto, p.data(), n) <= 0.999 && it < 20000) {
        sso_deform(p.data(), n, Metric::Auto, Metric::Auto, 1.0, next.data());
        p.swap(next);
        ++it;
      }
      EXPECT_GT(polygon_quality(Metric::Auto, p.data(), n), 0.999) << "n " << n;
      worst = std::max(worst, it);
      total += it;
    }
    ASSERT_EQ(tested, 100);
    EXPECT_LE(worst, 150 * n * n) << "n " << n;
    std::printf(
        "[ SSO ] n = %d: q > 0.999 after %.1f iterations on average, %d at most (100 "
        "random valid polygons)\n",
        n, double(total) / tested, worst);
  }
}

TEST(SsoElement, InvariantUnderSimilarity) {
  std::mt19937 rng(3);
  for (int n = 3; n <= 8; ++n)
    for (int trial = 0; trial < 50; ++trial) {
      const std::vector<Vec2> p = random_polygon(n, rng);
      const double s = 37.5, a = 0.7, ca = std::cos(a), sa = std::sin(a);
      const Vec2 t{-12.0, 4.5};
      auto map = [&](Vec2 v) {
        return Vec2{s * (ca * v.x - sa * v.y) + t.x, s * (sa * v.x + ca * v.y) + t.y};
      };
      std::vector<Vec2> q(n);
      for (int i = 0; i < n; ++i) q[i] = map(p[i]);
      ElementDeformation dp = deform_element(p, Metric::Auto, 1.0);
      ElementDeformation dq = deform_element(q, Metric::Auto, 1.0);
      for (int i = 0; i < n; ++i) {
        const Vec2 expect = map(dp.shrunk[i]);
        EXPECT_NEAR(dq.shrunk[i].x, expect.x, 1e-10 * s);
        EXPECT_NEAR(dq.shrunk[i].y, expect.y, 1e-10 * s);
      }
    }
}

TEST(SsoElement, DegenerateInputIsReturnedUnchanged) {
  const std::vector<Vec2> p = {{1, 1}, {1, 1}, {1, 1}};
  ElementDeformation d = deform_element(p, Metric::Auto, 1.0);
  for (const Vec2& v : d.shrunk) {
    EXPECT_EQ(v.x, 1.0);
    EXPECT_EQ(v.y, 1.0);
  }
}

}  // namespace
}  // namespace meshsmooth
