// The blocked cycle (core/planar/detail/sso_blocks.h) against the plain one (core/planar/sso.h),
// bit for bit, on triangle, quadrilateral, mixed and hexagon meshes, in a local and in a shuffled
// numbering (most nodes on seams), for block sizes from one lane block up, weights, metrics, pins,
// a node in no element, slide mode and 1, 2 and 4 threads; and the structure of the blocks itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "core/planar/boundary.h"
#include "core/planar/detail/sso_blocks.h"
#include "core/planar/detail/triangle_lanes.h"
#include "core/planar/sso.h"
#include "core/quality/stats.h"
#include "core/smoother/smoother.h"
#include "tests/support/test_meshes.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace meshsmooth {
namespace {

bool same_bits(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec2)) == 0;
}

// Triangles and quadrilaterals mixed in runs, so that lane blocks of both kinds and mixed blocks
// all occur.
Mesh mixed_grid(int nx, int ny, uint32_t seed) {
  return testing::split_quads(testing::grid_mesh({nx, ny, testing::GridCells::Quads, 0.3, seed}),
                              [](size_t e) { return (e / 11) % 2 == 0; });
}

// A mesh with one more node that no element uses.
Mesh with_lone_node(Mesh mesh) {
  mesh.points.push_back({0.5, 0.5, 0});
  build_topology(mesh);
  return mesh;
}

std::vector<Mesh> test_meshes() {
  std::vector<Mesh> meshes;
  meshes.push_back(testing::grid_mesh({40, 30, testing::GridCells::Triangles, 0.3, 1}));
  meshes.push_back(testing::grid_mesh({30, 20, testing::GridCells::Quads, 0.3, 2}));
  meshes.push_back(mixed_grid(30, 20, 3));
  meshes.push_back(testing::honeycomb(12, 10, 0.2, 4));
  meshes.push_back(
      testing::shuffled(testing::grid_mesh({40, 30, testing::GridCells::Triangles, 0.3, 5}), 6));
  meshes.push_back(testing::shuffled(mixed_grid(30, 20, 7), 8));
  meshes.push_back(
      with_lone_node(testing::grid_mesh({20, 20, testing::GridCells::Triangles, 0.3, 9})));
  // Several blocks of the default size, so that the quality summary spans blocks.
  meshes.push_back(testing::grid_mesh({120, 100, testing::GridCells::Triangles, 0.3, 10}));
  meshes.push_back(testing::shuffled(mixed_grid(100, 80, 11), 12));
  return meshes;
}

std::vector<uint8_t> free_nodes(const Mesh& mesh, uint32_t pin_every) {
  std::vector<uint8_t> movable(mesh.num_nodes());
  for (size_t i = 0; i < mesh.num_nodes(); ++i)
    movable[i] = !mesh.boundary[i] && i % pin_every != 3 &&
                 mesh.node_elem_offsets[i + 1] > mesh.node_elem_offsets[i];
  return movable;
}

std::vector<Vec2> positions_of(const Mesh& mesh) {
  std::vector<Vec2> p(mesh.num_nodes());
  for (size_t i = 0; i < p.size(); ++i) p[i] = xy(mesh.points[i]);
  return p;
}

