#include "core/planar/detail/triangle_lanes.h"

#include <cmath>

#include "core/quality/quality.h"

// One copy of each lane kernel per instruction set, chosen at load time (GCC/Clang function
// multi-versioning): the build stays portable x86-64 and still uses the machine's widest
// vectors. Contraction stays off in every copy (-ffp-contract=off), so all copies give the same
// bits.
#if defined(__x86_64__) && defined(__linux__) && (defined(__GNUC__) || defined(__clang__))
#define MS_LANE_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#define MS_LANE_CLONES_BELOW_AVX512 __attribute__((target_clones("avx2", "default")))
#else
#define MS_LANE_CLONES
#define MS_LANE_CLONES_BELOW_AVX512
#endif

namespace meshsmooth {
namespace {

// The portable kernels' shrunk corners, structure of arrays (corner i of lane l is
// (x[i][l], y[i][l])), as the lane loops write them.
template <int n>
struct ShrunkLanes {
  double x[n][kTriangleLanes];
  double y[n][kTriangleLanes];
  // Each corner to its place (LaneOutput).
  void store(LaneOutput out) const {
    for (int l = 0; l < kTriangleLanes; ++l)
      for (int i = 0; i < n; ++i) out[n * l + i] = Vec2{x[i][l], y[i][l]};
  }
};
using TriangleLanes = ShrunkLanes<3>;
using QuadLanes = ShrunkLanes<4>;

// The lane loops' verdicts (1.0 or 0.0: a byte store in a lane loop would ask for 16-lane
// vectors) as bytes, when asked for.
void store_verdicts(const double* ok, uint8_t* valid) {
  if (valid)
    for (int l = 0; l < kTriangleLanes; ++l) valid[l] = ok[l] != 0.0 ? 1 : 0;
}

// std::max(a, b) and std::min(a, b) exactly: (a < b) ? b : a and (b < a) ? b : a.
inline double max_of(double a, double b) {
  return a < b ? b : a;
}
inline double min_of(double a, double b) {
  return b < a ? b : a;
}

// radius_ratio_from_sides (core/planar/detail/sso_triangle.h) as selects.
inline double radius_ratio_lane(double la, double lb, double lc, double area2) {
  const double prod = la * lb * lc;
  const double q = max_of(0.0, (lb + lc - la)) * max_of(0.0, (lc + la - lb)) *
                   max_of(0.0, (la + lb - lc)) / prod;
  const double s = area2 > 0 ? q : -q;
  const double clamped = s != s ? -1.0 : max_of(-1.0, min_of(1.0, s));
  // Bitwise | and &: no short circuit, so the compiler can if-convert the lane loop.
  return (!(prod > 0) | (area2 == 0)) ? 0.0 : clamped;
}

}  // namespace

namespace detail {

bool cpu_has_avx512_lanes() {
#if MS_TRIANGLE_LANES_AVX512
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vl");
  }();
  return has;
#else
  return false;
#endif
}

// Machines with AVX-512 take the AVX-512 kernel (core/planar/detail/triangle_lanes_avx512.cpp), so
// no clone for them here.
MS_LANE_CLONES_BELOW_AVX512
void sso_deform_triangle_lanes_portable(const LaneCorners& in, double sigma, LaneOutput out,
                                        double* q_before, double* q_after, uint8_t* valid) {
  const double third = 1.0 / 3;
  TriangleLanes lanes;
  TriangleLanes* const shrunk = &lanes;
  double ok[kTriangleLanes];  // as in check_triangle_lanes: no byte stores in the lane loop
#pragma omp simd
  for (int l = 0; l < kTriangleLanes; ++l) {
    const double p0x = in.x(3, l, 0), p0y = in.y(3, l, 0);
    const double p1x = in.x(3, l, 1), p1y = in.y(3, l, 1);
    const double p2x = in.x(3, l, 2), p2y = in.y(3, l, 2);
    // sso_deform_triangle, line by line.
    const double d0x = p2x - p1x, d0y = p2y - p1y;
    const double d1x = p0x - p2x, d1y = p0y - p2y;
    const double d2x = p1x - p0x, d2y = p1y - p0y;
    const double la = std::sqrt(d0x * d0x + d0y * d0y);
    const double lb = std::sqrt(d1x * d1x + d1y * d1y);
    const double lc = std::sqrt(d2x * d2x + d2y * d2y);
    const double area2 = d2x * (p2y - p0y) - d2y * (p2x - p0x);
    const double q = radius_ratio_lane(la, lb, lc, area2);
    const double l_mean = (((0.0 + lc) + la) + lb) / 3.0;
    const double lambda = sigma * (1.0 - q) * l_mean;
    // stretch(p_i, a, len): p_i + lambda * ((1 / len) * rot90ccw(a)), or p_i + lambda * 0.
    const double i0 = 1.0 / la, i1 = 1.0 / lb, i2 = 1.0 / lc;
    const double s0x = p0x + lambda * (la > 0 ? i0 * -d0y : 0.0);
    const double s0y = p0y + lambda * (la > 0 ? i0 * d0x : 0.0);
    const double s1x = p1x + lambda * (lb > 0 ? i1 * -d1y : 0.0);
    const double s1y = p1y + lambda * (lb > 0 ? i1 * d1x : 0.0);
    const double s2x = p2x + lambda * (lc > 0 ? i2 * -d2y : 0.0);
    const double s2y = p2y + lambda * (lc > 0 ? i2 * d2x : 0.0);
    const double cx = third * (((0.0 + p0x) + p1x) + p2x);
    const double cy = third * (((0.0 + p0y) + p1y) + p2y);
    const double csx = third * (((0.0 + s0x) + s1x) + s2x);
    const double csy = third * (((0.0 + s0y) + s1y) + s2y);
    const double e01x = s1x - s0x, e01y = s1y - s0y;
    const double e12x = s2x - s1x, e12y = s2y - s1y;
    const double e20x = s0x - s2x, e20y = s0y - s2y;
    const double l_stretched =
        (((0.0 + std::sqrt(e01x * e01x + e01y * e01y)) + std::sqrt(e12x * e12x + e12y * e12y)) +
         std::sqrt(e20x * e20x + e20y * e20y)) /
        3.0;
    const double ratio = l_mean / l_stretched;  // computed in every lane, used where defined
    const double k = l_stretched > 0 ? ratio : 1.0;
    // A triangle of zero perimeter stays as it is.
    const bool keep = !(l_mean > 0);
    const double r0x = keep ? p0x : cx + k * (s0x - csx), r0y = keep ? p0y : cy + k * (s0y - csy);
    const double r1x = keep ? p1x : cx + k * (s1x - csx), r1y = keep ? p1y : cy + k * (s1y - csy);
    const double r2x = keep ? p2x : cx + k * (s2x - csx), r2y = keep ? p2y : cy + k * (s2y - csy);
    shrunk->x[0][l] = r0x, shrunk->y[0][l] = r0y;
    shrunk->x[1][l] = r1x, shrunk->y[1][l] = r1y;
    shrunk->x[2][l] = r2x, shrunk->y[2][l] = r2y;
    q_before[l] = q;
    // polygon_is_valid's other two corner crosses (the first is area2).
    const double c1 = (p2x - p1x) * (p0y - p1y) - (p2y - p1y) * (p0x - p1x);
    const double c2 = (p0x - p2x) * (p1y - p2y) - (p0y - p2y) * (p1x - p2x);
    ok[l] = (area2 > 0) & (c1 > 0) & (c2 > 0) ? 1.0 : 0.0;
  }
  store_verdicts(ok, valid);
  lanes.store(out);
  if (!q_after) return;
#pragma omp simd
  for (int l = 0; l < kTriangleLanes; ++l) {
    const double e0x = shrunk->x[2][l] - shrunk->x[1][l], e0y = shrunk->y[2][l] - shrunk->y[1][l];
    const double e1x = shrunk->x[0][l] - shrunk->x[2][l], e1y = shrunk->y[0][l] - shrunk->y[2][l];
    const double e2x = shrunk->x[1][l] - shrunk->x[0][l], e2y = shrunk->y[1][l] - shrunk->y[0][l];
    const double area2 =
        e2x * (shrunk->y[2][l] - shrunk->y[0][l]) - e2y * (shrunk->x[2][l] - shrunk->x[0][l]);
    // For a kept (zero-perimeter) triangle this is its own radius ratio, q_before, as the
    // scalar kernel's early return gives.
    q_after[l] =
        radius_ratio_lane(std::sqrt(e0x * e0x + e0y * e0y), std::sqrt(e1x * e1x + e1y * e1y),
                          std::sqrt(e2x * e2x + e2y * e2y), area2);
  }
}

}  // namespace detail

