// Planar or surface by the best-fit plane (issue 14): a planar mesh in any plane is planar, held
// in its plane's frame and mapped back exactly where it was; it smooths to the xy result; a
// curved mesh stays a surface.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/mesh/mesh.h"
#include "core/mesh/plane_fit.h"
#include "core/smoother/smoother.h"
#include "tests/support/test_meshes.h"

using namespace meshsmooth;
using namespace meshsmooth::testing;

namespace {

// A rotation (axis, angle; Rodrigues) followed by a translation.
struct Motion {
  Vec3 axis{0, 0, 1};
  double angle = 0;
  Vec3 shift{0, 0, 0};
  Vec3 rotated(Vec3 p) const {
    const Vec3 a = normalized(axis);
    const double c = std::cos(angle), s = std::sin(angle);
    return c * p + s * cross(a, p) + ((1 - c) * dot(a, p)) * a;
  }
  Vec3 operator()(Vec3 p) const { return rotated(p) + shift; }
};

Mesh moved(Mesh m, const Motion& motion) {
  for (Vec3& p : m.points) p = motion(p);
  return m;
}

Mesh jittered_grid() {
  GridOptions o;
  o.nx = 8;
  o.ny = 6;
  o.cells = GridCells::MixedRandom;
  o.jitter = 0.35;
  o.seed = 5;
  return grid_mesh(o);
}

double max_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, norm(a[i] - b[i]));
  return d;
}

// The mesh smoothed, its points where they lie in space.
std::vector<Vec3> smoothed(Mesh mesh, const SmoothOptions& options) {
  validate_mesh(mesh, "test");
  Smoother s(std::move(mesh), options);
  s.run();
  return world_points(s.mesh());
}

const Motion kGeneral{{1, 2, 3}, 0.7, {3e3, -2e3, 5e3}};
const Motion kIntoXz{{1, 0, 0}, M_PI / 2, {0, 0, 0}};

}  // namespace

TEST(PlaneFit, RotatedAndTranslatedPointsArePlanarWithTheRotatedNormal) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1, 1);
  const Mesh flat = jittered_grid();
  for (int trial = 0; trial < 20; ++trial) {
    const Motion m{{unit(rng), unit(rng), unit(rng)},
                   3 * unit(rng),
                   {1e6 * unit(rng), 1e6 * unit(rng), 1e6 * unit(rng)}};
    const PlaneFit fit = fit_plane(moved(flat, m).points);
    EXPECT_TRUE(fit.planar) << trial << ": " << fit.max_distance / fit.diagonal;
    const Vec3 n = m.rotated(Vec3{0, 0, 1});
    EXPECT_NEAR(std::fabs(dot(fit.normal, n)), 1.0, 1e-12) << trial;
  }
}

TEST(PlaneFit, CurvatureAboveTheToleranceIsASurfaceBelowIsAPlane) {
  Mesh m = jittered_grid();  // the unit square: diagonal sqrt(2)
  for (double bump : {1e-6, 1e-8}) {
    Mesh b = m;
    for (Vec3& p : b.points) p.z = bump * p.x * p.x;
    EXPECT_FALSE(fit_plane(b.points).planar) << bump;
  }
  for (double bump : {1e-12, 1e-11}) {
    Mesh b = m;
    for (Vec3& p : b.points) p.z = bump * p.x * p.x;
    EXPECT_TRUE(fit_plane(b.points).planar) << bump;
  }
}

TEST(PlaneFrame, AxisPlanesGetWorldAxesAndTheXyPlaneTheIdentity) {
  const MeshPlane xy = frame_of_plane({0, 0, 0}, {0, 0, 1});
  EXPECT_EQ(xy.u.x, 1.0);
  EXPECT_EQ(xy.v.y, 1.0);
  const MeshPlane xz = frame_of_plane({0, 0, 0}, {0, -1, 0});
  EXPECT_EQ(xz.u.x, 1.0);
  EXPECT_EQ(xz.v.z, 1.0);  // (0, -1, 0) x (1, 0, 0)
  const MeshPlane g = frame_of_plane({1, 2, 3}, normalized(Vec3{1, 2, 3}));
  EXPECT_NEAR(dot(g.u, g.normal), 0.0, 1e-15);
  EXPECT_NEAR(norm(cross(g.u, g.v) - g.normal), 0.0, 1e-15);
}

