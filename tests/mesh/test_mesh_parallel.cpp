// validate_mesh() and build_topology() on meshes large enough that their loops are split between
// threads (the edge scan works in ranges of 16384 nodes): the outputs (node-element CSR, boundary
// edges and flags, orientation, inverted count, reference normals) and the first problem reported
// are the same for 1, 2 and 4 threads, and are the hand-derived ones.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/mesh/error.h"
#include "core/mesh/mesh.h"

namespace meshsmooth {
namespace {

constexpr uint32_t kN = 250;  // quads per side: 251^2 = 63001 nodes, four ranges of the scan

uint32_t node(uint32_t i, uint32_t j) {
  return j * (kN + 1) + i;
}

// The kN x kN unit grid, counter-clockwise quads, element (i, j) numbered j * kN + i. `z` lifts
// node i into space when non-zero (a surface).
Mesh grid(bool clockwise = false, double z = 0) {
  Mesh m;
  for (uint32_t j = 0; j <= kN; ++j)
    for (uint32_t i = 0; i <= kN; ++i)
      m.points.push_back({double(i), double(j), z * std::sin(i + 0.3 * j)});
  for (uint32_t j = 0; j < kN; ++j)
    for (uint32_t i = 0; i < kN; ++i) {
      const uint32_t a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      if (clockwise)
        m.add_element({a, d, c, b});
      else
        m.add_element({a, b, c, d});
    }
  return m;
}

struct Validated {
  Mesh mesh;
  ValidationReport report;
  std::string error;
};

Validated validate_with_threads(Mesh m, int threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  Validated v;
  try {
    v.report = validate_mesh(m, "t");
  } catch (const MeshError& e) {
    v.error = e.what();
  }
  omp_set_num_threads(saved);
  v.mesh = std::move(m);
  return v;
}

void expect_same(const Validated& a, const Validated& b, int threads) {
  EXPECT_EQ(a.error, b.error) << threads << " threads";
  EXPECT_EQ(a.mesh.elem_nodes, b.mesh.elem_nodes) << threads << " threads";
  EXPECT_EQ(a.mesh.node_elem_offsets, b.mesh.node_elem_offsets) << threads << " threads";
  EXPECT_EQ(a.mesh.node_elems, b.mesh.node_elems) << threads << " threads";
  EXPECT_EQ(a.mesh.boundary_edges, b.mesh.boundary_edges) << threads << " threads";
  EXPECT_EQ(a.mesh.boundary, b.mesh.boundary) << threads << " threads";
  EXPECT_EQ(a.report.flipped, b.report.flipped) << threads << " threads";
  EXPECT_EQ(a.report.inverted_elements, b.report.inverted_elements) << threads << " threads";
  EXPECT_EQ(a.report.messages, b.report.messages) << threads << " threads";
  ASSERT_EQ(a.mesh.ref_normals.size(), b.mesh.ref_normals.size());
  for (size_t e = 0; e < a.mesh.ref_normals.size(); ++e) {
    EXPECT_EQ(a.mesh.ref_normals[e].x, b.mesh.ref_normals[e].x);
    EXPECT_EQ(a.mesh.ref_normals[e].z, b.mesh.ref_normals[e].z);
  }
}

// The grid's topology as derived by hand: border nodes flagged, 4 kN boundary edges in
// counter-clockwise order, each node's elements in increasing order.
void expect_grid_topology(const Mesh& m) {
  ASSERT_EQ(m.boundary_edges.size(), size_t(8 * kN));
  for (uint32_t j = 0; j <= kN; ++j)
    for (uint32_t i = 0; i <= kN; ++i)
      ASSERT_EQ(m.boundary[node(i, j)], i == 0 || j == 0 || i == kN || j == kN) << i << " " << j;
  // Scanned from the smaller node: the bottom edge (i, 0)-(i+1, 0) comes first, forwards.
  EXPECT_EQ(m.boundary_edges[0], node(0, 0));
  EXPECT_EQ(m.boundary_edges[1], node(1, 0));
  for (size_t k = 0; k < m.boundary_edges.size(); k += 2) {
    const uint32_t a = m.boundary_edges[k], b = m.boundary_edges[k + 1];
    const uint32_t ai = a % (kN + 1), aj = a / (kN + 1);
    if (aj == 0 && b == a + 1) continue;        // bottom, +x
    if (ai == kN && b == a + kN + 1) continue;  // right, +y
    if (aj == kN && b + 1 == a) continue;       // top, -x
    if (ai == 0 && b + kN + 1 == a) continue;   // left, -y
    ADD_FAILURE() << "boundary edge " << a << " -> " << b << " is not counter-clockwise";
  }
  for (size_t v = 0; v < m.num_nodes(); ++v)
    for (uint32_t k = m.node_elem_offsets[v] + 1; k < m.node_elem_offsets[v + 1]; ++k)
      ASSERT_LT(m.node_elems[k - 1], m.node_elems[k]) << "node " << v;
  EXPECT_EQ(m.node_elem_offsets[node(1, 1) + 1] - m.node_elem_offsets[node(1, 1)], 4u);
}

TEST(MeshParallel, GridTopologyIsTheSameForAnyThreadCount) {
  const Validated one = validate_with_threads(grid(), 1);
  ASSERT_EQ(one.error, "");
  EXPECT_FALSE(one.report.flipped);
  EXPECT_EQ(one.report.inverted_elements, 0u);
  expect_grid_topology(one.mesh);
  for (int threads : {2, 4}) expect_same(one, validate_with_threads(grid(), threads), threads);
}

TEST(MeshParallel, ClockwiseGridIsFlippedTheSameForAnyThreadCount) {
  const Validated one = validate_with_threads(grid(true), 1);
  ASSERT_EQ(one.error, "");
  EXPECT_TRUE(one.report.flipped);
  EXPECT_EQ(one.report.inverted_elements, 0u);
  // (a d c b) reversed after its first node is (a b c d): the counter-clockwise grid.
  EXPECT_EQ(one.mesh.elem_nodes, grid().elem_nodes);
  expect_grid_topology(one.mesh);
  for (int threads : {2, 4}) expect_same(one, validate_with_threads(grid(true), threads), threads);
}

TEST(MeshParallel, SurfaceNormalsAreTheSameForAnyThreadCount) {
  const Validated one = validate_with_threads(grid(false, 0.25), 1);
  ASSERT_EQ(one.error, "");
  EXPECT_EQ(one.mesh.dim, 3);
  ASSERT_EQ(one.mesh.ref_normals.size(), size_t(kN) * kN);
  for (const Vec3& n : one.mesh.ref_normals) ASSERT_NEAR(norm(n), 1.0, 1e-12);
  for (int threads : {2, 4})
    expect_same(one, validate_with_threads(grid(false, 0.25), threads), threads);
}

TEST(MeshParallel, InvertedElementsAreCountedTheSameForAnyThreadCount) {
  // Two interior nodes pushed past their neighbours: each tangles the elements around it.
  auto tangled = [] {
    Mesh m = grid();
    m.points[node(10, 10)].x += 3;
    m.points[node(200, 230)].y -= 3;
    return m;
  };
  const Validated one = validate_with_threads(tangled(), 1);
  ASSERT_EQ(one.error, "");
  EXPECT_GT(one.report.inverted_elements, 0u);
  for (int threads : {2, 4}) expect_same(one, validate_with_threads(tangled(), threads), threads);
}

TEST(MeshParallel, FirstProblemInNodeOrderIsReportedForAnyThreadCount) {
  // A clockwise quad at (50, 220) (node 55270, in the scan's fourth range) meets the quad below
  // it along edge (55270, 55271) in the same direction.
  auto with_flipped = [] {
    Mesh m = grid();
    const uint32_t e = 220 * kN + 50;
    uint32_t* v = m.elem_nodes.data() + m.elem_offsets[e];
    std::swap(v[1], v[3]);  // (a b c d) -> (a d c b)
    return m;
  };
  const std::string inconsistent =
      "t: inconsistent orientation: elements 54800, 55050 traverse edge (55270, 55271) in the "
      "same direction";
  // A triangle on the edge (20180, 20181) between quads 19850 and 20100 (second range) makes
  // it non-manifold: found first, in node order, whichever thread finds which.
  auto with_both = [&] {
    Mesh m = with_flipped();
    m.add_element({node(101, 80), node(100, 80), node(105, 80)});
    return m;
  };
  const std::string non_manifold =
      "t: non-manifold edge (20180, 20181): used by 3 elements (19850, 20100, 62500)";
  for (int threads : {1, 2, 4}) {
    EXPECT_EQ(validate_with_threads(with_flipped(), threads).error, inconsistent) << threads;
    EXPECT_EQ(validate_with_threads(with_both(), threads).error, non_manifold) << threads;
  }
}

TEST(MeshParallel, FirstBadElementAndNodeInOrderAreReportedForAnyThreadCount) {
  // Elements 40000 (a repeated node) and 50000 (an index out of range), nodes 30000 and 60000
  // (NaN): the lowest of each is named, and the node check comes first.
  auto bad_elements = [] {
    Mesh m = grid();
    m.elem_nodes[m.elem_offsets[40000] + 2] = m.elem_nodes[m.elem_offsets[40000]];
    m.elem_nodes[m.elem_offsets[50000] + 1] = 70000;
    return m;
  };
  auto bad_nodes = [&] {
    Mesh m = bad_elements();
    m.points[60000].z = std::nan("");
    m.points[30000].x = std::nan("");
    return m;
  };
  const uint32_t repeated = node(0, 160);  // element 40000 is (0, 160); its first node
  for (int threads : {1, 2, 4}) {
    EXPECT_EQ(validate_with_threads(bad_elements(), threads).error,
              "t: element 40000: node " + std::to_string(repeated) + " repeated")
        << threads;
    EXPECT_EQ(validate_with_threads(bad_nodes(), threads).error,
              "t: node 30000: non-finite coordinate")
        << threads;
  }
}

TEST(MeshParallel, UnreferencedNodesAreCountedFromTheTopology) {
  Mesh m = grid();
  m.points.push_back({0.5, 0.5, 0});
  m.points.push_back({1.5, 0.5, 0});
  const Validated v = validate_with_threads(std::move(m), 2);
  ASSERT_EQ(v.error, "");
  EXPECT_EQ(v.report.unreferenced_nodes, 2u);
}

TEST(MeshParallel, BuildTopologyMatchesValidation) {
  const Validated one = validate_with_threads(grid(), 1);
  for (int threads : {1, 2, 4}) {
    Mesh m = grid();
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    build_topology(m);
    omp_set_num_threads(saved);
    EXPECT_EQ(m.node_elems, one.mesh.node_elems) << threads;
    EXPECT_EQ(m.boundary_edges, one.mesh.boundary_edges) << threads;
    EXPECT_EQ(m.boundary, one.mesh.boundary) << threads;
    EXPECT_EQ(m.pinned.size(), m.num_nodes());
  }
}

}  // namespace
}  // namespace meshsmooth