TEST(SsoBlocks, EveryNodeAndCornerHasOnePlace) {
  for (const Mesh& mesh : test_meshes()) {
    for (uint32_t block : {8u, 64u, 4096u}) {
      const SsoBlocks b = build_sso_blocks(mesh, block);
      const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
      ASSERT_EQ(b.num_blocks(), (ne + block - 1) / block);
      // Interior, seam and lone nodes partition the nodes.
      std::vector<int> seen(nn, 0);
      for (size_t k = 0; k < b.num_blocks(); ++k)
        for (uint32_t n = b.block_node_offsets[k]; n < b.block_node_offsets[k + 1]; ++n) {
          const uint32_t i = b.block_nodes[n];
          seen[i]++;
          for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j)
            ASSERT_EQ(mesh.node_elems[j] / block, k) << "interior node " << i;
        }
      for (uint32_t i : b.seam_nodes) {
        seen[i]++;
        uint32_t lo = ~0u, hi = 0;
        for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j) {
          lo = std::min(lo, mesh.node_elems[j] / block);
          hi = std::max(hi, mesh.node_elems[j] / block);
        }
        ASSERT_LT(lo, hi) << "seam node " << i << " has all its elements in one block";
      }
      for (uint32_t i : b.lone_nodes) {
        seen[i]++;
        ASSERT_EQ(mesh.node_elem_offsets[i], mesh.node_elem_offsets[i + 1]);
      }
      for (size_t i = 0; i < nn; ++i) ASSERT_EQ(seen[i], 1) << "node " << i;
      EXPECT_TRUE(std::is_sorted(b.seam_nodes.begin(), b.seam_nodes.end()));

      // A block's corners fill its scratch buffer in element order; each interior copy is read
      // from its own corner there, each seam copy is exported from there once, to its slot.
      auto scratch_corner = [&](uint32_t i, uint32_t j) {  // node i's incidence j
        const uint32_t e = mesh.node_elems[j];
        const uint32_t* v = mesh.element(e);
        const uint32_t local = uint32_t(std::find(v, v + mesh.element_size(e), i) - v);
        return mesh.elem_offsets[e] + local - mesh.elem_offsets[(e / block) * block];
      };
      uint32_t most_corners = 0;
      for (size_t k = 0; k < b.num_blocks(); ++k) {
        const size_t first = k * block, last = std::min(first + block, ne);
        ASSERT_EQ(b.block_corner(mesh, k), mesh.elem_offsets[first]);
        most_corners = std::max(most_corners, mesh.elem_offsets[last] - mesh.elem_offsets[first]);
        std::vector<int> used(mesh.elem_offsets[last] - mesh.elem_offsets[first], 0);
        uint32_t copy = b.interior_offsets[k];
        for (uint32_t n = b.block_node_offsets[k]; n < b.block_node_offsets[k + 1]; ++n) {
          const uint32_t i = b.block_nodes[n];
          for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j) {
            ASSERT_EQ(b.interior_corners[copy], scratch_corner(i, j)) << "node " << i;
            used[b.interior_corners[copy++]]++;
          }
        }
        ASSERT_EQ(copy, b.interior_offsets[k + 1]);
        for (uint32_t x = b.seam_export_offsets[k]; x < b.seam_export_offsets[k + 1]; ++x)
          used[b.seam_exports[x]]++;
        for (int u : used) ASSERT_EQ(u, 1) << "block " << k;  // every corner read exactly once
      }
      EXPECT_EQ(b.scratch_corners, most_corners);
      // Each seam copy is the seam buffer entry its element's block exports, from that copy's
      // corner; every entry serves one copy.
      std::vector<int> seam_used(b.seam_corners(), 0);
      for (size_t s = 0; s < b.seam_nodes.size(); ++s) {
        const uint32_t i = b.seam_nodes[s];
        for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j) {
          const uint32_t entry = b.seam_copies[b.seam_offsets[s] + (j - mesh.node_elem_offsets[i])];
          const uint32_t k = mesh.node_elems[j] / block;  // the block that exports this copy
          ASSERT_GE(entry, b.seam_export_offsets[k]) << "seam node " << i;
          ASSERT_LT(entry, b.seam_export_offsets[k + 1]) << "seam node " << i;
          EXPECT_EQ(b.seam_exports[entry], scratch_corner(i, j)) << "seam node " << i;
          seam_used[entry]++;
        }
      }
      for (int u : seam_used) ASSERT_EQ(u, 1);
      ASSERT_EQ(b.seam_exports.size(), b.seam_corners());
    }
  }
}

TEST(SsoBlocks, ShuffledNumberingPutsMostNodesOnSeams) {
  const Mesh local = testing::grid_mesh({40, 30, testing::GridCells::Triangles, 0.3, 5});
  const Mesh random = testing::shuffled(local, 6);
  const SsoBlocks a = build_sso_blocks(local, 1024), b = build_sso_blocks(random, 1024);
  EXPECT_LT(a.seam_nodes.size(), local.num_nodes() / 8);
  EXPECT_GT(b.seam_nodes.size(), random.num_nodes() / 2);
}

