// The Smoother on surface meshes: the same step/run API as planar meshes, the planar result for a
// planar mesh placed in space, validity, the paper variant, refused baselines.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/mesh/error.h"
#include "core/smoother/smoother.h"
#include "core/surface/sso_surface.h"
#include "generate/generate_surface.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

// A rotation about the axis (1, 2, 3) by 0.7 rad, then a shift: z is no longer constant.
Vec3 place(Vec3 p) {
  const Vec3 k = normalized(Vec3{1, 2, 3});
  const double c = std::cos(0.7), s = std::sin(0.7);
  const Vec3 r = c * p + s * cross(k, p) + (dot(k, p) * (1 - c)) * k;
  return r + Vec3{0.3, -1.2, 2.5};
}
Vec3 unplace(Vec3 q) {
  const Vec3 k = normalized(Vec3{1, 2, 3});
  const double c = std::cos(-0.7), s = std::sin(-0.7);
  const Vec3 p = q - Vec3{0.3, -1.2, 2.5};
  return c * p + s * cross(k, p) + (dot(k, p) * (1 - c)) * k;
}

TEST(SurfaceSmoother, PlanarMeshInSpaceMatchesPlanarSmoother) {
  for (bool guard : {false, true}) {
    const Mesh planar = testing::grid_mesh({10, 10, testing::GridCells::Triangles, 0.25, 7});
    Mesh surface;
    for (const Vec3& p : planar.points) surface.points.push_back(place(p));
    surface.elem_offsets = planar.elem_offsets;
    surface.elem_nodes = planar.elem_nodes;
    testing::validate_as_surface(surface, "placed");
    ASSERT_EQ(surface.dim, 3);
    SmoothOptions o;
    o.passes.finish = o.passes.polish = false;  // planar-only passes
    o.guard.enabled = guard;
    o.stop.tol = 0;
    o.stop.cycles = 15;
    Smoother a(planar, o), b(surface, o);
    const RunReport ra = a.run(), rb = b.run();
    EXPECT_EQ(ra.cycles.size(), rb.cycles.size());
    double worst = 0;
    for (size_t i = 0; i < planar.num_nodes(); ++i)
      worst = std::max(worst, norm(unplace(b.mesh().points[i]) - a.mesh().points[i]));
    EXPECT_LT(worst, 1e-9) << "guard " << guard;
    EXPECT_NEAR(ra.mean_after, rb.mean_after, 1e-9);
  }
}

TEST(SurfaceSmoother, RunImprovesSurfacesWithoutFlips) {
  NoisySphereOptions so;
  so.subdivisions = 3;
  HoledBlockOptions bo;
  bo.around = 32, bo.radial = bo.vertical = 4;
  for (const Mesh& m : {generate_noisy_sphere(so).mesh, generate_holed_block(bo).mesh}) {
    SmoothOptions o;
    o.stop.cycles = 20;
    Smoother s(m, o);
    const RunReport r = s.run();
    EXPECT_GT(r.mean_after, r.mean_before + 0.1);
    EXPECT_EQ(r.invalid_after, 0u);
    // The surface finish pass runs and, with the quality floor, the minimum never falls.
    EXPECT_TRUE(r.finished);
    EXPECT_FALSE(r.finish.skipped);
    EXPECT_GE(r.min_after, r.min_before);
    for (const CycleReport& c : r.cycles) EXPECT_EQ(c.invalid, 0u);
    EXPECT_EQ(count_invalid_surface_elements(s.mesh()), 0u);
  }
}

TEST(SurfaceSmoother, PaperVariantUsesQuadricsOnly) {
  // Without projection the nodes leave the sphere (QEM only slows that); with it they stay on the
  // input triangles, inside the unit sphere.
  NoisySphereOptions so;
  so.subdivisions = 3;
  const Mesh m = generate_noisy_sphere(so).mesh;
  SmoothOptions paper;
  paper.sso.variant = SsoVariant::Paper;
  paper.stop.cycles = 20;
  Smoother sp(m, paper);
  sp.run();
  SmoothOptions def;
  def.stop.cycles = 20;
  Smoother sd(m, def);
  sd.run();
  double off_paper = 0, outside_default = 0;
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    off_paper = std::max(off_paper, std::fabs(norm(sp.mesh().points[i]) - 1));
    outside_default = std::max(outside_default, norm(sd.mesh().points[i]) - 1);
  }
  EXPECT_GT(off_paper, 1e-4);
  EXPECT_LE(outside_default, 1e-12);
}

