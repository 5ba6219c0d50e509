// The finish pass and the polish of the default pipeline (core/passes/finish.h,
// core/passes/polish.h).
#include <gtest/gtest.h>

#include "core/passes/finish.h"
#include "core/passes/polish.h"
#include "core/smoother/smoother.h"
#include "generate/generate.h"

using namespace ms;

namespace {

RunReport run_method(const Mesh& mesh, SmoothMethod method) {
  SmoothOptions o;
  o.method = method;
  o.keep_history = false;
  Smoother s(mesh, o);
  return s.run();
}

std::vector<uint8_t> interior_nodes(const Mesh& m) {
  std::vector<uint8_t> movable(m.num_nodes());
  for (size_t i = 0; i < m.num_nodes(); ++i)
    movable[i] = !m.boundary[i] && m.node_elem_offsets[i + 1] > m.node_elem_offsets[i];
  return movable;
}

}  // namespace

// The curved quad mesh of docs/results.md (the analogue of the paper's Table 2), seed 1: the one
// mesh where the default pipeline's minimum once fell short of GETMe's (0.5731 against 0.5753,
// when the finish pass's relaxation was capped at 20 steps per element). The whole pipeline and
// GETMe both run here, about a second in all. Can fail.
TEST(FinishPass, CurvedQuadMinimumAtLeastGetme) {
  CurvedQuadOptions co;
  co.seed = 1;
  const Mesh m = generate_curved_quad(co).mesh;
  const RunReport sso = run_method(m, SmoothMethod::Sso);
  const RunReport getme = run_method(m, SmoothMethod::Getme);
  EXPECT_EQ(sso.invalid_after, 0u);
  EXPECT_GE(sso.min_after, getme.min_after);
  EXPECT_GE(sso.mean_after, getme.mean_after);
}

// The finish pass and the polish each never lower the minimum and never make a valid mesh
// invalid, on several generated meshes after five SSO cycles.
TEST(FinishPass, FinishAndPolishNeverLowerMinimumNorInvalidate) {
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    MixedOptions mo;
    mo.seed = seed;
    mo.target_elements = 300;
    mo.target_mean = 0.5;
    CurvedQuadOptions co;
    co.seed = seed;
    co.n_radial = co.n_angular = 12;
    for (const Mesh& start : {generate_mixed(mo).mesh, generate_curved_quad(co).mesh}) {
      SmoothOptions so;
      so.passes.finish = false;
      so.passes.polish = false;
      so.stop.cycles = 5;
      Smoother s(start, so);
      s.run();
      Mesh m = s.mesh();
      ASSERT_EQ(count_invalid_elements(m), 0u);
      const std::vector<uint8_t> movable = interior_nodes(m);
      double mean0, min0;
      mean_min_quality(m, Metric::Auto, &mean0, &min0);
      const FinishReport f = finish_worst_elements(m, movable, nullptr, Metric::Auto, 2.0);
      double mean1, min1;
      mean_min_quality(m, Metric::Auto, &mean1, &min1);
      EXPECT_EQ(count_invalid_elements(m), 0u) << "seed " << seed;
      EXPECT_GE(min1, min0) << "seed " << seed;
      EXPECT_NEAR(f.min_after, min1, 1e-12);
      const PolishReport p = polish_mean(m, movable, nullptr, Metric::Auto, 2.0);
      double mean2, min2;
      mean_min_quality(m, Metric::Auto, &mean2, &min2);
      EXPECT_EQ(count_invalid_elements(m), 0u) << "seed " << seed;
      EXPECT_GE(min2, min1) << "seed " << seed;
      EXPECT_GE(mean2, mean1) << "seed " << seed;
      EXPECT_NEAR(p.mean_after, mean2, 1e-12);
    }
  }
}
