// Quality metrics against hand-derived values and properties (range, sign, invariance). Every
// expected number is derived in the comment next to it, never taken from the code under test.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/quality/quality.h"
#include "tests/support/test_meshes.h"

using namespace meshsmooth;

namespace {

constexpr Metric kAllMetrics[] = {Metric::RadiusRatio, Metric::MeanRatio, Metric::ScaledJacobian,
                                  Metric::MinAngle};
const double kSqrt2 = std::sqrt(2.0), kSqrt3 = std::sqrt(3.0);

double q(Metric m, const std::vector<Vec2>& p) {
  return polygon_quality(m, p.data(), int(p.size()));
}

std::vector<Vec2> regular_polygon(int n, double radius = 1.0, double phase = 0.0,
                                  Vec2 centre = {}) {
  std::vector<Vec2> p;
  for (int k = 0; k < n; ++k) {
    double t = phase + 2 * kPi * k / n;
    p.push_back({centre.x + radius * std::cos(t), centre.y + radius * std::sin(t)});
  }
  return p;
}

std::vector<Vec2> reversed(std::vector<Vec2> p) {
  return {p.rbegin(), p.rend()};
}

// Random similarity x -> s R x + t.
struct Similarity {
  double s, c, sn;
  Vec2 t;
  Vec2 operator()(Vec2 x) const {
    return {s * (c * x.x - sn * x.y) + t.x, s * (sn * x.x + c * x.y) + t.y};
  }
};
Similarity random_similarity(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(0, 2 * kPi), logscale(-6, 6), shift(-1e3, 1e3);
  double a = angle(rng);
  return {std::exp(logscale(rng)), std::cos(a), std::sin(a), {shift(rng), shift(rng)}};
}

// A random convex polygon: n distinct points on a circle at sorted random angles,
// counter-clockwise.
std::vector<Vec2> random_convex(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0, 2 * kPi);
  std::vector<double> t(static_cast<size_t>(n));
  for (;;) {
    for (double& x : t) x = u(rng);
    std::sort(t.begin(), t.end());
    bool separated = true;  // keep corners well apart so the polygon is far from degenerate
    for (int k = 0; k < n; ++k) {
      double gap = (k + 1 < n ? t[size_t(k + 1)] : t[0] + 2 * kPi) - t[size_t(k)];
      separated = separated && gap > 1e-3 && gap < kPi - 1e-3;
    }
    if (separated) break;
  }
  std::vector<Vec2> p;
  for (double x : t) p.push_back({std::cos(x), std::sin(x)});
  return p;
}

double triangle_area(Vec2 a, Vec2 b, Vec2 c) {
  return 0.5 * cross(b - a, c - a);
}

}  // namespace

TEST(Quality, MetricNamesRoundTrip) {
  for (Metric m : {Metric::Auto, Metric::RadiusRatio, Metric::MeanRatio, Metric::ScaledJacobian,
                   Metric::MinAngle})
    EXPECT_EQ(parse_metric(metric_name(m)), m);
  EXPECT_EQ(parse_metric("auto"), Metric::Auto);
  EXPECT_EQ(parse_metric("mean-ratio"), Metric::MeanRatio);
  EXPECT_FALSE(parse_metric("meanratio").has_value());
  EXPECT_FALSE(parse_metric("").has_value());
}

TEST(Quality, EquilateralTriangleIsOneForEveryMetric) {
  // Sides a = b = c: radius ratio a^3 / a^3 = 1; mean ratio 4 sqrt3 A / (3 a^2) with
  // A = sqrt3/4 a^2 gives 1; every corner is 60 degrees, so scaled Jacobian sin60/sin60 = 1 and
  // min angle 60/60 = 1.
  std::vector<Vec2> p = {{0, 0}, {1, 0}, {0.5, kSqrt3 / 2}};
  for (Metric m : kAllMetrics) EXPECT_NEAR(q(m, p), 1.0, 1e-14) << metric_name(m);
  EXPECT_NEAR(q(Metric::Auto, p), 1.0, 1e-14);
}

