// Closest points on triangles and through the BVH, against hand-derived values and brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/surface/bvh.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

void expect_vec(Vec3 a, Vec3 b, double tol = 1e-15) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Bvh, ClosestPointOnTriangleRegions) {
  const Vec3 a{0, 0, 0}, b{2, 0, 0}, c{0, 2, 0};
  expect_vec(closest_point_on_triangle({0.5, 0.5, 3}, a, b, c), {0.5, 0.5, 0});  // face
  expect_vec(closest_point_on_triangle({-1, -1, 1}, a, b, c), a);                // vertex a
  expect_vec(closest_point_on_triangle({3, -1, 0}, a, b, c), b);                 // vertex b
  expect_vec(closest_point_on_triangle({1, -1, 5}, a, b, c), {1, 0, 0});         // edge ab
  expect_vec(closest_point_on_triangle({2, 2, 0}, a, b, c), {1, 1, 0});          // edge bc
  expect_vec(closest_point_on_triangle({-3, 1, 0}, a, b, c), {0, 1, 0});         // edge ca
  // Degenerate (collinear) triangle: closest point on its segment.
  expect_vec(closest_point_on_triangle({1, 1, 0}, a, b, {1, 0, 0}), {1, 0, 0});
}

struct Soup {
  std::vector<Vec3> points;
  std::vector<uint32_t> tris;
};

Soup random_soup(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), small(-0.1, 0.1);
  Soup s;
  for (int t = 0; t < n; ++t) {
    const Vec3 c{u(rng), u(rng), u(rng)};
    for (int j = 0; j < 3; ++j) {
      s.points.push_back(c + Vec3{small(rng), small(rng), small(rng)});
      s.tris.push_back(uint32_t(s.points.size() - 1));
    }
  }
  return s;
}

double brute_force(const Soup& s, Vec3 p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t t = 0; t < s.tris.size(); t += 3) {
    const Vec3 q = closest_point_on_triangle(p, s.points[s.tris[t]], s.points[s.tris[t + 1]],
                                             s.points[s.tris[t + 2]]);
    best = std::min(best, norm(q - p));
  }
  return best;
}

TEST(Bvh, MatchesBruteForce) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    const Soup s = random_soup(500, seed);
    const TriangleBvh bvh(s.points, s.tris);
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int q = 0; q < 300; ++q) {
      const Vec3 p{u(rng), u(rng), u(rng)};
      const ClosestPoint cp = bvh.closest_point(p);
      EXPECT_EQ(cp.distance, brute_force(s, p));
      EXPECT_NEAR(norm(cp.point - p), cp.distance, 1e-15);
    }
  }
}

TEST(Bvh, RefitAfterMovingCornersMatchesBruteForce) {
  Soup s = random_soup(300, 9);
  TriangleBvh bvh(s.points, s.tris);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> move(-0.3, 0.3), u(-1.5, 1.5);
  for (Vec3& p : s.points) p += Vec3{move(rng), move(rng), move(rng)};
  bvh.refit(s.points);
  for (int q = 0; q < 300; ++q) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    EXPECT_EQ(bvh.closest_point(p).distance, brute_force(s, p));
  }
}

TEST(Bvh, FromMeshFansPolygons) {
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5}, {0, 1, 0.5}};
  m.add_element({0, 1, 2, 3});
  testing::validate_as_surface(m, "quad");
  const TriangleBvh bvh = TriangleBvh::from_mesh(m);
  EXPECT_EQ(bvh.num_triangles(), 2u);
  EXPECT_NEAR(bvh.closest_point({0, 1, 0.5}).distance, 0.0, 1e-15);
}

}  // namespace
}  // namespace meshsmooth
