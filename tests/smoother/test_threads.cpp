// Thread-count determinism: 50 default-pipeline cycles give the same bytes on 1, 2 and
// 4 OpenMP threads. Every parallel loop of the engine writes only its own element's or node's
// slots and gathers in a fixed CSR order, and every reduction is summed serially in index order,
// so the scheduling cannot reach the floating-point results. The meshes are above
// kParallelMinItems elements and nodes, so the loops really are split between threads.
#include <gtest/gtest.h>

#include <cstring>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/smoother/smoother.h"
#include "generate/generate.h"

namespace meshsmooth {
namespace {

#ifdef _OPENMP
// Runs the default pipeline's 50 cycles (SSO, equal weights, guard, best state) with `threads`
// threads. The finish pass and the polish are left out: they are sequential by design, so they
// cannot depend on the thread count, and on 20k elements they would make this test take minutes.
std::vector<Vec3> smooth_with_threads(const Mesh& mesh, int threads) {
  omp_set_num_threads(threads);
  SmoothOptions o;
  o.stop.cycles = 50;
  o.stop.tol = 0;  // all 50 cycles, so every one of them is compared
  o.passes.finish = o.passes.polish = false;
  o.keep_history = false;
  Smoother s(mesh, o);
  s.run();
  return s.mesh().points;
}

void expect_same_bytes_for_1_2_4_threads(const Mesh& mesh) {
  ASSERT_GE(long(mesh.num_elements()), 2 * kParallelMinItems);
  ASSERT_GE(long(mesh.num_nodes()), kParallelMinItems);
  const int saved = omp_get_max_threads();
  const std::vector<Vec3> one = smooth_with_threads(mesh, 1);
  for (int threads : {2, 4}) {
    const std::vector<Vec3> many = smooth_with_threads(mesh, threads);
    ASSERT_EQ(one.size(), many.size());
    EXPECT_EQ(std::memcmp(one.data(), many.data(), one.size() * sizeof(Vec3)), 0)
        << threads << " threads changed the result";
  }
  omp_set_num_threads(saved);
  // The smoothing did something, so the comparison is not between three copies of the input.
  EXPECT_NE(std::memcmp(one.data(), mesh.points.data(), one.size() * sizeof(Vec3)), 0);
}
#endif

TEST(Threads, TriangleMeshSameBytesFor124Threads) {
#ifdef _OPENMP
  StructuredPlateOptions p;  // 2 x 1 tiles x 8 x 24 x 24 = 9,216 triangles, 4,800 nodes
  p.tiles_x = 2;
  p.tiles_y = 1;
  p.cells = 24;
  p.layers = 24;
  expect_same_bytes_for_1_2_4_threads(generate_plate_structured(p).mesh);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

TEST(Threads, MixedMeshSameBytesFor124Threads) {
#ifdef _OPENMP
  MixedOptions m;
  m.target_elements = 9000;  // Voronoi cells as generated (distorting them takes seconds)
  expect_same_bytes_for_1_2_4_threads(generate_mixed(m).mesh);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

}  // namespace
}  // namespace meshsmooth
