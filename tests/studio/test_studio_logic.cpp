// The editor's logic without a window: camera, colour maps, display triangulation, picking, the
// script parser, and the document driven through commands (pins, selection, undo/redo, smoothing).
//
// Links meshsmooth_studio_logic (the studio's GL-free sources) and no GL.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "app/studio/commands.h"
#include "app/studio/document.h"
#include "app/studio/picking.h"
#include "app/studio/script.h"
#include "app/studio/settings.h"
#include "core/io/io.h"
#include "core/mesh/error.h"
#include "core/smoother/option_table.h"
#include "render/colormap.h"
#include "render/triangulate.h"
#include "tests/support/test_meshes.h"

using namespace meshsmooth;
using namespace meshsmooth::studio;

namespace {

Mesh validated(Mesh m) {
  validate_mesh(m, "test");
  return m;
}

// An n x n grid of unit quads with interior nodes displaced by a fixed pattern (none inverted).
Mesh perturbed_grid(int n) {
  return meshsmooth::testing::grid_mesh({n, n, meshsmooth::testing::GridCells::Quads, 0.3, 1,
                                         meshsmooth::testing::GridLayout::UnitCellsPattern});
}

double polygon_area(const Vec2* p, int n) {
  double a = 0;
  for (int i = 0; i < n; ++i) a += cross(p[i], p[(i + 1) % n]);
  return 0.5 * a;
}

Command command(CommandKind k, long n = 0) {
  Command c;
  c.kind = k;
  c.n = n;
  return c;
}

}  // namespace

// --- camera ------------------------------------------------------------------------------------

TEST(StudioCamera, ZoomKeepsTheWorldPointUnderTheCursor) {
  Camera2D cam;
  cam.center = {3, -2};
  cam.scale = 40;
  const Viewport vp{800, 600};
  for (Vec2 cursor : {Vec2{0, 0}, Vec2{123, 456}, Vec2{799, 1}}) {
    Vec2 before = cam.to_world(cursor, vp);
    cam.zoom_at(cursor, 1.7, vp);
    Vec2 after = cam.to_world(cursor, vp);
    EXPECT_NEAR(before.x, after.x, 1e-12);
    EXPECT_NEAR(before.y, after.y, 1e-12);
  }
}

TEST(StudioCamera, FitShowsTheWholeBoxCentred) {
  Camera2D cam;
  const Viewport vp{1000, 500};
  cam.fit({-1, 0}, {3, 1}, vp, 0.05);
  // The box is 4 x 1; the 1000 x 500 view limits it by width: 4 units span 90% of 1000 px.
  EXPECT_DOUBLE_EQ(cam.scale, 0.9 * 1000 / 4);
  Vec2 lo = cam.to_screen({-1, 0}, vp), hi = cam.to_screen({3, 1}, vp);
  EXPECT_NEAR(lo.x, 50, 1e-9);
  EXPECT_NEAR(hi.x, 950, 1e-9);
  EXPECT_NEAR(0.5 * (lo.y + hi.y), 250, 1e-9);  // centred vertically
  EXPECT_GT(lo.y, hi.y);                        // world y up is screen y down
}

TEST(StudioCamera, PanDragsTheWorldWithTheCursor) {
  Camera2D cam;
  cam.scale = 10;
  const Viewport vp{100, 100};
  Vec2 grabbed = cam.to_world({20, 30}, vp);
  cam.pan(15, -5);
  Vec2 now = cam.to_screen(grabbed, vp);
  EXPECT_NEAR(now.x, 35, 1e-12);
  EXPECT_NEAR(now.y, 25, 1e-12);
}

// --- colour maps ---------------------------------------------------------------------------------

TEST(StudioColormap, EndpointsAndLinearGrayscale) {
  using render::ColorMapId;
  // matplotlib's viridis ends (published values).
  render::Rgb v0 = render::colormap_at(ColorMapId::Viridis, 0),
              v1 = render::colormap_at(ColorMapId::Viridis, 1);
  EXPECT_NEAR(v0.r, 0.267004, 1e-6);
  EXPECT_NEAR(v0.b, 0.329415, 1e-6);
  EXPECT_NEAR(v1.g, 0.906157, 1e-6);
  for (double t : {0.0, 0.13, 0.5, 0.8, 1.0}) {
    render::Rgb g = render::colormap_at(ColorMapId::Grayscale, t);
    EXPECT_NEAR(g.r, t, 1e-6);
    EXPECT_NEAR(g.g, t, 1e-6);
    render::Rgb r = render::colormap_at(ColorMapId::Grayscale, t, true);
    EXPECT_NEAR(r.b, 1 - t, 1e-6);
  }
}

