// The surface polish (core/surface/surface_polish.h) and its Jacobi step
// (SurfaceSso::laplace_cycle): the mean rises, the minimum never falls, nothing flips, free nodes
// stay on the input surface and pinned ones where they were, the floor holds, and the result is
// the same for one and two threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstring>

#include "core/quality/stats.h"
#include "core/surface/surface_polish.h"
#include "generate/generate_surface.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

void mean_min(const Mesh& m, double* mean, double* min) {
  std::vector<double> q(m.num_elements());
  for (size_t e = 0; e < q.size(); ++e) q[e] = element_quality(m, e, Metric::Auto);
  mean_and_min(q, mean, min);
}

// Above the engine's one-thread size (4,096 items), so the polish's loops split.
std::vector<Mesh> test_surfaces() {
  NoisySphereOptions so;
  so.subdivisions = 4;
  HoledBlockOptions bo;
  bo.around = 48, bo.radial = bo.vertical = 6;
  return {generate_noisy_sphere(so).mesh, generate_holed_block(bo).mesh};
}

// The state the polish meets in a run: a few SSO-QEM cycles after loading.
Mesh after_cycles(const Mesh& original, SurfaceSso& sso) {
  Mesh m = original;
  for (int c = 0; c < 5; ++c) sso.cycle(m);
  return m;
}

TEST(SurfacePolish, RaisesTheMeanKeepsTheMinimumAndStaysOnTheSurface) {
  for (const Mesh& original : test_surfaces()) {
    const std::vector<uint32_t> pins{0, 5, 17};
    SurfaceSso sso(original, SurfaceSsoOptions{}, pins);
    Mesh m = after_cycles(original, sso);
    const Mesh before = m;
    double mean0 = 0, min0 = 0;
    mean_min(m, &mean0, &min0);
    const PolishReport r = surface_polish_mean(m, sso, Metric::Auto);
    double mean1 = 0, min1 = 0;
    mean_min(m, &mean1, &min1);
    EXPECT_GT(r.sweeps, 0);
    EXPECT_GT(r.moves, 0u);
    EXPECT_DOUBLE_EQ(r.mean_before, mean0);
    EXPECT_NEAR(r.mean_after, mean1, 1e-12);
    EXPECT_GT(mean1, mean0 + 1e-3);
    EXPECT_GE(min1, min0);
    EXPECT_EQ(count_invalid_surface_elements(m), 0u);
    for (size_t i = 0; i < m.num_nodes(); ++i) {
      const Vec3 p = m.points[i];
      if (!sso.movable()[i]) {
        EXPECT_EQ(0, std::memcmp(&p, &before.points[i], sizeof(Vec3))) << "fixed node " << i;
      } else if (sso.features().kind(i) == FeatureNodeKind::Line) {
        EXPECT_LT(norm(sso.features().project(i, p) - p), 1e-12) << "line node " << i;
      } else {
        EXPECT_LT(testing::distance_to_triangles(original, p), 1e-9) << "node " << i;
      }
    }
  }
}

TEST(SurfacePolish, SameBytesForOneAndTwoThreads) {
  for (const Mesh& original : test_surfaces()) {
    std::vector<Vec3> results[2];
    const int saved = omp_get_max_threads();
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      SurfaceSso sso(original, SurfaceSsoOptions{});
      Mesh m = after_cycles(original, sso);
      surface_polish_mean(m, sso, Metric::Auto);
      results[threads - 1] = m.points;
    }
    omp_set_num_threads(saved);
    EXPECT_EQ(0,
              std::memcmp(results[0].data(), results[1].data(), results[0].size() * sizeof(Vec3)));
  }
}

TEST(SurfacePolish, LaplaceCycleHoldsItsFloor) {
  for (const Mesh& original : test_surfaces()) {
    SurfaceSso sso(original, SurfaceSsoOptions{});
    Mesh m = after_cycles(original, sso);
    double mean0 = 0, min0 = 0;
    mean_min(m, &mean0, &min0);
    // A floor at the current minimum: moves happen, none takes an element below it.
    std::vector<uint8_t> held;
    const SurfaceCycleReport r = sso.laplace_cycle(m, Metric::Auto, min0, 1e-4, &held);
    EXPECT_TRUE(r.guarded);
    EXPECT_GT(r.max_move, 0);
    double mean1 = 0, min1 = 0;
    mean_min(m, &mean1, &min1);
    EXPECT_GE(min1, min0);
    EXPECT_EQ(count_invalid_surface_elements(m), 0u);
    ASSERT_EQ(held.size(), m.num_nodes());
    // A floor no element meets: the guard rejects everything and every proposal is held back.
    const Mesh start = m;
    sso.laplace_cycle(m, Metric::Auto, 2.0, 1e-4, &held);
    EXPECT_EQ(0, std::memcmp(m.points.data(), start.points.data(), m.num_nodes() * sizeof(Vec3)));
    EXPECT_GT(std::count(held.begin(), held.end(), uint8_t(1)), 0);
  }
}

}  // namespace
}  // namespace meshsmooth
