// The eight-lane triangle kernels (core/planar/detail/triangle_lanes.h) against the scalar ones,
// bit for bit: random triangles over twelve orders of magnitude in both orientations, degenerate
// ones, and the whole cycle on meshes where some blocks of eight are triangles and some are not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "core/planar/detail/sso_triangle.h"
#include "core/planar/detail/triangle_lanes.h"
#include "core/planar/sso.h"
#include "core/quality/quality.h"
#include "core/quality/stats.h"
#include "core/smoother/smoother.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Eight n-gons as the kernels read them: packed positions (stride 2) or mesh points (stride 3),
// with their corners numbered out of order, as in a mesh.
template <int n>
struct LaneInput {
  std::vector<Vec2> positions;
  std::vector<Vec3> points;
  uint32_t nodes[n * kTriangleLanes];
  explicit LaneInput(const Vec2 (*poly)[n]) {
    constexpr int count = n * kTriangleLanes;
    positions.resize(count);
    points.resize(count);
    for (int k = 0; k < count; ++k) {
      const uint32_t node = uint32_t((k * 5 + 3) % count);  // 5 is prime to 24 and 32
      nodes[k] = node;
      positions[node] = poly[k / n][k % n];
      points[node] = {poly[k / n][k % n].x, poly[k / n][k % n].y, 7.0};
    }
  }
  LaneCorners packed() const { return {&positions[0].x, 2, nodes}; }
  LaneCorners from_points() const { return {&points[0].x, 3, nodes}; }
};

// Where a lane kernel puts the shrunk corners: corner i of lane l at corner[n * l + i], and one
// guard entry after them that no kernel may write.
template <int n>
struct LaneSink {
  static constexpr int kCount = n * kTriangleLanes;
  Vec2 corner[kCount + 1] = {};
  LaneSink() { corner[kCount] = {12345.0, 54321.0}; }
  Vec2* place = corner;
  Vec2 at(int l, int i) const { return corner[n * l + i]; }
  bool guard_intact() const { return corner[kCount].x == 12345.0 && corner[kCount].y == 54321.0; }
};

using TriangleKernel = void (*)(const LaneCorners&, double, LaneOutput, double*, double*, uint8_t*);

// The implementations behind sso_deform_triangle_lanes that this CPU can run, by name.
std::vector<std::pair<const char*, TriangleKernel>> triangle_kernels() {
  std::vector<std::pair<const char*, TriangleKernel>> k = {
      {"dispatched",
       [](const LaneCorners& in, double sigma, LaneOutput out, double* qb, double* qa,
          uint8_t* valid) { sso_deform_triangle_lanes(in, sigma, out, qb, qa, valid); }},
      {"portable", detail::sso_deform_triangle_lanes_portable},
      // The pair kernel, on the block and on the block with its lanes in reverse order: the
      // second block's lane l must be the first's lane 7 - l.
      {"pair", [](const LaneCorners& in, double sigma, LaneOutput out, double* qb, double* qa,
                  uint8_t* valid) {
         uint32_t reversed_nodes[3 * kTriangleLanes];
         for (int l = 0; l < kTriangleLanes; ++l)
           for (int i = 0; i < 3; ++i)
             reversed_nodes[3 * l + i] = in.nodes[3 * (kTriangleLanes - 1 - l) + i];
         LaneCorners reversed = in;
         reversed.nodes = reversed_nodes;
         LaneSink<3> twin;
         double twin_qb[kTriangleLanes], twin_qa[kTriangleLanes];
         uint8_t twin_valid[kTriangleLanes];
         const LaneBlock pair[2] = {
             {in, out, qb, qa, valid},
             {reversed, twin.place, twin_qb, qa ? twin_qa : nullptr, valid ? twin_valid : nullptr}};
         sso_deform_triangle_lane_pair(pair, sigma);
         for (int l = 0; l < kTriangleLanes; ++l) {
           const int r = kTriangleLanes - 1 - l;
           for (int i = 0; i < 3; ++i)
             EXPECT_EQ(std::memcmp(&out[3 * l + i], &twin.place[3 * r + i], sizeof(Vec2)), 0) << l;
           EXPECT_TRUE(same_bits(qb[l], twin_qb[r])) << l;
           if (qa) {
             EXPECT_TRUE(same_bits(qa[l], twin_qa[r])) << l;
           }
           if (valid) {
             EXPECT_EQ(valid[l], twin_valid[r]) << l;
           }
         }
       }}};
#if MS_TRIANGLE_LANES_AVX512
  if (detail::cpu_has_avx512_lanes())
    k.push_back({"avx512", [](const LaneCorners& in, double sigma, LaneOutput out, double* qb,
                              double* qa, uint8_t* valid) {
                   detail::sso_deform_triangle_lanes_avx512({in, out, qb, qa, valid}, sigma);
                 }});
#endif
  return k;
}

