// Plain and smart Laplacian smoothing: hand-derived positions on tiny meshes, the neighbour table,
// fixed and pinned nodes, similarity invariance, and the smart variant's guarantee that the
// minimum quality never drops, over many jittered grids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/baselines/laplace.h"
#include "core/quality/quality.h"
#include "generate/generate.h"
#include "tests/support/test_meshes.h"

using namespace meshsmooth;

namespace {

using meshsmooth::testing::generator_meshes;
using meshsmooth::testing::grid_mesh;
using meshsmooth::testing::GridCells;
using meshsmooth::testing::GridLayout;
using meshsmooth::testing::l_shape_fan;

double min_quality(const Mesh& m, Metric metric) {
  double q = 2;
  for (size_t e = 0; e < m.num_elements(); ++e) q = std::min(q, element_quality(m, e, metric));
  return q;
}

size_t count_inverted(const Mesh& m) {
  size_t n = 0;
  for (size_t e = 0; e < m.num_elements(); ++e) n += signed_area2(m, e) <= 0 ? 1 : 0;
  return n;
}

// Applies x -> s R x + t to every node.
void similarity(Mesh& m, double s, double angle, Vec2 t) {
  const double c = std::cos(angle), sn = std::sin(angle);
  for (Vec3& p : m.points) {
    const double x = p.x, y = p.y;
    p.x = s * (c * x - sn * y) + t.x;
    p.y = s * (sn * x + c * y) + t.y;
  }
}

}  // namespace

TEST(Laplace, NeighboursAreEdgeNeighboursOnly) {
  Mesh quads = grid_mesh({3, 3, GridCells::Quads, 0.0, 1, GridLayout::UnitCells});
  NodeNeighbours nb = build_node_neighbours(quads);
  // Interior node (1, 1) = index 5 of a 4x4 grid: 4 edge neighbours, no diagonals.
  ASSERT_EQ(nb.count(5), 4u);
  std::vector<uint32_t> got(nb.nodes.begin() + nb.offsets[5], nb.nodes.begin() + nb.offsets[6]);
  EXPECT_EQ(got, (std::vector<uint32_t>{1, 4, 6, 9}));
  // Corner node 0 of the quad grid: neighbours 1 and 4.
  EXPECT_EQ(nb.count(0), 2u);
  Mesh fan = l_shape_fan();
  NodeNeighbours nf = build_node_neighbours(fan);
  EXPECT_EQ(nf.count(0), 8u);  // the free node sees the whole ring
  EXPECT_EQ(nf.count(1), 3u);  // a ring node: centre and its two ring neighbours
}

TEST(Laplace, HandDerivedMoveInvertsTheLShape) {
  Mesh m = l_shape_fan();
  ASSERT_EQ(count_inverted(m), 0u);
  NodeNeighbours nb = build_node_neighbours(m);
  LaplaceCycleReport r = laplace_cycle(m, nb);
  EXPECT_EQ(r.nodes_moved, 1u);
  EXPECT_DOUBLE_EQ(m.points[0].x, 1.0625);
  EXPECT_DOUBLE_EQ(m.points[0].y, 1.0625);
  EXPECT_NEAR(r.max_move, std::sqrt(2.0) * 0.5625, 1e-15);
  // Triangles (p, (2,1), (1,1)) and (p, (1,1), (1,2)) are elements 3 and 4.
  EXPECT_LT(signed_area2(m, 3), 0);
  EXPECT_LT(signed_area2(m, 4), 0);
  EXPECT_EQ(count_inverted(m), 2u);
  EXPECT_LT(min_quality(m, Metric::Auto), 0);
}

TEST(Laplace, SmartLaplaceRefusesTheInvertingMove) {
  Mesh m = l_shape_fan();
  const double before = min_quality(m, Metric::Auto);
  NodeNeighbours nb = build_node_neighbours(m);
  for (int c = 0; c < 10; ++c) {
    LaplaceCycleReport r = smart_laplace_cycle(m, nb);
    EXPECT_EQ(r.nodes_moved, 0u);
    EXPECT_EQ(r.nodes_rejected, 1u);
  }
  EXPECT_EQ(m.points[0].x, 0.5);
  EXPECT_EQ(m.points[0].y, 0.5);
  EXPECT_EQ(count_inverted(m), 0u);
  EXPECT_EQ(min_quality(m, Metric::Auto), before);
}

TEST(Laplace, RegularGridIsAFixedPoint) {
  for (int kind : {0, 1}) {
    Mesh m = grid_mesh({5, 4, GridCells(kind), 0.0, 1, GridLayout::UnitCells});
    const Mesh start = m;
    NodeNeighbours nb = build_node_neighbours(m);
    LaplaceCycleReport r = laplace_cycle(m, nb);
    EXPECT_LT(r.max_move, 1e-15);
    for (size_t i = 0; i < m.num_nodes(); ++i) {
      EXPECT_NEAR(m.points[i].x, start.points[i].x, 1e-15);
      EXPECT_NEAR(m.points[i].y, start.points[i].y, 1e-15);
    }
  }
}