TEST(StudioColormap, InvalidQualityIsOutsideEveryMap) {
  for (render::ColorMapId id : render::all_colormaps()) {
    EXPECT_EQ(render::parse_colormap(render::colormap_name(id)), id);
    for (double q : {0.0, -0.5, std::nan("")}) {
      render::Rgb c = render::quality_color(id, false, {0, 1}, q);
      EXPECT_EQ(c.r, render::kInvalidColor.r);
      EXPECT_EQ(c.g, render::kInvalidColor.g);
    }
    // No sampled colour of any map is near magenta.
    for (int i = 0; i <= 100; ++i) {
      render::Rgb c = render::colormap_at(id, i / 100.0);
      double d = std::fabs(c.r - 1) + c.g + std::fabs(c.b - 1);
      EXPECT_GT(d, 0.5) << render::colormap_name(id) << " at " << i;
    }
  }
}

TEST(StudioColormap, RobustRangeIgnoresOutliersAndInvalid) {
  std::vector<double> q;
  for (int i = 0; i < 1000; ++i) q.push_back(0.5 + 0.3 * i / 999.0);  // 0.5 .. 0.8
  q.push_back(0.001);  // a few outliers and invalid elements
  q.push_back(-1);
  q.push_back(0);
  auto r = render::robust_range(q);
  EXPECT_NEAR(r[0], 0.503, 0.003);
  EXPECT_NEAR(r[1], 0.797, 0.003);
  auto one = render::robust_range({0.7, 0.7, 0.7});
  EXPECT_LT(one[0], 0.7);
  EXPECT_GT(one[1], 0.7);
  auto none = render::robust_range({-1, 0});
  EXPECT_EQ(none[0], 0);
  EXPECT_EQ(none[1], 1);
}

// --- display triangulation
// ------------------------------------------------------------------------

TEST(StudioTriangulate, NonConvexPolygonsAreCoveredExactly) {
  // An L, an arrow head (reflex corner), a comb: n-2 triangles, all positive, areas summing to
  // the polygon's.
  std::vector<std::vector<Vec2>> polys = {
      {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}},
      {{0, 0}, {2, 1}, {0, 2}, {0.8, 1}},
      {{0, 0},
       {5, 0},
       {5, 2},
       {4, 2},
       {4, 0.5},
       {3, 0.5},
       {3, 2},
       {2, 2},
       {2, 0.5},
       {1, 0.5},
       {1, 2},
       {0, 2}},
  };
  for (const auto& p : polys) {
    const int n = int(p.size());
    std::vector<uint32_t> tris(3 * (n - 2));
    ASSERT_TRUE(render::triangulate_polygon(p.data(), n, tris.data()));
    EXPECT_TRUE(render::triangulation_valid(p.data(), n, tris.data()));
    double sum = 0;
    for (int t = 0; t < n - 2; ++t) {
      Vec2 tri[3] = {p[tris[3 * t]], p[tris[3 * t + 1]], p[tris[3 * t + 2]]};
      double a = polygon_area(tri, 3);
      EXPECT_GT(a, 0);
      sum += a;
    }
    EXPECT_NEAR(sum, polygon_area(p.data(), n), 1e-12);
  }
}

TEST(StudioTriangulate, WireframeHasTrueEdgesOnly) {
  // Two quads sharing an edge: 7 unique edges, no diagonal.
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 0}};
  m.add_element({0, 1, 4, 5});
  m.add_element({1, 2, 3, 4});
  m = validated(m);
  std::vector<uint32_t> edges = render::unique_edges(m);
  ASSERT_EQ(edges.size(), 14u);
  for (size_t i = 0; i < edges.size(); i += 2) {
    uint32_t a = edges[i], b = edges[i + 1];
    bool diagonal =
        (a == 0 && b == 4) || (a == 1 && b == 5) || (a == 1 && b == 3) || (a == 2 && b == 4);
    EXPECT_FALSE(diagonal) << a << "-" << b;
  }
  EXPECT_EQ(render::triangulate_mesh(m).size(), 12u);  // 2 triangles per quad
}

TEST(StudioTriangulate, MovedNodesAreRetriangulatedInTheirSlot) {
  // A quad that is non-convex at load (reflex at node 3, so the ears are (3,0,1) and (1,2,3))
  // becomes reflex at node 0 instead: triangle (3,0,1) turns clockwise and must be replaced.
  Mesh m;
  m.points = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {1.6, 0.4, 0}};
  m.add_element({0, 1, 2, 3});
  m = validated(m);
  std::vector<uint32_t> tris = render::triangulate_mesh(m);
  m.points[3] = {0, 2, 0};
  m.points[0] = {1.2, 1.0, 0};
  std::vector<uint32_t> changed = render::retriangulate_invalid(m, tris);
  ASSERT_EQ(changed.size(), 1u);
  Vec2 p[4];
  for (int k = 0; k < 4; ++k) p[k] = xy(m.points[k]);
  EXPECT_TRUE(render::triangulation_valid(p, 4, tris.data()));
}