TEST(Quality, RightIsoscelesTriangle) {
  // Legs 1, 1, hypotenuse sqrt2, area 1/2.
  std::vector<Vec2> p = {{0, 0}, {1, 0}, {0, 1}};
  // Radius ratio: a = sqrt2 (opposite the right angle), b = c = 1:
  // (b+c-a)(c+a-b)(a+b-c)/(abc) = (2-sqrt2) sqrt2 sqrt2 / sqrt2 = (2-sqrt2) sqrt2 = 2(sqrt2-1).
  EXPECT_NEAR(radius_ratio(p[0], p[1], p[2]), 2 * (kSqrt2 - 1), 1e-14);
  // Mean ratio: 4 sqrt3 A / (a^2+b^2+c^2) = 4 sqrt3 (1/2) / (1+1+2) = sqrt3/2.
  EXPECT_NEAR(mean_ratio(p.data(), 3), kSqrt3 / 2, 1e-14);
  // Scaled Jacobian: corner sines sin90 = 1, sin45 = sqrt2/2 (twice); min sqrt2/2 over the
  // equilateral's sin60 = sqrt3/2 gives sqrt2/sqrt3 = sqrt(2/3).
  EXPECT_NEAR(scaled_jacobian(p.data(), 3), std::sqrt(2.0 / 3.0), 1e-14);
  // Min angle: 45 degrees over 60 = 3/4.
  EXPECT_NEAR(min_angle(p.data(), 3), 0.75, 1e-14);
}

TEST(Quality, UnitSquareAndRegularHexagonMeanRatioOne) {
  // Square: W = I for quads and every corner's D_k is a rotation (orthonormal columns, det 1), so
  // S_k = D_k, det S_k = 1, |S_k|_F^2 = 2 and q_k = 2*1/2 = 1.
  std::vector<Vec2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(mean_ratio(square.data(), 4), 1.0, 1e-14);
  EXPECT_NEAR(scaled_jacobian(square.data(), 4), 1.0, 1e-14);  // sin90/sin90
  EXPECT_NEAR(min_angle(square.data(), 4), 1.0, 1e-14);        // 90/90
  // Hexagon: each D_k is s R_k W for a rotation R_k and the edge length s, so S_k = s R_k,
  // det = s^2, |S_k|_F^2 = 2 s^2, q_k = 1.
  std::vector<Vec2> hexagon = regular_polygon(6, 2.5);
  EXPECT_NEAR(mean_ratio(hexagon.data(), 6), 1.0, 1e-14);
}

TEST(Quality, RegularPolygonsAreOneAtAnyPose) {
  // Regular n-gons, n = 3..12 (and every size up to 64, fewer poses), rotated, translated and
  // scaled: the regular element is 1 under every metric (for n > 3 radius-ratio falls back to mean
  // ratio). The offset is kept within 100 radii: further out, rounding the coordinates themselves
  // already distorts the polygon.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> phase(0, 2 * kPi), logr(-8, 8), shift(-100, 100);
  for (int n = 3; n <= kMaxElementSize; ++n)
    for (int trial = 0; trial < (n <= 12 ? 20 : 2); ++trial) {
      double r = std::exp(logr(rng));
      std::vector<Vec2> p = regular_polygon(n, r, phase(rng), {r * shift(rng), r * shift(rng)});
      for (Metric m : kAllMetrics) EXPECT_NEAR(q(m, p), 1.0, 1e-9) << metric_name(m) << " n=" << n;
      EXPECT_NEAR(q(Metric::Auto, p), 1.0, 1e-9);
    }
}

