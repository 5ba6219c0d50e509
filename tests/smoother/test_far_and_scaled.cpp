// Meshes far from the origin and at extreme scales (issue 15, "High"): validation, orientation,
// statistics and smoothing of a mesh translated by 1e9 or scaled by 2^+-330 (planar; surfaces
// 2^+-200) agree with the mesh where it was. The translated copies are exact: each mesh is first
// snapped to the grid of doubles at the translated magnitude (p -> (p + t) - t, exact both ways),
// so the translated mesh holds the same geometry, every difference of two of its points is the same
// double, and any predicate taken relative to an element's own corner gives the same bits. Scaling
// by a power of two is exact without underflow or overflow (2^-330 * 2^-330 * 2^-330 ~ 1e-298 still
// normal).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/io/io.h"
#include "core/quality/stats.h"
#include "core/smoother/smoother.h"
#include "generate/generate.h"
#include "generate/generate_surface.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

std::vector<Mesh> planar_meshes() {
  std::vector<Mesh> out;
  for (uint32_t seed = 1; seed <= 2; ++seed) {
    out.push_back(testing::grid_mesh({7, 6, testing::GridCells::Quads, 0.35, seed}));
    out.push_back(testing::grid_mesh({7, 6, testing::GridCells::Triangles, 0.35, seed}));
    out.push_back(testing::grid_mesh(
        {6, 6, testing::GridCells::MixedRandom, 0.3, seed, testing::GridLayout::UnitSquare, 0.5}));
    out.push_back(testing::honeycomb(4, 5, 0.25, seed));
  }
  for (Mesh& m : testing::generator_meshes()) out.push_back(std::move(m));
  return out;
}

std::vector<Mesh> surface_meshes() {
  NoisySphereOptions sphere;
  sphere.subdivisions = 2;
  HoledBlockOptions block;
  block.around = 16;
  block.radial = block.vertical = 3;
  HoledBlockOptions quads = block;
  quads.quads = true;
  return {generate_noisy_sphere(sphere).mesh, generate_holed_block(block).mesh,
          generate_holed_block(quads).mesh};
}

// A fresh copy of `m` (points mapped, elements as they are) validated as a reader would.
template <class Map>
Mesh mapped(const Mesh& m, Map map, ValidationReport* report = nullptr) {
  Mesh t;
  for (const Vec3& p : world_points(m)) t.points.push_back(map(p));
  t.elem_offsets = m.elem_offsets;
  t.elem_nodes = m.elem_nodes;
  const ValidationReport r = validate_mesh(t, "mapped");
  if (report) *report = r;
  return t;
}

// `m` with every coordinate on the grid of doubles at `m + shift` (exact: p + s rounds once, and
// (p + s) - s is exact), so that translating the result by `shift` is exact.
Mesh snapped(const Mesh& m, Vec3 shift) {
  return mapped(m, [&](Vec3 p) { return (p + shift) - shift; });
}

struct Transform {
  const char* name;
  Vec3 shift;
  double scale;
};

std::vector<Transform> transforms(Vec3 shift, int scale_exponent) {
  return {{"translated", shift, 1.0},
          {"scaled up", {0, 0, 0}, std::ldexp(1.0, scale_exponent)},
          {"scaled down", {0, 0, 0}, std::ldexp(1.0, -scale_exponent)}};
}

void expect_same_stats(const Mesh& a, const Mesh& b, const std::string& label) {
  const QualityStats sa = quality_stats(a, element_qualities(a, Metric::Auto));
  const QualityStats sb = quality_stats(b, element_qualities(b, Metric::Auto));
  EXPECT_NEAR(sb.total.mean, sa.total.mean, 1e-9 * std::fabs(sa.total.mean)) << label;
  EXPECT_NEAR(sb.total.min, sa.total.min, 1e-9 * std::fabs(sa.total.min)) << label;
  EXPECT_EQ(sb.total.invalid, sa.total.invalid) << label;
}

// Short smoothing: cycles only, since the sequential passes compare qualities at thresholds, where
// a rounding apart can take another branch (as in SmootherSso.InvariantUnderTranslation...).
SmoothOptions cycles_only() {
  SmoothOptions o;
  o.stop.cycles = 5;
  o.stop.tol = 0;
  o.passes.finish = o.passes.polish = false;
  return o;
}

// The largest distance between corresponding nodes.
double max_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, norm(a[i] - b[i]));
  return d;
}