// --- picking -----------------------------------------------------------------------------------

TEST(StudioPicking, NodesAndElementsUnderTheCursor) {
  Mesh m = perturbed_grid(3);
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    Vec2 p = xy(m.points[i]) + Vec2{0.01, -0.01};
    auto hit = nearest_node(m, p, 0.05);
    ASSERT_TRUE(hit);
    EXPECT_EQ(*hit, i);
  }
  EXPECT_FALSE(nearest_node(m, {-5, -5}, 0.1));
  for (size_t e = 0; e < m.num_elements(); ++e) {
    Vec2 c{0, 0};
    for (int k = 0; k < 4; ++k) c += 0.25 * xy(m.points[m.element(e)[k]]);
    auto hit = element_at(m, c);
    ASSERT_TRUE(hit);
    EXPECT_EQ(*hit, e);
  }
  EXPECT_FALSE(element_at(m, {10, 10}));
}

// --- script parser ----------------------------------------------------------------------------

TEST(StudioScript, ParsesCommandsAndRejectsBadLines) {
  EXPECT_FALSE(parse_script_line("   # only a comment"));
  EXPECT_FALSE(parse_script_line(""));
  auto step = parse_script_line("step 12  # twelve");
  ASSERT_TRUE(step);
  EXPECT_EQ(step->kind, CommandKind::Step);
  EXPECT_EQ(step->n, 12);
  auto open = parse_script_line("open my meshes/a b.off");
  ASSERT_TRUE(open);
  EXPECT_EQ(open->text, "my meshes/a b.off");
  auto range = parse_script_line("select-range 0.25 0.5");
  ASSERT_TRUE(range);
  EXPECT_EQ(range->a, 0.25);
  EXPECT_EQ(range->b, 0.5);
  for (const char* bad : {"frobnicate", "step x", "step 0", "pin", "pin 1 2", "stretch abc",
                          "select-range 1", "range 0.2", "reverse maybe"})
    EXPECT_THROW(parse_script_line(bad), std::invalid_argument) << bad;
}

// An argument each form accepts, so that every word of the command table can be tried.
std::string sample_args(ScriptArgs form) {
  switch (form) {
    case ScriptArgs::None:
    case ScriptArgs::Cycles:
      return "";
    case ScriptArgs::Path:
      return "my meshes/a.off";
    case ScriptArgs::Word:
      return "x";
    case ScriptArgs::OnOff:
    case ScriptArgs::Chunks:
      return "on";
    case ScriptArgs::Integer:
      return "3";
    case ScriptArgs::Number:
      return "0.5";
    case ScriptArgs::Interval:
      return "0 1";
    case ScriptArgs::Box:
      return "0 0 1 1";
    case ScriptArgs::ColourRange:
      return "auto";
  }
  return "";
}

TEST(StudioScript, EveryWordOfTheCommandTableParsesAndIsInTheUsage) {
  std::set<std::string> words;
  std::set<CommandKind> kinds;
  for (const CommandInfo& row : command_table()) {
    EXPECT_TRUE(kinds.insert(row.kind).second) << "two rows for one kind";
    if (!row.word) continue;
    EXPECT_TRUE(words.insert(row.word).second) << row.word << " twice";
    EXPECT_EQ(find_command(row.word), &row);
    EXPECT_NE(script_usage().find(row.word), std::string::npos) << row.word;
    const std::string line = std::string(row.word) + " " + sample_args(row.script_args);
    const std::optional<Command> c = parse_script_line(line);
    ASSERT_TRUE(c) << line;
    EXPECT_EQ(c->kind, row.kind) << line;
    if (row.script_args != ScriptArgs::Path) {  // a path takes the rest of the line
      EXPECT_THROW(parse_script_line(line + " 1 2 3 4 5"), std::invalid_argument) << line;
    }
  }
  EXPECT_FALSE(find_command("frobnicate"));
  for (const char* directive : {"frames N", "interactive on|off", "wait-answer", "drop PATH"})
    EXPECT_NE(script_usage().find(directive), std::string::npos) << directive;
}