TEST(Quality, TwoByOneRectangle) {
  // Mean ratio with W = I (quads), so S_k = D_k. At corner (0,0): e1 = (2,0), e2 = (0,1), so
  // det S = 2 and |S|_F^2 = 4 + 1 = 5, q = 2*2/5 = 4/5. Every corner has one edge of length 2 and
  // one of length 1 at a right angle, so every q_k = 4/5 and the mean is 4/5.
  std::vector<Vec2> p = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_NEAR(mean_ratio(p.data(), 4), 0.8, 1e-14);
  // Angles alone do not see the stretch: all corners are right angles.
  EXPECT_NEAR(scaled_jacobian(p.data(), 4), 1.0, 1e-14);
  EXPECT_NEAR(min_angle(p.data(), 4), 1.0, 1e-14);
  // The same by the long side first: labelling does not matter.
  std::vector<Vec2> r = {{2, 1}, {0, 1}, {0, 0}, {2, 0}};
  EXPECT_NEAR(mean_ratio(r.data(), 4), 0.8, 1e-14);
}

TEST(Quality, ClockwiseTriangleIsNegative) {
  // The equilateral triangle run clockwise: every corner's det D_k is -sqrt3/2, so radius ratio
  // -1, mean ratio min q_k = -1, scaled Jacobian -sin60/sin60 = -1, min angle -60/60 = -1.
  std::vector<Vec2> cw = reversed({{0, 0}, {1, 0}, {0.5, kSqrt3 / 2}});
  for (Metric m : kAllMetrics) EXPECT_NEAR(q(m, cw), -1.0, 1e-14) << metric_name(m);
  // The right isosceles triangle clockwise: the signed versions of the values above.
  std::vector<Vec2> ri = reversed({{0, 0}, {1, 0}, {0, 1}});
  EXPECT_NEAR(q(Metric::RadiusRatio, ri), -2 * (kSqrt2 - 1), 1e-14);
  EXPECT_NEAR(q(Metric::MeanRatio, ri), -kSqrt3 / 2, 1e-14);
  for (Metric m : kAllMetrics) EXPECT_LT(q(m, ri), 0) << metric_name(m);
}

TEST(Quality, CollinearTriangleIsZero) {
  // Zero area: radius ratio has a factor a+b-c = 0 and a zero sign; every det D_k = 0 so mean
  // ratio and scaled Jacobian are 0; the smallest corner angle is 0 (the middle corner is 180).
  for (std::vector<Vec2> p : {std::vector<Vec2>{{0, 0}, {1, 0}, {2, 0}},
                              std::vector<Vec2>{{2, 0}, {1, 0}, {0, 0}},  // -0.0 cross product
                              std::vector<Vec2>{{0, 0}, {2, 2}, {1, 1}},
                              std::vector<Vec2>{{1, 1}, {1, 1}, {3, 5}}})  // coincident corners
    for (Metric m : kAllMetrics) EXPECT_EQ(q(m, p), 0.0) << metric_name(m);
}

TEST(Quality, ReflexQuadIsInvalid) {
  // Arrowhead (0,0), (2,1), (0,2), (0.5,1): counter-clockwise (shoelace 2A = 0 + 4 - 1 + 0 = 3)
  // with a reflex corner at (0.5,1): e1 = (-0.5,-1), e2 = (-0.5,1), det D = -0.5 - 0.5 = -1.
  std::vector<Vec2> p = {{0, 0}, {2, 1}, {0, 2}, {0.5, 1}};
  // Mean ratio (W = I): that corner has |D|_F^2 = 1.25 + 1.25 = 2.5, q = 2(-1)/2.5 = -0.8; not all
  // dets are positive, so the element scores the minimum q_k (the other corners are positive).
  EXPECT_NEAR(mean_ratio(p.data(), 4), -0.8, 1e-14);
  // Scaled Jacobian: that corner's det / (|e1||e2|) = -1 / 1.25 = -0.8, over sin90 = 1.
  EXPECT_NEAR(scaled_jacobian(p.data(), 4), -0.8, 1e-14);
  // Min angle: the interior angle there is 360 - acos(-0.6) = 233.13 degrees, seen signed as
  // -126.87 degrees; over 90 that is -1.41, clamped to -1.
  EXPECT_LT(min_angle(p.data(), 4), 0);
  EXPECT_EQ(min_angle(p.data(), 4), -1.0);
}

