// The Smoother's cycle methods (core/smoother/cycle_method.h): what each one says it does after
// the cycles, and the Smoother's switching between them keeping every method's view of the
// positions current.
#include <gtest/gtest.h>

#include <cstring>

#include "core/mesh/error.h"
#include "core/smoother/cycle_method.h"
#include "core/smoother/smoother.h"
#include "generate/generate_surface.h"
#include "tests/support/test_meshes.h"

using namespace meshsmooth;

namespace {

bool same_positions(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

SmoothOptions cycles_only() {
  SmoothOptions o;
  o.stop.tol = 0;
  o.keep_history = false;
  return o;
}

}  // namespace

// SSO (planar and surface) and GETMe have a finish pass and keep their best state (SSO only in
// the default variant); the Laplacians have neither; only the surface methods have no polish.
TEST(CycleMethods, EachSaysWhatFollowsItsCycles) {
  const Mesh plane =
      meshsmooth::testing::grid_mesh({4, 4, meshsmooth::testing::GridCells::MixedRandom, 0.2, 1,
                                      meshsmooth::testing::GridLayout::UnitSquare, 1.0});
  NoisySphereOptions n;
  n.subdivisions = 1;
  const Mesh sphere = generate_noisy_sphere(n).mesh;
  SmoothOptions paper;
  paper.sso.variant = SsoVariant::Paper;
  const SmoothOptions standard;

  const auto planar = make_cycle_method(SmoothMethod::Sso, plane);
  EXPECT_TRUE(planar->has_finish() && planar->has_polish());
  EXPECT_TRUE(planar->keeps_best_state(standard));
  EXPECT_FALSE(planar->keeps_best_state(paper));
  EXPECT_EQ(planar->device_refusal(standard), "");

  const auto surface = make_cycle_method(SmoothMethod::Sso, sphere);
  EXPECT_TRUE(surface->has_finish() && surface->has_polish());
  EXPECT_TRUE(surface->keeps_best_state(standard));
  EXPECT_NE(surface->device_refusal(standard).find("surface"), std::string::npos);

  const auto getme = make_cycle_method(SmoothMethod::Getme, plane);
  EXPECT_TRUE(getme->has_finish() && getme->keeps_best_state(standard));
  for (SmoothMethod m : {SmoothMethod::Laplace, SmoothMethod::SmartLaplace}) {
    const auto laplace = make_cycle_method(m, plane);
    EXPECT_FALSE(laplace->has_finish() || laplace->keeps_best_state(standard)) << method_name(m);
    EXPECT_NE(laplace->device_refusal(standard).find("sso"), std::string::npos);
  }
  for (SmoothMethod m : {SmoothMethod::SmartLaplace, SmoothMethod::Getme})
    EXPECT_THROW(make_cycle_method(m, sphere), MeshError) << method_name(m);
  // laplace on a surface: the tangential Laplacian, without the surface SSO's passes.
  const auto tangential = make_cycle_method(SmoothMethod::Laplace, sphere);
  EXPECT_FALSE(tangential->has_finish() || tangential->has_polish());
  EXPECT_FALSE(tangential->keeps_best_state(standard));
  EXPECT_NE(tangential->device_refusal(standard).find("sso"), std::string::npos);
}

// A Laplacian cycle between SSO cycles moves the nodes under the SSO method's cycle computed
// ahead: the next SSO cycle must start from the Laplacian's positions, as a fresh Smoother there
// does (the mesh stays valid, so the untangling measure plays no part).
TEST(CycleMethods, SwitchingMethodsLiveStartsFromTheOtherMethodsPositions) {
  const Mesh mesh =
      meshsmooth::testing::grid_mesh({12, 12, meshsmooth::testing::GridCells::MixedRandom, 0.3, 3,
                                      meshsmooth::testing::GridLayout::UnitSquare, 1.0});
  Smoother live(mesh, cycles_only());
  live.step();
  live.step();
  live.options().method = SmoothMethod::Laplace;
  live.step();
  ASSERT_EQ(count_invalid_elements(live.mesh()), 0u);
  Mesh after_laplace = mesh;
  after_laplace.points = live.mesh().points;
  Smoother fresh(after_laplace, cycles_only());
  live.options().method = SmoothMethod::Sso;
  for (int c = 0; c < 3; ++c) {
    const CycleReport a = live.step(), b = fresh.step();
    EXPECT_EQ(a.mean_quality, b.mean_quality) << "cycle " << c;
    EXPECT_EQ(a.max_move, b.max_move) << "cycle " << c;
  }
  EXPECT_TRUE(same_positions(live.mesh().points, fresh.mesh().points));
}

// On a surface only SSO runs: a baseline chosen live refuses at the next cycle, as it does when
// the Smoother is made.
TEST(CycleMethods, BaselineChosenLiveOnASurfaceRefuses) {
  NoisySphereOptions n;
  n.subdivisions = 1;
  Smoother s(generate_noisy_sphere(n).mesh, cycles_only());
  s.step();
  s.options().method = SmoothMethod::Getme;
  EXPECT_THROW(s.step(), MeshError);
  s.options().method = SmoothMethod::Sso;
  EXPECT_NO_THROW(s.step());
}
