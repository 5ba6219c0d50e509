// UserOrderSmoother: a mesh smoothed renumbered comes back in the caller's numbering: its pins
// where they were, its qualities and worst elements those of the caller's elements.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/mesh/error.h"
#include "core/quality/stats.h"
#include "core/smoother/user_order.h"
#include "generate/generate.h"

namespace meshsmooth {
namespace {

Mesh mixed_mesh() {
  MixedOptions mo;
  mo.target_elements = 600;
  mo.target_mean = 0.5;
  return generate_mixed(mo).mesh;
}

TEST(UserOrderSmoother, RenumberedRunComesBackInTheUsersNumbering) {
  const Mesh start = mixed_mesh();
  SmoothOptions o;
  o.keep_history = false;
  o.stop.cycles = 5;
  o.boundary.pins = {7, 123, 301};
  UserOrderSmoother engine(start, o, ReorderMode::On);
  ASSERT_TRUE(engine.reordered());
  engine.smoother().run();
  const Mesh& user = engine.user_mesh();
  ASSERT_EQ(user.num_nodes(), start.num_nodes());
  ASSERT_EQ(user.elem_nodes, start.elem_nodes);  // the caller's elements, in the caller's order
  for (uint32_t pin : o.boundary.pins) {
    EXPECT_EQ(user.points[pin].x, start.points[pin].x);
    EXPECT_EQ(user.points[pin].y, start.points[pin].y);
  }
  size_t moved = 0;
  for (size_t i = 0; i < start.num_nodes(); ++i)
    moved += user.points[i].x != start.points[i].x || user.points[i].y != start.points[i].y;
  EXPECT_GT(moved, start.num_nodes() / 2);
  const std::vector<double> q = engine.qualities();
  EXPECT_EQ(q, element_qualities(user, o.metric));
  const std::vector<WorstElement> worst = engine.explain_worst(3);
  ASSERT_EQ(worst.size(), 3u);
  const auto lowest = std::min_element(q.begin(), q.end());
  EXPECT_EQ(worst[0].element, uint32_t(lowest - q.begin()));
  EXPECT_EQ(worst[0].quality, *lowest);
  std::vector<uint32_t> corners(
      user.element(worst[0].element),
      user.element(worst[0].element) + user.element_size(worst[0].element));
  EXPECT_EQ(worst[0].nodes, corners);
  const Vec3 node5 = user.points[5];
  const Mesh taken = engine.take_user_mesh();  // `user` is given away with it
  ASSERT_EQ(taken.points.size(), start.num_nodes());
  EXPECT_EQ(taken.points[5].x, node5.x);
  EXPECT_EQ(taken.points[5].y, node5.y);
}

TEST(UserOrderSmoother, AutoRenumbersOnlyLargePlanarMeshesAndTakesWithoutReorder) {
  const Mesh start = mixed_mesh();
  SmoothOptions o;
  o.keep_history = false;
  o.stop.cycles = 2;
  UserOrderSmoother engine(start, o, ReorderMode::Auto);
  EXPECT_FALSE(engine.reordered());  // 600 elements, below kReorderAutoElements
  engine.smoother().run();
  const std::vector<Vec3> smoothed = engine.user_mesh().points;
  const std::vector<Vec3> taken = engine.take_user_mesh().points;
  ASSERT_EQ(taken.size(), smoothed.size());
  for (size_t i = 0; i < taken.size(); ++i) {
    EXPECT_EQ(taken[i].x, smoothed[i].x);
    EXPECT_EQ(taken[i].y, smoothed[i].y);
  }
}

TEST(UserOrderSmoother, ReorderModeRefusesOtherWords) {
  EXPECT_EQ(reorder_mode("on", "--reorder"), ReorderMode::On);
  EXPECT_EQ(reorder_mode("off", "--reorder"), ReorderMode::Off);
  EXPECT_EQ(reorder_mode("auto", "--reorder"), ReorderMode::Auto);
  try {
    reorder_mode("yes", "--reorder");
    FAIL() << "no error";
  } catch (const MeshError& e) {
    EXPECT_STREQ(e.what(), "--reorder: 'yes' is not one of auto | on | off");
  }
}

}  // namespace
}  // namespace meshsmooth
