// Per-node and per-element attributes (colours, normals, UVs) through every format that carries
// them; COFF and the other OFF variants; big-endian PLY.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <regex>

#include "core/io/detail/formats.h"
#include "core/io/node_attributes.h"
#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

// The bent surface with every attribute, each value distinct and with all digits in use.
Mesh attributed_surface() {
  Mesh m = bent_surface();
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    const double k = double(i);
    m.node_normals.push_back({awkward(0.1, int(i)), -awkward(0.2, int(i)), 1.0 / (k + 3)});
    m.node_uvs.push_back({awkward(k, 1) / 7, awkward(-k, 2) / 11});
    for (int c = 0; c < 4; ++c) m.node_colors.push_back(uint8_t((37 * i + 61 * size_t(c)) % 256));
  }
  for (size_t e = 0; e < m.num_elements(); ++e)
    for (int c = 0; c < 4; ++c) m.elem_colors.push_back(uint8_t((91 * e + 17 * size_t(c)) % 256));
  return m;
}

bool same_vec3s(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](const Vec3& p, const Vec3& q) {
           return p.x == q.x && p.y == q.y && p.z == q.z;
         });
}

bool same_vec2s(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(),
                    [](const Vec2& p, const Vec2& q) { return p.x == q.x && p.y == q.y; });
}

Mesh parse_off_text(const std::string& text) {
  ReadReport report;
  return parse_off(text, "t.off", report);
}

std::string off_error(const std::string& text) {
  try {
    parse_off_text(text);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(IoAttributes, EachFormatKeepsWhatItCanCarryExactly) {
  TempDir dir;
  const Mesh m = attributed_surface();
  struct Variant {
    std::string file;
    WriteOptions options;
    bool colours;  // OBJ has no colours; normals and UVs everywhere here
  };
  WriteOptions binary, big;
  binary.binary = true;
  big.big_endian = true;
  const std::vector<Variant> variants = {{"a.ply", {}, true},  {"b.ply", binary, true},
                                         {"c.ply", big, true}, {"d.off", {}, true},
                                         {"e.obj", {}, false}, {"g.vtk", {}, true}};
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.file);
    write_mesh(m, dir.file(v.file), v.options);
    const Mesh back = read_mesh(dir.file(v.file));
    expect_same_mesh(m, back, v.file == "e.obj" ? 1e-15 : 0.0, v.file);
    EXPECT_TRUE(same_vec3s(back.node_normals, m.node_normals));
    EXPECT_TRUE(same_vec2s(back.node_uvs, m.node_uvs));
    EXPECT_EQ(back.node_colors, v.colours ? m.node_colors : std::vector<uint8_t>{});
    EXPECT_EQ(back.elem_colors, v.colours ? m.elem_colors : std::vector<uint8_t>{});
  }
  // MSH cannot carry them (here) and still writes the mesh.
  write_mesh(m, dir.file("f.msh"));
  EXPECT_TRUE(read_mesh(dir.file("f.msh")).node_colors.empty());
}