TEST(Quality, TriangleMeanRatioMatchesClosedForm) {
  // Property: for any triangle, with signed area A, mean ratio = 4 sqrt3 A / (a^2 + b^2 + c^2)
  // (|S_k|_F^2 = (2/3)(a^2+b^2+c^2) and det S_k = 4A/sqrt3 at every corner, so all q_k agree).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 5000; ++i) {
    Vec2 a{u(rng), u(rng)}, b{u(rng), u(rng)}, c{u(rng), u(rng)};
    double s2 = dot(b - a, b - a) + dot(c - b, c - b) + dot(a - c, a - c);
    double expected = 4 * kSqrt3 * triangle_area(a, b, c) / s2;
    Vec2 p[3] = {a, b, c};
    EXPECT_NEAR(mean_ratio(p, 3), expected, 1e-12);
  }
}

TEST(Quality, TriangleMetricsMatchIndependentFormulas) {
  // Property on random counter-clockwise triangles, against formulas computed another way:
  // radius ratio 2r/R with r = A/s and R = abc/(4A), so 2r/R = 8 A^2 / (s abc); angles from the
  // law of cosines for the scaled Jacobian (min sine / sin60) and min angle (min angle / 60).
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-10, 10);
  int tested = 0;
  while (tested < 5000) {
    Vec2 p[3] = {{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    double area = triangle_area(p[0], p[1], p[2]);
    if (area < 1e-3) continue;
    ++tested;
    double a = norm(p[2] - p[1]), b = norm(p[0] - p[2]), c = norm(p[1] - p[0]);
    double s = (a + b + c) / 2;
    EXPECT_NEAR(radius_ratio(p[0], p[1], p[2]), 8 * area * area / (s * a * b * c), 1e-9);
    double angles[3] = {std::acos((b * b + c * c - a * a) / (2 * b * c)),
                        std::acos((c * c + a * a - b * b) / (2 * c * a)),
                        std::acos((a * a + b * b - c * c) / (2 * a * b))};
    double min_sine = 2, min_ang = 10;
    for (double t : angles)
      min_sine = std::min(min_sine, std::sin(t)), min_ang = std::min(min_ang, t);
    EXPECT_NEAR(scaled_jacobian(p, 3), min_sine / (kSqrt3 / 2), 1e-7);
    EXPECT_NEAR(min_angle(p, 3), min_ang / (kPi / 3), 1e-7);
  }
}

TEST(Quality, AllMetricsInRangeOnRandomPolygons) {
  // Property: any polygon, simple or not, any orientation, scores in [-1, 1] and never NaN.
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> size(3, 12);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 500; ++i) {
      int n = size(rng);
      std::vector<Vec2> p(static_cast<size_t>(n));
      for (Vec2& x : p) x = {u(rng), u(rng)};
      for (Metric m : {Metric::Auto, Metric::RadiusRatio, Metric::MeanRatio, Metric::ScaledJacobian,
                       Metric::MinAngle}) {
        double v = q(m, p);
        ASSERT_FALSE(std::isnan(v));
        ASSERT_GE(v, -1.0);
        ASSERT_LE(v, 1.0);
      }
    }
  }
}

TEST(Quality, ConvexIsPositiveAndItsMirrorIsNot) {
  // Property: a convex counter-clockwise polygon has every det D_k > 0 and every corner angle in
  // (0, 180), so every metric is > 0; run clockwise, every det is < 0, so every metric is < 0.
  std::mt19937_64 rng(5);
  for (int i = 0; i < 2000; ++i) {
    int n = 3 + i % 10;
    std::vector<Vec2> p = random_convex(rng, n);
    for (Metric m : kAllMetrics) {
      EXPECT_GT(q(m, p), 0) << metric_name(m) << " n=" << n;
      EXPECT_LE(q(m, p), 1.0);
      EXPECT_LT(q(m, reversed(p)), 0) << metric_name(m) << " n=" << n;
    }
  }
}

