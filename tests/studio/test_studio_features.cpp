// The editor's feature lines (the engine's surface constraints, shown over the 3D view) and the
// explanation of an inspected element. GL-free (studio_logic_tests).
#include <gtest/gtest.h>

#include <algorithm>

#include "app/studio/commands.h"
#include "app/studio/document.h"
#include "app/studio/script.h"
#include "core/smoother/smoother.h"
#include "generate/generate_surface.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth::studio {
namespace {

Mesh holed_block() {
  HoledBlockOptions o;
  o.around = 32, o.radial = 4, o.vertical = 4;
  return generate_holed_block(o).mesh;
}

// A square tent: base (+-1, +-1, 0), apex node 4 at (0, 0, 1); its faces meet at 60 degrees.
Mesh tent() {
  Mesh m;
  m.points = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 1}};
  for (uint32_t k = 0; k < 4; ++k) m.add_element({k, (k + 1) % 4, 4});
  validate_mesh(m, "tent");
  return m;
}

CommandResult run(Document& doc, const std::string& line) {
  return apply(doc, *parse_script_line(line));
}

bool contains(const std::vector<uint32_t>& v, uint32_t x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

TEST(StudioFeatureLines, FollowTheFeatureOptions) {
  Document doc;
  doc.load(holed_block(), "block");
  const FeatureLineView at_load = doc.feature_lines();
  EXPECT_EQ(at_load.corners.size(), 8u);  // the box corners (the rims turn too little)
  ASSERT_FALSE(at_load.edges.empty());
  ASSERT_EQ(at_load.edges.size() % 2, 0u);
  // Every node of a feature edge is a corner or a line node, and every line node is on one.
  std::vector<uint8_t> on_edge(doc.mesh().num_nodes(), 0);
  for (uint32_t v : at_load.edges) {
    on_edge[v] = 1;
    EXPECT_TRUE(contains(at_load.corners, v) || contains(at_load.line_nodes, v)) << v;
  }
  for (uint32_t v : at_load.line_nodes) EXPECT_TRUE(on_edge[v]) << v;

  const uint64_t rev = doc.revisions().features;
  ASSERT_TRUE(run(doc, "feature-angle 180").ok);
  EXPECT_GT(doc.revisions().features, rev);
  EXPECT_TRUE(doc.feature_lines().edges.empty());
  EXPECT_TRUE(doc.feature_lines().corners.empty());
  EXPECT_TRUE(doc.feature_lines().line_nodes.empty());
  ASSERT_TRUE(run(doc, "feature-angle 30").ok);
  EXPECT_EQ(doc.feature_lines().edges, at_load.edges);

  // Changed while cycles run in the background: read from the engine once they have ended.
  doc.background_jobs = true;
  ASSERT_TRUE(run(doc, "step 2").ok);
  ASSERT_TRUE(run(doc, "feature-angle 180").ok);
  doc.finish_job();
  EXPECT_TRUE(doc.feature_lines().edges.empty());
  EXPECT_EQ(doc.cycle(), 2);

  // A planar mesh has none.
  doc.background_jobs = false;
  doc.load(testing::grid_mesh({3, 3, testing::GridCells::Triangles, 0.2, 1}), "grid");
  EXPECT_TRUE(doc.feature_lines().edges.empty());
}

TEST(StudioFeatureLines, ViewToggleIsACommandAndAScriptLine) {
  Document doc;
  EXPECT_TRUE(doc.view.show_features);  // on by default
  ASSERT_TRUE(run(doc, "features off").ok);
  EXPECT_FALSE(doc.view.show_features);
  ASSERT_TRUE(run(doc, "features on").ok);
  EXPECT_TRUE(doc.view.show_features);
  Command toggle;
  toggle.kind = CommandKind::ShowFeatures;
  toggle.n = -1;
  ASSERT_TRUE(apply(doc, toggle).ok);
  EXPECT_FALSE(doc.view.show_features);
  EXPECT_THROW(parse_script_line("features maybe"), std::invalid_argument);
}

TEST(StudioInspector, InspectExplainsAsTheEngineDoes) {
  Document doc;
  const Mesh block = holed_block();
  doc.load(block, "block");
  ASSERT_TRUE(run(doc, "step 2").ok);
  const CommandResult r = run(doc, "inspect 17");
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.message, doc.inspected_explanation());
  EXPECT_EQ(doc.log_lines().back().text, r.message);
  // The engine the document keeps, on the same positions and pins, says the same.
  Smoother engine(block, doc.smooth_options());
  engine.set_pinned_flags(doc.mesh().pinned);
  engine.set_positions(doc.mesh().points);
  EXPECT_EQ(r.message, engine.explain_element(17).message);
  ASSERT_TRUE(run(doc, "inspect -1").ok);
  EXPECT_EQ(doc.update_inspection(), "");
}

TEST(StudioInspector, ExplanationFollowsTheFeatureOptions) {
  // The tent's apex is a feature corner at 30 degrees (its base is pinned, as the editor pins
  // every boundary node on load); at 90 degrees there are no feature lines and the apex, alone
  // free, is at the best position the surface allows.
  Document doc;
  doc.load(tent(), "tent");
  ASSERT_TRUE(run(doc, "inspect 0").ok);
  EXPECT_NE(doc.inspected_explanation().find("1 feature corner"), std::string::npos)
      << doc.inspected_explanation();
  EXPECT_NE(doc.inspected_explanation().find("2 pinned"), std::string::npos)
      << doc.inspected_explanation();
  ASSERT_TRUE(run(doc, "feature-angle 90").ok);
  const std::string& now = doc.update_inspection();
  EXPECT_NE(now.find("best position the surface allows"), std::string::npos) << now;
}

}  // namespace meshsmooth::studio