TEST(IoVtk, PointDataAfterOtherArraysIsFoundAndCellColoursNeedOneCellPerElement) {
  TempDir dir;
  const std::string head =
      "# vtk DataFile Version 3.0\nparaview\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
      "0 0 0 1 0 0 1 1 0 0 1 0\n";
  const std::string data =
      "CELL_DATA CELLS\nSCALARS id int 1\nLOOKUP_TABLE default\nIDS\n"
      "COLOR_SCALARS rgb 3\nCOLOURS\n"
      "POINT_DATA 4\nFIELD FieldData 1\ntemperature 2 4 double\n1 2 3 4 5 6 7 8\n"
      "VECTORS velocity float\n0 0 0 0 0 0 0 0 0 0 0 0\n"
      "NORMALS n float\n0 0 1 0 0 1 0 0 1 0 0 -1\n"
      "TEXTURE_COORDINATES tc 3 float\n0 0 9 1 0 9 1 1 9 0 1 9\n";
  auto with = [&](std::string text, const std::string& cells, const std::string& ids,
                  const std::string& colours) {
    text = std::regex_replace(text, std::regex("CELLS"), cells);
    text = std::regex_replace(text, std::regex("IDS"), ids);
    return std::regex_replace(text, std::regex("COLOURS"), colours);
  };
  write_text(dir.file("a.vtk"),
             head + "POLYGONS 2 8\n3 0 1 2\n3 0 2 3\n" + with(data, "2", "7 8", "1 0 0 0 0.5 1"));
  const Mesh a = read_mesh(dir.file("a.vtk"));
  EXPECT_EQ(a.elem_colors, (std::vector<uint8_t>{255, 0, 0, 255, 0, 128, 255, 255}));
  ASSERT_EQ(a.node_normals.size(), 4u);
  EXPECT_EQ(a.node_normals[3].z, -1.0);
  ASSERT_EQ(a.node_uvs.size(), 4u);
  EXPECT_EQ(a.node_uvs[2].x, 1.0);
  EXPECT_EQ(a.node_uvs[2].y, 1.0);
  // With a line among the cells, cell i is no longer element i: the cell colours are dropped.
  write_text(dir.file("b.vtk"), head + "LINES 1 3\n2 0 1\nPOLYGONS 2 8\n3 0 1 2\n3 0 2 3\n" +
                                    with(data, "3", "6 7 8", "0 0 0 1 0 0 0 0.5 1"));
  const Mesh b = read_mesh(dir.file("b.vtk"));
  EXPECT_TRUE(b.elem_colors.empty());
  EXPECT_EQ(b.node_normals.size(), 4u);
  // Broken attribute data is a located error.
  write_text(dir.file("c.vtk"),
             head + "POLYGONS 2 8\n3 0 1 2\n3 0 2 3\n" + with(data, "2", "7 8", "1 0 0 0 2 1"));
  EXPECT_NE(read_error(dir.file("c.vtk"))
                .find("c.vtk:15: COLOR_SCALARS value '2' is not a number in 0..1"),
            std::string::npos)
      << read_error(dir.file("c.vtk"));
}

TEST(IoAttributes, WrongSizedAttributesAreRefusedBeforeWriting) {
  TempDir dir;
  Mesh m = attributed_surface();
  m.node_colors.pop_back();
  EXPECT_THROW(write_mesh(m, dir.file("x.ply")), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.ply")));
}

TEST(IoOff, ColourOffKeepsVertexColoursAsBytes) {
  // Integers are 0..255; a colour with a fraction in it is 0..1 (0.5 -> 128); alpha optional.
  const Mesh m = parse_off_text(
      "COFF\n4 2 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0\n1 1 0 0.5 0.25 1.0 0\n0 1 0 1 2 3 4\n"
      "3 0 1 2\n3 0 2 3\n");
  EXPECT_EQ(m.node_colors,
            (std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 128, 64, 255, 0, 1, 2, 3, 4}));
  EXPECT_TRUE(m.elem_colors.empty());
  std::ostringstream out;
  write_off(m, out, {});
  EXPECT_EQ(out.str().rfind("COFF\n", 0), 0u);
  EXPECT_EQ(parse_off_text(out.str()).node_colors, m.node_colors);
}

TEST(IoOff, FaceColoursAreKeptAndUncolouredFacesGetTheDefault) {
  const Mesh m = parse_off_text(
      "OFF\n4 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 1.0 0.0 0.0\n3 0 2 3\n3 1 2 3 7\n");
  // Face 1 has none, face 2 a colour-map index: Geomview's grey for both.
  EXPECT_EQ(m.elem_colors,
            (std::vector<uint8_t>{255, 0, 0, 255, 170, 170, 170, 255, 170, 170, 170, 255}));
  std::ostringstream out;
  write_off(m, out, {});
  EXPECT_EQ(parse_off_text(out.str()).elem_colors, m.elem_colors);
}

