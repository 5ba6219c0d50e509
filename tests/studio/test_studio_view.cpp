// What keeps the editor interactive on big meshes, and box select on surfaces: the coarse
// stand-in (vertex clustering), view culling by chunks, and the visible-node box select.
// GL-free (studio_logic_tests).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "app/studio/commands.h"
#include "app/studio/document.h"
#include "app/studio/picking.h"
#include "render/vertex_clustering.h"
#include "render/view_culling.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth::studio {
namespace {

using testing::add_square;
using testing::stacked_squares;

// Looking down -z at the middle of the stack (the eye on +z), or up from below.
Camera3D looking(bool down) {
  Camera3D cam;
  cam.center = {0.5, 0.5, 0.5};
  cam.distance = 4;
  cam.yaw = down ? 0.0 : 3.141592653589793;
  return cam;
}

std::set<size_t> as_set(const std::vector<size_t>& v) {
  return {v.begin(), v.end()};
}

// Triangles of an n x n grid over the unit square, nodes (i/n, j/n) as floats, and its index
// triangles (two per cell).
void unit_grid(int n, std::vector<float>& xyz, std::vector<uint32_t>& tris) {
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) xyz.insert(xyz.end(), {float(i) / n, float(j) / n, 0.0f});
  auto id = [n](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      tris.insert(tris.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      tris.insert(tris.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
}

}  // namespace

TEST(StudioBoxSelect3D, SelectsTheVisibleNodesInTheBoxOnly) {
  const Mesh m = stacked_squares();
  const Viewport vp{400, 400};
  const double tol = 1e-9;
  // From above the upper square hides the lower one: its corners project inside the upper
  // square's picture (they are farther away), so only nodes 4-7 are selected.
  EXPECT_EQ(as_set(visible_nodes_in_box(m, looking(true), vp, {0, 0}, {400, 400}, tol)),
            (std::set<size_t>{4, 5, 6, 7}));
  // From below it is the other way round.
  EXPECT_EQ(as_set(visible_nodes_in_box(m, looking(false), vp, {0, 0}, {400, 400}, tol)),
            (std::set<size_t>{0, 1, 2, 3}));
  // The left half of the picture from above: the upper corners with x = 0 (nodes 4 and 7; x = 0.5
  // is at pixel 200). The corners may be given in any order.
  EXPECT_EQ(as_set(visible_nodes_in_box(m, looking(true), vp, {199, 400}, {0, 0}, tol)),
            (std::set<size_t>{4, 7}));
  // A box beside the squares selects nothing; one outside the viewport is clipped away.
  EXPECT_TRUE(visible_nodes_in_box(m, looking(true), vp, {0, 0}, {20, 20}, tol).empty());
  EXPECT_TRUE(visible_nodes_in_box(m, looking(true), vp, {500, 500}, {900, 900}, tol).empty());
  // Without the upper square nothing hides the lower one.
  Mesh lower;
  lower.dim = 3;
  add_square(lower, 0.0);
  build_topology(lower);
  EXPECT_EQ(as_set(visible_nodes_in_box(lower, looking(true), vp, {0, 0}, {400, 400}, tol)),
            (std::set<size_t>{0, 1, 2, 3}));
}

TEST(StudioBoxSelect3D, CommandReplacesAddsAndRemovesInViewPixels) {
  Document doc;
  doc.load(stacked_squares(), "stack");
  doc.view.camera3d = looking(true);
  doc.view.viewport3d = {400, 400};
  auto box = [&](double x0, double y0, double x1, double y1, long mode) {
    Command c;
    c.kind = CommandKind::SelectBox;
    c.a = x0;
    c.b = y0;
    c.c = x1;
    c.d = y1;
    c.n = mode;
    ASSERT_TRUE(apply(doc, c).ok);
  };
  auto selected = [&] {
    std::set<size_t> s;
    for (size_t i = 0; i < doc.selected().size(); ++i)
      if (doc.selected()[i]) s.insert(i);
    return s;
  };
  box(0, 0, 400, 400, 0);
  EXPECT_EQ(selected(), (std::set<size_t>{4, 5, 6, 7}));
  box(0, 0, 199, 400, 2);  // Ctrl: remove the left half
  EXPECT_EQ(selected(), (std::set<size_t>{5, 6}));
  box(0, 0, 199, 400, 1);  // Shift: add it back
  EXPECT_EQ(selected(), (std::set<size_t>{4, 5, 6, 7}));
  box(0, 0, 199, 400, 0);  // replace
  EXPECT_EQ(selected(), (std::set<size_t>{4, 7}));
  EXPECT_EQ(doc.num_selected(), 2u);
}

TEST(StudioCoarseMesh, CellForTargetTilesTheArea) {
  std::vector<float> xyz;
  std::vector<uint32_t> tris;
  unit_grid(16, xyz, tris);
  // Area 1 in 64 square cells: edge 1/8.
  EXPECT_NEAR(render::cell_for_target(xyz, tris, 64), 0.125, 1e-6);
  EXPECT_EQ(render::cell_for_target(xyz, {}, 64), 0.0);
}

TEST(StudioCoarseMesh, VertexClusteringKeepsOneNodePerCellAndCoversTheMesh) {
  for (int n : {32, 64, 100}) {
    std::vector<float> xyz;
    std::vector<uint32_t> tris;
    unit_grid(n, xyz, tris);
    const double cell = 0.125;
    const render::ClusteredTriangles c = render::cluster_triangles(xyz, tris, cell);
    ASSERT_EQ(c.source.size() * 3, c.corners.size());
    ASSERT_FALSE(c.source.empty());
    // At most one representative per cell: the corners used, binned, never share a cell.
    std::set<uint32_t> reps(c.corners.begin(), c.corners.end());
    std::set<std::pair<int, int>> cells;
    for (uint32_t v : reps)
      EXPECT_TRUE(
          cells.insert({int(std::floor(xyz[3 * v] / cell)), int(std::floor(xyz[3 * v + 1] / cell))})
              .second)
          << n;
    // 9 x 9 cells are touched (the nodes at 1.0 open a ninth column and row): at most 81
    // representatives.
    EXPECT_LE(reps.size(), 81u);
    std::set<std::array<uint32_t, 3>> seen;
    double area = 0;
    for (size_t t = 0; t < c.source.size(); ++t) {
      std::array<uint32_t, 3> k{c.corners[3 * t], c.corners[3 * t + 1], c.corners[3 * t + 2]};
      EXPECT_TRUE(k[0] != k[1] && k[1] != k[2] && k[0] != k[2]);  // no degenerate triangle
      EXPECT_LT(c.source[t], tris.size() / 3);
      std::sort(k.begin(), k.end());
      EXPECT_TRUE(seen.insert(k).second);  // no duplicate
      const float* p = &xyz[3 * k[0]];
      const float* q = &xyz[3 * k[1]];
      const float* r = &xyz[3 * k[2]];
      area += 0.5 * std::abs((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
    }
    // The representatives are the first node met in each cell, at most one cell edge from its
    // far side, so the coarse mesh covers at least the unit square less a one-cell border
    // strip, (1 - 2/8)^2 of it; coarse triangles that fold over each other can add area, but
    // far less than the square again.
    EXPECT_GE(area, 0.75 * 0.75) << n;
    EXPECT_LE(area, 1.5) << n;
    // Far fewer triangles than the grid's 2 n^2.
    EXPECT_LE(c.source.size(), 2u * 81u) << n;
  }
}

TEST(StudioViewCulling, ChunksOutsideTheClipVolumeAreSkippedAndRunsMerge) {
  // Ten nodes on the x axis at x = 0..9, two per chunk.
  std::vector<float> xyz;
  for (int i = 0; i < 10; ++i) xyz.insert(xyz.end(), {float(i), 0.0f, 0.0f});
  const std::vector<render::Chunk> chunks = render::make_chunks(nullptr, 10, 1, 2, xyz);
  ASSERT_EQ(chunks.size(), 5u);
  EXPECT_EQ(chunks[2].first, 4u);
  EXPECT_EQ(chunks[2].lo[0], 4.0f);
  EXPECT_EQ(chunks[2].hi[0], 5.0f);
  // clip x = (x - 3) / 2: the clip volume is 1 <= x <= 5. Chunks [0, 1] (touching it), [2, 3]
  // and [4, 5] are kept as one run; [6, 7] and [8, 9] lie beyond x = w.
  std::array<double, 16> mvp{0.5, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, -1.5, 0, 0, 1};
  auto runs = render::visible_runs(chunks, mvp);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0][0], 0u);
  EXPECT_EQ(runs[0][1], 6u);
  EXPECT_EQ(render::visible_count(runs), 6u);
  // clip x = x - 7: only [6, 7] and [8, 9] are kept (x in [6, 8]).
  mvp[0] = 1;
  mvp[12] = -7;
  runs = render::visible_runs(chunks, mvp);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0][0], 6u);
  EXPECT_EQ(runs[0][1], 4u);
  // Two triangles per chunk of an index list: boxes come from the indexed nodes.
  const std::vector<uint32_t> tris{0, 1, 2, 7, 8, 9};
  const auto tri_chunks = render::make_chunks(tris.data(), 2, 3, 1, xyz);
  ASSERT_EQ(tri_chunks.size(), 2u);
  EXPECT_EQ(tri_chunks[1].lo[0], 7.0f);
  EXPECT_EQ(tri_chunks[1].hi[0], 9.0f);
  // Beyond y: everything is at y = 0, moved to clip y = 2.
  mvp = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 2, 0, 1};
  EXPECT_TRUE(render::visible_runs(chunks, mvp).empty());
}

}  // namespace meshsmooth::studio