TEST(Quality, InvariantUnderSimilarityAndRelabelling) {
  // Property: every metric depends only on shape: a rotation, uniform scale and translation, or
  // starting the polygon at another corner, leaves it unchanged.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    int n = 3 + i % 10;
    std::vector<Vec2> p(static_cast<size_t>(n));
    for (Vec2& x : p) x = {u(rng), u(rng)};
    Similarity t = random_similarity(rng);
    std::vector<Vec2> moved, shifted;
    for (Vec2 x : p) moved.push_back(t(x));
    for (int k = 0; k < n; ++k) shifted.push_back(p[size_t((k + 1) % n)]);
    for (Metric m : kAllMetrics) {
      EXPECT_NEAR(q(m, moved), q(m, p), 1e-9) << metric_name(m);
      EXPECT_NEAR(q(m, shifted), q(m, p), 1e-12) << metric_name(m);
    }
  }
}

TEST(Quality, SizeOutsideThreeToSixtyFourThrows) {
  std::vector<Vec2> p = regular_polygon(65);
  for (Metric m : kAllMetrics) {
    EXPECT_THROW(polygon_quality(m, p.data(), 65), std::invalid_argument);
    EXPECT_THROW(polygon_quality(m, p.data(), 2), std::invalid_argument);
  }
  // An unvalidated mesh with a 65-node element: refused, not read into a 64-corner buffer.
  Mesh big;
  std::vector<uint32_t> ids;
  for (Vec2 x : p) {
    ids.push_back(uint32_t(big.points.size()));
    big.points.push_back({x.x, x.y, 0});
  }
  big.add_element(ids.data(), 65);
  for (int dim : {2, 3}) {
    big.dim = dim;
    EXPECT_THROW(element_quality(big, 0, Metric::MeanRatio), std::invalid_argument);
  }
}

TEST(Quality, NonFiniteCornersNeverScoreValid) {
  // Coordinates that overflowed (say, during a diverging smoothing run) must not look good: no
  // NaN, and <= 0 under every metric.
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::vector<Vec2> p :
       {std::vector<Vec2>{{0, 0}, {inf, 0}, {0, 1}}, std::vector<Vec2>{{0, 0}, {1, 0}, {nan, 1}},
        std::vector<Vec2>{{0, 0}, {1, 0}, {1, 1}, {0, inf}},
        std::vector<Vec2>{{0, 0}, {1, 0}, {1, nan}, {0, 1}}})
    for (Metric m : kAllMetrics) {
      double v = q(m, p);
      EXPECT_FALSE(std::isnan(v)) << metric_name(m);
      EXPECT_LE(v, 0.0) << metric_name(m);
    }
}

TEST(Quality, AutoIsRadiusRatioForTrianglesMeanRatioOtherwise) {
  // Triangle (0,0), (3,0), (1,1): sides a = sqrt5, b = sqrt2, c = 3, area 3/2. Radius ratio
  // (b+c-a)(c+a-b)(a+b-c)/(abc) = 2.17814 * 3.82186 * 0.65028 / (3 sqrt10) = 0.57062; mean ratio
  // 4 sqrt3 (3/2) / (5 + 2 + 9) = 3 sqrt3 / 8 = 0.64952. They differ, so Auto's value says which
  // one it picked.
  std::vector<Vec2> tri = {{0, 0}, {3, 0}, {1, 1}};
  EXPECT_NEAR(q(Metric::RadiusRatio, tri), 0.57062, 1e-5);
  EXPECT_NEAR(q(Metric::MeanRatio, tri), 3 * kSqrt3 / 8, 1e-14);
  EXPECT_NEAR(q(Metric::Auto, tri), 0.57062, 1e-5);
  // Every other size: mean ratio (radius-ratio too, as it is defined for triangles only). The 2:1
  // rectangle's mean ratio is 4/5 (TwoByOneRectangle) while its scaled Jacobian and min angle
  // are 1.
  std::vector<Vec2> quad = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_NEAR(q(Metric::Auto, quad), 0.8, 1e-14);
  EXPECT_NEAR(q(Metric::RadiusRatio, quad), 0.8, 1e-14);
  std::mt19937_64 rng(9);
  for (int n = 5; n <= 12; ++n) {
    std::vector<Vec2> p = random_convex(rng, n);
    EXPECT_EQ(q(Metric::Auto, p), mean_ratio(p.data(), n));
  }
}

