// Mesh model: topology, validation messages, orientation.
#include <gtest/gtest.h>

#include "core/mesh/error.h"
#include "core/mesh/mesh.h"

using namespace meshsmooth;

namespace {

// Two triangles forming the unit square, counter-clockwise.
Mesh unit_square_tris() {
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.add_element({0, 1, 2});
  m.add_element({0, 2, 3});
  return m;
}

std::string validation_error(Mesh m) {
  try {
    validate_mesh(m, "t.obj");
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Mesh, TopologyOfTwoTriangles) {
  Mesh m = unit_square_tris();
  ValidationReport r = validate_mesh(m, "t");
  EXPECT_FALSE(r.flipped);
  EXPECT_EQ(m.dim, 2);
  EXPECT_EQ(m.boundary_edges.size(), 8u);  // 4 boundary edges, 2 nodes each
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m.boundary[i], 1);
  // Node 0 and 2 are in both triangles, 1 and 3 in one.
  EXPECT_EQ(m.node_elem_offsets[1] - m.node_elem_offsets[0], 2u);
  EXPECT_EQ(m.node_elem_offsets[2] - m.node_elem_offsets[1], 1u);
  EXPECT_EQ(m.node_elem_offsets[3] - m.node_elem_offsets[2], 2u);
}

TEST(Mesh, ClockwiseMeshIsFlipped) {
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.add_element({0, 2, 1});
  m.add_element({0, 3, 2});
  ValidationReport r = validate_mesh(m, "t");
  EXPECT_TRUE(r.flipped);
  EXPECT_GT(signed_area2(m, 0), 0);
  EXPECT_GT(signed_area2(m, 1), 0);
  EXPECT_EQ(m.element(0)[0], 0u);  // first node kept
}

TEST(Mesh, ErrorsNameTheElement) {
  {
    Mesh m = unit_square_tris();
    m.elem_nodes[4] = 9;
    EXPECT_NE(validation_error(m).find("element 1: node index 9 out of range"), std::string::npos);
  }
  {
    Mesh m = unit_square_tris();
    m.elem_nodes[1] = 0;
    EXPECT_NE(validation_error(m).find("element 0: node 0 repeated"), std::string::npos);
  }
  {
    Mesh m = unit_square_tris();
    m.points[2].x = std::nan("");
    EXPECT_NE(validation_error(m).find("node 2: non-finite"), std::string::npos);
  }
  {
    Mesh m = unit_square_tris();
    m.add_element({0, 2, 1});  // third use of edge (0, 2)... also same direction as element 0? no
    EXPECT_NE(validation_error(m).find("non-manifold edge (0, 2)"), std::string::npos);
  }
  {
    Mesh m = unit_square_tris();
    m.elem_nodes = {0, 1, 2, 0, 3, 2};  // second triangle reversed: edge (0, 2) same direction? no
    // Element 1 is (0 3 2): edge 2->0 of element 0 and 0->... element 1 uses 2->0 too.
    EXPECT_NE(validation_error(m).find("inconsistent orientation"), std::string::npos);
  }
}

TEST(Mesh, UnreferencedNodesAreKeptAndReported) {
  Mesh m = unit_square_tris();
  m.points.push_back({5, 5, 0});
  ValidationReport r = validate_mesh(m, "t");
  EXPECT_EQ(r.unreferenced_nodes, 1u);
  EXPECT_EQ(m.num_nodes(), 5u);
}

TEST(Mesh, SurfaceGetsReferenceNormals) {
  Mesh m = unit_square_tris();
  m.points[2].z = 0.5;
  validate_mesh(m, "t");
  EXPECT_EQ(m.dim, 3);
  ASSERT_EQ(m.ref_normals.size(), 2u);
  EXPECT_GT(m.ref_normals[0].z, 0.5);
}
