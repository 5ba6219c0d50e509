// BoundarySlide along given curves: inner nodes slide between their two curve neighbours, ends,
// junctions and corners are held, repeated edges count once, and the boundary rule is unchanged
// for nodes off the curves.
#include <gtest/gtest.h>

#include "core/mesh/error.h"
#include "core/planar/boundary.h"
#include "tests/support/test_meshes.h"

using namespace meshsmooth;

namespace {

// A 4 x 4 grid of quads in the unit square, nodes numbered row by row (node = 5 * row + column).
Mesh grid() {
  meshsmooth::testing::GridOptions o;
  o.nx = 4;
  o.ny = 4;
  return meshsmooth::testing::grid_mesh(o);
}

}  // namespace

TEST(BoundaryCurves, InnerNodesSlideEndsJunctionsAndCornersAreHeld) {
  const Mesh m = grid();
  ASSERT_EQ(m.num_nodes(), 25u);
  // The middle row from column 0 to 4 (straight), a branch up from its node 12 to the top, and
  // the L 1 - 6 - 5, given twice, in both orientations.
  const std::vector<uint32_t> curves = {10, 11, 11, 12, 12, 13, 13, 14, 12, 17,
                                        17, 22, 1,  6,  6,  5,  6,  1,  5,  6};
  const BoundarySlide s(m, 20.0, false, curves);
  for (uint32_t n : {11u, 13u, 17u}) EXPECT_TRUE(s.slides(n)) << n;
  // Ends (10, 14 on the boundary; 22, 1, 5), the junction 12 and the L's corner 6: held.
  for (uint32_t n : {10u, 14u, 22u, 12u, 6u, 1u, 5u}) {
    EXPECT_TRUE(s.on_curve(n)) << n;
    EXPECT_FALSE(s.slides(n)) << n;
  }
  EXPECT_FALSE(s.on_curve(7));
  EXPECT_FALSE(s.slides(2));  // a boundary node, and the boundary does not slide here
  EXPECT_EQ(s.num_sliding(), 3u);
  // Node 11 slides on the segments to 10 and 12 only: a point off the row comes back onto it.
  const Vec2 at = xy(m.points[11]);
  const Vec2 p = s.project(11, at + Vec2{0.03, 0.1});
  EXPECT_DOUBLE_EQ(p.x, at.x + 0.03);
  EXPECT_DOUBLE_EQ(p.y, at.y);
}

TEST(BoundaryCurves, TheBoundaryRuleHoldsOffTheCurvesAndTheCurveWinsOnThem) {
  const Mesh m = grid();
  const BoundarySlide boundary_only(m, 20.0);
  // The bottom side y = 0 as a curve from (0, 0) to (2, 0): node 1 slides along it either way,
  // node 2 is the curve's end, so held although the boundary alone would let it slide.
  const BoundarySlide both(m, 20.0, true, {0, 1, 1, 2});
  EXPECT_TRUE(boundary_only.slides(2));
  EXPECT_FALSE(both.slides(2));
  EXPECT_TRUE(both.slides(1));
  EXPECT_TRUE(both.slides(3));   // off the curve: the boundary rule
  EXPECT_FALSE(both.slides(0));  // a corner of the domain, and the curve's end
  EXPECT_THROW(BoundarySlide(m, 20.0, false, {3, 25}), MeshError);
}