namespace {

// A single-element surface mesh of the polygon p lifted into 3D by a rotation that takes +z to
// a tilted axis, validated as a reader would (so ref_normals hold the normal as loaded).
Mesh lifted(const std::vector<Vec2>& p, double tilt, double spin, Vec3 offset) {
  Mesh m;
  const double ct = std::cos(tilt), st = std::sin(tilt), cs = std::cos(spin), ss = std::sin(spin);
  std::vector<uint32_t> ids;
  for (Vec2 x : p) {
    // Rotate about x by tilt, then about z by spin.
    Vec3 r{x.x, ct * x.y, st * x.y};
    m.points.push_back(Vec3{cs * r.x - ss * r.y, ss * r.x + cs * r.y, r.z} + offset);
    ids.push_back(uint32_t(ids.size()));
  }
  m.add_element(ids.data(), int(ids.size()));
  meshsmooth::testing::validate_as_surface(m, "lifted");
  return m;
}

}  // namespace

TEST(Quality, SurfaceElementMeasuredInItsOwnPlane) {
  // A planar polygon rotated into space has the same shape, so the same quality as flat.
  std::vector<std::vector<Vec2>> shapes = {{{0, 0}, {1, 0}, {0, 1}},
                                           {{0, 0}, {2, 0}, {2, 1}, {0, 1}},
                                           {{0, 0}, {2, 1}, {0, 2}, {0.5, 1}},
                                           regular_polygon(7, 3.0, 0.3)};
  for (const auto& p : shapes) {
    Mesh m = lifted(p, 0.7, 1.9, {5, -3, 2});
    ASSERT_EQ(m.dim, 3);
    for (Metric m_ : {Metric::Auto, Metric::RadiusRatio, Metric::MeanRatio, Metric::ScaledJacobian,
                      Metric::MinAngle})
      EXPECT_NEAR(element_quality(m, 0, m_), q(m_, p), 1e-12) << metric_name(m_);
  }
  // Hand value through the 3D path: the 2:1 rectangle's mean ratio 4/5 (see TwoByOneRectangle).
  Mesh rect = lifted({{0, 0}, {2, 0}, {2, 1}, {0, 1}}, 1.2, 0.4, {});
  EXPECT_NEAR(element_quality(rect, 0, Metric::MeanRatio), 0.8, 1e-12);
}

TEST(Quality, FlippedSurfaceElementScoresLikeClockwise) {
  // Swapping two corners' positions turns the element's normal against its normal as loaded. It
  // is then seen mirrored, as the clockwise polygon, so it scores what a planar clockwise element
  // does: the equilateral triangle -1 under every metric (see ClockwiseTriangleIsNegative).
  Mesh m = lifted({{0, 0}, {1, 0}, {0.5, kSqrt3 / 2}}, 0.9, 0.2, {1, 1, 1});
  for (Metric mt : kAllMetrics) EXPECT_NEAR(element_quality(m, 0, mt), 1.0, 1e-12);
  std::swap(m.points[1], m.points[2]);
  for (Metric mt : kAllMetrics) EXPECT_NEAR(element_quality(m, 0, mt), -1.0, 1e-12);
  // A flipped 2:1 rectangle: every corner det is -2, so the mean ratio is min q_k = -4/5.
  Mesh r = lifted({{0, 0}, {2, 0}, {2, 1}, {0, 1}}, 0.5, 2.0, {});
  std::swap(r.points[1], r.points[3]);
  EXPECT_NEAR(element_quality(r, 0, Metric::MeanRatio), -0.8, 1e-12);
  for (Metric mt : kAllMetrics) EXPECT_LE(element_quality(r, 0, mt), 0.0);
  // An irregular quad, whose corners score differently: flipped in space it scores exactly what
  // its mirror image (x, -y), a clockwise polygon, scores in the plane.
  std::vector<Vec2> quad = {{0, 0}, {3, 0}, {2, 1.5}, {0.5, 1}}, mirror;
  for (Vec2 x : quad) mirror.push_back({x.x, -x.y});
  // Same rotation, so the same plane; the mirrored corners run against the loaded normal.
  Mesh k = lifted(quad, 2.2, 0.8, {0, 4, 0});
  k.points = lifted(mirror, 2.2, 0.8, {0, 4, 0}).points;
  for (Metric mt : kAllMetrics) {
    EXPECT_NEAR(element_quality(k, 0, mt), q(mt, mirror), 1e-12) << metric_name(mt);
    EXPECT_LT(element_quality(k, 0, mt), 0.0) << metric_name(mt);
  }
}

