// The SSO inspector's model (inspector.h) against the statistics on every element of surfaces
// and planar meshes, the `print` script word, and the histogram's bins and axis ticks.
// GL-free (studio_logic_tests).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/studio/commands.h"
#include "app/studio/document.h"
#include "app/studio/histogram.h"
#include "app/studio/inspector.h"
#include "app/studio/script.h"
#include "core/quality/stats.h"
#include "generate/generate.h"
#include "generate/generate_surface.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth::studio {
namespace {

Command print_command(const char* what) {
  Command c;
  c.kind = CommandKind::Print;
  c.text = what;
  return c;
}

Command number_command(CommandKind k, long n) {
  Command c;
  c.kind = k;
  c.n = n;
  return c;
}

// The inspector's q before is the statistics' quality of the same element, on every element,
// under every metric, and its in-plane corners keep the element's edge lengths (they are the
// element in its own plane, not its shadow on xy).
void expect_inspector_matches_stats(const Mesh& mesh, const char* name) {
  Document doc;
  doc.load(mesh, name);
  for (Metric metric : {Metric::Auto, Metric::MeanRatio, Metric::ScaledJacobian}) {
    ASSERT_EQ(doc.set_option("metric", metric_name(metric)), "");
    const std::vector<double> q = element_qualities(doc.mesh(), metric);
    for (size_t e = 0; e < doc.mesh().num_elements(); ++e) {
      const InspectedElement in = inspect_element(doc, e);
      // Surface triangles under radius ratio are measured from their edge lengths in the
      // statistics, in their plane here: equal up to rounding.
      ASSERT_NEAR(in.deformation.factors.q_before, q[e], 1e-12)
          << name << " element " << e << " metric " << metric_name(metric);
      const uint32_t* v = doc.mesh().element(e);
      const int n = doc.mesh().element_size(e);
      for (int k = 0; k < n; ++k) {
        const double in_space = norm(doc.mesh().points[v[(k + 1) % n]] - doc.mesh().points[v[k]]);
        const double in_plane =
            norm(in.deformation.corners[size_t((k + 1) % n)] - in.deformation.corners[size_t(k)]);
        // Planar quads of a CAD part are planar; the cylinder's quads are not, and their
        // projection shortens an edge by at most its out-of-plane tilt.
        ASSERT_NEAR(in_plane, in_space, 0.05 * in_space) << name << " element " << e;
      }
    }
  }
}

}  // namespace

TEST(StudioInspector, QualityBeforeIsTheStatisticsOnEverySurfaceElement) {
  NoisySphereOptions sphere;
  expect_inspector_matches_stats(generate_noisy_sphere(sphere).mesh, "sphere");
  HoledBlockOptions block;
  block.quads = true;
  expect_inspector_matches_stats(generate_holed_block(block).mesh, "quad block");
}

TEST(StudioInspector, QualityBeforeIsTheStatisticsOnEveryPlanarElement) {
  expect_inspector_matches_stats(generate_plate_structured({}).mesh, "plate");
  testing::GridOptions g;
  g.nx = g.ny = 6;
  g.jitter = 0.3;
  g.cells = testing::GridCells::MixedRandom;
  expect_inspector_matches_stats(testing::grid_mesh(g), "mixed grid");
}

TEST(StudioInspector, AFlippedSurfaceElementIsSeenMirroredAndScoresAsInTheStatistics) {
  Mesh sphere = generate_noisy_sphere({}).mesh;
  const size_t e = 17;
  sphere.ref_normals[e] = -1.0 * sphere.ref_normals[e];  // its normal now points against it
  Document doc;
  doc.load(sphere, "sphere");
  const double q = element_quality(doc.mesh(), e, doc.metric());
  ASSERT_LT(q, 0);
  EXPECT_NEAR(inspect_element(doc, e).deformation.factors.q_before, q, 1e-12);
}

TEST(StudioInspector, LambdaAndKFollowTheirEquations) {
  Document doc;
  doc.load(generate_noisy_sphere({}).mesh, "sphere");
  for (size_t e : {size_t(0), size_t(100), size_t(4000)}) {
    const InspectedElement in = inspect_element(doc, e);
    const ElementDeformation& d = in.deformation;
    const int n = int(d.corners.size());
    // eq. 4: lambda = sigma (1 - q) * mean edge length (the paper drives it by the same q).
    EXPECT_NEAR(d.factors.lambda,
                in.sigma * (1 - d.factors.q_before) * polygon_mean_edge_length(d.corners.data(), n),
                1e-12);
    // eq. 5: k is the ratio of the mean edge lengths before and after stretching, so the shrunk
    // element has the input's mean edge length.
    EXPECT_NEAR(polygon_mean_edge_length(d.shrunk.data(), n),
                polygon_mean_edge_length(d.corners.data(), n), 1e-12);
  }
}