void expect_lanes_match(const Vec2 (*tri)[3], double sigma, TriangleKernel kernel) {
  const LaneInput<3> input(tri);
  LaneSink<3> out, out_points;
  double qb[kTriangleLanes], qa[kTriangleLanes], quality[kTriangleLanes];
  double qb_points[kTriangleLanes], quality_points[kTriangleLanes];
  uint8_t valid[kTriangleLanes], deform_valid[kTriangleLanes], valid_points[kTriangleLanes];
  kernel(input.packed(), sigma, out.place, qb, qa, deform_valid);
  check_triangle_lanes(input.packed(), valid, quality);
  // The same corners read from mesh points (stride 3) give the same bits.
  kernel(input.from_points(), sigma, out_points.place, qb_points, nullptr, nullptr);
  check_triangle_lanes(input.from_points(), valid_points, quality_points);
  EXPECT_EQ(std::memcmp(out.corner, out_points.corner, sizeof out.corner), 0);
  EXPECT_TRUE(out.guard_intact() && out_points.guard_intact());
  EXPECT_EQ(std::memcmp(qb, qb_points, sizeof qb), 0);
  EXPECT_EQ(std::memcmp(quality, quality_points, sizeof quality), 0);
  EXPECT_EQ(std::memcmp(valid, valid_points, sizeof valid), 0);
  for (int l = 0; l < kTriangleLanes; ++l) {
    Vec2 shrunk[3];
    double q_before = 0, q_after = 0;
    sso_deform_triangle(tri[l], sigma, shrunk, &q_before, &q_after);
    EXPECT_TRUE(same_bits(qb[l], q_before)) << l << ": " << qb[l] << " vs " << q_before;
    EXPECT_TRUE(same_bits(qa[l], q_after)) << l << ": " << qa[l] << " vs " << q_after;
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(same_bits(out.at(l, i).x, shrunk[i].x)) << l << " corner " << i;
      EXPECT_TRUE(same_bits(out.at(l, i).y, shrunk[i].y)) << l << " corner " << i;
    }
    EXPECT_EQ(valid[l], polygon_is_valid(tri[l], 3) ? 1 : 0) << l;
    EXPECT_EQ(deform_valid[l], valid[l]) << l;
    const double rr = radius_ratio(tri[l][0], tri[l][1], tri[l][2]);
    EXPECT_TRUE(same_bits(quality[l], rr)) << l << ": " << quality[l] << " vs " << rr;
    EXPECT_TRUE(same_bits(qb[l], rr)) << l;  // the deform's q_before serves as the check's
  }
}

// Runs the deform kernels (every implementation) and the check kernel on eight triangles and
// compares every output with the scalar kernels.
void expect_lanes_match(const Vec2 (*tri)[3], double sigma) {
  for (const auto& [name, kernel] : triangle_kernels()) {
    SCOPED_TRACE(name);
    expect_lanes_match(tri, sigma, kernel);
  }
}

TEST(TriangleLanes, BitIdenticalToScalarKernelsOnRandomTriangles) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), scale(-6.0, 6.0);
  Vec2 tri[kTriangleLanes][3];
  for (int t = 0; t < 4000; ++t) {
    for (auto& p : tri) {
      const double s = std::pow(10.0, scale(rng));
      for (Vec2& c : p) c = {s * u(rng), s * u(rng)};
    }
    expect_lanes_match(tri, t % 3 == 0 ? 1.0 : 2.0);
  }
}

