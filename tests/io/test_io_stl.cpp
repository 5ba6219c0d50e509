// STL: binary and ASCII round trips, binary-or-ASCII detection by size (a binary file may start
// with "solid"), welding, and located errors for broken files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

#include "core/io/detail/formats.h"
#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

// The corners of element e of `m`, in order.
std::vector<Vec3> corners(const Mesh& m, size_t e) {
  std::vector<Vec3> c;
  for (int i = 0; i < m.element_size(e); ++i) c.push_back(m.points[m.element(e)[i]]);
  return c;
}

// Same triangles in the same order with the same corner positions (within `rel` relative), and
// the same node count: the welded mesh is the original up to node numbering.
void expect_same_triangles(const Mesh& a, const Mesh& b, double rel, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.num_elements(), b.num_elements());
  EXPECT_EQ(a.num_nodes(), b.num_nodes());
  size_t off = 0;
  for (size_t e = 0; e < a.num_elements(); ++e) {
    const std::vector<Vec3> ca = corners(a, e), cb = corners(b, e);
    ASSERT_EQ(ca.size(), cb.size());
    for (size_t i = 0; i < ca.size(); ++i) {
      const double d[3] = {ca[i].x - cb[i].x, ca[i].y - cb[i].y, ca[i].z - cb[i].z};
      const double s[3] = {ca[i].x, ca[i].y, ca[i].z};
      for (int k = 0; k < 3; ++k)
        if (!(std::fabs(d[k]) <= rel * std::fabs(s[k]))) ++off;
    }
  }
  EXPECT_EQ(off, 0u);
}

void put32(std::string& s, uint32_t v) {
  for (int k = 0; k < 4; ++k) s.push_back(char((v >> (8 * k)) & 0xff));
}

void put_float(std::string& s, float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, 4);
  put32(s, bits);
}

// A binary STL of `tris` (9 floats each) whose 80-byte header starts with `header`.
std::string binary_stl(const std::string& header, const std::vector<std::vector<float>>& tris) {
  std::string s = header;
  s.resize(80, ' ');
  put32(s, uint32_t(tris.size()));
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) put_float(s, 0.0f);  // normal: ignored on reading
    for (float v : t) put_float(s, v);
    s.append(2, '\0');
  }
  return s;
}

const std::vector<std::vector<float>> kTwoTriangles = {{0, 0, 0, 1, 0, 0, 1, 1, 0},
                                                       {0, 0, 0, 1, 1, 0, 0, 1, 0}};

Mesh parse(const std::string& text, const StlReadOptions& options = {}) {
  ReadReport report;
  return parse_stl(text, "t.stl", report, options);
}

