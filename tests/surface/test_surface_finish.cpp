// The surface worst-element pass (core/surface/surface_finish.h) and the cycle's quality floor: the
// minimum never falls and rises on a jittered surface, no element flips, fixed and pinned nodes
// stay bit-identical, feature nodes on their lines, free nodes on the input surface, and the
// geometric guard's samples within the limit (checked by brute force).
#include <gtest/gtest.h>

#include <algorithm>

#include "core/surface/surface_finish.h"
#include "generate/generate_surface.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

double min_quality(const Mesh& m) {
  double q = 2;
  for (size_t e = 0; e < m.num_elements(); ++e)
    q = std::min(q, element_quality(m, e, Metric::Auto));
  return q;
}

std::vector<Mesh> test_surfaces() {
  NoisySphereOptions so;
  so.subdivisions = 3;
  HoledBlockOptions bo;
  bo.around = 32, bo.radial = bo.vertical = 4;
  return {generate_noisy_sphere(so).mesh, generate_holed_block(bo).mesh};
}

TEST(SurfaceFinish, RaisesTheMinimumWithoutFlipsOrLeavingTheSurface) {
  for (const Mesh& original : test_surfaces()) {
    Mesh m = original;
    std::vector<uint32_t> pins{0, 5, 17};
    SurfaceSso sso(m, SurfaceSsoOptions{}, pins);
    const double min_before = min_quality(m);
    const FinishReport f = surface_finish_worst_elements(m, sso, Metric::Auto, 2.0);
    EXPECT_FALSE(f.skipped);
    EXPECT_GT(f.accepted, 0u);
    EXPECT_DOUBLE_EQ(f.min_before, min_before);
    EXPECT_NEAR(f.min_after, min_quality(m), 1e-12);
    // The jittered inputs' worst elements (about 0.05) are far from their ceilings.
    EXPECT_GT(f.min_after, min_before + 0.05);
    EXPECT_EQ(count_invalid_surface_elements(m), 0u);
    for (size_t i = 0; i < m.num_nodes(); ++i) {
      const Vec3 p = m.points[i];
      if (!sso.movable()[i]) {
        EXPECT_EQ(p.x, original.points[i].x);
        EXPECT_EQ(p.y, original.points[i].y);
        EXPECT_EQ(p.z, original.points[i].z);
      } else if (sso.features().kind(i) == FeatureNodeKind::Line) {
        EXPECT_LT(norm(sso.features().project(i, p) - p), 1e-12) << "line node " << i;
      } else {
        EXPECT_LT(testing::distance_to_triangles(original, p), 1e-9) << "node " << i;
      }
    }
    for (uint32_t i : pins) EXPECT_FALSE(sso.movable()[i]);
  }
}

TEST(SurfaceFinish, KeepsTheGeometricGuardsSamplesWithinTheLimit) {
  for (const Mesh& original : test_surfaces()) {
    Mesh m = original;
    SurfaceSsoOptions o;
    o.max_deviation = 0.01;  // tight, so that the guard has to refuse moves
    SurfaceSso sso(m, o);
    surface_finish_worst_elements(m, sso, Metric::Auto, 2.0);
    const double limit = o.max_deviation * mean_edge_length(original) * (1 + 1e-12);
    for (size_t e = 0; e < m.num_elements(); ++e) {
      const uint32_t* v = m.element(e);
      const uint32_t* w = original.element(e);
      EXPECT_LE(testing::distance_to_triangles(
                    original, (1.0 / 3) * (m.points[v[0]] + m.points[v[1]] + m.points[v[2]])),
                limit);
      for (int i = 0; i < 3; ++i) {
        EXPECT_LE(testing::distance_to_triangles(original,
                                                 0.5 * (m.points[v[i]] + m.points[v[(i + 1) % 3]])),
                  limit);
        EXPECT_LE(testing::distance_to_triangles(
                      m, 0.5 * (original.points[w[i]] + original.points[w[(i + 1) % 3]])),
                  limit);
      }
    }
    for (const Vec3& p : original.points) EXPECT_LE(testing::distance_to_triangles(m, p), limit);
  }
}

TEST(SurfaceFinish, NeverLowersTheMinimumOfASmoothedMesh) {
  for (const Mesh& original : test_surfaces()) {
    Mesh m = original;
    SurfaceSso sso(m, SurfaceSsoOptions{});
    for (int c = 0; c < 10; ++c) sso.cycle(m);
    const double before = min_quality(m);
    const FinishReport f = surface_finish_worst_elements(m, sso, Metric::Auto, 2.0);
    EXPECT_GE(f.min_after, before);
    EXPECT_GE(min_quality(m), before);
    EXPECT_EQ(count_invalid_surface_elements(m), 0u);
  }
}

// The cycle's quality floor (SurfaceSsoOptions::keep_min_quality): no cycle takes an element
// below the input's minimum.
TEST(SurfaceFinish, CyclesNeverGoBelowTheInputsMinimum) {
  for (const Mesh& original : test_surfaces()) {
    Mesh m = original;
    SurfaceSso sso(m, SurfaceSsoOptions{});
    const double floor = min_quality(original);
    for (int c = 0; c < 20; ++c) {
      sso.cycle(m);
      ASSERT_GE(min_quality(m), floor) << "cycle " << c;
    }
  }
}

}  // namespace
}  // namespace meshsmooth