TEST(TriangleLanes, BitIdenticalOnDegenerateTriangles) {
  const double inf = std::numeric_limits<double>::infinity();
  const Vec2 tri[2][kTriangleLanes][3] = {
      {
          {{0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2}},  // regular: a fixed point
          {{0, 0}, {1, 0}, {2, 0}},                     // collinear
          {{0, 0}, {0, 0}, {1, 1}},                     // two corners coincide
          {{3, 3}, {3, 3}, {3, 3}},                     // a point: kept as it is
          {{0, 0}, {1, 0}, {0.5, 1e-12}},               // cap
          {{0, 0}, {1e-9, 0}, {0.5, 1}},                // needle
          {{-0.0, 0}, {1, -0.0}, {0, 1}},               // signed zeros
          {{0, 0}, {0, 1}, {1, 0}},                     // clockwise
      },
      {
          {{0, 0}, {inf, 0}, {0, 1}},                  // overflow: NaN quality scores -1
          {{-0.0, -0.0}, {-0.0, -0.0}, {-0.0, -0.0}},  // a signed-zero point
          {{1e300, 0}, {-1e300, 0}, {0, 1e300}},       // side lengths overflow
          {{1e-300, 0}, {0, 1e-300}, {0, 0}},          // side lengths underflow
          {{0, 0}, {1, 1e-300}, {2, 0}},               // flat by a hair
          {{5, 5}, {5, 5}, {5, 6}},                    // repeated corner
          {{0, 0}, {2, 0}, {1, 1e8}},                  // tall needle
          {{0, 0}, {1, 0}, {0, 1}},                    // right isosceles
      }};
  for (const auto& block : tri) expect_lanes_match(block, 2.0);
}

// The quadrilateral lanes against sso_deform(p, 4, MeanRatio, MeanRatio), mean_ratio and
// polygon_is_valid: convex, non-convex, inverted, bow-tie and degenerate quadrilaterals.
void expect_quad_lanes_match(const Vec2 (*quad)[4], double sigma) {
  const LaneInput<4> input(quad);
  LaneSink<4> out, out_points;
  double qb[kTriangleLanes], qa[kTriangleLanes], qb_points[kTriangleLanes];
  uint8_t valid[kTriangleLanes];
  sso_deform_quad_lanes(input.packed(), sigma, out.place, qb, qa, valid);
  sso_deform_quad_lanes(input.from_points(), sigma, out_points.place, qb_points, nullptr);
  EXPECT_EQ(std::memcmp(out.corner, out_points.corner, sizeof out.corner), 0);
  EXPECT_TRUE(out.guard_intact() && out_points.guard_intact());
  EXPECT_EQ(std::memcmp(qb, qb_points, sizeof qb), 0);
  for (int l = 0; l < kTriangleLanes; ++l) {
    Vec2 shrunk[4];
    const SsoFactors f =
        sso_deform(quad[l], 4, Metric::MeanRatio, Metric::MeanRatio, sigma, shrunk);
    EXPECT_TRUE(same_bits(qb[l], f.q_before)) << l << ": " << qb[l] << " vs " << f.q_before;
    EXPECT_TRUE(same_bits(qb[l], mean_ratio(quad[l], 4))) << l;
    EXPECT_TRUE(same_bits(qa[l], f.q_after)) << l << ": " << qa[l] << " vs " << f.q_after;
    for (int i = 0; i < 4; ++i) {
      EXPECT_TRUE(same_bits(out.at(l, i).x, shrunk[i].x)) << l << " corner " << i;
      EXPECT_TRUE(same_bits(out.at(l, i).y, shrunk[i].y)) << l << " corner " << i;
    }
    EXPECT_EQ(valid[l], polygon_is_valid(quad[l], 4) ? 1 : 0) << l;
  }
}

