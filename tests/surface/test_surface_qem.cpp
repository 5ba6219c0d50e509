// Node quadrics (eq. 8) against hand-derived values, and the closed-form QEM shrink factor
// (eq. 9-10) against a numerical minimum of E(k).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/surface/quadric.h"
#include "core/surface/sso_surface.h"

namespace meshsmooth {
namespace {

TEST(SurfaceQuadric, PlaneQuadricIsSquaredDistance) {
  // z = 1: (0, 0, 1, -1); Q(3, 4, 5) = (5 - 1)^2.
  const Quadric z1 = Quadric::plane({0, 0, 1}, {7, -2, 1});
  EXPECT_DOUBLE_EQ(z1.evaluate({3, 4, 5}), 16.0);
  // x + y = 1: n = (1, 1, 0)/sqrt2, d = -1/sqrt2; (2, 2, 7) is (2 + 2 - 1)/sqrt2 away: Q = 9/2.
  const double s = 1.0 / std::sqrt(2.0);
  const Quadric xy = Quadric::plane({s, s, 0}, {1, 0, 0});
  EXPECT_NEAR(xy.evaluate({2, 2, 7}), 4.5, 1e-14);
  Quadric sum = z1;
  sum += xy;
  EXPECT_NEAR(sum.evaluate({2, 2, 7}), 36.0 + 4.5, 1e-13);
  EXPECT_NEAR(sum.evaluate({1, 0, 1}), 0.0, 1e-15);  // on both planes
  EXPECT_DOUBLE_EQ(sum.trace_a(), 2.0);              // two unit normals
}

// The corner of a cube: three quads in the planes x = 0, y = 0, z = 0 around node 0, outward
// normals -x, -y, -z. Each plane is counted once at node 0, so Q_0(p) = x^2 + y^2 + z^2, and a node
// on the edge x = y = 0 sees two planes: Q(p) = x^2 + y^2.
TEST(SurfaceQuadric, CubeCornerNodeQuadricsByHand) {
  Mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  m.add_element({0, 2, 4, 1});  // z = 0, normal -z
  m.add_element({0, 3, 5, 2});  // x = 0, normal -x
  m.add_element({0, 1, 6, 3});  // y = 0, normal -y
  validate_mesh(m, "cube-corner");
  const std::vector<Quadric> q = node_quadrics(m);
  const Vec3 p{0.3, -0.2, 0.5};
  EXPECT_NEAR(q[0].evaluate(p), 0.09 + 0.04 + 0.25, 1e-15);
  EXPECT_NEAR(q[3].evaluate(p), 0.09 + 0.04, 1e-15);  // node (0,0,1): planes x = 0 and y = 0
  for (size_t i = 0; i < m.num_nodes(); ++i) EXPECT_NEAR(q[i].evaluate(m.points[i]), 0.0, 1e-15);
}

double golden_section_min(const std::function<double(double)>& f, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  for (int it = 0; it < 200 && b - a > 1e-12; ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - g * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + g * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return normalized(Vec3{n(rng), n(rng), n(rng)});
}

TEST(SurfaceQem, ClosedFormKMatchesGoldenSection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 4;
    std::vector<Quadric> quadrics(n);
    std::vector<const Quadric*> qp(n);
    std::vector<Vec3> d(n);
    const Vec3 c{u(rng), u(rng), u(rng)};
    for (int i = 0; i < n; ++i) {
      for (int plane = 0; plane < 3 + trial % 5; ++plane)
        quadrics[i] += Quadric::plane(random_unit(rng), {u(rng), u(rng), u(rng)});
      qp[i] = &quadrics[i];
      d[i] = Vec3{u(rng), u(rng), u(rng)};
    }
    auto energy = [&](double k) {
      double e = 0;
      for (int i = 0; i < n; ++i) e += quadrics[i].evaluate(c + k * d[i]);
      return e;
    };
    // No fallback: k_qem is the bare minimiser of E (k itself is clamped to a positive range).
    const QemShrink s = qem_shrink_factor(c, d.data(), qp.data(), n, 1.0, 0.0, 1e300);
    ASSERT_FALSE(s.flat);
    const double k_numeric = golden_section_min(energy, -50, 50);
    EXPECT_NEAR(s.k_qem, k_numeric, 1e-6 * std::max(1.0, std::fabs(k_numeric)))
        << "trial " << trial;
    // The parabola's coefficients reproduce E.
    for (double k : {-1.0, 0.0, 0.5, 2.0})
      EXPECT_NEAR(s.alpha * k * k + 2 * s.beta * k + s.gamma, energy(k), 1e-9 * (1 + energy(k)));
  }
}

TEST(SurfaceQem, KDoesNotDependOnWhereTheElementLies) {
  // Quadrics held relative to their nodes: the same element and planes at the origin and at 1e9
  // (every point first snapped to the doubles at 1e9, so that the shift is exact) give the same
  // terms. On absolute coordinates c = d^2 ~ 1e18 there, and Q(x) cancels to noise.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const Vec3 shift{1e9, -2e9, 1e9};
  auto snap = [&](Vec3 p) { return (p + shift) - shift; };
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 3 + trial % 3;
    std::vector<Quadric> near(n), far(n);
    std::vector<const Quadric*> near_p(n), far_p(n);
    std::vector<Vec3> d(n);
    const Vec3 c = snap({u(rng), u(rng), u(rng)});
    for (int i = 0; i < n; ++i) {
      const Vec3 node = snap(c + Vec3{u(rng), u(rng), u(rng)});
      near[i].origin = node;
      far[i].origin = node + shift;
      for (int plane = 0; plane < 4; ++plane) {
        const Vec3 normal = random_unit(rng), point = snap(node + 0.1 * random_unit(rng));
        near[i] += Quadric::plane(normal, point, node);
        far[i] += Quadric::plane(normal, point + shift, node + shift);
      }
      near_p[i] = &near[i];
      far_p[i] = &far[i];
      d[i] = Vec3{u(rng), u(rng), u(rng)};
    }
    const QemShrink a = qem_shrink_factor(c, d.data(), near_p.data(), n, 1.0, 0.0, 1e300);
    const QemShrink b = qem_shrink_factor(c + shift, d.data(), far_p.data(), n, 1.0, 0.0, 1e300);
    EXPECT_EQ(a.k_qem, b.k_qem) << "trial " << trial;
    EXPECT_EQ(a.gamma, b.gamma) << "trial " << trial;
  }
}

TEST(SurfaceQem, DeformedElementMinimisesItsQuadricError) {
  // A bent patch: corners on a paraboloid, the quadric of each corner made of planes through it.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int trial = 0; trial < 50; ++trial) {
    Vec3 p[3] = {{0, 0, 0}, {1, 0, 0}, {0.2, 0.4, 0}};
    std::vector<Quadric> q(3);
    const Quadric* qp[3];
    for (int i = 0; i < 3; ++i) {
      p[i].x += u(rng);
      p[i].y += u(rng);
      p[i].z = 0.5 * (p[i].x * p[i].x + p[i].y * p[i].y);
      for (int plane = 0; plane < 5; ++plane)
        q[i] +=
            Quadric::plane(normalized(Vec3{-p[i].x, -p[i].y, 1} + 0.3 * random_unit(rng)), p[i]);
      qp[i] = &q[i];
    }
    SsoCycleParams params;
    Vec3 shrunk[3];
    QemShrink s;
    sso_surface_deform(p, 3, normalized(cross(p[1] - p[0], p[2] - p[0])), qp, params, 0.0, 1e300,
                       shrunk, &s);
    if (s.flat) continue;  // a regular input: nothing to minimise
    auto energy_at = [&](double scale) {
      // Rescale the returned corners about their centroid: E must not drop.
      const Vec3 c = (1.0 / 3) * (shrunk[0] + shrunk[1] + shrunk[2]);
      double e = 0;
      for (int i = 0; i < 3; ++i) e += q[i].evaluate(c + scale * (shrunk[i] - c));
      return e;
    };
    EXPECT_LE(energy_at(1.0), energy_at(1.01) + 1e-15);
    EXPECT_LE(energy_at(1.0), energy_at(0.99) + 1e-15);
  }
}

