// The Smoother on whole meshes: fixed and pinned nodes, the validity guard, slide mode, the paper
// variant against a direct transcription of eq. 3-7, similarity invariance, thread-count
// independence, the re-entrant corner that plain Laplacian folds, and the default pipeline
// against the baselines on a small hard mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/io/io.h"
#include "core/planar/boundary.h"
#include "core/smoother/smoother.h"
#include "generate/generate.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

std::vector<Mesh> property_meshes() {
  std::vector<Mesh> out;
  for (uint32_t seed = 1; seed <= 4; ++seed) {
    out.push_back(testing::grid_mesh({7, 6, testing::GridCells::Quads, 0.35, seed}));
    out.push_back(testing::grid_mesh({7, 6, testing::GridCells::Triangles, 0.35, seed}));
    out.push_back(testing::grid_mesh(
        {6, 6, testing::GridCells::MixedRandom, 0.3, seed, testing::GridLayout::UnitSquare, 0.5}));
    out.push_back(testing::honeycomb(4, 5, 0.25, seed));
  }
  QuadGridOptions q;
  q.nx = q.ny = 8;
  out.push_back(generate_quad_grid(q).mesh);
  CurvedQuadOptions c;
  c.n_radial = c.n_angular = 10;
  out.push_back(generate_curved_quad(c).mesh);
  MixedOptions m;
  m.target_elements = 150;
  m.target_mean = 0.45;
  out.push_back(generate_mixed(m).mesh);
  // The bundled small assets (the tangled one is covered by UntanglesTangledMesh).
  for (const char* name : {"quad-grid", "plate", "plate-unstructured", "curved-quad", "mixed"})
    out.push_back(read_mesh(std::string(MESHSMOOTH_SOURCE_DIR) + "/assets/small/" + name + ".obj"));
  return out;
}

SmoothOptions quick(SsoVariant v = SsoVariant::Default) {
  SmoothOptions o;
  o.sso.variant = v;
  o.stop.cycles = 8;
  o.stop.tol = 0;
  // Short sequential passes keep the property tests fast; the properties hold for any length.
  o.passes.finish_pass.max_failures_in_row = 40;
  o.passes.rounds = 1;
  o.passes.polish_pass.max_sweeps = 3;
  return o;
}

bool same_bits(const Vec3& a, const Vec3& b) {
  return std::memcmp(&a, &b, sizeof(Vec3)) == 0;
}

// --cycles 0 measures the input: no cycle, no pass, every position bit-identical, planar and
// surface alike (the passes used to run and move most nodes).
TEST(SmootherSso, ZeroCyclesLeaveEveryNodeWhereItWas) {
  std::vector<Mesh> meshes = property_meshes();
  meshes.push_back(
      read_mesh(std::string(MESHSMOOTH_SOURCE_DIR) + "/assets/bunny.obj"));  // a surface
  for (const Mesh& m : meshes) {
    SmoothOptions o;
    o.stop.cycles = 0;
    Smoother smoother(m, o);
    const RunReport r = smoother.run();
    EXPECT_TRUE(r.cycles.empty());
    ASSERT_EQ(smoother.mesh().points.size(), m.points.size());
    for (size_t i = 0; i < m.points.size(); ++i)
      ASSERT_TRUE(same_bits(smoother.mesh().points[i], m.points[i])) << "node " << i;
  }
}

TEST(SmootherSso, FixedBoundaryAndPinnedNodesAreBitIdentical) {
  std::mt19937 rng(5);
  for (const Mesh& m : property_meshes())
    for (SsoVariant v : {SsoVariant::Default, SsoVariant::Paper}) {
      SmoothOptions o = quick(v);
      for (int k = 0; k < 4; ++k) o.boundary.pins.push_back(uint32_t(rng() % m.num_nodes()));
      Smoother s(m, o);
      s.run();
      for (size_t i = 0; i < m.num_nodes(); ++i) {
        if (m.boundary[i] || s.mesh().pinned[i]) {
          EXPECT_TRUE(same_bits(m.points[i], s.mesh().points[i])) << i;
        }
      }
    }
}