TEST(TriangleLanes, QuadLanesBitIdenticalToScalarKernels) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), scale(-6.0, 6.0), jitter(-0.45, 0.45);
  Vec2 quad[kTriangleLanes][4];
  for (int t = 0; t < 3000; ++t) {
    for (auto& p : quad) {
      const double s = std::pow(10.0, scale(rng));
      if (t % 2) {  // a jittered square: mostly convex, sometimes not
        const Vec2 sq[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int i = 0; i < 4; ++i)
          p[i] = {s * (sq[i].x + jitter(rng)), s * (sq[i].y + jitter(rng))};
      } else {  // anything: inverted, bow-ties, reflex corners
        for (Vec2& c : p) c = {s * u(rng), s * u(rng)};
      }
    }
    expect_quad_lanes_match(quad, t % 3 == 0 ? 1.0 : 2.0);
  }
  const double inf = std::numeric_limits<double>::infinity();
  const Vec2 degenerate[kTriangleLanes][4] = {
      {{0, 0}, {1, 0}, {1, 1}, {0, 1}},        // the square: a fixed point
      {{0, 0}, {1, 0}, {2, 0}, {3, 0}},        // collinear
      {{2, 2}, {2, 2}, {2, 2}, {2, 2}},        // a point: kept as it is
      {{0, 0}, {1, 0}, {1, 1}, {1, 1}},        // repeated corner
      {{0, 0}, {1, 1}, {1, 0}, {0, 1}},        // bow-tie
      {{0, 0}, {0, 1}, {1, 1}, {1, 0}},        // clockwise
      {{0, 0}, {inf, 0}, {1, 1}, {0, 1}},      // overflow: NaN quality scores -1
      {{-0.0, 0}, {1, -0.0}, {1, 1}, {0, 1}},  // signed zeros
  };
  expect_quad_lanes_match(degenerate, 2.0);
}

// The cycle through the lane kernel equals the cycle element by element through sso_deform:
// a triangle mesh (every block of eight goes through the lanes, and a short tail does not) and a
// mixed mesh (the blocks holding a quad go element by element), with equal and gain weights.
TEST(TriangleLanes, CycleMatchesElementByElementDeform) {
  // Quadrilaterals with some cut into triangles: blocks of eight then mix sizes.
  const Mesh mixed =
      testing::split_quads(testing::grid_mesh({9, 7, testing::GridCells::Quads, 0.3, 5}),
                           [](size_t e) { return e % 3 == 0; });
  const Mesh triangles = testing::grid_mesh({9, 7, testing::GridCells::Triangles, 0.3, 5});
  const Mesh quads =
      testing::grid_mesh({9, 7, testing::GridCells::Quads, 0.3, 5});  // quadrilateral lanes
  for (const Mesh* mesh : {&triangles, &quads, static_cast<const Mesh*>(&mixed)}) {
    ASSERT_NE(mesh->num_elements() % kTriangleLanes, 0u);  // a tail block
    for (WeightMode w : {WeightMode::Equal, WeightMode::QualityGain}) {
      SsoCycleParams params;
      params.stretch = 2.0;
      params.weights = w;
      std::vector<uint8_t> movable(mesh->num_nodes(), 1);
      const std::vector<uint32_t> slots = incidence_corner_slots(*mesh);
      SsoCycleBuffers buffers;
      std::vector<Vec2> fast;
      sso_cycle_positions(*mesh, slots, params, movable, buffers, fast);

      // Reference: eq. 3-7 element by element through the general sso_deform.
      std::vector<Vec2> corners(mesh->elem_nodes.size());
      std::vector<double> weight(mesh->num_elements());
      for (size_t e = 0; e < mesh->num_elements(); ++e) {
        const int n = mesh->element_size(e);
        Vec2 p[kMaxElementSize];
        for (int i = 0; i < n; ++i) p[i] = xy(mesh->points[mesh->element(e)[i]]);
        const SsoFactors f = sso_deform(p, n, Metric::Auto, Metric::Auto, 2.0,
                                        corners.data() + mesh->elem_offsets[e]);
        weight[e] = w == WeightMode::Equal ? 1.0 : std::max(f.q_after - f.q_before, 1e-6);
      }
      for (size_t i = 0; i < mesh->num_nodes(); ++i) {
        Vec2 sum{};
        double wsum = 0;
        for (uint32_t j = mesh->node_elem_offsets[i]; j < mesh->node_elem_offsets[i + 1]; ++j) {
          const double we = weight[mesh->node_elems[j]];
          sum += w == WeightMode::Equal ? corners[slots[j]] : we * corners[slots[j]];
          wsum += we;
        }
        const Vec2 ref = (1.0 / wsum) * sum;
        ASSERT_TRUE(same_bits(fast[i].x, ref.x) && same_bits(fast[i].y, ref.y))
            << "node " << i << " of a mesh of " << mesh->num_elements() << " elements";
      }
    }
  }
}

