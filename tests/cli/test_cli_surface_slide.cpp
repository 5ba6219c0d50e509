// --slide-group on a surface mesh (issue 14): a physical curve across a curved surface (a seam
// row of a height field, given as MSH line elements) keeps its nodes on its original polyline in
// space while they slide along it; without the flag they leave it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>

#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

constexpr int kN = 10;  // kN x kN squares, each two triangles
constexpr int kSeamRow = 5;

double height(double x, double y) {
  return 0.8 * std::sin(0.45 * x) * std::cos(0.35 * y);
}

// The height field, its interior nodes pushed off the regular grid (the seam's along the seam
// only, so the seam stays the grid row), and the seam row as line elements of physical curve 7
// "seam".
Mesh seamed_surface() {
  Mesh m;
  for (int j = 0; j <= kN; ++j)
    for (int i = 0; i <= kN; ++i) {
      double x = i, y = j;
      if (i > 0 && i < kN && j > 0 && j < kN) {
        x += 0.3 * std::sin(1.7 * (i + 11 * j));
        if (j != kSeamRow) y += 0.3 * std::cos(2.3 * (i + 7 * j));
      }
      m.points.push_back({x, y, height(x, y)});
    }
  auto node = [](int i, int j) { return uint32_t(j * (kN + 1) + i); };
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      m.add_element({node(i, j), node(i + 1, j), node(i + 1, j + 1)});
      m.add_element({node(i, j), node(i + 1, j + 1), node(i, j + 1)});
    }
  m.elem_physical.assign(m.num_elements(), 1);
  m.elem_entity.assign(m.num_elements(), 1);
  m.msh.physical_names = {{1, 7, "seam"}, {2, 1, "skin"}};
  for (int i = 0; i < kN; ++i) {
    m.msh.other_types.push_back(1);  // a 2-node line
    m.msh.other_tags.push_back(1000 + i);
    m.msh.other_physical.push_back(7);
    m.msh.other_entity.push_back(10);
    m.msh.other_nodes.insert(m.msh.other_nodes.end(), {node(i, kSeamRow), node(i + 1, kSeamRow)});
    m.msh.other_offsets.push_back(uint32_t(m.msh.other_nodes.size()));
  }
  return m;
}

double distance_to_segment_3d(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
  return norm(p - (a + ab * t));
}

// Distance from `p` to the seam's polyline at the positions of `m`.
double distance_to_seam(Vec3 p, const Mesh& m) {
  double d = 1e300;
  const std::vector<uint32_t>& v = m.msh.other_nodes;
  for (size_t k = 0; k + 1 < v.size(); k += 2)
    d = std::min(d, distance_to_segment_3d(p, m.points[v[k]], m.points[v[k + 1]]));
  return d;
}

int smooth(const std::string& args) {
  const std::string cmd = std::string(MESHSMOOTH_CLI) + " smooth " + args + " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace

TEST(CliSurfaceSlide, SlideGroupKeepsASeamAcrossASurfaceOnItsPolyline) {
  TempDir dir;
  const Mesh before = seamed_surface();
  const std::string in = dir.file("seamed.msh");
  write_mesh(before, in);
  ASSERT_EQ(read_mesh(in).dim, 3);  // smoothed as a surface
  ASSERT_EQ(smooth(in + " -o " + dir.file("slid.msh") + " --slide-group seam"), 0);
  ASSERT_EQ(smooth(in + " -o " + dir.file("free.msh")), 0);
  const Mesh slid = read_mesh(dir.file("slid.msh")), free = read_mesh(dir.file("free.msh"));
  double worst = 0, worst_free = 0;
  size_t moved = 0;
  for (int i = 0; i <= kN; ++i) {
    const uint32_t n = uint32_t(kSeamRow * (kN + 1) + i);
    worst = std::max(worst, distance_to_seam(slid.points[n], before));
    worst_free = std::max(worst_free, distance_to_seam(free.points[n], before));
    moved += norm(slid.points[n] - before.points[n]) > 1e-3;
    if (i == 0 || i == kN) {  // the seam's ends, on the fixed boundary
      EXPECT_EQ(norm(slid.points[n] - before.points[n]), 0.0) << "end node " << n;
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(moved, 3u);         // they slid along the seam
  EXPECT_GT(worst_free, 1e-3);  // held by nothing else: without the flag they leave it
}