TEST(SmootherSso, GuardNeverMakesAValidMeshInvalid) {
  // Large stretch provokes folds; the guard must catch every one, every cycle.
  int meshes = 0;
  for (uint32_t seed = 1; seed <= 12; ++seed)
    for (bool tri : {false, true}) {
      Mesh m = testing::grid_mesh(
          {8, 7, tri ? testing::GridCells::Triangles : testing::GridCells::Quads, 0.4, seed});
      if (count_invalid_elements(m) != 0) continue;
      meshes++;
      for (double sigma : {1.0, 4.0}) {
        SmoothOptions o = quick();
        o.sso.stretch = sigma;
        o.passes.finish = o.passes.polish = false;
        Smoother s(m, o);
        for (int c = 0; c < 10; ++c) {
          CycleReport r = s.step();
          ASSERT_EQ(r.invalid, 0u) << "seed " << seed << " cycle " << c;
        }
        s.finish();
        s.polish();
        EXPECT_EQ(count_invalid_elements(s.mesh()), 0u);
      }
    }
  EXPECT_GE(meshes, 10);
}

TEST(SmootherSso, SlideKeepsBoundaryOnOriginalPolylineAndCornersFixed) {
  for (const Mesh& m : property_meshes()) {
    SmoothOptions o = quick();
    o.boundary.mode = BoundaryMode::Slide;
    Smoother s(m, o);
    s.run();
    const BoundarySlide& slide = s.slide();
    for (size_t i = 0; i < m.num_nodes(); ++i) {
      if (!m.boundary[i]) continue;
      const Vec2 p = xy(s.mesh().points[i]);
      if (!slide.slides(i)) {
        EXPECT_TRUE(same_bits(m.points[i], s.mesh().points[i])) << "corner " << i;
        continue;
      }
      // On one of the original boundary edges.
      double best = 1e300;
      for (size_t j = 0; j + 1 < m.boundary_edges.size(); j += 2)
        best = std::min(best, distance_to_segment(p, xy(m.points[m.boundary_edges[j]]),
                                                  xy(m.points[m.boundary_edges[j + 1]])));
      EXPECT_LT(best, 1e-12) << "node " << i;
    }
    EXPECT_EQ(count_invalid_elements(s.mesh()), 0u);
  }
}

/// Eq. 3-7 transcribed directly, independent of core/planar/sso.cpp: the paper's SSO cycle on a
/// mesh.
std::vector<Vec2> paper_cycle_by_hand(const Mesh& m) {
  const size_t ne = m.num_elements();
  std::vector<std::vector<Vec2>> deformed(ne);
  std::vector<double> gain(ne);
  for (size_t e = 0; e < ne; ++e) {
    const int n = m.element_size(e);
    std::vector<Vec2> p(n), s(n), out(n);
    for (int i = 0; i < n; ++i) p[i] = xy(m.points[m.element(e)[i]]);
    double l = 0;
    for (int i = 0; i < n; ++i) l += norm(p[(i + 1) % n] - p[i]);
    l /= n;
    const double q = polygon_quality(Metric::Auto, p.data(), n);
    const double lambda = (1 - q) * l;  // eq. 4
    for (int i = 0; i < n; ++i) {       // eq. 3
      Vec2 d = p[(i + n - 1) % n] - p[(i + 1) % n];
      Vec2 nrm{-d.y / norm(d), d.x / norm(d)};
      s[i] = p[i] + lambda * nrm;
    }
    Vec2 c{}, cs{};
    double ls = 0;
    for (int i = 0; i < n; ++i) {
      c = c + (1.0 / n) * p[i];
      cs = cs + (1.0 / n) * s[i];
      ls += norm(s[(i + 1) % n] - s[i]) / n;
    }
    for (int i = 0; i < n; ++i) out[i] = c + (l / ls) * (s[i] - cs);  // eq. 5
    gain[e] = std::max(polygon_quality(Metric::Auto, out.data(), n) - q, 1e-6);
    deformed[e] = out;
  }
  std::vector<Vec2> x(m.num_nodes());
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    x[i] = xy(m.points[i]);
    if (m.boundary[i]) continue;
    Vec2 sum{};
    double w = 0;
    for (size_t e = 0; e < ne; ++e)
      for (int k = 0; k < m.element_size(e); ++k)
        if (m.element(e)[k] == i) {
          sum = sum + gain[e] * deformed[e][k];  // eq. 7
          w += gain[e];
        }
    if (w > 0) x[i] = (1.0 / w) * sum;
  }
  return x;
}