// The spacing of doubles at the largest coordinate of `shift`.
double ulp_at(Vec3 shift) {
  const double m = std::max(std::fabs(shift.x), std::max(std::fabs(shift.y), std::fabs(shift.z)));
  return std::ldexp(1.0, std::ilogb(m) - 52);
}

// Each mesh, snapped, against itself translated by `shift` and scaled by 2^+-scale_exponent: the
// same validation (nothing reversed, nothing inverted), the same statistics, and after smoothing
// the same positions, scaled ones exactly and translated ones within `ulps` spacings of the doubles
// at the shift.
void check_transforms(const std::vector<Mesh>& meshes, Vec3 shift, int scale_exponent,
                      double ulps) {
  for (size_t k = 0; k < meshes.size(); ++k) {
    const Mesh m = snapped(meshes[k], shift);
    const int dim = m.dim;
    Smoother base(m, cycles_only());
    base.run();
    const std::vector<Vec3> base_result = world_points(base.mesh());
    for (const Transform& t : transforms(shift, scale_exponent)) {
      const std::string label = "mesh " + std::to_string(k) + " " + t.name;
      ValidationReport report;
      const Mesh moved = mapped(
          m, [&](Vec3 p) { return t.scale * p + t.shift; }, &report);
      ASSERT_EQ(moved.dim, dim) << label;
      EXPECT_FALSE(report.flipped) << label;
      EXPECT_EQ(report.inverted_elements, 0u) << label;
      EXPECT_EQ(moved.elem_nodes, m.elem_nodes) << label;  // no element reversed
      expect_same_stats(m, moved, label);
      Smoother s(moved, cycles_only());
      s.run();
      std::vector<Vec3> back = world_points(s.mesh());
      for (Vec3& p : back) p = (1.0 / t.scale) * (p - t.shift);
      const double d = max_distance(back, base_result);
      if (t.scale != 1.0)
        EXPECT_EQ(d, 0.0) << label;
      else
        EXPECT_LE(d, ulps * ulp_at(shift)) << label << ": " << d / ulp_at(shift) << " ulps, "
                                           << d / mean_edge_length(m) << " mean edge lengths";
    }
  }
}

// Planar, translated by 1e9: every position a cycle computes there is rounded to the doubles at
// 1e9 (spacing 1.2e-7), a rounding the cycle at the origin does not make. SSO's shrink and the
// averaging over a node's elements mix these roundings rather than amplify them, so after five
// cycles the results stay within a few dozen spacings: 128 of them, 1.5e-5 absolute, which for
// the unit-cell meshes here is ~1e-5 mean edge lengths (6e-8 is the precision of one coordinate
// at 1e9 at all). Scaled by 2^+-330 every operation scales exactly: the same bits, scaled back.
TEST(FarAndScaled, PlanarMeshesAgreeTranslatedAndScaled) {
  check_transforms(planar_meshes(), {1e9, -1e9, 0}, 330, 128);
}

// Surfaces at (1e9, 2e9, -1e9) (spacing 2.4e-7 at 2e9): as planar, each cycle's lift from an
// element's own plane frame rounds once more at that magnitude; 128 spacings again. Scaled by
// 2^+-200 (1e+-60), not 2^+-330: the projection onto the surface as loaded (closest points in
// core/surface/bvh.cpp and surface_walk.cpp) takes products of four lengths, which leave the
// range of doubles beyond about 1e+-75.
TEST(FarAndScaled, SurfaceMeshesAgreeTranslatedAndScaled) {
  check_transforms(surface_meshes(), {1e9, 2e9, -1e9}, 200, 128);
}

// Nodes (i, j) * cell + offset, cells counter-clockwise or clockwise (the file order reversed).
Mesh grid_at(int n, double cell, Vec3 offset, bool clockwise, double jitter = 0) {
  Mesh g = testing::grid_mesh(
      {n, n, testing::GridCells::Quads, jitter, 3, testing::GridLayout::UnitCellsPattern});
  Mesh m;
  for (const Vec3& p : g.points) m.points.push_back(cell * p + offset);
  for (size_t e = 0; e < g.num_elements(); ++e) {
    const uint32_t* v = g.element(e);
    if (clockwise)
      m.add_element({v[0], v[3], v[2], v[1]});
    else
      m.add_element({v[0], v[1], v[2], v[3]});
  }
  return m;
}

TEST(FarAndScaled, ClockwiseUnitGridAt1e9IsReversedAndPerfect) {
  Mesh m = grid_at(2, 1.0, {1e9, 1e9, 0}, true);
  const ValidationReport r = validate_mesh(m, "far");
  EXPECT_TRUE(r.flipped);
  EXPECT_EQ(r.inverted_elements, 0u);
  const QualityStats s = quality_stats(m, element_qualities(m, Metric::Auto));
  EXPECT_EQ(s.total.mean, 1.0);
  EXPECT_EQ(s.total.min, 1.0);
  EXPECT_EQ(s.total.invalid, 0u);
}

