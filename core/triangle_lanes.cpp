#include "core/triangle_lanes.h"

#include <cmath>

// One copy of each lane kernel per instruction set, chosen at load time (GCC/Clang function
// multi-versioning): the build stays portable x86-64 and still uses the machine's widest
// vectors. Contraction stays off in every copy (-ffp-contract=off), so all copies give the same
// bits.
#if defined(__x86_64__) && defined(__linux__) && (defined(__GNUC__) || defined(__clang__))
#define MS_LANE_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define MS_LANE_CLONES
#endif

namespace ms {
namespace {

// std::max(a, b) and std::min(a, b) exactly: (a < b) ? b : a and (b < a) ? b : a.
inline double max_of(double a, double b) { return a < b ? b : a; }
inline double min_of(double a, double b) { return b < a ? b : a; }

// radius_ratio_from_sides (core/sso_triangle.h) as selects.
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

void load_triangle_lanes(const Mesh& mesh, size_t first, TriangleLanes* lanes) {
  const uint32_t* v = mesh.elem_nodes.data() + mesh.elem_offsets[first];
  for (int l = 0; l < kTriangleLanes; ++l)
    for (int i = 0; i < 3; ++i) {
      const Vec3& p = mesh.points[v[3 * l + i]];
      lanes->x[i][l] = p.x;
      lanes->y[i][l] = p.y;
    }
}

void load_triangle_lanes(const Mesh& mesh, const Vec2* positions, size_t first,
                         TriangleLanes* lanes) {
  const uint32_t* v = mesh.elem_nodes.data() + mesh.elem_offsets[first];
  for (int l = 0; l < kTriangleLanes; ++l)
    for (int i = 0; i < 3; ++i) {
      const Vec2 p = positions[v[3 * l + i]];
      lanes->x[i][l] = p.x;
      lanes->y[i][l] = p.y;
    }
}

MS_LANE_CLONES
void sso_deform_triangle_lanes(const TriangleLanes& in, double sigma, TriangleLanes* shrunk,
                               double* q_before, double* q_after, uint8_t* valid) {
  const double third = 1.0 / 3;
  double ok[kTriangleLanes];  // as in check_triangle_lanes: no byte stores in the lane loop
#pragma omp simd
  for (int l = 0; l < kTriangleLanes; ++l) {
    const double p0x = in.x[0][l], p0y = in.y[0][l];
    const double p1x = in.x[1][l], p1y = in.y[1][l];
    const double p2x = in.x[2][l], p2y = in.y[2][l];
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
    const double l_stretched = (((0.0 + std::sqrt(e01x * e01x + e01y * e01y)) +
                                 std::sqrt(e12x * e12x + e12y * e12y)) +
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
  if (valid)
    for (int l = 0; l < kTriangleLanes; ++l) valid[l] = ok[l] != 0.0 ? 1 : 0;
  if (!q_after) return;
#pragma omp simd
  for (int l = 0; l < kTriangleLanes; ++l) {
    const double e0x = shrunk->x[2][l] - shrunk->x[1][l], e0y = shrunk->y[2][l] - shrunk->y[1][l];
    const double e1x = shrunk->x[0][l] - shrunk->x[2][l], e1y = shrunk->y[0][l] - shrunk->y[2][l];
    const double e2x = shrunk->x[1][l] - shrunk->x[0][l], e2y = shrunk->y[1][l] - shrunk->y[0][l];
    const double area2 = e2x * (shrunk->y[2][l] - shrunk->y[0][l]) -
                         e2y * (shrunk->x[2][l] - shrunk->x[0][l]);
    // For a kept (zero-perimeter) triangle this is its own radius ratio, q_before, as the
    // scalar kernel's early return gives.
    q_after[l] = radius_ratio_lane(std::sqrt(e0x * e0x + e0y * e0y),
                                   std::sqrt(e1x * e1x + e1y * e1y),
                                   std::sqrt(e2x * e2x + e2y * e2y), area2);
  }
}

MS_LANE_CLONES
void check_triangle_lanes(const TriangleLanes& in, uint8_t* valid, double* quality) {
  // The verdicts as doubles first: a byte store in the lane loop would ask for 16-lane vectors.
  double ok[kTriangleLanes];
#pragma omp simd
  for (int l = 0; l < kTriangleLanes; ++l) {
    const double p0x = in.x[0][l], p0y = in.y[0][l];
    const double p1x = in.x[1][l], p1y = in.y[1][l];
    const double p2x = in.x[2][l], p2y = in.y[2][l];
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
  for (int l = 0; l < kTriangleLanes; ++l) valid[l] = ok[l] != 0.0 ? 1 : 0;
}

}  // namespace ms