void sso_deform_triangle_lanes(const LaneCorners& in, double sigma, LaneOutput shrunk,
                               double* q_before, double* q_after, uint8_t* valid) {
#if MS_TRIANGLE_LANES_AVX512
  if (detail::cpu_has_avx512_lanes())
    return detail::sso_deform_triangle_lanes_avx512({in, shrunk, q_before, q_after, valid}, sigma);
#endif
  detail::sso_deform_triangle_lanes_portable(in, sigma, shrunk, q_before, q_after, valid);
}

void sso_deform_triangle_lane_pair(const LaneBlock* pair, double sigma) {
#if MS_TRIANGLE_LANES_AVX512
  if (detail::cpu_has_avx512_lanes())
    return detail::sso_deform_triangle_lane_pair_avx512(pair, sigma);
#endif
  for (int k = 0; k < 2; ++k)
    detail::sso_deform_triangle_lanes_portable(pair[k].in, sigma, pair[k].shrunk, pair[k].q_before,
                                               pair[k].q_after, pair[k].valid);
}

namespace {

// The regular quadrilateral's corner from core/quality/quality.cpp's own table (not recomputed
// here: a constant-folded cosine could differ from the library's in the last bit).
struct QuadCorner {
  double cos, sin;
};
QuadCorner quad_corner() {
  return {regular_corner_cos(4), regular_corner_sin(4)};
}

// mean_ratio(p, 4) of one lane, as selects: its loop stops at the first NaN minimum (then -1),
// which `nan` keeps here instead.
inline double mean_ratio_quad_lane(const double* px, const double* py, double ca, double sa) {
  double sum = 0, qmin = 2.0;
  bool all_positive = true, nan = false;
  for (int k = 0; k < 4; ++k) {
    const int next = (k + 1) & 3, prev = (k + 3) & 3;
    const double e1x = px[next] - px[k], e1y = py[next] - py[k];
    const double e2x = px[prev] - px[k], e2y = py[prev] - py[k];
    const double inv_sa = 1.0 / sa;
    const double s2x = inv_sa * (e2x - ca * e1x), s2y = inv_sa * (e2y - ca * e1y);
    const double det = e1x * s2y - e1y * s2x;
    const double fro2 = (e1x * e1x + e1y * e1y) + (s2x * s2x + s2y * s2y);
    const double ratio = 2.0 * det / fro2;
    const double qk = fro2 > 0 ? ratio : 0.0;
    all_positive = all_positive & (det > 0);
    sum += qk;
    const double lowered = !(qk >= qmin) ? qk : qmin;
    qmin = nan ? qmin : lowered;
    nan = nan | (qmin != qmin);
  }
  const double sel = all_positive ? sum / 4 : (0.0 < qmin ? 0.0 : qmin);
  const double clamped = sel != sel ? -1.0 : max_of(-1.0, min_of(1.0, sel));
  return nan ? -1.0 : clamped;
}

}  // namespace