// set_positions restarts from given positions against the reference as constructed: cycles from
// a state handed back give what cycles from that state gave the first time, on a surface (the
// projection target and quadrics stay the loaded ones) and in the plane.
TEST(SurfaceSmoother, SetPositionsKeepsTheLoadedReference) {
  NoisySphereOptions so;
  so.subdivisions = 2;
  for (const Mesh& mesh : {generate_noisy_sphere(so).mesh,
                           testing::grid_mesh({8, 8, testing::GridCells::Triangles, 0.3, 3})}) {
    SmoothOptions o;
    Smoother a(mesh, o), b(mesh, o);
    for (int i = 0; i < 3; ++i) a.step();
    const std::vector<Vec3> at3 = a.mesh().points;
    for (int i = 0; i < 2; ++i) a.step();
    for (int i = 0; i < 7; ++i) b.step();
    b.finish();  // positions moved between cycles by someone other than the cycle
    b.set_positions(at3);
    ASSERT_EQ(b.history().size(), 1u);  // the history restarts at the given positions
    EXPECT_EQ(b.history_cycle(0), 7);   // the cycle count goes on from the 7 done
    for (int i = 0; i < 2; ++i) b.step();
    double worst = 0, drift = 0;
    for (size_t i = 0; i < mesh.num_nodes(); ++i) {
      worst = std::max(worst, norm(a.mesh().points[i] - b.mesh().points[i]));
      drift = std::max(drift, norm(b.original_points()[i] - mesh.points[i]));
    }
    EXPECT_EQ(worst, 0.0) << "dim " << mesh.dim;
    EXPECT_EQ(drift, 0.0);
    EXPECT_THROW(b.set_positions({}), MeshError);
  }
}

TEST(SurfaceSmoother, SetPinnedFlagsReplacesEveryPin) {
  const Mesh mesh = testing::grid_mesh({8, 8, testing::GridCells::Triangles, 0.3, 3});
  SmoothOptions o;
  o.boundary.pins = {10, 11};
  Smoother s(mesh, o);
  std::vector<uint8_t> pinned(mesh.num_nodes(), 0);
  pinned[20] = 1;
  s.set_pinned_flags(pinned);
  EXPECT_EQ(s.movable()[20], 0);
  EXPECT_EQ(s.movable()[10], mesh.boundary[10] ? 0 : 1);  // an option pin is replaced too
  const Vec3 held = s.mesh().points[20];
  for (int i = 0; i < 5; ++i) s.step();
  EXPECT_EQ(s.mesh().points[20].x, held.x);
  EXPECT_EQ(s.mesh().points[20].y, held.y);
  EXPECT_THROW(s.set_pinned_flags({1, 0}), MeshError);
}

TEST(SurfaceSmoother, PlanarBaselinesRefuseSurfaces) {
  // laplace runs the tangential Laplacian on surfaces (tests/surface/test_tangential_laplace.cpp).
  const Mesh m = generate_noisy_sphere({}).mesh;
  SmoothOptions o;
  for (SmoothMethod method : {SmoothMethod::SmartLaplace, SmoothMethod::Getme}) {
    o.method = method;
    EXPECT_THROW(Smoother(m, o), MeshError) << method_name(method);
  }
}

TEST(SurfaceSmoother, FeatureAngleOptionControlsFixedNodes) {
  HoledBlockOptions bo;
  bo.around = 32, bo.radial = bo.vertical = 4;
  const Mesh m = generate_holed_block(bo).mesh;
  SmoothOptions o;
  Smoother with_features(m, o);
  o.surface.feature_angle_deg = 180;  // no feature lines: nothing is fixed on a closed surface
  Smoother without(m, o);
  size_t fixed_with = 0, fixed_without = 0;
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    fixed_with += !with_features.movable()[i];
    fixed_without += !without.movable()[i];
  }
  EXPECT_EQ(fixed_with, 8u);  // the box corners
  EXPECT_EQ(fixed_without, 0u);
}

}  // namespace
}  // namespace meshsmooth
