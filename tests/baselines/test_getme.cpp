// GETMe: the element transformation against an independent complex-number implementation of the
// two-step construction (paper eqs. (1)-(2)), regular polygons as fixed points, centroid and
// perimeter, convergence of single polygons; the smoothing loops on jittered grids: fixed and
// pinned nodes, validity, similarity invariance, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "core/baselines/getme.h"
#include "core/baselines/laplace.h"
#include "core/quality/quality.h"
#include "generate/distort.h"
#include "generate/generate.h"
#include "tests/support/test_meshes.h"

using namespace meshsmooth;

namespace {

using meshsmooth::testing::generator_meshes;
using meshsmooth::testing::grid_mesh;
using meshsmooth::testing::GridCells;
using meshsmooth::testing::GridLayout;
using meshsmooth::testing::l_shape_fan;

using cplx = std::complex<double>;

std::vector<Vec2> regular_polygon(int n, double radius, double phase, Vec2 centre) {
  std::vector<Vec2> p(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2 * kPi * k / n;
    p[size_t(k)] = {centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)};
  }
  return p;
}

// A random counter-clockwise star-shaped polygon (sorted random angles, random radii); it may be
// non-convex.
std::vector<Vec2> random_polygon(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> ang(0, 2 * kPi), rad(0.2, 2.0), off(-5, 5);
  std::vector<double> a(static_cast<size_t>(n));
  for (double& x : a) x = ang(rng);
  std::sort(a.begin(), a.end());
  const Vec2 c{off(rng), off(rng)};
  std::vector<Vec2> p(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double r = rad(rng);
    p[size_t(k)] = {c.x + r * std::cos(a[size_t(k)]), c.y + r * std::sin(a[size_t(k)])};
  }
  return p;
}

Vec2 centroid(const std::vector<Vec2>& p) {
  Vec2 c{};
  for (Vec2 q : p) c += q;
  return (1.0 / double(p.size())) * c;
}

double perimeter(const std::vector<Vec2>& p) {
  double s = 0;
  for (size_t k = 0; k < p.size(); ++k) s += norm(p[(k + 1) % p.size()] - p[k]);
  return s;
}

// The generalised two-step construction written out with complex numbers, independently of the
// library's expanded coefficients: a_k = w z_{k-1} + (1 - w) z_k, then
// z'_k = (1 - conj w) a_k + conj(w) a_{k+1}, w = lambda + i (1 - lambda) tan(theta). At lambda = 0
// these are the paper's eqs. (1) and (2) verbatim (w = i tan(theta), conj w = -w).
std::vector<Vec2> two_step(const std::vector<Vec2>& z, double lambda, double theta) {
  const int n = int(z.size());
  const cplx w(lambda, (1 - lambda) * std::tan(theta));
  std::vector<cplx> a(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const cplx zk(z[size_t(k)].x, z[size_t(k)].y);
    const cplx zp(z[size_t((k + n - 1) % n)].x, z[size_t((k + n - 1) % n)].y);
    a[size_t(k)] = w * zp + (1.0 - w) * zk;
  }
  std::vector<Vec2> out(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const cplx r = (1.0 - std::conj(w)) * a[size_t(k)] + std::conj(w) * a[size_t((k + 1) % n)];
    out[size_t(k)] = {r.real(), r.imag()};
  }
  return out;
}

double mesh_min(const Mesh& m) {
  double q = 2;
  for (size_t e = 0; e < m.num_elements(); ++e)
    q = std::min(q, element_quality(m, e, Metric::MeanRatio));
  return q;
}

size_t count_invalid(const Mesh& m) {
  size_t n = 0;
  for (size_t e = 0; e < m.num_elements(); ++e)
    n += element_quality(m, e, Metric::MeanRatio) > 0 ? 0 : 1;
  return n;
}

void similarity(Mesh& m, double s, double angle, Vec2 t) {
  const double c = std::cos(angle), sn = std::sin(angle);
  for (Vec3& p : m.points) {
    const double x = p.x, y = p.y;
    p.x = s * (c * x - sn * y) + t.x;
    p.y = s * (sn * x + c * y) + t.y;
  }
}

}  // namespace

TEST(Getme, DefaultAngles) {
  EXPECT_DOUBLE_EQ(getme_default_theta(3), kPi / 4);
  EXPECT_DOUBLE_EQ(getme_default_theta(4), kPi / 6);
  for (int n = 5; n <= 12; ++n) EXPECT_DOUBLE_EQ(getme_default_theta(n), kPi / n);
}