TEST(SmootherSso, PaperVariantMatchesEq7Transcription) {
  for (uint32_t seed = 1; seed <= 3; ++seed)
    for (bool tri : {false, true}) {
      Mesh m = testing::grid_mesh(
          {5, 4, tri ? testing::GridCells::MixedRandom : testing::GridCells::Quads, 0.3, seed,
           testing::GridLayout::UnitSquare, 0.6});
      SmoothOptions o = quick(SsoVariant::Paper);
      Smoother s(m, o);
      for (int c = 0; c < 3; ++c) {
        Mesh expected_mesh = s.mesh();
        std::vector<Vec2> expected = paper_cycle_by_hand(expected_mesh);
        s.step();
        for (size_t i = 0; i < m.num_nodes(); ++i) {
          EXPECT_NEAR(s.mesh().points[i].x, expected[i].x, 1e-12);
          EXPECT_NEAR(s.mesh().points[i].y, expected[i].y, 1e-12);
        }
      }
    }
}

TEST(SmootherSso, InvariantUnderTranslationRotationScaling) {
  for (const Mesh& m : property_meshes()) {
    const double sc = 12.5, a = 0.9, ca = std::cos(a), sa = std::sin(a);
    auto map = [&](Vec3 p) {
      return Vec3{sc * (ca * p.x - sa * p.y) + 100.0, sc * (sa * p.x + ca * p.y) - 40.0, p.z};
    };
    Mesh t = m;
    for (Vec3& p : t.points) p = map(p);
    SmoothOptions o = quick();
    o.passes.finish = o.passes.polish =
        false;  // sequential passes compare floats at thresholds; cycles only
    Smoother s1(m, o), s2(t, o);
    for (int c = 0; c < 5; ++c) {
      s1.step();
      s2.step();
    }
    for (size_t i = 0; i < m.num_nodes(); ++i) {
      const Vec3 e = map(s1.mesh().points[i]);
      EXPECT_NEAR(s2.mesh().points[i].x, e.x, 1e-8 * sc);
      EXPECT_NEAR(s2.mesh().points[i].y, e.y, 1e-8 * sc);
    }
  }
}

TEST(SmootherSso, ThreadCountDoesNotChangeBits) {
#ifdef _OPENMP
  // Meshes above kParallelMinItems elements and nodes, so the loops really run on several threads.
  const int saved = omp_get_max_threads();
  std::vector<Mesh> meshes = {testing::grid_mesh({70, 70, testing::GridCells::Triangles, 0.3, 1}),
                              testing::grid_mesh({70, 70, testing::GridCells::Quads, 0.3, 2})};
  ASSERT_GE(long(meshes[1].num_nodes()), kParallelMinItems);
  ASSERT_GE(long(meshes[1].num_elements()), kParallelMinItems);
  for (const Mesh& m : meshes) {
    std::vector<std::vector<Vec3>> results;
    for (int threads : {1, 2, 3}) {
      omp_set_num_threads(threads);
      SmoothOptions o = quick();
      o.stop.cycles = 4;
      o.passes.finish = o.passes.polish =
          false;  // sequential by design; the parallel part is the cycles
      Smoother s(m, o);
      s.run();
      results.push_back(s.mesh().points);
    }
    for (size_t k = 1; k < results.size(); ++k)
      ASSERT_EQ(std::memcmp(results[0].data(), results[k].data(), results[0].size() * sizeof(Vec3)),
                0);
  }
  omp_set_num_threads(saved);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

TEST(SmootherSso, ReentrantCornerFoldsLaplaceNotSso) {
  const Mesh m = testing::reentrant_l_shape();
  ASSERT_EQ(count_invalid_elements(m), 0u);
  SmoothOptions lap;
  lap.method = SmoothMethod::Laplace;
  lap.stop.cycles = 1;
  Smoother l(m, lap);
  l.run();
  EXPECT_GT(count_invalid_elements(l.mesh()), 0u);
  for (SsoVariant v : {SsoVariant::Default, SsoVariant::Paper}) {
    SmoothOptions o = quick(v);
    o.stop.cycles = 20;
    Smoother s(m, o);
    for (int c = 0; c < 20; ++c)
      EXPECT_EQ(s.step().invalid, 0u) << variant_name(v) << " cycle " << c;
  }
}

TEST(SmootherSso, RegularMeshIsFixedPoint) {
  QuadGridOptions q;
  q.nx = q.ny = 6;
  q.distortion = 0;
  Mesh m = generate_quad_grid(q).mesh;
  Smoother s(m, quick());
  s.run();
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    EXPECT_NEAR(s.mesh().points[i].x, m.points[i].x, 1e-12);
    EXPECT_NEAR(s.mesh().points[i].y, m.points[i].y, 1e-12);
  }
}