TEST(SsoBlocks, RejectsBlockSizesThatSplitLaneBlocks) {
  const Mesh mesh = testing::grid_mesh({4, 4, testing::GridCells::Triangles, 0.2, 1});
  EXPECT_THROW(build_sso_blocks(mesh, 0), std::invalid_argument);
  EXPECT_THROW(build_sso_blocks(mesh, 12), std::invalid_argument);
  EXPECT_NO_THROW(build_sso_blocks(mesh, 16));
}

// The positions, moves and check of the blocked cycle equal the plain cycle's, for every
// combination, with 1, 2 and 4 threads.
TEST(SsoBlocks, CycleBitIdenticalToPlainCycle) {
#ifdef _OPENMP
  const int saved_threads = omp_get_max_threads();
#endif
  for (const Mesh& mesh : test_meshes()) {
    const std::vector<uint8_t> movable = free_nodes(mesh, 17);
    const std::vector<uint32_t> slots = incidence_corner_slots(mesh);
    for (uint32_t block : {8u, 64u, 4096u, kSsoBlockElements, 2 * kSsoBlockElements}) {
      const SsoBlocks blocks = build_sso_blocks(mesh, block);
      const bool summary_here = block % kQualitySumChunk == 0;
      for (WeightMode weights : {WeightMode::Equal, WeightMode::QualityGain, WeightMode::OneMinusQ})
        for (Metric metric : {Metric::Auto, Metric::MeanRatio}) {
          SsoCycleParams params;
          params.metric = params.lambda_metric = metric;
          params.stretch = 2.0;
          params.weights = weights;
          SsoCycleBuffers plain_buffers;
          std::vector<Vec2> expected;
          sso_cycle_positions(mesh, slots, params, movable, plain_buffers, expected);
          // The check is of the positions the cycle starts from.
          std::vector<uint8_t> expected_valid;
          std::vector<double> expected_quality;
          const size_t expected_invalid =
              check_elements(mesh, metric, &expected_valid, &expected_quality);
          double expected_mean = 0, expected_min = 0;
          mean_and_min(expected_quality, &expected_mean, &expected_min);
          const std::vector<Vec2> before = positions_of(mesh);
          for (int threads : {1, 2, 4}) {
#ifdef _OPENMP
            omp_set_num_threads(threads);
#endif
            SsoBlockBuffers buffers;
            std::vector<Vec2> out;
            std::vector<uint8_t> valid;
            MeanMin summary{-5.0, -5.0};
            // Points one would not find by chance: the pass must set x and y of every movable
            // node to its starting position and leave everything else.
            std::vector<Vec3> points(mesh.num_nodes(), Vec3{7.0, 8.0, 9.0});
            const SsoBlockedCycle r = sso_cycle_blocked(
                mesh, blocks, params, movable, before, buffers, out, nullptr,
                SsoBlockCheck{&valid, summary_here ? &summary : nullptr}, &points);
            ASSERT_TRUE(same_bits(out, expected)) << mesh.num_elements() << " elements, block "
                                                  << block << ", " << threads << " threads";
            EXPECT_EQ(r.invalid, expected_invalid);
            EXPECT_EQ(valid, expected_valid);
            if (summary_here) {
              EXPECT_EQ(std::memcmp(&summary.mean, &expected_mean, sizeof(double)), 0);
              EXPECT_EQ(std::memcmp(&summary.min, &expected_min, sizeof(double)), 0);
            }
            for (size_t i = 0; i < points.size(); ++i) {
              const Vec3 want =
                  movable[i] ? Vec3{before[i].x, before[i].y, 9.0} : Vec3{7.0, 8.0, 9.0};
              ASSERT_TRUE(points[i].x == want.x && points[i].y == want.y && points[i].z == want.z)
                  << "node " << i;
            }
            // The moves: summed in the blocks' order, the same as sso_block_moves, close to a
            // plain sum, and the same maximum and count.
            const MoveSummary again = sso_block_moves(blocks, movable, before, out, buffers);
            EXPECT_EQ(std::memcmp(&again, &r.moves, sizeof again), 0);
            double sum = 0, max = 0;
            size_t count = 0;
            for (size_t i = 0; i < out.size(); ++i)
              if (movable[i]) {
                const double d = norm(out[i] - before[i]);
                sum += d;
                max = std::max(max, d);
                count++;
              }
            EXPECT_EQ(r.moves.count, count);
            EXPECT_EQ(r.moves.max, max);
            EXPECT_NEAR(r.moves.sum, sum, 1e-12 * sum);
          }
        }
    }
  }
#ifdef _OPENMP
  omp_set_num_threads(saved_threads);
#endif
}