TEST(Getme, TransformIsTheTwoStepConstruction) {
  std::mt19937 rng(3);
  for (int n = 3; n <= 8; ++n)
    for (double lambda : {0.0, 0.3, 0.5}) {
      const std::vector<Vec2> z = random_polygon(n, rng);
      const double theta = getme_default_theta(n);
      const std::vector<Vec2> expect = two_step(z, lambda, theta);
      std::vector<Vec2> got(static_cast<size_t>(n));
      getme_transform_polygon(z.data(), n, got.data(), {lambda, theta});
      for (int k = 0; k < n; ++k) {
        EXPECT_NEAR(got[size_t(k)].x, expect[size_t(k)].x, 1e-12) << n << " " << lambda;
        EXPECT_NEAR(got[size_t(k)].y, expect[size_t(k)].y, 1e-12) << n << " " << lambda;
      }
    }
}

TEST(Getme, TriangleByHand) {
  // lambda = 1/2, theta = pi/4: c1 = 1/2, c2 = 0, c3 = 1, so z'_k = z_k + R(z_{k+1} - z_{k-1})/2.
  // For (0,0), (1,0), (0,1): z'_0 = (0,0) + R((1,0) - (0,1))/2 = R(1,-1)/2 = (-1/2, -1/2),
  // z'_1 = (1,0) + R((0,1) - (0,0))/2 = (1.5, 0), z'_2 = (0,1) + R((0,0) - (1,0))/2 = (0, 1.5).
  const Vec2 z[3] = {{0, 0}, {1, 0}, {0, 1}};
  Vec2 out[3];
  getme_transform_polygon(z, 3, out, {});
  EXPECT_NEAR(out[0].x, -0.5, 1e-15);
  EXPECT_NEAR(out[0].y, -0.5, 1e-15);
  EXPECT_NEAR(out[1].x, 1.5, 1e-15);
  EXPECT_NEAR(out[1].y, 0.0, 1e-15);
  EXPECT_NEAR(out[2].x, 0.0, 1e-15);
  EXPECT_NEAR(out[2].y, 1.5, 1e-15);
  // The right isosceles triangle (mean ratio sqrt(3)/2) gets closer to equilateral.
  EXPECT_GT(mean_ratio(out, 3), 0.999);
}

TEST(Getme, RegularPolygonIsAFixedPoint) {
  for (int n = 3; n <= 8; ++n)
    for (double radius : {1e-3, 1.0, 250.0})
      for (double phase : {0.0, 0.4, 2.0}) {
        const std::vector<Vec2> z = regular_polygon(n, radius, phase, {3.5, -7.0});
        std::vector<Vec2> out(static_cast<size_t>(n));
        getme_transform_element(z.data(), n, out.data());
        for (int k = 0; k < n; ++k) {
          EXPECT_NEAR(out[size_t(k)].x, z[size_t(k)].x, 1e-12 * (radius + 7)) << "n=" << n;
          EXPECT_NEAR(out[size_t(k)].y, z[size_t(k)].y, 1e-12 * (radius + 7)) << "n=" << n;
        }
      }
}

TEST(Getme, KeepsCentroidAndScalesToThePerimeter) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 50; ++trial)
    for (int n = 3; n <= 8; ++n) {
      const std::vector<Vec2> z = random_polygon(n, rng);
      std::vector<Vec2> raw(static_cast<size_t>(n)), scaled(static_cast<size_t>(n));
      getme_transform_polygon(z.data(), n, raw.data(), {});
      getme_transform_element(z.data(), n, scaled.data());
      const Vec2 c = centroid(z), cr = centroid(raw), cs = centroid(scaled);
      EXPECT_NEAR(cr.x, c.x, 1e-12);
      EXPECT_NEAR(cr.y, c.y, 1e-12);
      EXPECT_NEAR(cs.x, c.x, 1e-12);
      EXPECT_NEAR(cs.y, c.y, 1e-12);
      EXPECT_NEAR(perimeter(scaled), perimeter(z), 1e-12 * perimeter(z));
    }
}

TEST(Getme, CounterClockwiseNearRegularPolygonBecomesMoreRegular) {
  // With the transformation's rotation the wrong way round, the clockwise eigenmode would grow
  // and a perturbed counter-clockwise polygon would get worse.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  for (int n = 3; n <= 8; ++n)
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<Vec2> z = regular_polygon(n, 1.0, 0.1 * trial, {0, 0});
      for (Vec2& p : z) p += Vec2{u(rng), u(rng)};
      std::vector<Vec2> out(static_cast<size_t>(n));
      getme_transform_element(z.data(), n, out.data());
      EXPECT_GT(mean_ratio(out.data(), n), mean_ratio(z.data(), n)) << "n=" << n;
    }
}

