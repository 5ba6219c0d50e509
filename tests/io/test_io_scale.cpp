// Extreme scales (issue 15): a mesh whose extent leaves the range where areas and qualities hold
// in doubles is refused on reading with one line naming the file (planar beyond 1e120 or below
// 1e-120, surfaces beyond 1e+-70), never judged all inverted; inside the range it loads as it is,
// bit for bit, and `compare` prints a positive reference length.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <cstring>

#include "generate/generate_surface.h"
#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

Mesh scaled(const Mesh& m, double s) {
  Mesh out = m;
  for (Vec3& p : out.points) p = {p.x * s, p.y * s, p.z * s};
  return out;
}

Mesh sphere() {
  NoisySphereOptions o;
  o.subdivisions = 2;
  return generate_noisy_sphere(o).mesh;
}

std::string refusal(const std::string& path) {
  try {
    read_mesh(path);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(IoScale, MeshesOutOfRangeAreRefusedWithOneLineNamingTheFile) {
  TempDir dir;
  const struct {
    Mesh mesh;
    double scale;
  } cases[] = {{quad_grid(6, 5), 1e160}, {quad_grid(6, 5), 1e-200}, {sphere(), 1e80},
               {sphere(), 1e-80},        {sphere(), 1e130},         {quad_grid(3, 2), 1e300}};
  for (const auto& c : cases) {
    const std::string path = dir.file("far.obj");
    write_mesh(scaled(c.mesh, c.scale), path);
    const std::string msg = refusal(path);
    SCOPED_TRACE(std::to_string(c.scale));
    EXPECT_EQ(msg.rfind(path + ": the mesh spans ", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.scale > 1 ? "overflow" : "underflow"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(IoScale, MeshesInRangeLoadBitForBitAsPlanarOrSurface) {
  TempDir dir;
  const struct {
    Mesh mesh;
    double scale;
    int dim;
  } cases[] = {{quad_grid(6, 5), 1e100, 2}, {quad_grid(6, 5), 1e-100, 2}, {quad_grid(6, 5), 1, 2},
               {sphere(), 1e60, 3},         {sphere(), 1e-60, 3},         {sphere(), 1, 3}};
  for (const auto& c : cases) {
    SCOPED_TRACE(std::to_string(c.scale));
    const Mesh m = scaled(c.mesh, c.scale);
    WriteOptions o;
    o.binary = true;  // PLY doubles, bit for bit
    write_mesh(m, dir.file("m.ply"), o);
    ReadReport report;
    const Mesh back = read_mesh(dir.file("m.ply"), &report);
    EXPECT_EQ(back.dim, c.dim);
    EXPECT_EQ(report.validation.inverted_elements, 0u);
    ASSERT_EQ(back.num_nodes(), m.num_nodes());
    EXPECT_EQ(std::memcmp(back.points.data(), m.points.data(), m.num_nodes() * sizeof(Vec3)), 0);
  }
}

TEST(IoScale, CompareRefusesOutOfRangeAndPrintsAPositiveReferenceLengthInRange) {
  TempDir dir;
  for (double s : {1e160, 1e-200, 1e-100}) {
    SCOPED_TRACE(std::to_string(s));
    const std::string path = dir.file("m.obj"), out = dir.file("out.txt");
    write_mesh(scaled(quad_grid(6, 5), s), path);
    const std::string cmd =
        std::string(MESHSMOOTH_CLI) + " compare " + path + " " + path + " >" + out + " 2>&1";
    const int rc = std::system(cmd.c_str());
    const std::string text = read_text(out);
    ASSERT_TRUE(WIFEXITED(rc));
    const size_t at = text.find("mean edge length ");
    if (s != 1e-100) {
      EXPECT_EQ(WEXITSTATUS(rc), 2) << text;
      EXPECT_EQ(at, std::string::npos) << text;
      EXPECT_NE(text.find(path + ": the mesh spans"), std::string::npos) << text;
    } else {
      ASSERT_EQ(WEXITSTATUS(rc), 0) << text;
      ASSERT_NE(at, std::string::npos) << text;
      EXPECT_GT(std::strtod(text.c_str() + at + 17, nullptr), 0.0) << text;
    }
  }
}