TEST(SmootherSso, DefaultBeatsBaselinesOnSmallHardMesh) {
  // A small mixed mesh driven to mean 0.45: the default pipeline must reach a higher mean and a
  // higher minimum than GETMe and plain Laplacian, with no invalid element. Can fail.
  MixedOptions mo;
  mo.target_elements = 300;
  mo.target_mean = 0.45;
  const Mesh m = generate_mixed(mo).mesh;
  auto result = [&](SmoothMethod method) {
    SmoothOptions o;
    o.method = method;
    Smoother s(m, o);
    RunReport r = s.run();
    return r;
  };
  const RunReport sso = result(SmoothMethod::Sso);
  const RunReport getme = result(SmoothMethod::Getme);
  const RunReport lap = result(SmoothMethod::Laplace);
  EXPECT_EQ(sso.invalid_after, 0u);
  EXPECT_GT(sso.mean_after, getme.mean_after);
  EXPECT_GT(sso.mean_after, lap.mean_after);
  EXPECT_GE(sso.min_after, getme.min_after);
  EXPECT_GE(sso.min_after, lap.min_after);
}

TEST(SmootherSso, UntanglesTangledMesh) {
  TangledOptions t;
  t.target_elements = 300;
  const Mesh m = generate_tangled(t).mesh;
  ASSERT_GT(count_invalid_elements(m), 0u);
  Smoother s(m, SmoothOptions{});
  RunReport r = s.run();
  EXPECT_TRUE(r.was_tangled);
  EXPECT_TRUE(r.untangled);
  EXPECT_EQ(r.invalid_after, 0u);
}

TEST(SmootherSso, ExplainsFixedAndSingleFreeNodeElements) {
  // A 2 x 2 grid has one interior node: every element has a single free node, whose best place
  // is the centre; after smoothing each element is at its ceiling (exact: all other corners are
  // boundary nodes).
  Mesh m = testing::grid_mesh({2, 2, testing::GridCells::Quads, 0.3, 3});
  Smoother s(m, SmoothOptions{});
  s.run();
  std::vector<WorstElement> w = s.explain_worst(4);
  ASSERT_EQ(w.size(), 4u);
  for (const WorstElement& x : w) {
    EXPECT_EQ(x.free_nodes, 1);
    EXPECT_TRUE(x.ceiling_exact);
    EXPECT_EQ(x.verdict, WorstVerdict::AtCeiling) << x.message;
    EXPECT_NEAR(x.ceiling, 1.0, 1e-3);
  }
  // Pin the interior node: now nothing can move.
  SmoothOptions o;
  o.boundary.pins = {4};
  Smoother p(m, o);
  for (const WorstElement& x : p.explain_worst(2))
    EXPECT_EQ(x.verdict, WorstVerdict::AllNodesFixed);
}

TEST(SmootherSso, HistoryUndoAndReset) {
  Mesh m = testing::grid_mesh({5, 5, testing::GridCells::Triangles, 0.3, 2});
  Smoother s(m, quick());
  s.step();
  const std::vector<Vec3> after1 = s.mesh().points;
  s.step();
  s.jump_to(1);
  EXPECT_EQ(s.cycles_done(), 1);
  EXPECT_EQ(std::memcmp(after1.data(), s.mesh().points.data(), after1.size() * sizeof(Vec3)), 0);
  s.reset();
  EXPECT_EQ(std::memcmp(m.points.data(), s.mesh().points.data(), after1.size() * sizeof(Vec3)), 0);
}