TEST(ValidatePlanar, AnyPlaneIsPlanarInItsFrameAndComesBackWhereItWas) {
  const Mesh flat = jittered_grid();
  for (const Motion& motion : {kGeneral, kIntoXz}) {
    Mesh m = moved(flat, motion);
    const std::vector<Vec3> loaded = m.points;
    const ValidationReport r = validate_mesh(m, "test");
    EXPECT_EQ(m.dim, 2);
    EXPECT_TRUE(m.plane.rotated);
    EXPECT_FALSE(r.flipped);  // the frame faces the elements: none is reversed
    EXPECT_EQ(r.inverted_elements, 0u);
    // The normal is the rotated +z, the side the counter-clockwise elements face.
    EXPECT_NEAR(dot(plane_normal(m), motion.rotated(Vec3{0, 0, 1})), 1.0, 1e-12);
    for (const Vec3& p : m.points) EXPECT_LE(std::fabs(p.z), 1e-12);
    EXPECT_LE(max_distance(world_points(m), loaded), 1e-11);  // 1e-15 of the shift
    // Validated again (the editor reloads): same frame, same points.
    const std::vector<Vec3> framed = m.points;
    validate_mesh(m, "again");
    EXPECT_LE(max_distance(m.points, framed), 1e-11);
  }
  // The same mesh clockwise: the frame's normal turns, still no element reversed.
  Mesh cw = moved(flat, kGeneral);
  for (size_t e = 0; e < cw.num_elements(); ++e)
    std::reverse(cw.elem_nodes.begin() + cw.elem_offsets[e] + 1,
                 cw.elem_nodes.begin() + cw.elem_offsets[e + 1]);
  EXPECT_FALSE(validate_mesh(cw, "cw").flipped);
  EXPECT_NEAR(dot(plane_normal(cw), kGeneral.rotated(Vec3{0, 0, 1})), -1.0, 1e-12);
}

TEST(ValidatePlanar, XyMeshesKeepTheirPointsBitForBitAndCurvedOnesStaySurfaces) {
  Mesh m = jittered_grid();
  for (Vec3& p : m.points) p.z = 0.25;
  const std::vector<Vec3> loaded = m.points;
  validate_mesh(m, "xy");
  EXPECT_EQ(m.dim, 2);
  EXPECT_FALSE(m.plane.rotated);
  for (size_t i = 0; i < loaded.size(); ++i) {
    EXPECT_EQ(m.points[i].x, loaded[i].x);
    EXPECT_EQ(m.points[i].y, loaded[i].y);
    EXPECT_EQ(m.points[i].z, loaded[i].z);
  }
  Mesh bent = moved(jittered_grid(), kGeneral);
  for (Vec3& p : bent.points) p += 0.05 * std::sin(3 * p.x) * Vec3{0, 0, 1};
  validate_mesh(bent, "bent");
  EXPECT_EQ(bent.dim, 3);
  EXPECT_FALSE(bent.plane.rotated);
}

TEST(ValidatePlanar, SmoothingInAnyPlaneGivesTheXyResult) {
  const Mesh flat = jittered_grid();
  // The SSO cycles are rotation-equivariant: any plane gives the xy result, moved there.
  SmoothOptions cycles;
  cycles.passes.finish = false;
  cycles.passes.polish = false;
  const std::vector<Vec3> xy = smoothed(flat, cycles);
  for (const Motion& motion : {kGeneral, kIntoXz}) {
    std::vector<Vec3> want = xy;
    for (Vec3& p : want) p = motion(p);
    EXPECT_LE(max_distance(smoothed(moved(flat, motion), cycles), want), 1e-9);
  }
  // With every default pass: the finish pass searches along the axes of its plane
  // (core/passes/node_search.cpp), which the frame keeps for axis planes: the xz plane and one
  // node at z = 1e-12 give the xy result.
  const SmoothOptions defaults;
  const std::vector<Vec3> xy_default = smoothed(flat, defaults);
  std::vector<Vec3> want = xy_default;
  for (Vec3& p : want) p = kIntoXz(p);
  EXPECT_LE(max_distance(smoothed(moved(flat, kIntoXz), defaults), want), 1e-9);
  Mesh lifted = flat;
  lifted.points[20].z = 1e-12;
  std::vector<Vec3> got = smoothed(lifted, defaults);
  for (Vec3& p : got) p.z = 0;
  EXPECT_LE(max_distance(got, xy_default), 1e-9);
}
