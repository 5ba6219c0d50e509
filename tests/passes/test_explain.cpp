// The worst-element explanation on small hand-made surfaces whose answer is known: a cube (every
// node a feature corner), a tent (its apex a feature corner, or with no feature lines a free node
// at the best position the surface allows) and a ridge roof (one node sliding on a feature line,
// its ceiling derived by hand).
#include <gtest/gtest.h>

#include <cmath>

#include "core/passes/explain.h"
#include "core/passes/surface_node_search.h"
#include "core/smoother/smoother.h"
#include "core/surface/sso_surface.h"

namespace meshsmooth {
namespace {

// The unit cube, each face split into two triangles (outward normals). Node i = (x, y, z) with
// x = i & 1, y = (i >> 1) & 1, z = i >> 2.
Mesh cube() {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.points.push_back({double(i & 1), double((i >> 1) & 1), double(i >> 2)});
  const uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.add_element({f[0], f[1], f[2]});
    m.add_element({f[0], f[2], f[3]});
  }
  validate_mesh(m, "cube");
  return m;
}

// A square tent: base (+-1, +-1, 0) (nodes 0-3, the open boundary), apex node 4 at (0, 0, 1).
// Neighbouring faces meet at 60 degrees.
Mesh tent() {
  Mesh m;
  m.points = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1}};
  for (uint32_t k = 0; k < 4; ++k) m.add_element({k, (k + 1) % 4, 4});
  validate_mesh(m, "tent");
  return m;
}

// Radius ratio of the tent's faces: an isosceles triangle with base 2 and legs sqrt(3); by
// 2r/R = 16 A^2 / (a b c (a + b + c)) with area A = sqrt(2).
const double kTentQuality = 32.0 / (6.0 * (2.0 + 2.0 * std::sqrt(3.0)));

// A roof over [0, 2] in x: a ridge y = 0, z = 1 (nodes 0-2, node 1 at x = ridge_x) between two
// slopes down to z = 0 at y = -1 (nodes 3-5) and y = 1 (nodes 6-8), which meet at 90 degrees.
// Every node but 1 is on the open boundary; 1 lies on the ridge, a straight feature line.
Mesh roof(double ridge_x) {
  Mesh m;
  m.points = {{0, 0, 1},  {ridge_x, 0, 1}, {2, 0, 1}, {0, -1, 0}, {1, -1, 0},
              {2, -1, 0}, {0, 1, 0},       {1, 1, 0}, {2, 1, 0}};
  m.add_element({3, 4, 1});
  m.add_element({3, 1, 0});
  m.add_element({4, 5, 2});
  m.add_element({4, 2, 1});
  m.add_element({6, 1, 7});
  m.add_element({6, 0, 1});
  m.add_element({7, 2, 8});
  m.add_element({7, 1, 2});
  validate_mesh(m, "roof");
  return m;
}

// With the ridge node at x = 1 all eight faces are the right triangle with legs 1 and sqrt(2)
// (hypotenuse sqrt(3)): 2r/R = 2 (a + b - c) / c. Moving the node along the ridge shrinks one
// face of each slope's pair, so this is the best it can do (a scan of x confirms it).
const double kRoofCeiling = 2.0 * (1.0 + std::sqrt(2.0) - std::sqrt(3.0)) / std::sqrt(3.0);

SmoothOptions feature_angle(double degrees) {
  SmoothOptions o;
  o.surface.feature_angle_deg = degrees;
  return o;
}

TEST(ExplainSurface, CubeElementsHaveOnlyFeatureCorners) {
  Smoother s(cube(), SmoothOptions{});
  const std::vector<WorstElement> worst = s.explain_worst(12);
  ASSERT_EQ(worst.size(), 12u);
  for (const WorstElement& w : worst) {
    EXPECT_EQ(w.verdict, WorstVerdict::AllNodesFixed) << w.message;
    EXPECT_EQ(w.free_nodes, 0);
    ASSERT_EQ(w.freedom.size(), 3u);
    for (NodeFreedom f : w.freedom) EXPECT_EQ(f, NodeFreedom::FeatureCorner);
    EXPECT_NE(w.message.find("3 feature corners"), std::string::npos) << w.message;
  }
}

TEST(ExplainSurface, TentApexIsAFeatureCornerAtTheDefaultAngle) {
  Smoother s(tent(), SmoothOptions{});
  for (const WorstElement& w : s.explain_worst(4)) {
    EXPECT_EQ(w.verdict, WorstVerdict::AllNodesFixed) << w.message;
    ASSERT_EQ(w.nodes.size(), 3u);
    for (size_t i = 0; i < 3; ++i)
      EXPECT_EQ(w.freedom[i],
                w.nodes[i] == 4 ? NodeFreedom::FeatureCorner : NodeFreedom::FixedBoundary);
  }
}

TEST(ExplainSurface, TentApexWithoutFeaturesIsAtTheSurfacesCeiling) {
  // 60-degree creases are no features at 90: the apex moves on the tent, and any move from the
  // top flattens a face that is already flatter than equilateral.
  Smoother s(tent(), feature_angle(90));
  const std::vector<WorstElement> worst = s.explain_worst(4);
  ASSERT_EQ(worst.size(), 4u);
  for (const WorstElement& w : worst) {
    EXPECT_NEAR(w.quality, kTentQuality, 1e-12);
    EXPECT_EQ(w.free_nodes, 1);
    EXPECT_EQ(w.verdict, WorstVerdict::AtCeiling) << w.message;
    EXPECT_TRUE(w.ceiling_exact);
    EXPECT_NEAR(w.ceiling, kTentQuality, 1e-3);
    EXPECT_NE(w.message.find("best position the surface allows"), std::string::npos) << w.message;
  }
}