TEST(StudioScript, EveryOptionOfTheTableIsAScriptWordWithTheTablesBounds) {
  Document doc;
  doc.load(perturbed_grid(3), "grid");
  for (const OptionInfo& row : option_table()) {
    if (Document::option_not_settable(row.key)) {
      EXPECT_THROW(parse_script_line(row.key + " 1"), std::invalid_argument) << row.key;
      EXPECT_FALSE(doc.set_option(row.key, "1").empty()) << row.key;
      continue;
    }
    EXPECT_NE(script_usage().find(row.key), std::string::npos) << row.key;
    const std::optional<Command> c = parse_script_line(row.key + " " + row.default_value);
    ASSERT_TRUE(c) << row.key;
    EXPECT_EQ(c->kind, CommandKind::SetOption) << row.key;
    EXPECT_EQ(c->text, row.key);
    EXPECT_TRUE(apply(doc, *c).ok) << doc.log_lines().back().text;
    EXPECT_EQ(option_value(doc.smooth_options(), row.key), row.default_value);
    if (row.type != OptionType::Int && row.type != OptionType::Real) continue;
    // Beyond the row's upper bound: refused by the table, naming the option; nothing changes.
    Command beyond = *c;
    beyond.value = std::to_string(long(row.max) + 1);
    const CommandResult r = apply(doc, beyond);
    EXPECT_FALSE(r.ok) << row.key;
    EXPECT_EQ(r.message.rfind(row.key + ": ", 0), 0u) << r.message;
    EXPECT_EQ(option_value(doc.smooth_options(), row.key), row.default_value);
  }
  // Words that are a command too: the command when its arguments fit, else the option.
  EXPECT_EQ(parse_script_line("finish")->kind, CommandKind::Finish);
  const std::optional<Command> finish_off = parse_script_line("finish off");
  EXPECT_EQ(finish_off->kind, CommandKind::SetOption);
  EXPECT_EQ(finish_off->value, "off");
  EXPECT_EQ(parse_script_line("finish-pass off")->text, "finish");  // the word before the table
  for (const char* bad : {"guard maybe", "cycles 1.5", "stretch", "stretch 1 2", "tol x"})
    EXPECT_THROW(parse_script_line(bad), std::invalid_argument) << bad;
  // The metric is an option whose change the document's quality follows.
  ASSERT_TRUE(apply(doc, *parse_script_line("metric min-angle")).ok);
  EXPECT_EQ(doc.metric(), Metric::MinAngle);
  EXPECT_EQ(doc.quality()[0], element_quality(doc.mesh(), 0, Metric::MinAngle));
}

TEST(StudioScript, FileErrorsNameTheLine) {
  const std::string path = ::testing::TempDir() + "studio_bad_script.txt";
  std::ofstream(path) << "# header\nfit\n\nstep two\n";
  try {
    read_script(path);
    FAIL() << "accepted a bad script";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":4: "), std::string::npos) << e.what();
  }
}

TEST(StudioScript, WindowDirectivesParseAndBadOnesNameTheLine) {
  const std::string path = ::testing::TempDir() + "studio_directives.txt";
  std::ofstream(path) << "frames 3\ninteractive on\nexport a.off\nwait-answer\n"
                         "drop my meshes/b c.off  # a comment\ninteractive off\n";
  const std::vector<ScriptLine> lines = read_script(path);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0].directive, ScriptDirective::Frames);
  EXPECT_EQ(lines[0].wait_frames, 3);
  EXPECT_EQ(lines[1].directive, ScriptDirective::Interactive);
  EXPECT_TRUE(lines[1].on);
  EXPECT_EQ(lines[2].directive, ScriptDirective::Command);
  EXPECT_EQ(lines[2].command.kind, CommandKind::Export);
  EXPECT_EQ(lines[2].command.text, "a.off");
  EXPECT_EQ(lines[3].directive, ScriptDirective::WaitAnswer);
  EXPECT_EQ(lines[4].directive, ScriptDirective::Drop);
  EXPECT_EQ(lines[4].path, "my meshes/b c.off");  // spaces kept, comment dropped
  EXPECT_EQ(lines[4].line, 5);
  EXPECT_FALSE(lines[5].on);
  for (const char* bad : {"interactive maybe", "interactive", "wait-answer now", "drop"}) {
    std::ofstream(path) << "fit\n" << bad << "\n";
    try {
      read_script(path);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const MeshError& e) {
      EXPECT_NE(std::string(e.what()).find(path + ":2: "), std::string::npos) << e.what();
    }
  }
}

// --- document through commands ------------------------------------------------------------------

