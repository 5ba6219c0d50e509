// Attributes through `meshsmooth smooth`: colours and UVs come back unchanged on every node,
// normals unchanged where a node did not move and fresh where it did, and a big-endian PLY comes
// back big-endian.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>

#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

// A 5x5 triangle grid in z = 0 with its interior nodes pushed off the regular positions (so the
// smoother moves them), and every attribute set; normals tilted, so a fresh one is told apart.
Mesh attributed_plate() {
  Mesh m = triangle_grid(5, 5);
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    Vec3& p = m.points[i];
    p = {double(i % 6), double(i / 6), 0.0};
    const bool interior = i % 6 != 0 && i % 6 != 5 && i / 6 != 0 && i / 6 != 5;
    if (interior) p = p + Vec3{0.3 * std::sin(1.7 * double(i)), 0.3 * std::cos(2.3 * double(i)), 0};
    m.node_normals.push_back({0.25, -0.5, 1.0});
    m.node_uvs.push_back({awkward(0, int(i)) / 9, awkward(1, int(i)) / 13});
    for (int c = 0; c < 4; ++c) m.node_colors.push_back(uint8_t((53 * i + 29 * size_t(c)) % 256));
  }
  for (size_t e = 0; e < m.num_elements(); ++e)
    for (int c = 0; c < 4; ++c) m.elem_colors.push_back(uint8_t((11 * e + 71 * size_t(c)) % 256));
  return m;
}

int smooth(const std::string& in, const std::string& out) {
  const std::string cmd =
      std::string(MESHSMOOTH_CLI) + " smooth " + in + " -o " + out + " 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(CliAttributes, SmoothKeepsColoursAndUvsAndRefreshesMovedNormals) {
  TempDir dir;
  const Mesh in = attributed_plate();
  WriteOptions big;
  big.big_endian = true;
  for (const std::string name : {"plate.ply", "plate.off"}) {
    SCOPED_TRACE(name);
    write_mesh(in, dir.file(name), big);
    const std::string out = dir.file("smooth-" + name);
    ASSERT_EQ(smooth(dir.file(name), out), 0);
    const Mesh back = read_mesh(out);
    ASSERT_EQ(back.num_nodes(), in.num_nodes());
    EXPECT_EQ(back.node_colors, in.node_colors);
    EXPECT_EQ(back.elem_colors, in.elem_colors);
    ASSERT_EQ(back.node_uvs.size(), in.node_uvs.size());
    ASSERT_EQ(back.node_normals.size(), in.node_normals.size());
    size_t moved = 0;
    for (size_t i = 0; i < in.num_nodes(); ++i) {
      EXPECT_EQ(back.node_uvs[i].x, in.node_uvs[i].x) << i;
      EXPECT_EQ(back.node_uvs[i].y, in.node_uvs[i].y) << i;
      const Vec3 p = back.points[i], q = in.points[i], n = back.node_normals[i];
      const bool still = p.x == q.x && p.y == q.y && p.z == q.z;
      moved += !still;
      // A planar counter-clockwise mesh in z = 0: every fresh normal is exactly +z (the file's
      // sense: its normals have z > 0); an unmoved node keeps the file's tilted one.
      const Vec3 expect = still ? in.node_normals[i] : Vec3{0, 0, 1};
      EXPECT_TRUE(n.x == expect.x && n.y == expect.y && n.z == expect.z)
          << i << ": " << n.x << " " << n.y << " " << n.z;
    }
    EXPECT_GE(moved, 10u);  // the 16 interior nodes were pushed off; the boundary is fixed
  }
  const std::string header = read_text(dir.file("smooth-plate.ply")).substr(0, 40);
  EXPECT_NE(header.find("format binary_big_endian"), std::string::npos) << header;
}