TEST(Getme, RandomPolygonsBecomeRegular) {
  // Iterations until mean ratio > 0.999, worst over 200 random polygons per size. Bounds are
  // from the eigenvalue ratio of the two leading modes (about 0.07 for triangles, 0.27 for quads,
  // 0.65 for pentagons, 0.75 for hexagons per step) with margin for bad starts.
  std::mt19937 rng(2024);
  const int bound[4] = {6, 10, 30, 40};
  for (int n = 3; n <= 6; ++n) {
    int worst = 0;
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<Vec2> z = random_polygon(n, rng), next(static_cast<size_t>(n));
      int it = 0;
      while (mean_ratio(z.data(), n) <= 0.999 && it < 1000) {
        getme_transform_element(z.data(), n, next.data());
        z.swap(next);
        ++it;
      }
      worst = std::max(worst, it);
    }
    EXPECT_LE(worst, bound[n - 3]) << "n=" << n;
    std::printf(
        "[ GETMe    ] %d-gon: mean ratio > 0.999 within %d transformations (worst of 200)"
        "\n",
        n, worst);
  }
}

TEST(Getme, RegularQuadGridDoesNotMove) {
  Mesh m = grid_mesh({6, 5, GridCells::Quads, 0.0, 1, GridLayout::UnitCells});
  const Mesh start = m;
  GetmeCycleReport r = getme_simultaneous_cycle(m);
  EXPECT_LT(r.max_move, 1e-14);
  EXPECT_EQ(r.nodes_reset, 0u);
  EXPECT_NEAR(r.mean_quality, 1.0, 1e-14);
  GetmeResult s = getme_sequential(m);
  EXPECT_NEAR(s.min_after, 1.0, 1e-14);
  for (size_t i = 0; i < m.num_nodes(); ++i) EXPECT_NEAR(m.points[i].x, start.points[i].x, 1e-14);
}

TEST(Getme, FixedAndPinnedNodesAreBitIdentical) {
  for (int kind : {0, 1, 2}) {
    Mesh m = grid_mesh({8, 7, GridCells(kind), 0.35, 21u + unsigned(kind), GridLayout::UnitCells});
    for (size_t i = 0; i < m.num_nodes(); i += 4) m.pinned[i] = 1;
    for (Vec3& p : m.points) p.z = -1.5;
    const Mesh start = m;
    for (int c = 0; c < 5; ++c) getme_simultaneous_cycle(m);
    getme_smooth(m);
    getme_sequential(m);
    size_t moved = 0;
    for (size_t i = 0; i < m.num_nodes(); ++i) {
      EXPECT_EQ(m.points[i].z, -1.5);
      if (m.is_fixed(i)) {
        EXPECT_EQ(m.points[i].x, start.points[i].x) << "node " << i;
        EXPECT_EQ(m.points[i].y, start.points[i].y) << "node " << i;
      } else {
        moved += m.points[i].x != start.points[i].x ? 1 : 0;
      }
    }
    EXPECT_GT(moved, 0u);
  }
}

TEST(Getme, LShapeIsNotInverted) {
  Mesh m = l_shape_fan();
  GetmeSmoothResult r = getme_smooth(m);
  EXPECT_EQ(count_invalid(m), 0u);
  EXPECT_EQ(r.invalid_after, 0u);
  // GETMe's simultaneous phase optimises the mean, here at some cost to the minimum.
  EXPECT_GE(r.mean_after, r.mean_before);
  EXPECT_LT(m.points[0].x, 1.0);  // still inside the kernel [0,1]^2
  EXPECT_LT(m.points[0].y, 1.0);
}