MS_LANE_CLONES
void sso_deform_quad_lanes(const LaneCorners& in, double sigma, LaneOutput out, double* q_before,
                           double* q_after, uint8_t* valid) {
  const QuadCorner rc = quad_corner();
  QuadLanes lanes;
  QuadLanes* const shrunk = &lanes;
  double ok[kTriangleLanes];
#pragma omp simd
  for (int l = 0; l < kTriangleLanes; ++l) {
    double px[4], py[4];
    for (int i = 0; i < 4; ++i) px[i] = in.x(4, l, i), py[i] = in.y(4, l, i);
    const double q = mean_ratio_quad_lane(px, py, rc.cos, rc.sin);
    // polygon_mean_edge_length: |p1 - p0| + |p2 - p1| + |p3 - p2| + |p0 - p3|, from 0, over 4.
    double edges = 0;
    for (int i = 0; i < 4; ++i) {
      const double dx = px[(i + 1) & 3] - px[i], dy = py[(i + 1) & 3] - py[i];
      edges += std::sqrt(dx * dx + dy * dy);
    }
    const double l_mean = edges / 4;
    const double lambda = sigma * (1.0 - q) * l_mean;  // eq. 4
    // Eq. 3, 6: stretch_direction(p, 4, i) = unit(rot90ccw(p[i-1] - p[i+1])).
    double sx[4], sy[4];
    for (int i = 0; i < 4; ++i) {
      const double ax = px[(i + 3) & 3] - px[(i + 1) & 3], ay = py[(i + 3) & 3] - py[(i + 1) & 3];
      const double dx = -ay, dy = ax;
      const double len = std::sqrt(dx * dx + dy * dy);
      const double inv = 1.0 / len;
      sx[i] = px[i] + lambda * (len > 0 ? inv * dx : 0.0);
      sy[i] = py[i] + lambda * (len > 0 ? inv * dy : 0.0);
    }
    // Eq. 5: vertex_centroid is (1.0 / n) * (sum from 0), the mean edge length as above.
    const double cx = (1.0 / 4) * ((((0.0 + px[0]) + px[1]) + px[2]) + px[3]);
    const double cy = (1.0 / 4) * ((((0.0 + py[0]) + py[1]) + py[2]) + py[3]);
    const double csx = (1.0 / 4) * ((((0.0 + sx[0]) + sx[1]) + sx[2]) + sx[3]);
    const double csy = (1.0 / 4) * ((((0.0 + sy[0]) + sy[1]) + sy[2]) + sy[3]);
    double stretched_edges = 0;
    for (int i = 0; i < 4; ++i) {
      const double dx = sx[(i + 1) & 3] - sx[i], dy = sy[(i + 1) & 3] - sy[i];
      stretched_edges += std::sqrt(dx * dx + dy * dy);
    }
    const double l_stretched = stretched_edges / 4;
    const double ratio = l_mean / l_stretched;
    const double k = l_stretched > 0 ? ratio : 1.0;
    const bool keep = !(l_mean > 0);  // a quadrilateral of zero perimeter stays as it is
    for (int i = 0; i < 4; ++i) {
      const double rx = cx + k * (sx[i] - csx), ry = cy + k * (sy[i] - csy);
      shrunk->x[i][l] = keep ? px[i] : rx;
      shrunk->y[i][l] = keep ? py[i] : ry;
    }
    q_before[l] = q;
    // polygon_is_valid: every corner's cross(e1, e2) > 0.
    bool all = true;
    for (int i = 0; i < 4; ++i) {
      const double e1x = px[(i + 1) & 3] - px[i], e1y = py[(i + 1) & 3] - py[i];
      const double e2x = px[(i + 3) & 3] - px[i], e2y = py[(i + 3) & 3] - py[i];
      all = all & (e1x * e2y - e1y * e2x > 0);
    }
    ok[l] = all ? 1.0 : 0.0;
  }
  store_verdicts(ok, valid);
  lanes.store(out);
  if (!q_after) return;
#pragma omp simd
  for (int l = 0; l < kTriangleLanes; ++l) {
    double px[4], py[4];
    for (int i = 0; i < 4; ++i) px[i] = shrunk->x[i][l], py[i] = shrunk->y[i][l];
    // A kept quadrilateral is its input: this is then q_before, as sso_deform's early return.
    q_after[l] = mean_ratio_quad_lane(px, py, rc.cos, rc.sin);
  }
}