TEST(Quality, DegenerateSurfaceElementIsZero) {
  // Collinear corners in space have a zero Newell normal: no plane to measure in, quality 0.
  Mesh m;
  m.points = {{0, 0, 0}, {1, 1, 1}, {3, 1, 2}};
  m.add_element({0, 1, 2});
  meshsmooth::testing::validate_as_surface(m, "t");
  m.points[2] = {2, 2, 2};
  for (Metric mt : kAllMetrics) EXPECT_EQ(element_quality(m, 0, mt), 0.0);
}

TEST(Quality, PlanarMeshUsesXY) {
  // Planar meshes are measured in xy (z is constant and ignored): the unit right isosceles
  // triangle at z = 4 gives the values of RightIsoscelesTriangle.
  Mesh m;
  m.points = {{0, 0, 4}, {1, 0, 4}, {0, 1, 4}};
  m.add_element({0, 1, 2});
  validate_mesh(m, "t");
  ASSERT_EQ(m.dim, 2);
  EXPECT_NEAR(element_quality(m, 0, Metric::Auto), 2 * (kSqrt2 - 1), 1e-14);
  EXPECT_NEAR(element_quality(m, 0, Metric::MeanRatio), kSqrt3 / 2, 1e-14);
}

TEST(Quality, RadiusRatio3dOfTrianglesInSpace) {
  // A right isosceles triangle with legs 1, tilted out of every coordinate plane: r = (2 - sqrt2)
  // / 2, R = sqrt2 / 2, so 2r/R = 2 sqrt2 - 2; signed by the side its normal faces.
  const Vec3 u = normalized(Vec3{1, 2, 2}), w = normalized(cross(u, Vec3{0, 0, 1}));
  const Vec3 o{3, -1, 7}, a = o, b = o + u, c = o + w;
  const Vec3 n = cross(b - a, c - a);
  EXPECT_NEAR(radius_ratio_3d(a, b, c, n), 2 * kSqrt2 - 2, 1e-14);
  EXPECT_NEAR(radius_ratio_3d(a, b, c, -1.0 * n), -(2 * kSqrt2 - 2), 1e-14);
  // Equilateral: 1. Collinear or repeated corners: 0.
  const Vec3 v = normalized(cross(n, u));
  const Vec3 e = o + 0.5 * u + (kSqrt3 / 2) * v;
  EXPECT_NEAR(radius_ratio_3d(o, o + u, e, n), 1.0, 1e-14);
  EXPECT_EQ(radius_ratio_3d(a, b, a + 2.0 * u, n), 0.0);
  EXPECT_EQ(radius_ratio_3d(a, a, c, n), 0.0);
  // element_quality of a surface triangle takes it; it agrees with the planar radius ratio of the
  // same triangle laid in the xy plane.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> r(-1, 1);
  for (int k = 0; k < 100; ++k) {
    const Vec2 p[3] = {{r(rng), r(rng)}, {r(rng), r(rng)}, {r(rng), r(rng)}};
    const Vec3 q[3] = {o + p[0].x * u + p[0].y * v, o + p[1].x * u + p[1].y * v,
                       o + p[2].x * u + p[2].y * v};
    // u x v = n / |n| up to sign: the planar orientation is the one seen from u x v.
    EXPECT_NEAR(radius_ratio_3d(q[0], q[1], q[2], cross(u, v)), radius_ratio(p[0], p[1], p[2]),
                1e-12);
  }
}
