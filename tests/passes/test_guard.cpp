// The shared validity guard (core/passes/guard.h) on hand-built one-rings, with the planar rule
// (strictly convex counter-clockwise) as the element test; the positions of each pull are worked
// out by hand.
#include <gtest/gtest.h>

#include "core/detail/corner_scratch.h"
#include "core/mesh/mesh.h"
#include "core/passes/guard.h"
#include "core/planar/sso.h"

using namespace meshsmooth;

namespace {

// Square [-1, 1]^2 cut into four triangles around a centre node 4; only the centre may move.
Mesh square_fan() {
  Mesh m;
  m.points = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 0}};
  m.add_element({0, 1, 4});
  m.add_element({1, 2, 4});
  m.add_element({2, 3, 4});
  m.add_element({3, 0, 4});
  validate_mesh(m, "square_fan");
  return m;
}

// Planar positions in `at`; constrain() leaves a node where it is put, or (with `on_x_axis`)
// drops it onto y = 0, as a boundary slide would. `flag_node` >= 0 makes that node an extra
// offender in every round, whatever its position.
class Fan final : public GuardedCycle<Vec2> {
 public:
  Fan(const Mesh& mesh, std::vector<Vec2> at) : mesh_(mesh), at(std::move(at)) {}
  bool accepts(size_t e) const override {
    const uint32_t* v = mesh_.element(e);
    CornerScratch p;
    for (int i = 0; i < mesh_.element_size(e); ++i) p[i] = at[v[i]];
    return polygon_is_valid(p, mesh_.element_size(e));
  }
  Vec2 constrain(size_t, Vec2 x, Vec2) const override { return on_x_axis ? Vec2{x.x, 0} : x; }
  void place(size_t node, Vec2 x) override { at[node] = x; }
  GuardExtraOffenders extra_offenders() override {
    if (flag_node < 0) return {};
    flags.assign(mesh_.num_nodes(), 0);
    flags[size_t(flag_node)] = 1;
    return {nullptr, flags.data(), 1};
  }
  void restored_all() override { restores++; }

  std::vector<uint8_t> verdicts() const {
    std::vector<uint8_t> v(mesh_.num_elements());
    for (size_t e = 0; e < v.size(); ++e) v[e] = accepts(e) ? 1 : 0;
    return v;
  }

  const Mesh& mesh_;
  std::vector<Vec2> at;
  bool on_x_axis = false;
  int flag_node = -1;
  std::vector<uint8_t> flags;
  int restores = 0;
};

std::vector<Vec2> corners_and(Vec2 centre) {
  return {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, centre};
}

struct GuardRun {
  GuardReport report;
  std::vector<uint8_t> accepted;
};

GuardRun guard(const Mesh& m, const std::vector<uint8_t>& movable, Fan& fan, int partial_rounds) {
  const std::vector<Vec2> previous = corners_and({0, 0});
  GuardRun run;
  run.accepted = fan.verdicts();
  size_t rejected = 0;
  for (uint8_t a : run.accepted) rejected += a ? 0 : 1;
  GuardBuffers buffers;
  run.report = pull_back_rejected(m, movable, previous, fan.at, run.accepted, rejected,
                                  partial_rounds, fan, buffers);
  return run;
}

const std::vector<uint8_t> kCentreMoves{0, 0, 0, 0, 1};

}  // namespace

// Centre proposed at (3, 0), outside the square: halfway gives 1.5 (still outside, the right
// element inverted), halfway again 0.75 (inside): two rounds, one node reset, all valid.
TEST(Guard, HalfwayPullsUntilValid) {
  const Mesh m = square_fan();
  Fan fan(m, corners_and({3, 0}));
  const GuardRun run = guard(m, kCentreMoves, fan, 2);
  EXPECT_EQ(run.report.rounds, 2);
  EXPECT_EQ(run.report.nodes_reset, 1u);
  EXPECT_EQ(run.report.rejected, 0u);
  EXPECT_EQ(fan.at[4].x, 0.75);
  EXPECT_EQ(fan.at[4].y, 0.0);
  EXPECT_EQ(run.accepted, fan.verdicts());
  for (uint8_t a : run.accepted) EXPECT_EQ(a, 1);
}

// At (5, 0) two halfway rounds leave 1.25, still outside: the third round puts the centre fully
// back. Without halfway rounds the first round does.
TEST(Guard, FullyBackAfterThePartialRounds) {
  const Mesh m = square_fan();
  Fan fan(m, corners_and({5, 0}));
  const GuardRun run = guard(m, kCentreMoves, fan, 2);
  EXPECT_EQ(run.report.rounds, 3);
  EXPECT_EQ(fan.at[4].x, 0.0);
  EXPECT_EQ(run.report.rejected, 0u);

  Fan direct(m, corners_and({0.5, 0.25}));
  direct.at[4] = {3, 3};
  const GuardRun once = guard(m, kCentreMoves, direct, 0);
  EXPECT_EQ(once.report.rounds, 1);
  EXPECT_EQ(direct.at[4].x, 0.0);
  EXPECT_EQ(direct.at[4].y, 0.0);
}

// A pulled node is re-constrained: (3, 2) halfway is (1.5, 1), dropped onto y = 0, then 0.75.
TEST(Guard, PulledNodeIsConstrained) {
  const Mesh m = square_fan();
  Fan fan(m, corners_and({3, 2}));
  fan.on_x_axis = true;
  const GuardRun run = guard(m, kCentreMoves, fan, 2);
  EXPECT_EQ(run.report.rounds, 2);
  EXPECT_EQ(fan.at[4].x, 0.75);
  EXPECT_EQ(fan.at[4].y, 0.0);
}

// A valid proposal is left alone; an invalid one with no movable node cannot be pulled back and
// stays rejected, every node where it was.
TEST(Guard, NothingToPull) {
  const Mesh m = square_fan();
  Fan valid(m, corners_and({0.5, -0.25}));
  const GuardRun ok = guard(m, kCentreMoves, valid, 2);
  EXPECT_EQ(ok.report.rounds, 0);
  EXPECT_EQ(ok.report.nodes_reset, 0u);
  EXPECT_EQ(valid.at[4].x, 0.5);

  Fan fixed(m, corners_and({3, 0}));
  const GuardRun stuck = guard(m, std::vector<uint8_t>(5, 0), fixed, 2);
  EXPECT_EQ(stuck.report.rounds, 0);
  EXPECT_EQ(stuck.report.rejected, 1u);  // (1, 2, 4): the one on the right edge, inverted
  EXPECT_EQ(fixed.at[4].x, 3.0);
}

// An extra offender that no pull resolves: two halfway rounds, one full round, then a full round
// that moves nothing puts every movable node back where the cycle started, once, the node that
// never offended (0) included.
TEST(Guard, UnresolvedExtraOffenderRestoresEverything) {
  const Mesh m = square_fan();
  Fan fan(m, corners_and({0.5, 0.5}));
  fan.at[0] = {-0.9, -1};
  fan.flag_node = 4;
  const GuardRun run = guard(m, {1, 0, 0, 0, 1}, fan, 2);
  EXPECT_EQ(run.report.rounds, 4);
  EXPECT_EQ(fan.restores, 1);
  EXPECT_EQ(run.report.nodes_reset, 2u);
  EXPECT_EQ(fan.at[0].x, -1.0);
  EXPECT_EQ(fan.at[4].x, 0.0);
  EXPECT_EQ(fan.at[4].y, 0.0);
  EXPECT_EQ(run.accepted, fan.verdicts());
}