TEST(SurfaceQem, FlatNeighbourhoodFallsBackToPlanarK) {
  // Every quadric made of planes containing the move directions: E is constant in k.
  const Quadric plane = Quadric::plane({0, 0, 1}, {0, 0, 0.5});
  const Quadric* qp[3] = {&plane, &plane, &plane};
  const Vec3 d[3] = {{1, 0, 0}, {0, 1, 0}, {-1, -1, 0}};
  const QemShrink s = qem_shrink_factor({0.3, 0.1, 0.5}, d, qp, 3, 0.87, 1e-10, 2.0);
  EXPECT_TRUE(s.flat);
  EXPECT_EQ(s.k, 0.87);
  EXPECT_EQ(s.alpha, 0.0);
}

TEST(SurfaceQem, ClampKeepsKNearPlanar) {
  // A single steep plane through the centroid: E(k) = k^2 alpha + 2 beta k with -beta/alpha huge.
  const Quadric q = Quadric::plane(normalized(Vec3{0, 1e-3, 1}), {0, 0, -1});
  const Quadric* qp[3] = {&q, &q, &q};
  const Vec3 d[3] = {{1, 0, 0}, {0, 1, 0}, {-1, -1, 0}};
  const QemShrink s = qem_shrink_factor({0, 0, 0}, d, qp, 3, 1.0, 0.0, 2.0);
  EXPECT_FALSE(s.flat);
  EXPECT_GE(s.k, 0.5);
  EXPECT_LE(s.k, 2.0);
}

}  // namespace
}  // namespace meshsmooth