TEST(StudioHistory, UndoHandsBackTheStateBeforeAndKeepsTheCurrentOneToRedo) {
  auto state = [](double x, long cycle, std::string label) {
    return Snapshot{{Vec3{x, 0, 0}}, {0}, cycle, std::move(label)};
  };
  History h;
  EXPECT_FALSE(h.can_undo());
  h.push(state(1, 0, "cycle 1"));
  h.push(state(2, 1, "pin 3"));
  Snapshot back = h.undo(state(3, 1, ""));
  EXPECT_EQ(back.points[0].x, 2);
  EXPECT_EQ(back.label, "pin 3");
  ASSERT_EQ(h.redo_depth(), 1u);
  Snapshot forward = h.redo(state(2, 1, ""));
  EXPECT_EQ(forward.points[0].x, 3);  // the state undone, under the label of the step undone
  EXPECT_EQ(forward.label, "pin 3");
  EXPECT_EQ(h.undo_depth(), 2u);
  h.undo(state(3, 1, ""));
  h.push(state(4, 1, "pin 5"));  // a new step: what was undone can no longer be redone
  EXPECT_FALSE(h.can_redo());
  // A run of cycles from cycle 1: the states it passed through, each its own step.
  CycleSnapshots run = CycleSnapshots::for_mesh(1);
  for (int c = 1; c < 4; ++c) run.keep({Vec3{10.0 + c, 0, 0}}, c);
  run.drop_from(3);
  h.push_cycles(std::move(run), {0}, 1);
  ASSERT_EQ(h.undo_depth(), 4u);
  EXPECT_EQ(h.undo_stack().back().cycle, 3);
  EXPECT_EQ(h.undo_stack().back().label, "cycle 4");
  EXPECT_EQ(h.undo_stack().back().points[0].x, 12);
}

TEST(StudioDocument, LoadPinsTheBoundaryAndPinEditsUndo) {
  Document doc;
  doc.load(perturbed_grid(4), "grid");
  const Mesh& m = doc.mesh();
  for (size_t i = 0; i < m.num_nodes(); ++i) EXPECT_EQ(m.pinned[i], m.boundary[i]) << i;
  const size_t interior = 12;  // (2, 2)
  ASSERT_FALSE(m.boundary[interior]);
  EXPECT_TRUE(apply(doc, command(CommandKind::TogglePin, interior)).ok);
  EXPECT_TRUE(m.pinned[interior]);
  EXPECT_TRUE(apply(doc, command(CommandKind::UnpinAll)).ok);
  EXPECT_EQ(std::count(m.pinned.begin(), m.pinned.end(), 1), 0);
  EXPECT_TRUE(apply(doc, command(CommandKind::Undo)).ok);
  EXPECT_TRUE(m.pinned[interior]);
  EXPECT_TRUE(apply(doc, command(CommandKind::Undo)).ok);
  EXPECT_FALSE(m.pinned[interior]);
  EXPECT_FALSE(apply(doc, command(CommandKind::Undo)).ok);  // nothing left
  EXPECT_TRUE(apply(doc, command(CommandKind::Redo)).ok);
  EXPECT_TRUE(m.pinned[interior]);
  EXPECT_FALSE(apply(doc, command(CommandKind::Pin, 999)).ok);  // out of range: no change
  EXPECT_EQ(doc.redo_depth(), 1u);
}

TEST(StudioDocument, StepsImproveUndoRestoresExactlyAndPinsHold) {
  Document doc;
  doc.load(perturbed_grid(6), "grid");
  const std::vector<Vec3> start = doc.mesh().points;
  const double mean0 = doc.convergence()[0].mean;
  ASSERT_TRUE(apply(doc, command(CommandKind::Pin, 24)).ok);  // (3, 3), interior
  Command step = command(CommandKind::Step, 4);
  ASSERT_TRUE(apply(doc, step).ok) << doc.log_lines().back().text;
  EXPECT_EQ(doc.cycle(), 4);
  ASSERT_EQ(doc.convergence().size(), 5u);
  EXPECT_GT(doc.convergence().back().mean, mean0);
  const Mesh& m = doc.mesh();
  for (size_t i = 0; i < m.num_nodes(); ++i)
    if (m.pinned[i]) {
      EXPECT_EQ(m.points[i].x, start[i].x) << i;
      EXPECT_EQ(m.points[i].y, start[i].y) << i;
    }
  const std::vector<Vec3> after = m.points;
  // Every cycle is its own undo step: one undo is the state after 3 cycles, run separately.
  Document three;
  three.load(perturbed_grid(6), "grid");
  ASSERT_TRUE(apply(three, command(CommandKind::Pin, 24)).ok);
  ASSERT_TRUE(apply(three, command(CommandKind::Step, 3)).ok);
  ASSERT_TRUE(apply(doc, command(CommandKind::Undo)).ok);
  EXPECT_EQ(doc.cycle(), 3);
  for (size_t i = 0; i < m.num_nodes(); ++i) EXPECT_EQ(m.points[i].x, three.mesh().points[i].x);
  ASSERT_TRUE(apply(doc, command(CommandKind::JumpToCycle, 0)).ok);
  EXPECT_EQ(doc.cycle(), 0);
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    EXPECT_EQ(m.points[i].x, start[i].x);
    EXPECT_EQ(m.points[i].y, start[i].y);
  }
  ASSERT_TRUE(apply(doc, command(CommandKind::JumpToCycle, 4)).ok);
  for (size_t i = 0; i < m.num_nodes(); ++i) EXPECT_EQ(m.points[i].x, after[i].x);
  // Smoothing again from an earlier state continues from there (the engine is rebuilt).
  ASSERT_TRUE(apply(doc, command(CommandKind::JumpToCycle, 0)).ok);
  ASSERT_TRUE(apply(doc, command(CommandKind::Step, 4)).ok);
  for (size_t i = 0; i < m.num_nodes(); ++i) EXPECT_EQ(m.points[i].x, after[i].x);
  EXPECT_TRUE(apply(doc, command(CommandKind::Reset)).ok);
  EXPECT_EQ(doc.cycle(), 0);
  EXPECT_EQ(m.points[8].x, start[8].x);
}