TEST(Laplace, FixedAndPinnedNodesAreBitIdentical) {
  for (int kind : {0, 1, 2}) {
    Mesh m = grid_mesh({8, 7, GridCells(kind), 0.3, 7u + unsigned(kind), GridLayout::UnitCells});
    for (size_t i = 0; i < m.num_nodes(); i += 5) m.pinned[i] = 1;
    for (Vec3& p : m.points) p.z = 0.25;  // z is carried through untouched
    const Mesh start = m;
    NodeNeighbours nb = build_node_neighbours(m);
    for (int c = 0; c < 30; ++c) {
      if (c % 2)
        laplace_cycle(m, nb);
      else
        smart_laplace_cycle(m, nb);
    }
    size_t moved = 0;
    for (size_t i = 0; i < m.num_nodes(); ++i) {
      EXPECT_EQ(m.points[i].z, 0.25);
      if (m.is_fixed(i)) {
        EXPECT_EQ(m.points[i].x, start.points[i].x) << "node " << i;
        EXPECT_EQ(m.points[i].y, start.points[i].y) << "node " << i;
      } else {
        moved += (m.points[i].x != start.points[i].x) ? 1 : 0;
      }
    }
    EXPECT_GT(moved, 0u);
  }
}

TEST(Laplace, UnusedNodesStayPut) {
  Mesh m = grid_mesh({4, 4, GridCells::Triangles, 0.3, 3, GridLayout::UnitCells});
  m.points.push_back({7, 7, 0});  // used by no element, so not "boundary"
  build_topology(m);
  NodeNeighbours nb = build_node_neighbours(m);
  laplace_cycle(m, nb);
  smart_laplace_cycle(m, nb);
  EXPECT_EQ(m.points.back().x, 7);
  EXPECT_EQ(m.points.back().y, 7);
}

TEST(Laplace, InvariantUnderSimilarity) {
  for (int kind : {0, 1, 2}) {
    Mesh a = grid_mesh({7, 6, GridCells(kind), 0.35, 11u + unsigned(kind), GridLayout::UnitCells});
    Mesh b = a;
    const double s = 3.7, angle = 0.83;
    const Vec2 t{-120.5, 42.25};
    similarity(b, s, angle, t);
    NodeNeighbours nb = build_node_neighbours(a);
    for (int c = 0; c < 10; ++c) {
      laplace_cycle(a, nb);
      laplace_cycle(b, nb);
      smart_laplace_cycle(a, nb);
      smart_laplace_cycle(b, nb);
    }
    similarity(a, s, angle, t);
    const double size = s * 7;
    for (size_t i = 0; i < a.num_nodes(); ++i) {
      EXPECT_NEAR(a.points[i].x, b.points[i].x, 1e-9 * size);
      EXPECT_NEAR(a.points[i].y, b.points[i].y, 1e-9 * size);
    }
  }
}

TEST(Laplace, SmartLaplaceNeverLowersTheMinimum) {
  int meshes = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    for (int kind : {0, 1, 2}) {
      // Strong jitter: some of these start tangled; the guarantee holds for them too.
      Mesh m = grid_mesh(
          {9, 8, GridCells(kind), 0.48, seed * 17u + unsigned(kind), GridLayout::UnitCells});
      NodeNeighbours nb = build_node_neighbours(m);
      for (Metric metric : {Metric::Auto, Metric::MeanRatio, Metric::MinAngle}) {
        Mesh w = m;
        double prev = min_quality(w, metric);
        const bool valid = prev > 0;
        for (int c = 0; c < 8; ++c) {
          smart_laplace_cycle(w, nb, {metric});
          const double now = min_quality(w, metric);
          ASSERT_GE(now, prev) << "seed " << seed << " kind " << kind << " cycle " << c;
          prev = now;
        }
        if (valid) {
          EXPECT_EQ(count_inverted(w), 0u);
        }
      }
      ++meshes;
    }
  }
  EXPECT_EQ(meshes, 90);
}

TEST(Laplace, PropertiesOnGeneratorMeshes) {
  for (Mesh m : generator_meshes()) {
    for (size_t i = 0; i < m.num_nodes(); i += 7) m.pinned[i] = 1;
    const Mesh start = m;
    NodeNeighbours nb = build_node_neighbours(m);
    Mesh plain = m;
    for (int c = 0; c < 10; ++c) laplace_cycle(plain, nb);
    double prev = min_quality(m, Metric::Auto);
    for (int c = 0; c < 10; ++c) {
      smart_laplace_cycle(m, nb);
      const double now = min_quality(m, Metric::Auto);
      ASSERT_GE(now, prev);
      prev = now;
    }
    EXPECT_EQ(count_inverted(m), 0u);  // the generators' meshes start valid
    for (size_t i = 0; i < m.num_nodes(); ++i) {
      if (!m.is_fixed(i)) continue;
      ASSERT_EQ(m.points[i].x, start.points[i].x);
      ASSERT_EQ(m.points[i].y, start.points[i].y);
      ASSERT_EQ(plain.points[i].x, start.points[i].x);
      ASSERT_EQ(plain.points[i].y, start.points[i].y);
    }
  }
}

TEST(Laplace, PlainLaplaceImprovesAJitteredGrid) {
  // Not a guarantee of the method, but on a jittered structured grid (optimum: the regular grid,
  // a fixed point) plain Laplacian converges towards it.
  Mesh m = grid_mesh({10, 10, GridCells::Quads, 0.3, 5, GridLayout::UnitCells});
  NodeNeighbours nb = build_node_neighbours(m);
  double last = 0;
  for (int c = 0; c < 200; ++c) last = laplace_cycle(m, nb).max_move;
  EXPECT_LT(last, 1e-3);
  EXPECT_GT(min_quality(m, Metric::MeanRatio), 0.99);
}

TEST(Laplace, RejectsSurfaceMeshes) {
  Mesh m = grid_mesh({3, 3, GridCells::Triangles, 0.0, 1, GridLayout::UnitCells});
  NodeNeighbours nb = build_node_neighbours(m);
  m.dim = 3;
  EXPECT_THROW(laplace_cycle(m, nb), std::invalid_argument);
  EXPECT_THROW(smart_laplace_cycle(m, nb), std::invalid_argument);
}