TEST(Getme, ReachesTheCeilingOfASingleFreeNode) {
  // One free node P inside a fixed scalene triangle ABC, joined to its corners: the best minimum
  // quality attainable is max over P of min(q(PAB), q(PBC), q(PCA)), found here by a grid search
  // refined by a pattern search. The GETMe authors report that their method reaches such ceilings
  // (the sequential phase balances the worst elements).
  const Vec2 a{0, 0}, b{3, 0.4}, c{0.8, 2.1};
  auto min_at = [&](Vec2 p) {
    const Vec2 t0[3] = {p, a, b}, t1[3] = {p, b, c}, t2[3] = {p, c, a};
    return std::min({mean_ratio(t0, 3), mean_ratio(t1, 3), mean_ratio(t2, 3)});
  };
  Vec2 best_p{};
  double ceiling = -2;
  for (int i = 0; i <= 100; ++i)
    for (int j = 0; j <= 100; ++j) {
      const Vec2 p{3.0 * i / 100, 2.1 * j / 100};
      if (min_at(p) > ceiling) {
        ceiling = min_at(p);
        best_p = p;
      }
    }
  for (double h = 0.05; h > 1e-10;) {
    bool improved = false;
    for (int d = 0; d < 8; ++d) {
      const Vec2 p = best_p + h * Vec2{std::cos(d * kPi / 4), std::sin(d * kPi / 4)};
      if (min_at(p) > ceiling) {
        ceiling = min_at(p);
        best_p = p;
        improved = true;
      }
    }
    if (!improved) h *= 0.5;
  }
  ASSERT_GT(ceiling, 0.5);
  for (Vec2 start : {Vec2{0.3, 0.3}, Vec2{2.0, 0.5}, Vec2{1.0, 1.5}}) {
    Mesh m;
    m.points = {{start.x, start.y, 0}, {a.x, a.y, 0}, {b.x, b.y, 0}, {c.x, c.y, 0}};
    m.add_element({0, 1, 2});
    m.add_element({0, 2, 3});
    m.add_element({0, 3, 1});
    validate_mesh(m, "single free node");
    GetmeSmoothResult r = getme_smooth(m);
    EXPECT_GT(r.min_after, ceiling - 2e-3) << "start " << start.x << ", " << start.y;
    EXPECT_LE(r.min_after, ceiling + 1e-9);
  }
}

TEST(Getme, GuardNeverMakesAValidMeshInvalid) {
  // Strongly jittered grids, default and aggressive parameters (lambda = 0 is the original
  // transformation and moves nodes furthest), many seeds; each cycle must leave no element
  // invalid. The aggressive runs must actually exercise the guard.
  size_t meshes = 0, resets = 0;
  for (unsigned seed = 1; seed <= 20; ++seed)
    for (int kind : {0, 1, 2}) {
      Mesh m = grid_mesh(
          {8, 8, GridCells(kind), 0.45, seed * 31u + unsigned(kind), GridLayout::UnitCells});
      if (count_invalid(m)) continue;
      ++meshes;
      for (double lambda : {0.5, 0.0}) {
        GetmeSimultaneousOptions opt;
        opt.transform.lambda = lambda;
        opt.transform.theta = lambda == 0 ? 1.2 : 0;
        Mesh w = m;
        for (int c = 0; c < 6; ++c) {
          GetmeCycleReport r = getme_simultaneous_cycle(w, opt);
          resets += r.nodes_reset;
          ASSERT_EQ(r.invalid_elements, 0u) << "seed " << seed << " kind " << kind;
          ASSERT_EQ(count_invalid(w), 0u);
        }
        GetmeSequentialOptions seq;
        seq.transform = opt.transform;
        seq.rho = 0.5;
        GetmeResult s = getme_sequential(w, seq);
        ASSERT_EQ(s.invalid_after, 0u);
        ASSERT_EQ(count_invalid(w), 0u);
      }
    }
  EXPECT_GE(meshes, 15u);
  EXPECT_GT(resets, 0u);
}

TEST(Getme, SequentialNeverLowersTheMinimumAndSimultaneousKeepsTheBestMean) {
  for (unsigned seed = 1; seed <= 6; ++seed)
    for (int kind : {0, 1, 2}) {
      Mesh m = grid_mesh(
          {10, 9, GridCells(kind), 0.4, seed + 100u * unsigned(kind), GridLayout::UnitCells});
      const double min0 = mesh_min(m);
      GetmeResult a = getme_simultaneous(m);
      EXPECT_GE(a.mean_after, a.mean_before);
      EXPECT_GE(a.cycles, 1);
      GetmeResult b = getme_sequential(m);
      EXPECT_GE(b.min_after, b.min_before);
      EXPECT_DOUBLE_EQ(b.min_before, a.min_after);
      EXPECT_DOUBLE_EQ(b.min_after, mesh_min(m));
      EXPECT_GT(b.min_after, min0);
    }
}

