// Constraints from an MSH file through `meshsmooth smooth`: --slide-group lets the nodes of a
// physical curve slide along its original polyline (a material interface, a boundary wall), its
// ends and corners fixed; --pin-tags pins by Gmsh node tag, from a list or a file; misuse exits 2
// with one line naming the flag, before the smoothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <map>

#include "core/mesh/physical_group.h"
#include "core/planar/boundary.h"
#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

const std::string kGood = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/good/";

// Runs `meshsmooth smooth ARGS`; its exit code, stderr into `err`.
int smooth(const TempDir& dir, const std::string& args, std::string* err = nullptr) {
  const std::string log = dir.file("stderr.txt");
  const std::string cmd = std::string(MESHSMOOTH_CLI) + " smooth " + args + " 2>" + log;
  const int rc = std::system(cmd.c_str());
  if (err) *err = read_text(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Distance from `p` to the polyline of `edges` (node pairs of `mesh`, at its positions).
double distance_to_edges(Vec2 p, const Mesh& mesh, const std::vector<uint32_t>& edges) {
  double d = 1e300;
  for (size_t j = 0; j + 1 < edges.size(); j += 2)
    d = std::min(d,
                 distance_to_segment(p, xy(mesh.points[edges[j]]), xy(mesh.points[edges[j + 1]])));
  return d;
}

std::vector<uint32_t> edge_nodes(const std::vector<uint32_t>& edges) {
  std::vector<uint32_t> n = edges;
  std::sort(n.begin(), n.end());
  n.erase(std::unique(n.begin(), n.end()), n.end());
  return n;
}

double moved(const Mesh& a, const Mesh& b, size_t i) {
  return norm(xy(a.points[i]) - xy(b.points[i]));
}

}  // namespace

TEST(CliConstraints, SlideGroupKeepsAnInterfaceOnItsPolylineAndHeldItStaysExactly) {
  TempDir dir;
  const std::string in = kGood + "two-material-gmsh41.msh";
  const Mesh before = read_mesh(in);
  const std::vector<uint32_t> edges = physical_group_edges(before, "interface");
  const std::vector<uint32_t> nodes = edge_nodes(edges);
  ASSERT_GT(nodes.size(), 10u);
  // The circle turns by about 22 degrees per node: a corner angle of 30 lets all of it slide.
  ASSERT_EQ(smooth(dir, in + " -o " + dir.file("slid.msh") +
                            " --slide-group interface --corner-angle 30"),
            0);
  ASSERT_EQ(smooth(dir, in + " -o " + dir.file("held.msh")), 0);
  const Mesh slid = read_mesh(dir.file("slid.msh")), held = read_mesh(dir.file("held.msh"));
  size_t slid_nodes = 0;
  for (uint32_t i : nodes) {
    EXPECT_LT(distance_to_edges(xy(slid.points[i]), before, edges), 1e-9) << "node " << i;
    EXPECT_LT(moved(held, before, i), 1e-12) << "node " << i;
    slid_nodes += moved(slid, before, i) > 1e-6;
  }
  EXPECT_GT(slid_nodes, nodes.size() / 2);
  // The rest of the boundary stays fixed.
  Mesh topo = before;
  build_topology(topo);
  for (size_t i = 0; i < topo.num_nodes(); ++i)
    if (topo.boundary[i]) {
      EXPECT_EQ(moved(slid, before, i), 0.0) << "boundary node " << i;
    }
}

TEST(CliConstraints, SlideGroupOnABoundaryWallSlidesAlongItWithItsEndsFixed) {
  TempDir dir;
  const std::string in = kGood + "two-material-gmsh22.msh";
  const Mesh before = read_mesh(in);
  const std::vector<uint32_t> edges = physical_group_edges(before, "wall");
  ASSERT_EQ(smooth(dir, in + " -o " + dir.file("o.msh") + " --slide-group 1"), 0);  // by tag
  const Mesh after = read_mesh(dir.file("o.msh"));
  // The wall is the side x = 0 from (0, 1) to (0, 0): its nodes stay on it, its ends where they
  // were, and its inner nodes move along it.
  std::map<uint32_t, int> degree;
  for (uint32_t n : edges) ++degree[n];
  size_t slid = 0;
  for (const auto& [n, d] : degree) {
    EXPECT_EQ(after.points[n].x, 0.0) << "node " << n;
    EXPECT_GE(after.points[n].y, 0.0);
    EXPECT_LE(after.points[n].y, 1.0);
    if (d == 1) {
      EXPECT_EQ(moved(after, before, n), 0.0) << "end node " << n;
    }
    slid += moved(after, before, n) > 1e-6;
  }
  EXPECT_GT(slid, 0u);
}

TEST(CliConstraints, PinTagsPinByGmshTagFromAListOrAFile) {
  TempDir dir;
  const std::string in = kGood + "two-material-gmsh41.msh";
  const Mesh before = read_mesh(in);
  ASSERT_EQ(smooth(dir, in + " -o " + dir.file("free.msh")), 0);
  const Mesh free = read_mesh(dir.file("free.msh"));
  // Three nodes that move when free, by tag.
  std::vector<int64_t> tags;
  std::vector<size_t> ids;
  for (size_t i = 0; i < before.num_nodes() && tags.size() < 3; ++i)
    if (moved(free, before, i) > 1e-3) tags.push_back(before.node_tags[i]), ids.push_back(i);
  ASSERT_EQ(tags.size(), 3u);
  write_text(dir.file("pins.txt"), "# pinned by tag\n" + std::to_string(tags[0]) + "\n  " +
                                       std::to_string(tags[1]) + "  # a comment\n\n" +
                                       std::to_string(tags[2]) + "\n");
  const std::string list =
      std::to_string(tags[0]) + "," + std::to_string(tags[1]) + ", " + std::to_string(tags[2]);
  for (const std::string& arg : {"'" + list + "'", dir.file("pins.txt")}) {
    SCOPED_TRACE(arg);
    ASSERT_EQ(smooth(dir, in + " -o " + dir.file("p.msh") + " --pin-tags " + arg), 0);
    const Mesh pinned = read_mesh(dir.file("p.msh"));
    for (size_t i : ids) EXPECT_EQ(moved(pinned, before, i), 0.0) << "node " << i;
  }
}

TEST(CliConstraints, SparseTagsAreTagsNotFileOrder) {
  // sparse-v41.msh tags its nodes 101..104, 205..208, 999: tag 102 is the second node.
  TempDir dir;
  const std::string in = kGood + "sparse-v41.msh";
  const Mesh m = read_mesh(in);
  ASSERT_EQ(m.node_tags[1], 102);
  std::string err;
  EXPECT_EQ(smooth(dir, in + " -o " + dir.file("o.msh") + " --pin-tags 102,999", &err), 0) << err;
  EXPECT_EQ(smooth(dir, in + " -o " + dir.file("o.msh") + " --pin-tags 2", &err), 2);
  EXPECT_NE(err.find("--pin-tags: node tag 2 is not in the mesh (its tags run from 101 to 999)"),
            std::string::npos)
      << err;
}

TEST(CliConstraints, MisuseExitsTwoWithOneLineNamingTheFlag) {
  TempDir dir;
  const std::string msh = kGood + "two-material-gmsh41.msh", out = " -o " + dir.file("o.msh");
  write_text(dir.file("bad-tags.txt"), "12\nseven\n");
  write_text(dir.file("broken.msh"), "$MeshFormat\n9.9 0 8\n");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {msh + out + " --slide-group matrix", "'matrix' has no line element: only physical curves"},
      {msh + out + " --slide-group roof", "--slide-group: no physical group 'roof'"},
      {msh + out + " --slide-group wall --method laplace", "only the sso method slides"},
      {msh + out + " --pin-tags 100000", "node tag 100000 is not in the mesh"},
      {msh + out + " --pin-tags " + dir.file("bad-tags.txt"), "bad-tags.txt:2: not a node tag"},
      {kGood + "polygons.obj -o " + dir.file("o.obj") + " --pin-tags 3", "has no node tags"},
      // Checked before the input is read: the broken input is never reached.
      {dir.file("broken.msh") + out + " --pin-tags " + dir.file("none.txt"), "none.txt"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    std::string err;
    EXPECT_EQ(smooth(dir, c.args, &err), 2);
    EXPECT_NE(err.find(c.message), std::string::npos) << err;
    // One line of error (the loader's notes about unsmoothed elements come before it).
    const size_t last = err.rfind("meshsmooth: ");
    EXPECT_EQ(err.find('\n', last), err.size() - 1) << err;
  }
}