TEST(StudioPrint, StatsArePrintedInTheCliSchemaFromTheCurrentPositions) {
  testing::GridOptions g;
  g.nx = g.ny = 4;
  Document doc;
  doc.load(testing::grid_mesh(g), "grid");  // 16 unit squares: every quality 1
  CommandResult r = apply(doc, print_command("stats"));
  ASSERT_TRUE(r.ok) << r.message;
  nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["nodes"], 25);
  EXPECT_EQ(j["elements"], 16);
  EXPECT_EQ(j["quality"]["mean"], 1.0);
  EXPECT_EQ(j["quality"]["min"], 1.0);
  EXPECT_EQ(j["quality"]["invalid"], 0);
  EXPECT_EQ(j["by_size"]["4"]["count"], 16);
  EXPECT_EQ(j["histogram"]["counts"].size(), 20u);  // `stats --json`'s default bins
  EXPECT_EQ(j["histogram"]["counts"][19], 16);
  EXPECT_EQ(r.output.find('\n'), std::string::npos);  // one line

  // After cycles: the statistics of the positions now, recomputed from scratch.
  g.jitter = 0.3;
  doc.load(testing::grid_mesh(g), "jittered");
  doc.step(3);
  j = nlohmann::json::parse(apply(doc, print_command("stats")).output);
  const QualityStats fresh = compute_quality_stats(doc.mesh(), doc.metric());
  EXPECT_DOUBLE_EQ(j["quality"]["mean"].get<double>(), fresh.total.mean);
  EXPECT_DOUBLE_EQ(j["quality"]["min"].get<double>(), fresh.total.min);
  EXPECT_EQ(j["worst"][0], fresh.total.worst.front());
}

TEST(StudioPrint, InspectorSelectionAndPins) {
  testing::GridOptions g;
  g.nx = g.ny = 3;
  g.jitter = 0.3;
  Document doc;
  doc.load(testing::grid_mesh(g), "grid");
  EXPECT_FALSE(apply(doc, print_command("inspector")).ok);  // nothing inspected yet
  ASSERT_TRUE(apply(doc, number_command(CommandKind::Inspect, 4)).ok);
  nlohmann::json j = nlohmann::json::parse(apply(doc, print_command("inspector")).output);
  EXPECT_EQ(j["element"], 4);
  EXPECT_EQ(j["nodes"], 4);
  EXPECT_NEAR(j["q_before"].get<double>(), element_quality(doc.mesh(), 4, doc.metric()), 1e-15);
  EXPECT_GT(j["q_after"].get<double>(), j["q_before"].get<double>());  // a jittered quad improves
  EXPECT_GT(j["lambda"].get<double>(), 0);

  // 16 nodes, 12 on the boundary (pinned on loading), 4 interior.
  j = nlohmann::json::parse(apply(doc, print_command("pins")).output);
  EXPECT_EQ(j["count"], 12);
  for (size_t id : j["pinned"].get<std::vector<size_t>>()) EXPECT_TRUE(doc.mesh().boundary[id]);

  j = nlohmann::json::parse(apply(doc, print_command("selection")).output);
  EXPECT_EQ(j["count"], 0);
  EXPECT_TRUE(j["range"].is_null());
  Command range;
  range.kind = CommandKind::SelectRange;
  range.a = 0;
  range.b = 2;  // every element: every node
  ASSERT_TRUE(apply(doc, range).ok);
  j = nlohmann::json::parse(apply(doc, print_command("selection")).output);
  EXPECT_EQ(j["count"], 16);
  EXPECT_EQ(j["range"][1], 2.0);

  const CommandResult bad = apply(doc, print_command("everything"));
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(bad.output.empty());
}

TEST(StudioPrint, ScriptWord) {
  std::optional<Command> c = parse_script_line("print inspector");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, CommandKind::Print);
  EXPECT_EQ(c->text, "inspector");
  c = parse_script_line("histogram-range unit");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->kind, CommandKind::HistogramRange);
  EXPECT_THROW(parse_script_line("print"), std::invalid_argument);
}

TEST(StudioHistogram, UnitBinsCountEveryValidElementOnceAndTheInvalidApart) {
  const QualityHistogram h = bin_quality({0.05, 0.5, 1.0, -0.2, 0.0, 0.999}, false, 10);
  EXPECT_EQ(h.lo, 0.0);
  EXPECT_EQ(h.hi, 1.0);
  EXPECT_EQ(h.invalid, 2u);
  EXPECT_EQ(h.counts, (std::vector<size_t>{1, 0, 0, 0, 0, 1, 0, 0, 0, 2}));  // 1.0 in the last
}