TEST(StudioDocument, SelectRangeSelectsTheNodesOfThoseElements) {
  Document doc;
  doc.load(perturbed_grid(5), "grid");
  Command c;
  c.kind = CommandKind::SelectRange;
  c.a = 0.0;
  c.b = 0.9;
  ASSERT_TRUE(apply(doc, c).ok);
  std::vector<uint8_t> expect(doc.mesh().num_nodes(), 0);
  for (size_t e = 0; e < doc.mesh().num_elements(); ++e)
    if (doc.quality()[e] >= 0.0 && doc.quality()[e] <= 0.9)
      for (int k = 0; k < 4; ++k) expect[doc.mesh().element(e)[k]] = 1;
  EXPECT_EQ(doc.selected(), expect);
  ASSERT_TRUE(doc.view.highlight);
  ASSERT_GT(doc.num_selected(), 0u);
  ASSERT_TRUE(apply(doc, command(CommandKind::PinSelection)).ok);
  for (size_t i = 0; i < expect.size(); ++i)
    if (expect[i]) {
      EXPECT_TRUE(doc.mesh().pinned[i]);
    }
  // Box select: replace, add, remove.
  Command box;
  box.kind = CommandKind::SelectBox;
  box.a = -0.5, box.b = -0.5, box.c = 0.5, box.d = 0.5;  // node 0 only
  ASSERT_TRUE(apply(doc, box).ok);
  EXPECT_EQ(doc.num_selected(), 1u);
  box.a = 4.5, box.c = 5.5, box.n = 1;  // add node (5, 0)
  ASSERT_TRUE(apply(doc, box).ok);
  EXPECT_EQ(doc.num_selected(), 2u);
  box.n = 2;  // remove it again
  ASSERT_TRUE(apply(doc, box).ok);
  EXPECT_EQ(doc.num_selected(), 1u);
  EXPECT_TRUE(doc.selected()[0]);
}

TEST(StudioDocument, PinsFileRoundTripAndBadFiles) {
  Document doc;
  doc.load(perturbed_grid(3), "grid");
  ASSERT_TRUE(apply(doc, command(CommandKind::Pin, 5)).ok);
  const std::string dir = ::testing::TempDir();
  Command exp;
  exp.kind = CommandKind::Export;
  exp.text = dir + "studio_pins_mesh.off";
  ASSERT_TRUE(apply(doc, exp).ok) << doc.log_lines().back().text;
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(pins_path_for(exp.text), dir + "studio_pins_mesh.pins");
  const std::vector<uint8_t> pinned = doc.mesh().pinned;
  ASSERT_TRUE(apply(doc, command(CommandKind::UnpinAll)).ok);
  Command load;
  load.kind = CommandKind::LoadPins;
  load.text = dir + "studio_pins_mesh.pins";
  ASSERT_TRUE(apply(doc, load).ok);
  EXPECT_EQ(doc.mesh().pinned, pinned);
  std::ofstream(dir + "studio_bad.pins") << "# ok\n3\n\n99\n";
  load.text = dir + "studio_bad.pins";
  CommandResult r = apply(doc, load);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("studio_bad.pins:4: node 99 out of range"), std::string::npos)
      << r.message;
  EXPECT_EQ(doc.mesh().pinned, pinned);  // a bad file changes nothing
}