TEST(IoOff, NormalAndTextureVariantsReadInGeomviewOrder) {
  // STCNOFF: x y z, nx ny nz, r g b a, u v.
  const Mesh m = parse_off_text(
      "STCNOFF\n3 1 0\n0 0 0 0 0 1 10 20 30 40 0.25 0.5\n1 0 0 0 0 1 1 2 3 4 1 0\n"
      "0 1 0 0 0 -1 5 6 7 8 0 1\n3 0 1 2\n");
  ASSERT_EQ(m.node_normals.size(), 3u);
  EXPECT_EQ(m.node_normals[2].z, -1.0);
  EXPECT_EQ(m.node_colors[0], 10);
  EXPECT_EQ(m.node_colors[11], 8);
  EXPECT_EQ(m.node_uvs[0].x, 0.25);
  EXPECT_EQ(m.node_uvs[0].y, 0.5);
  EXPECT_EQ(m.points[1].x, 1.0);
  const Mesh n = parse_off_text("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  EXPECT_EQ(n.node_normals.size(), 3u);
  EXPECT_TRUE(n.node_colors.empty());
}

TEST(IoOff, BrokenVariantLinesGiveOneLocatedLine) {
  const std::string head = "COFF\n3 1 0\n0 0 0 1 2 3\n1 0 0 1 2 3\n";
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {head + "0 1 0 1 2\n3 0 1 2\n", "t.off:5: node 2: 5 values, this OFF variant has 6 or 7"},
      {head + "0 1 0 1 2 300\n3 0 1 2\n",
       "t.off:5: node 2: colour value '300' out of range 0..255"},
      {head + "0 1 0 1 2 1.5\n3 0 1 2\n", "out of range 0..1"},
      {head + "0 1 0 1 2 nan\n3 0 1 2\n", "t.off:5: node 2: expected a colour value"},
      {"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 1 2\n", "t.off:6: element 0: 2 values after"},
      {"4OFF\n3 1 0\n", "t.off:1: expected an 'OFF' header"},
      {"NOFF\n3 1 0\n0 0 0 0 0 x\n", "t.off:3: node 0: expected a number, found 'x'"},
  };
  for (const Case& c : cases) {
    const std::string msg = off_error(c.text);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.expect << " | " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(IoPly, BigEndianReadsAsTheSameMeshAsLittleEndian) {
  // One file by hand in each byte order: float x y z, uchar colours, int indices.
  auto file = [](bool big) {
    std::string s = std::string("ply\nformat binary_") + (big ? "big" : "little") +
                    "_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nproperty uchar red\nproperty uchar green\n"
                    "property uchar blue\nelement face 1\nproperty list uchar int "
                    "vertex_indices\nend_header\n";
    auto put = [&](const void* p, int n) {
      const char* b = static_cast<const char*>(p);
      for (int k = 0; k < n; ++k) s.push_back(b[big ? n - 1 - k : k]);  // host little-endian
    };
    const float xyz[3][3] = {{0.5f, -1.25f, 3}, {2, 0, 1e-3f}, {0, 7.75f, -2}};
    for (int i = 0; i < 3; ++i) {
      for (float f : xyz[i]) put(&f, 4);
      for (int c = 0; c < 3; ++c) s.push_back(char(10 * i + c));
    }
    s.push_back(3);
    for (int32_t v : {0, 1, 2}) put(&v, 4);
    return s;
  };
  ReadReport little_report, big_report;
  const Mesh little = parse_ply(file(false), "l.ply", little_report);
  const Mesh big = parse_ply(file(true), "b.ply", big_report);
  expect_same_mesh(little, big, 0.0, "byte orders");
  EXPECT_EQ(big.points[0].y, -1.25);
  EXPECT_EQ(big.points[1].z, double(1e-3f));
  EXPECT_EQ(big.node_colors, little.node_colors);
  EXPECT_EQ(big.node_colors[4 * 2 + 1], 21);
  EXPECT_FALSE(little_report.big_endian);
  EXPECT_TRUE(big_report.big_endian);
}

TEST(IoPly, FloatColoursAndUvNamesAreRead) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property float red\nproperty float green\nproperty float blue\nproperty float alpha\n"
      "property float texture_u\nproperty float texture_v\nelement face 1\n"
      "property list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\n"
      "property uchar blue\nend_header\n0 0 1 0.5 0 1 0.25 0.75\n1 0 0 0 0 0 1 0\n"
      "0 1 0 0 0 0 0 1\n3 0 1 2 9 8 7\n";
  ReadReport report;
  const Mesh m = parse_ply(text, "c.ply", report);
  EXPECT_EQ(m.node_colors[0], 255);
  EXPECT_EQ(m.node_colors[1], 128);
  EXPECT_EQ(m.node_colors[3], 255);
  EXPECT_EQ(m.node_uvs[0].x, 0.25);
  EXPECT_EQ(m.node_uvs[2].y, 1.0);
  EXPECT_EQ(m.elem_colors, (std::vector<uint8_t>{9, 8, 7, 255}));
}

TEST(IoObj, TextureCoordinatesAndNormalsAreKeptPerNode) {
  TempDir dir;
  write_text(dir.file("a.obj"),
             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 1 1\n"
             "vn 0 0 1\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/5/1 -1/-2/-1\n");
  const Mesh m = read_mesh(dir.file("a.obj"));
  ASSERT_EQ(m.node_uvs.size(), 4u);  // vt 3 and vt 5 are equal: node 2 has one UV
  EXPECT_EQ(m.node_uvs[3].y, 1.0);
  EXPECT_EQ(m.node_uvs[2].x, 1.0);
  ASSERT_EQ(m.node_normals.size(), 4u);
  EXPECT_EQ(m.node_normals[3].z, 1.0);
}

TEST(IoObj, SeamsAndMissingIndicesDropTheAttributeWithAMessage) {
  TempDir dir;
  // Node 1 has UV (0 0) in one face and (1 0) in the other: a seam.
  write_text(dir.file("seam.obj"),
             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvn 0 0 1\n"
             "f 1/1/1 2/2/1 3/1/1\nf 1/1 3/2 4/1\n");
  ReadReport report;
  const Mesh m = read_mesh(dir.file("seam.obj"), &report);
  EXPECT_EQ(m.num_elements(), 2u);
  EXPECT_TRUE(m.node_uvs.empty());
  EXPECT_TRUE(m.node_normals.empty());  // the second face's corners name no normal
  std::string all;
  for (const std::string& s : report.messages) all += s + "\n";
  EXPECT_NE(all.find("texture coordinates not kept: node 2 has two"), std::string::npos) << all;
  EXPECT_NE(all.find("normals not kept: a face corner at line 9 has none"), std::string::npos)
      << all;
}

TEST(IoAttributes, MovedNodesGetFreshNormalsAndOthersKeepTheFilesBitForBit) {
  Mesh m = attributed_surface();
  build_topology(m);
  for (Vec3& n : m.node_normals) n = -1.0 * n;  // the file's convention, whatever it is
  const std::vector<Vec3> loaded = m.points;
  const std::vector<Vec3> file_normals = m.node_normals;
  const uint32_t moved = 7;
  m.points[moved].z += 0.25;
  refresh_moved_normals(m, loaded);
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    if (i == moved) continue;
    EXPECT_TRUE(same_vec3s({m.node_normals[i]}, {file_normals[i]})) << i;
  }
  Vec3 sum;
  for (uint32_t j = m.node_elem_offsets[moved]; j < m.node_elem_offsets[moved + 1]; ++j)
    sum += newell_normal(m, m.node_elems[j]);
  const Vec3 n = m.node_normals[moved];
  EXPECT_NEAR(norm(n), 1.0, 1e-15);
  EXPECT_NEAR(std::fabs(dot(n, sum)) / norm(sum), 1.0, 1e-15);  // along the fresh normal
  EXPECT_GT(dot(n, file_normals[moved]), 0.0);                  // in the file's sense
}

