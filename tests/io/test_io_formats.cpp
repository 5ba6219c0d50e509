// Format-specific reading: hand-written files in each dialect a user's tools produce, checked
// against the values written into them; tag preservation; VTK CELL_DATA; the conversion chain.
#include <gtest/gtest.h>

#include <cstring>

#include "core/io/detail/formats.h"
#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

std::vector<uint32_t> nodes_of(const Mesh& m, size_t e) {
  return std::vector<uint32_t>(m.element(e), m.element(e) + m.element_size(e));
}

// Binary little-endian bytes of a value, for hand-made binary PLY files.
template <typename T>
std::string le(T v) {
  std::string s(sizeof(T), '\0');
  std::memcpy(s.data(), &v, sizeof(T));  // the test machine is little-endian (x86-64, arm64)
  return s;
}

}  // namespace

// --- Gmsh ----------------------------------------------------------------------------------

TEST(IoMsh, Version41SparseTagsAreKeptAndOtherTypesSkipped) {
  TempDir dir;
  const std::string path = dir.file("sparse.msh");
  // Node tags 10, 20, 30, 40, 7 (not sorted, not contiguous); a point, a line, a triangle, a quad
  // and a tetrahedron-free second-order triangle (type 9) that must be skipped.
  write_text(path,
             "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
             "$PhysicalNames\n1\n2 5 \"plate\"\n$EndPhysicalNames\n"
             "$Entities\n1 0 1 0\n1 0 0 0 0\n1 0 0 0 2 1 0 0 0\n$EndEntities\n"
             "$Nodes\n2 5 7 40\n"
             "2 1 0 4\n10\n20\n30\n40\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
             "0 1 0 1\n7\n2 0.5 0\n$EndNodes\n"
             "$Elements\n4 5 1 900\n"
             "0 1 15 1\n1 10\n"
             "1 1 1 1\n2 10 20\n"
             "2 1 3 1\n500 10 20 30 40\n"
             "2 1 2 1\n900 20 7 30\n"
             "2 1 9 1\n3 10 20 30 40 7 10\n"  // nonsense type-9 nodes: skipped unread
             "$EndElements\n");
  // The header above says 5 elements in 4 blocks, but there are 5 blocks: a broken file.
  EXPECT_NE(read_error(path).find("sparse.msh"), std::string::npos);

  write_text(path,
             "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
             "$Nodes\n2 5 7 40\n"
             "2 1 0 4\n10\n20\n30\n40\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
             "2 1 1 1\n7\n2 0.5 0 0.25 0.5\n$EndNodes\n"
             "$Elements\n5 5 1 900\n"
             "0 1 15 1\n1 10\n"
             "1 1 1 1\n2 10 20\n"
             "2 1 3 1\n500 10 20 30 40\n"
             "2 1 2 1\n900 20 7 30\n"
             "2 1 9 1\n3 10 20 30 40 7 10\n"
             "$EndElements\n"
             "$NodeData\n1\n\"t\"\n1\n0\n3\n0\n1\n1\n10 1.5\n$EndNodeData\n");
  ReadReport report;
  Mesh m = read_mesh(path, &report);
  EXPECT_EQ(m.node_tags, (std::vector<int64_t>{10, 20, 30, 40, 7}));
  EXPECT_EQ(m.elem_tags, (std::vector<int64_t>{500, 900}));
  ASSERT_EQ(m.num_elements(), 2u);
  EXPECT_EQ(nodes_of(m, 0), (std::vector<uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(nodes_of(m, 1), (std::vector<uint32_t>{1, 4, 2}));
  EXPECT_EQ(m.points[4].x, 2.0);
  EXPECT_EQ(m.points[4].y, 0.5);
  EXPECT_EQ(report.skipped_elements, 3u);
  EXPECT_FALSE(report.messages.empty());

  // Written back, in both versions: the same tags come out.
  for (int version : {41, 22}) {
    WriteOptions opt;
    opt.msh_version = version;
    const std::string out = dir.file("out" + std::to_string(version) + ".msh");
    write_mesh(m, out, opt);
    Mesh back = read_mesh(out);
    expect_same_mesh(m, back, 0.0, "msh " + std::to_string(version));
  }
}

TEST(IoMsh, FilesWrittenByGmshAgreeAcrossVersions) {
  // The same plate meshed by Gmsh 4.8.4 and saved four ways (tests/data/README.md).
  const std::string dir = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/good/";
  ReadReport r41, r22, rpar, rvtk;
  Mesh m41 = read_mesh(dir + "plate-gmsh41.msh", &r41);
  Mesh m22 = read_mesh(dir + "plate-gmsh22.msh", &r22);
  Mesh par = read_mesh(dir + "plate-gmsh41-parametric.msh", &rpar);
  Mesh vtk = read_mesh(dir + "plate-gmsh.vtk", &rvtk);
  EXPECT_EQ(r41.skipped_elements, 3u);  // the three line elements of Physical Curve "wall"
  EXPECT_EQ(r22.skipped_elements, 3u);
  EXPECT_GT(rpar.skipped_elements, 3u);  // -save_all: every point and line element
  size_t quads = 0;
  for (size_t e = 0; e < m41.num_elements(); ++e) quads += m41.element_size(e) == 4;
  EXPECT_GT(quads, 0u);  // the recombined surface
  EXPECT_LT(quads, m41.num_elements());
  for (const Mesh* other : {&m22, &par, &vtk}) {
    ASSERT_EQ(other->num_elements(), m41.num_elements());
    // Same elements by node position, whatever the numbering of each file.
    for (size_t e = 0; e < m41.num_elements(); ++e) {
      ASSERT_EQ(other->element_size(e), m41.element_size(e));
      for (int k = 0; k < m41.element_size(e); ++k) {
        const Vec3 a = m41.points[m41.element(e)[k]], b = other->points[other->element(e)[k]];
        EXPECT_NEAR(norm(a - b), 0.0, 1e-9);
      }
    }
  }
}

TEST(IoMsh, Version22IsRead) {
  TempDir dir;
  const std::string path = dir.file("v22.msh");
  write_text(path,
             "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n"
             "3 0 0 0\n1 1 0 0\n4 1 1 0\n2 0 1 0\n$EndNodes\n"
             "$Elements\n3\n1 15 2 0 1 3\n7 1 2 0 1 3 1\n8 3 2 0 1 3 1 4 2\n$EndElements\n");
  ReadReport report;
  Mesh m = read_mesh(path, &report);
  EXPECT_EQ(m.node_tags, (std::vector<int64_t>{3, 1, 4, 2}));
  EXPECT_EQ(m.elem_tags, (std::vector<int64_t>{8}));
  EXPECT_EQ(nodes_of(m, 0), (std::vector<uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(report.skipped_elements, 2u);
}

TEST(IoMsh, PolygonsCannotBeWritten) {
  TempDir dir;
  try {
    write_mesh(mixed_polygons(), dir.file("p.msh"));
    ADD_FAILURE() << "expected MeshError";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("element 0"), std::string::npos) << e.what();
  }
}

TEST(IoMsh, QualityIsWrittenAsElementData) {
  TempDir dir;
  Mesh m = triangle_grid(1, 1);
  m.elem_tags = {11, 12};
  WriteOptions opt;
  opt.element_quality = {0.5, 0.75};
  write_mesh(m, dir.file("q.msh"), opt);
  const std::string text = read_text(dir.file("q.msh"));
  EXPECT_NE(text.find("$ElementData\n1\n\"quality\"\n1\n0\n3\n0\n1\n2\n11 0.5\n12 0.75\n"),
            std::string::npos)
      << text;
}

// --- VTK -----------------------------------------------------------------------------------

TEST(IoVtk, QualityIsWrittenAsCellData) {
  TempDir dir;
  Mesh m = quad_grid(2, 1);
  WriteOptions opt;
  opt.element_quality = {0.25, -0.5};
  opt.quality_name = "mean ratio";
  write_mesh(m, dir.file("q.vtk"), opt);
  const std::string text = read_text(dir.file("q.vtk"));
  EXPECT_NE(text.find("DATASET POLYDATA\n"), std::string::npos);
  EXPECT_NE(text.find("POLYGONS 2 10\n4 0 1 4 3\n4 1 2 5 4\n"), std::string::npos) << text;
  EXPECT_NE(
      text.find("CELL_DATA 2\nSCALARS mean_ratio double 1\nLOOKUP_TABLE default\n0.25\n-0.5\n"),
      std::string::npos)
      << text;
}

// A quad, a vertex cell, a triangle, a line and a pentagon (type 7), with cell data after.
const char* kGridPoints =
    "POINTS 8 float\n0 0 0 1 0 0 2 0 0\n0 1 0 1 1 0 2 1 0\n3 0.5 0\n1.5 1.6 0\n";

void expect_grid_cells(const std::string& path) {
  ReadReport report;
  Mesh m = read_mesh(path, &report);
  ASSERT_EQ(m.num_elements(), 3u);
  EXPECT_EQ(nodes_of(m, 0), (std::vector<uint32_t>{0, 1, 4, 3}));
  EXPECT_EQ(nodes_of(m, 1), (std::vector<uint32_t>{1, 2, 4}));
  EXPECT_EQ(nodes_of(m, 2), (std::vector<uint32_t>{2, 6, 5, 7, 4}));
  EXPECT_EQ(m.points[7].y, 1.6);  // declared float, read as the text says (to double)
  EXPECT_EQ(report.skipped_elements, 2u);
}

TEST(IoVtk, UnstructuredGridClassicLayout) {
  TempDir dir;
  const std::string path = dir.file("ug.vtk");
  write_text(path, std::string("# vtk DataFile Version 2.0\nfrom a solver\nASCII\n"
                               "DATASET UNSTRUCTURED_GRID\n") +
                       kGridPoints +
                       "CELLS 5 20\n4 0 1 4 3\n1 6\n3 1 2 4\n2 0 1\n5 2 6 5 7 4\n"
                       "CELL_TYPES 5\n9\n1\n5\n3\n7\n"
                       "CELL_DATA 5\nSCALARS p float 1\nLOOKUP_TABLE default\n1 2 3 4 5\n");
  expect_grid_cells(path);
}

TEST(IoVtk, UnstructuredGridVersion51Layout) {
  TempDir dir;
  const std::string path = dir.file("ug51.vtk");
  write_text(path, std::string("# vtk DataFile Version 5.1\nvtk output\nASCII\n"
                               "DATASET UNSTRUCTURED_GRID\n") +
                       kGridPoints +
                       "CELLS 6 15\nOFFSETS vtktypeint64\n0 4 5 8 10 15\n"
                       "CONNECTIVITY vtktypeint64\n0 1 4 3 6 1 2 4 0 1 2 6 5 7 4\n"
                       "CELL_TYPES 5\n9 1 5 3 7\n");
  expect_grid_cells(path);
}

TEST(IoVtk, PolydataSkipsLinesAndVertices) {
  TempDir dir;
  const std::string path = dir.file("pd.vtk");
  write_text(path,
             "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 4 double\n"
             "0 0 0\n1 0 0\n1 1 0\n0 1 0\nVERTICES 1 2\n1 0\nLINES 1 3\n2 0 1\n"
             "POLYGONS 2 8\n3 0 1 2\n3 0 2 3\nPOINT_DATA 4\nSCALARS t double\n"
             "LOOKUP_TABLE default\n0 0 0 0\n");
  ReadReport report;
  Mesh m = read_mesh(path, &report);
  EXPECT_EQ(m.num_elements(), 2u);
  EXPECT_EQ(report.skipped_elements, 2u);
}

// --- PLY -----------------------------------------------------------------------------------

TEST(IoPly, BinaryWithFloatCoordinatesAndExtraPropertiesIsRead) {
  TempDir dir;
  const std::string path = dir.file("extra.ply");
  std::string body;
  const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.5f}, {0, 1, 0.25f}};
  for (int i = 0; i < 4; ++i) {
    body += le(uint8_t(200));  // red, before x
    body += le(xyz[i][0]) + le(xyz[i][1]) + le(xyz[i][2]);
    body += le(int16_t(-3));  // a short after z
  }
  // Face: an unknown list before the indices, then the indices (uint), then a float.
  body += le(uint8_t(2)) + le(1.5f) + le(2.5f);
  body += le(uint8_t(4)) + le(uint32_t(0)) + le(uint32_t(1)) + le(uint32_t(2)) + le(uint32_t(3));
  body += le(0.75f);
  body += le(int32_t(0)) + le(int32_t(1));  // one edge element
  write_text(path,
             "ply\r\nformat binary_little_endian 1.0\r\ncomment made by hand\r\n"
             "element vertex 4\r\nproperty uchar red\r\nproperty float x\r\nproperty float y\r\n"
             "property float z\r\nproperty short s\r\nelement face 1\r\n"
             "property list uchar float texcoord\r\nproperty list uchar uint vertex_indices\r\n"
             "property float q\r\nelement edge 1\r\nproperty int vertex1\r\n"
             "property int vertex2\r\nend_header\n" +
                 body);
  ReadReport report;
  Mesh m = read_mesh(path, &report);
  ASSERT_EQ(m.num_nodes(), 4u);
  ASSERT_EQ(m.num_elements(), 1u);
  EXPECT_EQ(nodes_of(m, 0), (std::vector<uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(m.points[2].z, 0.5);
  EXPECT_EQ(m.points[3].z, 0.25);
  EXPECT_EQ(m.dim, 3);
  EXPECT_EQ(report.skipped_elements, 1u);  // the edge
}

TEST(IoPly, AsciiWithIntCountVertexIndexNameAndNanNormalsIsRead) {
  TempDir dir;
  const std::string path = dir.file("a.ply");
  write_text(path,
             "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
             "property float nx\nelement face 2\nproperty list int int vertex_index\n"
             "end_header\n0 0 nan\n1 0 nan\n1 1 inf\n0 1 0\n3 0 1 2\n3 0 2 3\n");
  Mesh m = read_mesh(path);
  EXPECT_EQ(m.num_elements(), 2u);
  EXPECT_EQ(m.dim, 2);
  EXPECT_EQ(nodes_of(m, 1), (std::vector<uint32_t>{0, 2, 3}));
}

TEST(IoPly, QualityIsWrittenAsFaceProperty) {
  TempDir dir;
  Mesh m = triangle_grid(1, 1);
  WriteOptions opt;
  opt.element_quality = {0.5, 0.75};
  write_mesh(m, dir.file("q.ply"), opt);
  const std::string text = read_text(dir.file("q.ply"));
  EXPECT_NE(text.find("property list uchar int vertex_indices\nproperty double quality\n"),
            std::string::npos);
  EXPECT_NE(text.find("3 0 1 3 0.5\n3 0 3 2 0.75\n"), std::string::npos) << text;
  opt.binary = true;
  write_mesh(m, dir.file("qb.ply"), opt);
  EXPECT_EQ(read_mesh(dir.file("qb.ply")).num_elements(), 2u);
}

// --- Across formats ------------------------------------------------------------------------

TEST(IoChain, ObjMshVtkPlyOffObjKeepsEverything) {
  TempDir dir;
  for (Mesh start : {triangle_grid(4, 3), bent_surface()}) {
    const std::string first = dir.file("start.obj");
    write_mesh(start, first);
    Mesh m = read_mesh(first);
    const Mesh original = m;
    for (const char* ext : {"msh", "vtk", "ply", "off", "obj"}) {
      const std::string path = dir.file(std::string("chain.") + ext);
      write_mesh(m, path);
      m = read_mesh(path);
      m.node_tags.clear();  // Gmsh adds 1..N tags; the formats after it have none
      m.elem_tags.clear();
    }
    // Only the OBJ reads round (tinyobjloader): the first one is in `original` already, so the
    // last read is the only inexact step.
    expect_same_mesh(original, m, 1e-15, "chain");
    EXPECT_EQ(m.dim, original.dim);
  }
}