// The guard re-checks only the elements around the nodes it pulled back; its report must still
// be a full check of the positions it leaves: the invalid count and the mean and minimum quality
// bit for bit, on meshes where the guard pulls back every cycle.
TEST(SmootherSso, GuardedStepReportsAFullCheckOfItsResult) {
  int rounds = 0;
  for (uint64_t seed : {1u, 2u, 3u})
    for (double stretch : {2.0, 4.0}) {  // long stretches: many proposals invert an element
      MixedOptions mo;
      mo.target_elements = 2000;
      mo.target_mean = 0.5;
      mo.seed = seed;
      const Mesh m = generate_mixed(mo).mesh;
      if (count_invalid_elements(m) != 0) continue;  // the guard acts on valid meshes only
      SmoothOptions o;
      o.keep_history = false;
      o.sso.stretch = stretch;
      Smoother s(m, o);
      for (int c = 0; c < 8; ++c) {
        const CycleReport r = s.step();
        rounds += r.guard_rounds;
        double mean = 0, min = 0;
        mean_min_quality(s.mesh(), Metric::Auto, &mean, &min);
        ASSERT_EQ(r.invalid, count_invalid_elements(s.mesh())) << "cycle " << c;
        ASSERT_EQ(std::memcmp(&r.mean_quality, &mean, sizeof mean), 0) << "cycle " << c;
        ASSERT_EQ(std::memcmp(&r.min_quality, &min, sizeof min), 0) << "cycle " << c;
      }
    }
  EXPECT_GT(rounds, 0) << "no cycle needed the guard: the test checks nothing";
}

// A step uses the cycle the previous step computed while checking its result only while nothing
// changed since: after a live option change, a pin, a change of boundary mode, a finish pass,
// set_positions, reset or jump_to, the next steps equal a fresh Smoother's steps from the same
// positions, pins and options.
TEST(SmootherSso, PreparedCycleNeverOutlivesItsPositionsOrOptions) {
  for (bool tri : {true, false}) {
    const Mesh m = testing::grid_mesh(
        {9, 8, tri ? testing::GridCells::Triangles : testing::GridCells::Quads, 0.35, 4});
    SmoothOptions o;
    o.keep_history = true;
    // The next step of `s` against a fresh engine on s's positions with s's options.
    auto expect_fresh = [&](Smoother& s, const char* what) {
      Mesh from = m;
      from.points = s.mesh().points;
      from.pinned = s.mesh().pinned;
      Smoother fresh(from, s.options());
      for (int k = 0; k < 2; ++k) {  // two: a stale cycle can hide in positions not yet shown
        s.step();
        fresh.step();
      }
      EXPECT_EQ(std::memcmp(s.mesh().points.data(), fresh.mesh().points.data(),
                            m.num_nodes() * sizeof(Vec3)),
                0)
          << what << (tri ? " (triangles)" : " (quads)");
    };
    Smoother s(m, o);
    s.step();
    s.options().sso.stretch = 1.3;  // live tuning, as the editor's slider
    expect_fresh(s, "stretch changed");
    s.options().sso.weights = WeightMode::QualityGain;
    expect_fresh(s, "weights changed");
    uint32_t interior = 0;
    while (m.boundary[interior]) ++interior;
    s.set_pinned(interior, true);  // the editor's pin: that node must not move any more
    expect_fresh(s, "after a pin");
    s.options().boundary.mode = BoundaryMode::Slide;
    s.refresh_constraints();
    expect_fresh(s, "boundary mode changed");
    // Back to fixed: a fresh engine would slide along the moved boundary, not the loaded one.
    s.options().boundary.mode = BoundaryMode::Fixed;
    s.refresh_constraints();
    expect_fresh(s, "boundary mode changed back");
    s.finish();
    expect_fresh(s, "after the finish pass");
    s.polish();
    expect_fresh(s, "after the polish");
    std::vector<Vec3> moved = s.mesh().points;
    for (Vec3& p : moved) p.x += 1e-3 * p.y;  // a shear keeps every element valid
    s.set_positions(moved);
    expect_fresh(s, "after set_positions");
    s.jump_to(0);
    expect_fresh(s, "after jump_to");
  }
}

}  // namespace
}  // namespace meshsmooth