TEST(Getme, PropertiesOnGeneratorMeshes) {
  for (Mesh m : generator_meshes()) {
    ASSERT_EQ(count_invalid(m), 0u);
    for (size_t i = 0; i < m.num_nodes(); i += 7) m.pinned[i] = 1;
    const Mesh start = m;
    for (int c = 0; c < 5; ++c) {
      GetmeCycleReport r = getme_simultaneous_cycle(m);
      ASSERT_EQ(r.invalid_elements, 0u);
    }
    GetmeSmoothResult r = getme_smooth(m);
    EXPECT_EQ(r.invalid_after, 0u);
    EXPECT_EQ(count_invalid(m), 0u);
    // Each phase keeps its own objective's best: the simultaneous one the mean, the sequential one
    // the minimum (it may trade some mean for it).
    EXPECT_GE(r.simultaneous.mean_after, r.simultaneous.mean_before);
    EXPECT_GE(r.sequential.min_after, r.sequential.min_before);
    for (size_t i = 0; i < m.num_nodes(); ++i) {
      if (!m.is_fixed(i)) continue;
      ASSERT_EQ(m.points[i].x, start.points[i].x);
      ASSERT_EQ(m.points[i].y, start.points[i].y);
    }
  }
}

TEST(Getme, PerturbedQuadGridApproachesTheRegularGrid) {
  Mesh m = grid_mesh({12, 12, GridCells::Quads, 0.3, 77, GridLayout::UnitCells});
  GetmeSmoothResult r = getme_smooth(m);
  EXPECT_GT(r.mean_after, 0.99);
  EXPECT_GT(r.min_after, 0.95);
  EXPECT_GT(r.mean_after, r.mean_before);
}

TEST(Getme, InvariantUnderSimilarity) {
  for (int kind : {0, 1, 2}) {
    Mesh a = grid_mesh({7, 6, GridCells(kind), 0.35, 41u + unsigned(kind), GridLayout::UnitCells});
    Mesh b = a;
    const double s = 0.37, angle = -2.1;
    const Vec2 t{1e3, -250.0};
    similarity(b, s, angle, t);
    for (int c = 0; c < 5; ++c) {
      getme_simultaneous_cycle(a);
      getme_simultaneous_cycle(b);
    }
    GetmeSequentialOptions seq;
    seq.max_steps = 3000;  // a fixed number of steps, so that stopping decisions cannot differ
    seq.rounds_without_gain = 1000;
    getme_sequential(a, seq);
    getme_sequential(b, seq);
    similarity(a, s, angle, t);
    const double size = s * 7;
    for (size_t i = 0; i < a.num_nodes(); ++i) {
      EXPECT_NEAR(a.points[i].x, b.points[i].x, 1e-9 * size) << "kind " << kind;
      EXPECT_NEAR(a.points[i].y, b.points[i].y, 1e-9 * size) << "kind " << kind;
    }
  }
}

TEST(Getme, Deterministic) {
  Mesh a = grid_mesh({9, 9, GridCells::MixedEveryThird, 0.4, 5, GridLayout::UnitCells}), b = a;
  getme_smooth(a);
  getme_smooth(b);
  for (size_t i = 0; i < a.num_nodes(); ++i) {
    EXPECT_EQ(a.points[i].x, b.points[i].x);
    EXPECT_EQ(a.points[i].y, b.points[i].y);
  }
}

TEST(Getme, RejectsSurfaceMeshes) {
  Mesh m = grid_mesh({3, 3, GridCells::Triangles, 0.0, 1, GridLayout::UnitCells});
  m.dim = 3;
  EXPECT_THROW(getme_simultaneous_cycle(m), std::invalid_argument);
  EXPECT_THROW(getme_sequential(m), std::invalid_argument);
}