TEST(StudioHistogram, DataBinsSpanTheDataRoundedToTheTicks) {
  // q in [0.83, 0.97]: a quarter of the span is 0.035, so the ticks go by 0.05 and the bins
  // cover [0.80, 1.00] instead of squeezing everything into the right fifth of [0, 1].
  std::vector<double> q;
  for (int i = 0; i <= 14; ++i) q.push_back(0.83 + 0.01 * i);
  q.push_back(-1);
  const QualityHistogram h = bin_quality(q, true, 20);
  EXPECT_NEAR(h.lo, 0.80, 1e-12);
  EXPECT_NEAR(h.hi, 1.00, 1e-12);
  size_t total = 0;
  for (size_t c : h.counts) total += c;
  EXPECT_EQ(total, 15u);
  EXPECT_EQ(h.invalid, 1u);
  EXPECT_EQ(h.counts[0], 0u);   // [0.80, 0.81): below the data
  EXPECT_EQ(h.counts[19], 0u);  // [0.99, 1.00]: above it
  EXPECT_GT(h.counts[3], 0u);   // 0.83

  // One value: a span of 0.1 about it, kept within [0, 1].
  const QualityHistogram one = bin_quality({1.0, 1.0}, true, 10);
  EXPECT_NEAR(one.lo, 0.95, 1e-12);
  EXPECT_EQ(one.hi, 1.0);
  EXPECT_EQ(one.counts.back(), 2u);
  // No valid value: [0, 1].
  const QualityHistogram none = bin_quality({-0.5}, true, 10);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
}

TEST(StudioHistogram, AxisTicksAreRoundValuesCoveringTheSpan) {
  EXPECT_EQ(tick_step(0, 1, 5), 0.2);
  EXPECT_EQ(tick_step(0, 37, 5), 10.0);
  EXPECT_NEAR(tick_step(0.8, 1.0, 5), 0.05, 1e-15);
  const std::vector<double> unit = axis_ticks(0, 1, 5);
  ASSERT_EQ(unit.size(), 6u);
  for (size_t i = 0; i < unit.size(); ++i) EXPECT_NEAR(unit[i], 0.2 * double(i), 1e-12);
  const std::vector<double> fine = axis_ticks(0.8, 1.0, 5);
  ASSERT_EQ(fine.size(), 5u);
  EXPECT_NEAR(fine.front(), 0.8, 1e-12);
  EXPECT_NEAR(fine.back(), 1.0, 1e-12);
  for (double t : axis_ticks(-0.4, 0.4, 4)) EXPECT_FALSE(std::signbit(t) && t == 0);  // no -0
}

}  // namespace meshsmooth::studio

namespace meshsmooth::studio {

TEST(StudioFocus, FliesToTheElementInspectsItAndSelectsItsMovableNodes) {
  const Mesh plate = generate_plate_structured({}).mesh;
  Document doc;
  doc.load(plate, "plate");
  const QualityStats stats = compute_quality_stats(doc.mesh(), doc.metric());
  const uint32_t e = stats.total.worst.front();
  ASSERT_TRUE(apply(doc, number_command(CommandKind::Focus, long(e))).ok);
  const uint32_t* v = doc.mesh().element(e);
  const int n = doc.mesh().element_size(e);
  Vec2 c{0, 0};
  for (int k = 0; k < n; ++k) c = c + xy(doc.mesh().points[v[k]]);
  c = (1.0 / n) * c;
  EXPECT_NEAR(doc.view.camera.center.x, c.x, 1e-12);
  EXPECT_NEAR(doc.view.camera.center.y, c.y, 1e-12);
  EXPECT_EQ(doc.view.inspected, std::optional<size_t>(e));
  // Selected: exactly the element's nodes that are not pinned (the boundary is, on loading).
  size_t expected = 0;
  for (int k = 0; k < n; ++k) {
    EXPECT_EQ(doc.selected()[v[k]] != 0, doc.mesh().pinned[v[k]] == 0) << "node " << v[k];
    expected += doc.mesh().pinned[v[k]] == 0;
  }
  EXPECT_EQ(doc.num_selected(), expected);
  EXPECT_FALSE(apply(doc, number_command(CommandKind::Focus, long(plate.num_elements()))).ok);

  // On a surface the eye looks at the element along its loaded normal.
  Document surface;
  surface.load(generate_noisy_sphere({}).mesh, "sphere");
  ASSERT_TRUE(apply(surface, number_command(CommandKind::Focus, 300)).ok);
  const Camera3D& cam = surface.view.camera3d;
  const Vec3 towards_eye = normalized(cam.eye() - cam.center);
  EXPECT_GT(dot(towards_eye, surface.mesh().ref_normals[300]), 0.999);
  EXPECT_EQ(surface.num_selected(), 3u);  // a closed surface: every node is free
}

TEST(StudioWorstList, IsTheEnginesExplanationOfTheWorstAndFollowsTheMesh) {
  testing::GridOptions g;
  g.nx = g.ny = 8;
  g.jitter = 0.4;
  Document doc;
  doc.load(testing::grid_mesh(g), "grid");
  const QualityStats stats = compute_quality_stats(doc.mesh(), doc.metric());
  std::vector<WorstElement> worst = doc.update_worst(5);
  ASSERT_EQ(worst.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(worst[i].element, stats.total.worst[i]);
    EXPECT_FALSE(worst[i].message.empty());
  }
  doc.step(2);  // the positions changed: a new list, again the statistics' worst
  worst = doc.update_worst(5);
  EXPECT_EQ(worst.front().element,
            compute_quality_stats(doc.mesh(), doc.metric()).total.worst.front());
}

}  // namespace meshsmooth::studio