std::string parse_error(const std::string& text) {
  try {
    parse(text);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(IoStl, BinaryAndAsciiRoundTripsWeldBackToTheSameTriangles) {
  TempDir dir;
  for (const Mesh& m : {triangle_grid(3, 2), triangle_grid(1, 1)}) {
    write_mesh(m, dir.file("b.stl"));
    WriteOptions ascii;
    ascii.ascii = true;
    write_mesh(m, dir.file("a.stl"), ascii);
    const std::string binary_bytes = read_text(dir.file("b.stl"));
    EXPECT_EQ(binary_bytes.size(), 84 + 50 * m.num_elements());  // binary is the default
    EXPECT_EQ(read_text(dir.file("a.stl")).rfind("solid meshsmooth\n", 0), 0u);
    // Binary stores float32 (half an ulp: 2^-24 relative); ASCII the shortest exact decimal.
    expect_same_triangles(m, read_mesh(dir.file("b.stl")), 0x1p-24, "binary");
    expect_same_triangles(m, read_mesh(dir.file("a.stl")), 0.0, "ascii");
  }
}

TEST(IoStl, BinaryFileStartingWithSolidIsReadAsBinary) {
  const std::string data = binary_stl("solid exported by a CAD tool", kTwoTriangles);
  const Mesh m = parse(data);
  EXPECT_EQ(m.num_elements(), 2u);
  EXPECT_EQ(m.num_nodes(), 4u);  // the shared edge's two corners welded
  EXPECT_EQ(m.points[2].x, 1.0);
  EXPECT_EQ(m.points[2].y, 1.0);
}

TEST(IoStl, AsciiKeywordsInAnyCaseAndSeveralSolids) {
  const std::string text =
      "solid a\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
      "   vertex 1 1 0\n  endloop\n endfacet\nendsolid a\n"
      "SOLID b\r\nFACET NORMAL 0 0 1\r\nOUTER LOOP\r\nVERTEX 0 0 0\r\nVERTEX 1 1 0\r\n"
      "VERTEX 0 1 0\r\nENDLOOP\r\nENDFACET\r\nENDSOLID b\r\n";
  const Mesh m = parse(text);
  EXPECT_EQ(m.num_elements(), 2u);
  EXPECT_EQ(m.num_nodes(), 4u);
}

TEST(IoStl, WeldToleranceIsRelativeToTheBoundingBox) {
  // The second triangle's corner (1, 1) is off by 1e-9 of the unit box: welded by default
  // (1e-7 of the longest side), kept apart with tolerance 0; 1e-3 of the box is never welded.
  for (double shift : {1e-9, 1e-3}) {
    auto tris = std::vector<std::vector<double>>{{0, 0, 0, 1, 0, 0, 1, 1, 0},
                                                 {0, 0, 0, 1 + shift, 1, 0, 0, 1, 0}};
    std::string text = "solid s\n";
    for (const auto& t : tris) {
      text += "facet normal 0 0 1\nouter loop\n";
      for (int c = 0; c < 3; ++c)
        text += "vertex " + std::to_string(t[3 * c]) + " " + std::to_string(t[3 * c + 1]) + " " +
                std::to_string(t[3 * c + 2]) + "\n";
      text += "endloop\nendfacet\n";
    }
    text += "endsolid s\n";
    // std::to_string prints 6 decimals: write the shifted value exactly instead.
    char exact[64];
    std::snprintf(exact, sizeof exact, "%.17g", 1 + shift);
    const std::string rounded = std::to_string(1 + shift);
    const size_t at = text.rfind("vertex " + rounded);
    text.replace(at + 7, rounded.size(), exact);
    StlReadOptions exact_weld;
    exact_weld.weld_tolerance = 0;
    EXPECT_EQ(parse(text, exact_weld).num_nodes(), 5u) << shift;
    EXPECT_EQ(parse(text).num_nodes(), shift < 1e-7 ? 4u : 5u) << shift;
  }
}

TEST(IoStl, DegenerateFacetsAreSkippedAndCounted) {
  auto tris = kTwoTriangles;
  tris.push_back({2, 2, 2, 2, 2, 2, 3, 3, 3});  // two equal corners
  ReadReport report;
  const Mesh m = parse_stl(binary_stl("x", tris), "t.stl", report);
  EXPECT_EQ(m.num_elements(), 2u);
  EXPECT_EQ(m.num_nodes(), 4u);  // no node left over from the skipped facet
  EXPECT_EQ(report.skipped_elements, 1u);
  ASSERT_EQ(report.messages.size(), 1u);
  EXPECT_NE(report.messages[0].find("facet 2"), std::string::npos) << report.messages[0];
}

TEST(IoStl, OnlyTrianglesAndFloatRangeCanBeWritten) {
  TempDir dir;
  EXPECT_THROW(write_mesh(quad_grid(1, 1), dir.file("q.stl")), MeshError);
  Mesh far = triangle_grid(1, 1);
  for (Vec3& p : far.points) p = 1e300 * p;  // beyond float32, and the weld scales with it
  EXPECT_THROW(write_mesh(far, dir.file("far.stl")), MeshError);
  WriteOptions ascii;
  ascii.ascii = true;
  write_mesh(far, dir.file("far-ascii.stl"), ascii);  // ASCII writes doubles
  // Parsed, not read: read_mesh() refuses a mesh that spans 1e300 (tests/io/test_io_scale.cpp).
  ReadReport report;
  const Mesh back = parse_stl(read_text(dir.file("far-ascii.stl")), "far-ascii.stl", report);
  EXPECT_EQ(back.num_elements(), 2u);
  ASSERT_EQ(back.num_nodes(), far.num_nodes());
  for (const Vec3& p : back.points)  // nodes numbered by first use: each is one of the mesh's
    EXPECT_TRUE(std::any_of(far.points.begin(), far.points.end(),
                            [&](const Vec3& q) { return p.x == q.x && p.y == q.y && p.z == q.z; }));
  EXPECT_FALSE(std::filesystem::exists(dir.file("q.stl")));
}

TEST(IoStl, BrokenFilesGiveOneLocatedLine) {
  const std::string good = binary_stl("x", kTwoTriangles);
  struct Case {
    std::string name, data, expect;
  };
  std::string nan_file = good;
  const float nan = std::nanf("");
  std::memcpy(nan_file.data() + 84 + 50 + 12 + 4, &nan, 4);  // facet 1, corner 0, y
  std::string huge_count = good;
  huge_count[83] = '\x7f';
  const std::string quad =
      "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
      "vertex 0 1 0\nendloop\nendfacet\nendsolid q\n";
  const std::string cut = "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0";
  const std::string solid_binary = binary_stl("solid x", kTwoTriangles).substr(0, 150);
  const std::vector<Case> cases = {
      {"truncated binary", good.substr(0, good.size() - 7), "header counts 2 facets (184 bytes)"},
      {"bad count", huge_count, "but the file has 184 bytes"},
      {"short", "abc", "shorter than the 84-byte header"},
      {"nan", nan_file, "facet 1: non-finite coordinate of corner 0"},
      {"quad facet", quad, "t.stl:7: facet 0: has more than 3 vertices (STL facets are triangles)"},
      {"cut ascii", cut, "t.stl:5: "},
      {"no endsolid", quad.substr(0, quad.find("vertex 0 1 0")) + "endloop\nendfacet\n",
       "file ends before 'endsolid'"},
      {"junk keyword", "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvortex 1 0 0\n",
       "t.stl:5: facet 0: expected 'endloop', found 'vortex'"},
      {"ascii nan", "solid q\nfacet normal 0 0 1\nouter loop\nvertex 0 nan 0\n", "t.stl:4: "},
      {"truncated solid binary", solid_binary, "truncated binary STL?"},
  };
  for (const Case& c : cases) {
    const std::string msg = parse_error(c.data);
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.name << ": " << msg;
    EXPECT_EQ(msg.rfind("t.stl:", 0), 0u) << c.name << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << c.name << ": " << msg;
  }
}
