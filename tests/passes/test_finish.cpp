// The finish pass and the polish of the default pipeline (core/passes/finish.h,
// core/passes/polish.h).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <set>

#include "core/passes/detail/worst_first.h"
#include "core/passes/finish.h"
#include "core/passes/polish.h"
#include "core/smoother/smoother.h"
#include "generate/generate.h"

using namespace meshsmooth;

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

// The worst-first queue against an ordered set of (quality, element) under random pushes (new
// elements and moves of queued ones, up and down) and pops: the same element comes out each time.
TEST(WorstFirstQueue, PopsInTheOrderOfAnOrderedSet) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> q(0.0, 1.0);
  const uint32_t n = 500;
  std::vector<double> start(n);
  for (double& x : start) x = std::round(q(rng) * 50) / 50;  // ties, broken by element
  detail::WorstFirstQueue queue;
  queue.fill(start);
  std::set<std::pair<double, uint32_t>> reference;
  std::vector<double> key = start;
  for (uint32_t e = 0; e < n; ++e) reference.insert({start[e], e});
  std::vector<uint8_t> in(n, 1);
  for (int step = 0; step < 20000; ++step) {
    if (rng() % 3 == 0 && !reference.empty()) {
      ASSERT_FALSE(queue.empty());
      const uint32_t e = queue.pop();
      ASSERT_EQ(e, reference.begin()->second);
      reference.erase(reference.begin());
      in[e] = 0;
    } else {
      const uint32_t e = uint32_t(rng() % n);
      const double v = std::round(q(rng) * 50) / 50;
      if (in[e]) reference.erase({key[e], e});
      reference.insert({v, e});
      key[e] = v;
      in[e] = 1;
      queue.push(e, v);
    }
    ASSERT_EQ(queue.empty(), reference.empty());
  }
}

// The finish pass's work is bounded by the mesh, not by the valence: on a fan of 3,000 triangles
// around one free node every attempt evaluates all 3,000 elements (a hundred positions in its
// node search), and an attempt cap let 2,000 of them run (10 s on 8,000). The evaluations stay
// within the two climbs' and two relaxation phases' budgets plus one attempt's overshoot each,
// and the minimum does not fall.
TEST(FinishPass, WorkOnAHighValenceFanIsBoundedByTheBudget) {
  const uint32_t n = 3000;
  Mesh m = generate_jittered_fan(n).mesh;
  const std::vector<uint8_t> movable = interior_nodes(m);
  FinishOptions o;
  const FinishReport r = finish_worst_elements(m, movable, nullptr, Metric::Auto, 1.2, o);
  const double one_attempt =
      double(o.blends.size() + size_t(o.search.max_evaluations) + 1) * n;  // blends, search
  const double bound = 2 * o.max_evaluations_per_element * n +
                       2 * o.relax_max_evaluations_per_element * n + 4 * one_attempt;
  EXPECT_GT(r.evaluations, 0u);
  EXPECT_LE(double(r.evaluations), bound);
  EXPECT_GE(r.min_after, r.min_before);
}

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

// The polish moves the nodes of one colour class in parallel: the same bytes for 1, 2 and 4
// threads, on a plate large enough (about 10^4 nodes per class) that the classes do run in
// parallel. And it raises the mean without lowering the minimum.
TEST(Polish, SameBytesForOneTwoAndFourThreads) {
  GearPlateOptions g;
  g.target_elements = 120000;
  const Mesh start = generate_plate_unstructured(g).mesh;
  const std::vector<uint8_t> movable = interior_nodes(start);
  const int saved = omp_get_max_threads();
  std::vector<Mesh> out;
  std::vector<PolishReport> reports;
  for (int threads : {1, 2, 4}) {
    omp_set_num_threads(threads);
    Mesh m = start;
    reports.push_back(polish_mean(m, movable, nullptr, Metric::Auto, 1.2));
    out.push_back(std::move(m));
  }
  omp_set_num_threads(saved);
  EXPECT_GT(reports[0].moves, start.num_nodes() / 2);
  EXPECT_GT(reports[0].mean_after, reports[0].mean_before);
  EXPECT_GE(reports[0].min_after, reports[0].min_before);
  for (size_t k = 1; k < out.size(); ++k)
    for (size_t i = 0; i < start.num_nodes(); ++i) {
      ASSERT_EQ(out[k].points[i].x, out[0].points[i].x) << "node " << i << ", run " << k;
      ASSERT_EQ(out[k].points[i].y, out[0].points[i].y) << "node " << i << ", run " << k;
    }
}

namespace {

// The climb alone (no relaxation) on the curved quad mesh under `o`, for its stopping rules.
FinishReport climb_curved_quad(FinishOptions o) {
  CurvedQuadOptions co;
  Mesh m = generate_curved_quad(co).mesh;
  o.relax = false;
  return finish_worst_elements(m, interior_nodes(m), nullptr, Metric::Auto, 1.2, o);
}

}  // namespace

// The window rule: a climb whose last `window_attempts` attempts raised the minimum by less than
// `window_gain` stops (on a near-regular 10^6 grid the minimum rose by 1e-6 at almost every
// attempt, so the failures-in-a-row rule never stopped it). With a gain no window can reach, the
// climb stops after its first window; with none asked, the rule never stops it.
TEST(FinishPass, ClimbStopsWhenTheMinimumRisesTooSlowly) {
  FinishOptions o;
  o.window_attempts = 50;
  o.window_evaluations_per_element = 1e9;  // the attempts close the window
  o.window_gain = 2.0;                     // above any rise of a quality in [-1, 1]
  const FinishReport r = climb_curved_quad(o);
  EXPECT_EQ(r.stop_reason, "minimum rising too slowly");
  EXPECT_EQ(r.attempts, 50u);
  EXPECT_GT(r.min_after, r.min_before);
  o.window_gain = -3.0;  // every window passes
  const FinishReport s = climb_curved_quad(o);
  EXPECT_NE(s.stop_reason, "minimum rising too slowly");
  EXPECT_GT(s.attempts, 50u);
}

// Attempts that each cost many evaluations (node searches at stuck elements) close the window by
// their work: here one evaluation per element, far below the work bound of 150.
TEST(FinishPass, ClimbWindowAlsoClosesAfterItsEvaluations) {
  FinishOptions o;
  o.window_attempts = 1000000;
  o.window_evaluations_per_element = 1.0;
  o.window_gain = 2.0;
  const FinishReport r = climb_curved_quad(o);
  EXPECT_EQ(r.stop_reason, "minimum rising too slowly");
  const double elements = 1024;  // generate_curved_quad's default 32 x 32 quads
  EXPECT_GT(double(r.evaluations), elements);
  EXPECT_LT(double(r.evaluations), 10.0 * elements);
  EXPECT_GE(r.min_after, r.min_before);
  o.window_evaluations_per_element = 1e9;
  const FinishReport s = climb_curved_quad(o);
  EXPECT_NE(s.stop_reason, "minimum rising too slowly");
  EXPECT_GT(s.evaluations, r.evaluations);
}