TEST(StudioDocument, FailedOpenKeepsThePreviousMesh) {
  Document doc;
  doc.load(perturbed_grid(2), "grid");
  Command open;
  open.kind = CommandKind::Open;
  open.text = ::testing::TempDir() + "does_not_exist.off";
  CommandResult r = apply(doc, open);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("previous mesh stays"), std::string::npos);
  EXPECT_EQ(doc.path(), "grid");
  EXPECT_EQ(doc.mesh().num_elements(), 4u);
}

TEST(StudioDocument, ExportKeepsColoursAndRefreshesTheNormalsOfMovedNodes) {
  Mesh m = perturbed_grid(6);
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    m.node_normals.push_back({0.5, 0.0, 1.0});  // tilted: a refreshed one is +z exactly
    for (int c = 0; c < 4; ++c) m.node_colors.push_back(uint8_t(7 * i + size_t(c)));
  }
  Document doc;
  doc.load(std::move(m), "grid");
  ASSERT_TRUE(apply(doc, command(CommandKind::Step, 3)).ok) << doc.log_lines().back().text;
  Command exp;
  exp.kind = CommandKind::Export;
  exp.text = ::testing::TempDir() + "export_normals.ply";
  ASSERT_TRUE(apply(doc, exp).ok) << doc.log_lines().back().text;
  const Mesh back = read_mesh(exp.text);
  EXPECT_EQ(back.node_colors, doc.mesh().node_colors);
  ASSERT_EQ(back.node_normals.size(), back.num_nodes());
  size_t moved = 0;
  for (size_t i = 0; i < back.num_nodes(); ++i) {
    const Vec3 p = back.points[i], q = doc.original_points()[i], n = back.node_normals[i];
    const bool still = p.x == q.x && p.y == q.y && p.z == q.z;
    moved += !still;
    EXPECT_TRUE(still ? n.x == 0.5 && n.z == 1.0 : n.x == 0 && n.y == 0 && n.z == 1.0) << i;
  }
  EXPECT_GT(moved, 0u);
}

TEST(StudioDocument, BackgroundCyclesMatchSynchronousOnesAndBlockEdits) {
  Document sync, async;
  sync.load(perturbed_grid(8), "grid");
  async.load(perturbed_grid(8), "grid");
  async.background_jobs = true;
  ASSERT_TRUE(apply(sync, command(CommandKind::Step, 6)).ok);
  ASSERT_TRUE(apply(async, command(CommandKind::Step, 6)).ok);
  // Until the job is adopted the document shows the state before, and refuses edits.
  EXPECT_EQ(async.cycle(), 0);
  if (async.busy()) {
    CommandResult r = apply(async, command(CommandKind::Pin, 40));
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("busy"), std::string::npos);
  }
  async.finish_job();
  EXPECT_FALSE(async.busy());
  EXPECT_EQ(async.cycle(), 6);
  for (size_t i = 0; i < sync.mesh().num_nodes(); ++i) {
    EXPECT_DOUBLE_EQ(async.mesh().points[i].x, sync.mesh().points[i].x) << i;
    EXPECT_DOUBLE_EQ(async.mesh().points[i].y, sync.mesh().points[i].y) << i;
  }
  ASSERT_EQ(async.convergence().size(), 7u);
  for (size_t c = 0; c < 7; ++c)
    EXPECT_NEAR(async.convergence()[c].mean, sync.convergence()[c].mean, 1e-12);
  EXPECT_NEAR(async.convergence()[6].mean, sync.convergence()[6].mean, 1e-12);
  ASSERT_TRUE(apply(async, command(CommandKind::Undo)).ok);  // one cycle back
  EXPECT_EQ(async.cycle(), 5);
  ASSERT_TRUE(apply(sync, command(CommandKind::Undo)).ok);
  for (size_t i = 0; i < sync.mesh().num_nodes(); ++i)
    EXPECT_EQ(async.mesh().points[i].x, sync.mesh().points[i].x) << i;
}

TEST(StudioDocument, CancelStopsBackgroundCyclesAndKeepsThoseDone) {
  Document doc;
  doc.load(perturbed_grid(20), "grid");
  doc.background_jobs = true;
  ASSERT_TRUE(apply(doc, command(CommandKind::Step, 100000)).ok);
  ASSERT_TRUE(doc.busy());
  ASSERT_TRUE(apply(doc, command(CommandKind::Cancel)).ok);
  doc.finish_job();
  EXPECT_FALSE(doc.busy());
  EXPECT_LT(doc.cycle(), 100000);
  EXPECT_EQ(doc.convergence().size(), size_t(doc.cycle()) + 1);
}