// The check of a state reports what element_quality, mean_and_min and polygon_is_valid give,
// bit for bit (meshes of more than one summing chunk), read from the mesh points or from packed
// positions that differ from them; check_elements (the Smoother's measure) agrees too.
TEST(TriangleLanes, CheckPositionsMatchesSeparatePasses) {
  // Quadrilaterals with some cut into triangles: blocks of eight then mix sizes.
  const Mesh mixed =
      testing::split_quads(testing::grid_mesh({110, 100, testing::GridCells::Quads, 0.3, 9}),
                           [](size_t e) { return e % 5 < 3; });
  const Mesh triangles = testing::grid_mesh({110, 100, testing::GridCells::Triangles, 0.3, 9});
  for (const Mesh* mesh : {&triangles, static_cast<const Mesh*>(&mixed)}) {
    ASSERT_GT(mesh->num_elements(), 2 * kQualitySumChunk);
    // Packed positions: the mesh's, with some nodes pushed far enough to invert elements.
    Mesh moved = *mesh;
    for (size_t i = 0; i < moved.num_nodes(); i += 37) moved.points[i].x += 0.03;
    std::vector<Vec2> positions(moved.num_nodes());
    for (size_t i = 0; i < moved.num_nodes(); ++i) positions[i] = xy(moved.points[i]);
    for (Metric metric : {Metric::Auto, Metric::MeanRatio}) {
      for (const std::vector<Vec2>* packed : {static_cast<const std::vector<Vec2>*>(nullptr),
                                              static_cast<const std::vector<Vec2>*>(&positions)}) {
        const Mesh& state = packed ? moved : *mesh;
        std::vector<uint8_t> valid;
        MeanMin summary;
        const size_t invalid = sso_check_positions(*mesh, metric, packed, valid, summary);
        double mean = 0, min = 0;
        mean_and_min(element_qualities(state, metric), &mean, &min);
        EXPECT_TRUE(same_bits(summary.mean, mean)) << summary.mean << " vs " << mean;
        EXPECT_TRUE(same_bits(summary.min, min)) << summary.min << " vs " << min;
        size_t expected_invalid = 0;
        for (size_t e = 0; e < state.num_elements(); ++e) {
          Vec2 p[kMaxElementSize];
          const int n = state.element_size(e);
          for (int i = 0; i < n; ++i) p[i] = xy(state.points[state.element(e)[i]]);
          const bool ok = polygon_is_valid(p, n);
          ASSERT_EQ(valid[e], ok ? 1 : 0) << "element " << e;
          expected_invalid += ok ? 0 : 1;
        }
        EXPECT_EQ(invalid, expected_invalid);
        if (packed) {
          EXPECT_GT(invalid, 0u);  // the moved nodes did invert elements
        }
        std::vector<uint8_t> valid_elements;
        std::vector<double> quality;
        EXPECT_EQ(check_elements(state, metric, &valid_elements, &quality), expected_invalid);
        EXPECT_EQ(valid_elements, valid);
        EXPECT_EQ(std::memcmp(quality.data(), element_qualities(state, metric).data(),
                              quality.size() * sizeof(double)),
                  0);
      }
    }
  }
}

}  // namespace
}  // namespace meshsmooth
