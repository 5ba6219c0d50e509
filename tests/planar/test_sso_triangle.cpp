// The triangle kernel of the SSO cycle (core/planar/detail/sso_triangle.h) against the general
// sso_deform: bit-identical shrunk corners and qualities on random (both orientations, scales
// 1e-6..1e6), needle, cap and degenerate triangles.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/planar/detail/sso_triangle.h"
#include "core/planar/sso.h"

namespace meshsmooth {
namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_kernel_matches(const Vec2* p, double sigma) {
  Vec2 general[3], fast[3];
  const SsoFactors f = sso_deform(p, 3, Metric::RadiusRatio, Metric::RadiusRatio, sigma, general);
  double qb = 0, qa = 0;
  sso_deform_triangle(p, sigma, fast, &qb, &qa);
  EXPECT_TRUE(same_bits(f.q_before, qb)) << f.q_before << " vs " << qb;
  EXPECT_TRUE(same_bits(f.q_after, qa)) << f.q_after << " vs " << qa;
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(same_bits(general[i].x, fast[i].x)) << i;
    EXPECT_TRUE(same_bits(general[i].y, fast[i].y)) << i;
  }
}

TEST(SsoTriangleKernel, BitIdenticalToGeneralDeformOnRandomTriangles) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), scale(-6.0, 6.0);
  for (int t = 0; t < 20000; ++t) {
    const double s = std::pow(10.0, scale(rng));
    Vec2 p[3] = {{s * u(rng), s * u(rng)}, {s * u(rng), s * u(rng)}, {s * u(rng), s * u(rng)}};
    expect_kernel_matches(p, t % 3 == 0 ? 1.0 : 2.0);  // both orientations occur
  }
}

TEST(SsoTriangleKernel, BitIdenticalOnDegenerateTriangles) {
  const Vec2 cases[][3] = {
      {{0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2}},  // regular: a fixed point
      {{0, 0}, {1, 0}, {2, 0}},                     // collinear
      {{0, 0}, {0, 0}, {1, 1}},                     // two corners coincide
      {{3, 3}, {3, 3}, {3, 3}},                     // a point
      {{0, 0}, {1, 0}, {0.5, 1e-12}},               // cap
      {{0, 0}, {1e-9, 0}, {0.5, 1}},                // needle
      {{-0.0, 0}, {1, -0.0}, {0, 1}},               // signed zeros
  };
  for (const auto& p : cases) expect_kernel_matches(p, 2.0);
}

}  // namespace
}  // namespace meshsmooth