namespace {

// Gauss-Seidel max-min optimisation: each free node in turn is moved by a pattern search to
// maximise the minimum mean ratio of its elements. A reference for "the best minimum attainable
// by moving nodes" (a local optimum, not a proof of the global one).
void maximin_sweeps(Mesh& m, const NodeNeighbours& nb, int sweeps) {
  auto local_min = [&m](size_t i) {
    double q = 2;
    for (uint32_t k = m.node_elem_offsets[i]; k < m.node_elem_offsets[i + 1]; ++k)
      q = std::min(q, element_quality(m, m.node_elems[k], Metric::MeanRatio));
    return q;
  };
  for (int s = 0; s < sweeps; ++s)
    for (size_t i = 0; i < m.num_nodes(); ++i) {
      if (!is_free_node(m, i)) continue;
      double best = local_min(i);
      if (best > 0.9) continue;  // only the nodes that can matter for the minimum
      double h = 0;
      for (uint32_t k = nb.offsets[i]; k < nb.offsets[i + 1]; ++k)
        h = std::max(h, norm(xy(m.points[nb.nodes[k]]) - xy(m.points[i])));
      h *= 0.1;
      Vec3 p = m.points[i];
      while (h > 1e-9) {
        bool improved = false;
        for (int d = 0; d < 8; ++d) {
          m.points[i] = {p.x + h * std::cos(d * kPi / 4), p.y + h * std::sin(d * kPi / 4), p.z};
          const double q = local_min(i);
          if (q > best) {
            best = q;
            p = m.points[i];
            improved = true;
          }
        }
        m.points[i] = p;
        if (!improved) h *= 0.5;
      }
    }
}

}  // namespace

// The faithfulness check on a gear plate like the one GETMe's authors test on: the hard plate's
// recipe (graded Delaunay gear, distorted to mean 0.77, planted slivers) without its pin holes.
// On the pin-hole fans of generate_hard_plate every step towards the worst sliver's target
// inverts a neighbouring sliver, so sequential GETMe stalls there (docs/baselines.md); that is a
// limit of the method, which the SSO finish pass gets past. About two seconds.
TEST(GetmeFaithfulness, GearPlate) {
  GearPlateOptions o;
  o.seed = 1;
  o.target_elements = 14000;
  o.grading = 3;
  GeneratedMesh g = generate_plate_unstructured(o);
  SeededRandom rng(1 ^ 0x5851f42d4c957f2dull);
  DistortOptions d;
  d.target_mean = 0.77;
  d.min_quality = 0.02;
  distort_to_mean_quality(g.mesh, d, rng);
  plant_bad_elements(g.mesh, 0.002, 3, rng);
  const Mesh start = g.mesh;
  auto report = [](const char* name, const Mesh& m, double seconds) {
    double sum = 0, qmin = 2, rsum = 0, rmin = 2;
    for (size_t e = 0; e < m.num_elements(); ++e) {
      const double q = element_quality(m, e, Metric::MeanRatio);
      const double r = element_quality(m, e, Metric::RadiusRatio);
      sum += q, qmin = std::min(qmin, q), rsum += r, rmin = std::min(rmin, r);
    }
    const double ne = double(m.num_elements());
    std::printf("%-22s mean ratio %.4f / %.4f   radius ratio %.4f / %.4f   inverted %zu   %.3f s\n",
                name, sum / ne, qmin, rsum / ne, rmin, count_invalid(m), seconds);
  };
  auto seconds = [](auto t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  report("initial", start, 0);
  const NodeNeighbours nb = build_node_neighbours(start);
  Mesh plain = start, smart = start, getme = start;
  auto t0 = std::chrono::steady_clock::now();
  for (int c = 0; c < 50; ++c) laplace_cycle(plain, nb);
  report("laplace x50", plain, seconds(t0));
  t0 = std::chrono::steady_clock::now();
  for (int c = 0; c < 50; ++c) smart_laplace_cycle(smart, nb);
  report("smart-laplace x50", smart, seconds(t0));
  GetmeSmoothResult r = getme_smooth(getme);
  std::printf("getme: %d simultaneous cycles (%.3f s), %zu sequential steps (%.3f s)\n",
              r.simultaneous.cycles, r.simultaneous.seconds, r.sequential.steps,
              r.sequential.seconds);
  report("getme", getme, r.seconds);
  EXPECT_EQ(count_invalid(smart), 0u);
  EXPECT_EQ(count_invalid(getme), 0u);
  EXPECT_GT(r.min_after, mesh_min(plain) + 0.1);  // GETMe's minimum far above Laplacian's
  EXPECT_GT(r.mean_after, 0.94);
  Mesh polished = getme;
  maximin_sweeps(polished, nb, 20);
  std::printf("max-min optimisation from GETMe's result: minimum %.4f -> %.4f\n", r.min_after,
              mesh_min(polished));
  // GETMe ends near a max-min optimum: within 1% of what optimising every free node in turn for
  // its worst element reaches from GETMe's result (measured 0.7985 against 0.8050 on seed 1; the
  // gear of the issue: 0.3355 against a ceiling of 0.337).
  EXPECT_LT(mesh_min(polished) - r.min_after, 0.01 * mesh_min(polished));
}