// A planar mesh in a tilted plane is held in its plane's frame: its file normals turn with it and
// come back, written, as they were loaded (up to the rotation's rounding).
TEST(IoAttributes, NormalsOfAPlanarMeshInATiltedPlaneComeBackAsLoaded) {
  Mesh m;
  const Vec3 u = normalized(Vec3{1, 2, 2}), w = normalized(cross(u, Vec3{0, 0, 1}));
  const Vec3 n = normalized(cross(u, w));
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) m.points.push_back(Vec3{5, 1, -2} + double(i) * u + double(j) * w);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const uint32_t a = uint32_t(3 * j + i);
      m.elem_nodes.insert(m.elem_nodes.end(), {a, a + 1, a + 4, a + 3});
      m.elem_offsets.push_back(uint32_t(m.elem_nodes.size()));
    }
  for (size_t i = 0; i < m.num_nodes(); ++i)
    m.node_normals.push_back(normalized(n + 0.1 * double(i) * u));  // distinct, off the normal
  const std::vector<Vec3> loaded = m.node_normals;
  validate_mesh(m, "tilted");
  ASSERT_TRUE(m.plane.rotated);
  EXPECT_NEAR(std::fabs(m.node_normals[0].z), 1.0, 1e-12);  // the plane's normal, in its frame
  const std::string path = ::testing::TempDir() + "/tilted.ply";
  write_mesh(m, path);
  Mesh back = read_mesh(path);  // validated, so held in its frame again: back to the world
  move_to_frame(back, MeshPlane{});
  ASSERT_EQ(back.node_normals.size(), loaded.size());
  for (size_t i = 0; i < loaded.size(); ++i)
    EXPECT_LT(norm(back.node_normals[i] - loaded[i]), 1e-14) << i;
}
