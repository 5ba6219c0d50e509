// Material interfaces are internal boundaries (issue 14): nodes between elements of different
// physical groups are found, and the Smoother holds them where they were loaded by default, in
// every boundary mode and through the reordering large meshes get, on the two-material plate
// Gmsh wrote from tests/data/two-material.geo (an inclusion of radius 0.3 about (0.5, 0.5)).
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/io.h"
#include "core/mesh/material_interface.h"
#include "core/mesh/reorder.h"
#include "core/smoother/smoother.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

const std::string kGood = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/good/";

bool on_circle(const Vec3& p) {
  return std::fabs(std::hypot(p.x - 0.5, p.y - 0.5) - 0.3) < 1e-9;
}

double largest_interface_move(const Mesh& before, const Mesh& after) {
  double most = 0;
  for (size_t i = 0; i < before.num_nodes(); ++i)
    if (on_circle(before.points[i]))
      most = std::max(most, std::hypot(after.points[i].x - before.points[i].x,
                                       after.points[i].y - before.points[i].y));
  return most;
}

TEST(MaterialInterface, NodesBetweenGroupsAreTheSharedColumn) {
  // 4 x 2 quads, the left two columns in group 1, the right two in group 2: the interface is the
  // grid line x = 2, nodes (2, 0), (2, 1), (2, 2).
  Mesh m =
      testing::grid_mesh({4, 2, testing::GridCells::Quads, 0.0, 1, testing::GridLayout::UnitCells});
  for (size_t e = 0; e < m.num_elements(); ++e) m.elem_physical.push_back(e % 4 < 2 ? 1 : 2);
  const std::vector<uint8_t> flags = material_interface_nodes(m);
  for (size_t i = 0; i < m.num_nodes(); ++i) EXPECT_EQ(flags[i], i % 5 == 2 ? 1 : 0) << i;
  m.elem_physical.assign(m.num_elements(), 7);  // one group: no interface
  for (uint8_t f : material_interface_nodes(m)) EXPECT_EQ(f, 0);
}

TEST(MaterialInterface, TwoMaterialPlateInterfaceIsTheInclusionCircle) {
  const Mesh m = read_mesh(kGood + "two-material-gmsh41.msh");
  const std::vector<uint8_t> flags = material_interface_nodes(m);
  size_t count = 0;
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    EXPECT_EQ(flags[i] != 0, on_circle(m.points[i])) << "node " << i;
    count += flags[i];
  }
  EXPECT_GT(count, 8u);
}

TEST(MaterialInterface, DefaultSmoothHoldsInterfaceNodesInEveryBoundaryMode) {
  for (const char* file : {"two-material-gmsh41.msh", "two-material-gmsh22-binary.msh"})
    for (BoundaryMode mode : {BoundaryMode::Fixed, BoundaryMode::Slide}) {
      SCOPED_TRACE(std::string(file) + " " + boundary_name(mode));
      const Mesh loaded = read_mesh(kGood + file);
      SmoothOptions o;
      o.boundary.mode = mode;
      Smoother s(loaded, o);
      s.run();
      EXPECT_LE(largest_interface_move(loaded, s.mesh()), 1e-12);
    }
}

TEST(MaterialInterface, InterfaceNodesMoveOnlyWhenAskedAndStayHeldWhenReordered) {
  const Mesh loaded = read_mesh(kGood + "two-material-gmsh41.msh");
  SmoothOptions o;
  o.boundary.hold_interfaces = false;
  Smoother free(loaded, o);
  free.run();
  EXPECT_GT(largest_interface_move(loaded, free.mesh()), 1e-3);  // so the held test can fail

  // Large meshes are smoothed renumbered (core/mesh/reorder.h): the groups go along.
  const Reordering order = spatial_order(loaded);
  Smoother held(apply_order(loaded, order), SmoothOptions{});
  held.run();
  Mesh back = loaded;
  restore_positions(held.mesh(), order, back);
  EXPECT_LE(largest_interface_move(loaded, back), 1e-12);
}

}  // namespace
}  // namespace meshsmooth