TEST(ExplainSurface, TentApexDownAFaceCanClimbBackOnTheSurface) {
  // The apex moved down face 0 (plane z = 1 + y), still on the tent as loaded: its search keeps
  // it on the tent and finds the top again.
  Smoother s(tent(), feature_angle(90));
  std::vector<Vec3> points = s.mesh().points;
  points[4] = {0.2, -0.4, 0.6};
  s.set_positions(points);
  const std::vector<WorstElement> worst = s.explain_worst(1);
  ASSERT_EQ(worst.size(), 1u);
  EXPECT_EQ(worst[0].verdict, WorstVerdict::SingleFreeNode) << worst[0].message;
  EXPECT_TRUE(worst[0].ceiling_exact);
  EXPECT_LT(worst[0].quality, kTentQuality - 0.1);
  EXPECT_NEAR(worst[0].ceiling, kTentQuality, 1e-3);
}

TEST(ExplainSurface, SearchKeepsTheNodeOnTheSurface) {
  const Mesh original = tent();
  SurfaceSsoOptions so;
  so.features.feature_angle_deg = 90;
  SurfaceSso sso(original, so);
  Mesh m = original;
  m.points[4] = {0.2, -0.4, 0.6};
  const SurfaceNodeSearchResult r = best_surface_position_for_node(
      m, 4, Metric::Auto, [&](uint32_t node, Vec3 p) { return sso.constrain(node, p); });
  // On the tent: on one of its four face planes |x| + ... i.e. z = 1 - max(|x|, |y|).
  const Vec3 p = r.position;
  EXPECT_NEAR(p.z, 1.0 - std::max(std::fabs(p.x), std::fabs(p.y)), 1e-9);
  double q = 2;
  for (size_t e = 0; e < m.num_elements(); ++e)
    q = std::min(q, surface_element_quality_with(m, e, 4, p, Metric::Auto));
  EXPECT_EQ(q, r.min_quality);
  EXPECT_NEAR(r.min_quality, kTentQuality, 1e-3);
}

TEST(ExplainSurface, RidgeNodeSlidesOnItsFeatureLineToTheHandDerivedCeiling) {
  Smoother s(roof(0.5), SmoothOptions{});
  std::vector<WorstElement> worst = s.explain_worst(1);
  ASSERT_EQ(worst.size(), 1u);
  const WorstElement& w = worst[0];
  EXPECT_EQ(w.free_nodes, 1);
  for (size_t i = 0; i < w.nodes.size(); ++i)
    EXPECT_EQ(w.freedom[i], w.nodes[i] == 1 ? NodeFreedom::Sliding : NodeFreedom::FixedBoundary);
  EXPECT_EQ(w.verdict, WorstVerdict::SingleFreeNode) << w.message;
  EXPECT_TRUE(w.ceiling_exact);
  EXPECT_NEAR(w.ceiling, kRoofCeiling, 1e-3);
  EXPECT_NE(w.message.find("on a feature line"), std::string::npos) << w.message;
  EXPECT_EQ(s.explain_element(w.element).message, w.message);  // one element, as in the list

  // At x = 1 it is there.
  std::vector<Vec3> points = s.mesh().points;
  points[1].x = 1;
  s.set_positions(points);
  worst = s.explain_worst(1);
  EXPECT_NEAR(worst[0].quality, kRoofCeiling, 1e-12);
  EXPECT_EQ(worst[0].verdict, WorstVerdict::AtCeiling) << worst[0].message;
  EXPECT_NE(worst[0].message.find("best position its feature line allows"), std::string::npos)
      << worst[0].message;
}

TEST(ExplainSurface, FollowsTheConstraintsOfAMethodChosenLater) {
  // No feature lines at 180 degrees: the ridge node is free on the surface, for the SSO the
  // Smoother was made with and for the tangential Laplacian chosen afterwards.
  SmoothOptions o = feature_angle(180);
  Smoother s(roof(0.5), o);
  EXPECT_EQ(s.node_freedoms()[1], NodeFreedom::Free);
  o.method = SmoothMethod::Laplace;
  s.set_options(o);
  s.step();
  ASSERT_NE(s.surface_constraints(), nullptr);
  EXPECT_EQ(s.surface_constraints()->features().kind(1), FeatureNodeKind::Free);
  EXPECT_EQ(s.node_freedoms()[1], NodeFreedom::Free);
}

TEST(ExplainPlanar, NamesPinnedAndBoundaryNodes) {
  // A single triangle whose nodes are all on the boundary, one of them pinned.
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.add_element({0, 1, 2});
  validate_mesh(m, "triangle");
  m.pinned[2] = 1;
  const std::vector<WorstElement> w =
      explain_worst_elements(m, std::vector<uint8_t>(3, 0), Metric::Auto, 1);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].verdict, WorstVerdict::AllNodesFixed);
  EXPECT_EQ(w[0].freedom,
            (std::vector<NodeFreedom>{NodeFreedom::FixedBoundary, NodeFreedom::FixedBoundary,
                                      NodeFreedom::Pinned}));
}

}  // namespace
}  // namespace meshsmooth