MS_LANE_CLONES
void check_triangle_lanes(const LaneCorners& in, uint8_t* valid, double* quality) {
  // The verdicts as doubles first: a byte store in the lane loop would ask for 16-lane vectors.
  double ok[kTriangleLanes];
#pragma omp simd
  for (int l = 0; l < kTriangleLanes; ++l) {
    const double p0x = in.x(3, l, 0), p0y = in.y(3, l, 0);
    const double p1x = in.x(3, l, 1), p1y = in.y(3, l, 1);
    const double p2x = in.x(3, l, 2), p2y = in.y(3, l, 2);
    // polygon_is_valid's three corner crosses.
    const double c0 = (p1x - p0x) * (p2y - p0y) - (p1y - p0y) * (p2x - p0x);
    const double c1 = (p2x - p1x) * (p0y - p1y) - (p2y - p1y) * (p0x - p1x);
    const double c2 = (p0x - p2x) * (p1y - p2y) - (p0y - p2y) * (p1x - p2x);
    ok[l] = (c0 > 0) & (c1 > 0) & (c2 > 0) ? 1.0 : 0.0;
    // radius_ratio(p0, p1, p2): sides c - b, a - c, b - a; area2 = cross(b - a, c - a) = c0.
    const double ax = p2x - p1x, ay = p2y - p1y;
    const double bx = p0x - p2x, by = p0y - p2y;
    const double la = std::sqrt(ax * ax + ay * ay), lb = std::sqrt(bx * bx + by * by);
    const double lc = std::sqrt((p1x - p0x) * (p1x - p0x) + (p1y - p0y) * (p1y - p0y));
    quality[l] = radius_ratio_lane(la, lb, lc, c0);
  }
  store_verdicts(ok, valid);
}

}  // namespace meshsmooth