// 0.1 mm cells at map coordinates (5e5, 5e6): an ulp there is 9e-10, 1e-5 of a cell, so the
// result may differ from the run at the origin by that much per rounding; the mean quality then
// agrees to about 1e-4 of its value.
TEST(FarAndScaled, ClockwiseMapGridSmoothsWithoutTangling) {
  Mesh far = grid_at(8, 1e-4, {5e5, 5e6, 0}, true, 0.3);
  Mesh near = grid_at(8, 1e-4, {0, 0, 0}, true, 0.3);
  const ValidationReport r = validate_mesh(far, "far");
  validate_mesh(near, "near");
  EXPECT_TRUE(r.flipped);
  EXPECT_EQ(r.inverted_elements, 0u);
  Smoother s_far(far, SmoothOptions{}), s_near(near, SmoothOptions{});
  const RunReport a = s_far.run(), b = s_near.run();
  EXPECT_FALSE(a.was_tangled);
  EXPECT_EQ(a.invalid_after, 0u);
  EXPECT_EQ(count_invalid_elements(s_far.mesh()), 0u);
  EXPECT_NEAR(a.mean_after, b.mean_after, 1e-4 * b.mean_after);
  EXPECT_GT(a.min_after, a.min_before);
}

TEST(FarAndScaled, CounterClockwiseMeshAt1e12KeepsItsOrientationThroughConvert) {
  const Mesh m = grid_at(3, 1.0, {1e12, 1e12, 0}, false);
  const std::string in = ::testing::TempDir() + "far_ccw.obj",
                    out = ::testing::TempDir() + "far_ccw.vtk";
  {
    std::ofstream f(in);
    f.precision(17);
    for (const Vec3& p : m.points) f << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (size_t e = 0; e < m.num_elements(); ++e) {
      f << 'f';
      for (int i = 0; i < m.element_size(e); ++i) f << ' ' << m.element(e)[i] + 1;
      f << '\n';
    }
  }
  ReadReport report;
  const Mesh read = read_mesh(in, &report);
  EXPECT_FALSE(report.validation.flipped);
  EXPECT_EQ(report.validation.inverted_elements, 0u);
  write_mesh(read, out);
  EXPECT_EQ(read_mesh(out).elem_nodes, m.elem_nodes);  // every element in its original order
  std::remove(in.c_str());
  std::remove(out.c_str());
}

// Two grids apart, the smaller one clockwise: each part is oriented on its own, so the small one
// is reversed (not called inverted) and the large one keeps its order.
TEST(FarAndScaled, OppositelyOrientedPartsAreEachOrientedOnTheirOwn) {
  for (bool large_clockwise : {false, true}) {
    const Mesh large = grid_at(4, 1.0, {0, 0, 0}, large_clockwise);
    const Mesh small = grid_at(2, 1.0, {10, 0, 0}, !large_clockwise);
    Mesh m = large;
    const uint32_t base = uint32_t(m.num_nodes());
    m.points.insert(m.points.end(), small.points.begin(), small.points.end());
    for (size_t e = 0; e < small.num_elements(); ++e) {
      const uint32_t* v = small.element(e);
      m.add_element({base + v[0], base + v[1], base + v[2], base + v[3]});
    }
    const std::vector<uint32_t> loaded = m.elem_nodes;
    const ValidationReport r = validate_mesh(m, "two parts");
    EXPECT_TRUE(r.flipped);
    EXPECT_EQ(r.inverted_elements, 0u);
    for (size_t e = 0; e < m.num_elements(); ++e) EXPECT_GT(signed_area2(m, e), 0) << e;
    const size_t large_corners = large.elem_nodes.size();
    const bool large_kept =
        std::equal(loaded.begin(), loaded.begin() + long(large_corners), m.elem_nodes.begin());
    EXPECT_EQ(large_kept, !large_clockwise);
    Smoother s(m, SmoothOptions{});
    const RunReport run = s.run();
    EXPECT_FALSE(run.was_tangled);
    EXPECT_EQ(run.invalid_after, 0u);
    // Two regular grids: nothing to move (a fixed point, up to the rounding of the averages).
    EXPECT_LE(max_distance(s.mesh().points, m.points), 1e-12);
  }
}

}  // namespace
}  // namespace meshsmooth