// A tangled state in a shuffled numbering (most elements touch seam nodes): the check counts
// and marks the invalid elements as the separate check does.
TEST(SsoBlocks, CheckOfATangledStateMatchesTheSeparateCheck) {
  const Mesh mesh =
      testing::shuffled(testing::grid_mesh({30, 30, testing::GridCells::Triangles, 0.45, 11}), 12);
  std::vector<Vec2> start = positions_of(mesh);
  for (size_t i = 0; i < start.size(); i += 5)
    if (!mesh.boundary[i]) start[i].x += 0.05;  // far enough to tangle the mesh
  std::vector<uint8_t> movable = free_nodes(mesh, 1000000);
  SsoCycleParams params;
  params.stretch = 1.0;
  const SsoBlocks blocks = build_sso_blocks(mesh, 64);
  SsoBlockBuffers buffers;
  std::vector<Vec2> out;
  std::vector<uint8_t> valid;
  const SsoBlockedCycle r = sso_cycle_blocked(mesh, blocks, params, movable, start, buffers, out,
                                              nullptr, SsoBlockCheck{&valid, nullptr});
  std::vector<uint8_t> again;
  MeanMin summary;
  const size_t invalid = sso_check_positions(mesh, params.metric, &start, again, summary);
  EXPECT_GT(invalid, 0u);
  EXPECT_EQ(r.invalid, invalid);
  EXPECT_EQ(valid, again);
  // A summary needs blocks of whole summing chunks.
  EXPECT_THROW(sso_cycle_blocked(mesh, blocks, params, movable, start, buffers, out, nullptr,
                                 SsoBlockCheck{&valid, &summary}),
               std::invalid_argument);
}

// Slide mode: sliding nodes are projected as the Smoother's write-back did.
TEST(SsoBlocks, SlidingNodesAreProjectedOntoTheBoundary) {
  Mesh mesh = testing::grid_mesh({20, 15, testing::GridCells::Triangles, 0.3, 13});
  const BoundarySlide slide(mesh, 20.0);
  ASSERT_GT(slide.num_sliding(), 0u);
  std::vector<uint8_t> movable(mesh.num_nodes());
  for (size_t i = 0; i < movable.size(); ++i) movable[i] = !mesh.boundary[i] || slide.slides(i);
  // Start off the boundary a little, so that the projection has something to do.
  std::vector<Vec2> start = positions_of(mesh);
  for (size_t i = 0; i < start.size(); ++i)
    if (slide.slides(i)) start[i] = start[i] + Vec2{0.004, -0.003};
  SsoCycleParams params;
  params.stretch = 2.0;
  std::vector<Vec2> expected;
  {
    Mesh state = mesh;
    for (size_t i = 0; i < state.num_nodes(); ++i) {
      state.points[i].x = start[i].x;
      state.points[i].y = start[i].y;
    }
    SsoCycleBuffers b;
    sso_cycle_positions(state, incidence_corner_slots(state), params, movable, b, expected);
    for (size_t i = 0; i < expected.size(); ++i)
      if (movable[i] && slide.slides(i)) expected[i] = slide.project(i, expected[i]);
  }
  SsoBlockBuffers buffers;
  std::vector<Vec2> out;
  sso_cycle_blocked(mesh, build_sso_blocks(mesh, 32), params, movable, start, buffers, out, &slide);
  EXPECT_TRUE(same_bits(out, expected));
}

}  // namespace
}  // namespace meshsmooth