TEST(StudioCommands, TheTableRefusesWithoutAMeshAndWhileBusyBeforeTheHandlerRuns) {
  Document empty;
  for (const CommandInfo& row : command_table()) {
    if (!row.needs_mesh) continue;
    CommandResult r = apply(empty, command(row.kind, 1));
    EXPECT_FALSE(r.ok) << (row.word ? row.word : "");
    EXPECT_EQ(r.message, "no mesh is open");
  }
  Document doc;
  doc.load(perturbed_grid(20), "grid");
  doc.background_jobs = true;
  ASSERT_TRUE(apply(doc, command(CommandKind::Step, 100000)).ok);
  ASSERT_TRUE(doc.busy());
  for (const CommandInfo& row : command_table()) {
    if (!row.refused_while_busy) continue;
    CommandResult r = apply(doc, command(row.kind, 1));
    EXPECT_FALSE(r.ok) << (row.word ? row.word : "");
    EXPECT_EQ(r.message, "busy: cycles (Cancel first)");
  }
  Command metric = command(CommandKind::SetOption);
  metric.text = "metric";
  metric.value = "min-angle";  // re-measures the quality, which the job measures too
  EXPECT_EQ(apply(doc, metric).message, "busy: cycles (Cancel first)");
  EXPECT_EQ(doc.metric(), Metric::Auto);
  EXPECT_EQ(doc.undo_depth(), 0u);  // no refused pin edit, undo or reset left a trace
  EXPECT_EQ(doc.cycle(), 0);
  ASSERT_TRUE(apply(doc, command(CommandKind::Cancel)).ok);
  doc.finish_job();
  EXPECT_FALSE(doc.busy());
}

// --- settings ----------------------------------------------------------------------------------

TEST(StudioSettings, RoundTripAndMalformedFiles) {
  const std::string dir = ::testing::TempDir() + "studio_settings_test/sub";
  const std::string path = dir + "/studio.json";
  std::filesystem::remove_all(dir);
  Settings s;
  s.colormap = render::ColorMapId::Turbo;
  s.reversed = true;
  s.show_panels = false;
  s.nodes = NodeDisplay::All;
  s.width = 900;
  s.height = 700;
  for (int i = 0; i < 14; ++i) add_recent(s.recent_files, "m" + std::to_string(i % 12) + ".off");
  ASSERT_EQ(s.recent_files.size(), kMaxRecent);
  EXPECT_EQ(s.recent_files.front(), "m1.off");  // the last added, once only
  std::string error, warning;
  ASSERT_TRUE(save_settings(s, path, &error)) << error;  // creates the folder
  Settings t = load_settings(path, &warning);
  EXPECT_TRUE(warning.empty());
  EXPECT_EQ(t.colormap, s.colormap);
  EXPECT_EQ(t.reversed, true);
  EXPECT_EQ(t.show_panels, false);
  EXPECT_EQ(t.nodes, NodeDisplay::All);
  EXPECT_EQ(t.width, 900);
  EXPECT_EQ(t.recent_files, s.recent_files);
  std::ofstream(path) << "{ \"colormap\": \"turbo\", \"width\": ";  // truncated
  Settings u = load_settings(path, &warning);
  EXPECT_NE(warning.find(path), std::string::npos);
  EXPECT_EQ(u.colormap, render::ColorMapId::Viridis);                 // defaults
  std::ofstream(path) << "{ \"colormap\": 3, \"width\": \"wide\" }";  // wrong types
  warning.clear();
  Settings v = load_settings(path, &warning);
  EXPECT_FALSE(warning.empty());
  EXPECT_EQ(v.width, 1280);
  EXPECT_EQ(load_settings(dir + "/missing.json", &warning).width, 1280);
}

TEST(StudioDocument, BackgroundOpenLoadsOrKeepsThePreviousMesh) {
  const std::string path = ::testing::TempDir() + "studio_open_job.off";
  write_mesh(perturbed_grid(3), path);
  Document doc;
  doc.background_jobs = true;
  Command open;
  open.kind = CommandKind::Open;
  open.text = path;
  ASSERT_TRUE(apply(doc, open).ok);
  doc.finish_job();
  ASSERT_TRUE(doc.has_mesh());
  EXPECT_EQ(doc.mesh().num_elements(), 9u);
  EXPECT_EQ(doc.path(), path);
  open.text = path + ".missing.off";
  ASSERT_TRUE(apply(doc, open).ok);  // accepted; the failure comes when the job ends
  doc.finish_job();
  EXPECT_EQ(doc.path(), path);
  EXPECT_EQ(doc.log_lines().back().level, LogLine::Level::Error);
  EXPECT_NE(doc.log_lines().back().text.find("previous mesh stays"), std::string::npos);
}
