// sso_deform_triangle_lanes written for AVX-512: one 512-bit register holds one quantity of all
// eight lanes. The portable lane loop (core/planar/detail/triangle_lanes.cpp) is left to the
// compiler, and GCC vectorises it with 256-bit registers even where 512 bits are available (the
// 32-bit node ids set its vector width); on this machine's cores a 512-bit square root or division
// costs what a 256-bit one does, and those are most of the kernel. Every lane performs the portable
// loop's IEEE operations in the same order, each select written as the same comparison, so the bits
// are the same (tests/planar/test_triangle_lanes.cpp runs both on the same triangles). Two blocks
// of eight can go through at once, their operations interleaved: each block alone is a chain of
// square roots and divisions, latency the core then hides with the other block's work.
#include "core/planar/detail/triangle_lanes.h"

#if MS_TRIANGLE_LANES_AVX512
#include <immintrin.h>

#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl")
// GCC 12's own intrinsics start some results from _mm512_undefined_pd(), which -Wuninitialized
// (and -Wmaybe-uninitialized) then reports in every function that inlines them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace meshsmooth::detail {
namespace {

using V = __m512d;
using M = __mmask8;

// U blocks of eight lanes: every operation below is applied to each block in turn, so the
// instruction stream interleaves the blocks' independent chains.
template <int U>
struct P {
  V v[U];
};
template <int U>
struct PM {
  M m[U];
};

#define MS_ALWAYS_INLINE inline __attribute__((always_inline))
#define MS_EACH(expr)                   \
  do {                                  \
    for (int u = 0; u < U; ++u) (expr); \
  } while (0)

template <int U>
MS_ALWAYS_INLINE P<U> set(double x) {
  P<U> r;
  MS_EACH(r.v[u] = _mm512_set1_pd(x));
  return r;
}
#define MS_BINARY(name, intrinsic)               \
  template <int U>                               \
  MS_ALWAYS_INLINE P<U> name(P<U> a, P<U> b) {   \
    MS_EACH(a.v[u] = intrinsic(a.v[u], b.v[u])); \
    return a;                                    \
  }
MS_BINARY(add, _mm512_add_pd)
MS_BINARY(sub, _mm512_sub_pd)
MS_BINARY(mul, _mm512_mul_pd)
MS_BINARY(div, _mm512_div_pd)
#undef MS_BINARY
template <int U>
MS_ALWAYS_INLINE P<U> sqrt(P<U> a) {
  MS_EACH(a.v[u] = _mm512_sqrt_pd(a.v[u]));
  return a;
}
// -a: the sign bit flipped.
template <int U>
MS_ALWAYS_INLINE P<U> neg(P<U> a) {
  MS_EACH(a.v[u] = _mm512_xor_pd(a.v[u], _mm512_set1_pd(-0.0)));
  return a;
}
template <int U, int kPredicate>
MS_ALWAYS_INLINE PM<U> compare(P<U> a, P<U> b) {
  PM<U> r;
  MS_EACH(r.m[u] = _mm512_cmp_pd_mask(a.v[u], b.v[u], kPredicate));
  return r;
}
template <int U>
MS_ALWAYS_INLINE PM<U> less(P<U> a, P<U> b) {
  return compare<U, _CMP_LT_OQ>(a, b);
}
template <int U>
MS_ALWAYS_INLINE PM<U> greater(P<U> a, P<U> b) {
  return compare<U, _CMP_GT_OQ>(a, b);
}
template <int U>  // !(a > b)
MS_ALWAYS_INLINE PM<U> not_greater(P<U> a, P<U> b) {
  return compare<U, _CMP_NGT_UQ>(a, b);
}
template <int U>
MS_ALWAYS_INLINE PM<U> equal(P<U> a, P<U> b) {
  return compare<U, _CMP_EQ_OQ>(a, b);
}
template <int U>  // a != a
MS_ALWAYS_INLINE PM<U> is_nan(P<U> a) {
  return compare<U, _CMP_UNORD_Q>(a, a);
}
template <int U>
MS_ALWAYS_INLINE PM<U> operator|(PM<U> a, PM<U> b) {
  MS_EACH(a.m[u] = M(a.m[u] | b.m[u]));
  return a;
}
template <int U>
MS_ALWAYS_INLINE PM<U> operator&(PM<U> a, PM<U> b) {
  MS_EACH(a.m[u] = M(a.m[u] & b.m[u]));
  return a;
}
template <int U>
MS_ALWAYS_INLINE P<U> select(PM<U> m, P<U> if_true, P<U> if_false) {
  MS_EACH(if_false.v[u] = _mm512_mask_blend_pd(m.m[u], if_false.v[u], if_true.v[u]));
  return if_false;
}
// m ? a * b : 0.0, the product zero-masked.
template <int U>
MS_ALWAYS_INLINE P<U> mul_or_zero(PM<U> m, P<U> a, P<U> b) {
  MS_EACH(a.v[u] = _mm512_maskz_mul_pd(m.m[u], a.v[u], b.v[u]));
  return a;
}
// std::max(a, b) and std::min(a, b) exactly: (a < b) ? b : a and (b < a) ? b : a.
template <int U>
MS_ALWAYS_INLINE P<U> max_of(P<U> a, P<U> b) {
  return select(less(a, b), b, a);
}
template <int U>
MS_ALWAYS_INLINE P<U> min_of(P<U> a, P<U> b) {
  return select(less(b, a), b, a);
}
template <int U>
MS_ALWAYS_INLINE P<U> length(P<U> x, P<U> y) {
  return sqrt(add(mul(x, x), mul(y, y)));
}

// radius_ratio_lane (core/planar/detail/triangle_lanes.cpp).
template <int U>
MS_ALWAYS_INLINE P<U> radius_ratio(P<U> la, P<U> lb, P<U> lc, P<U> area2) {
  const P<U> zero = set<U>(0.0), one = set<U>(1.0);
  const P<U> prod = mul(mul(la, lb), lc);
  const P<U> q =
      div(mul(mul(max_of(zero, sub(add(lb, lc), la)), max_of(zero, sub(add(lc, la), lb))),
              max_of(zero, sub(add(la, lb), lc))),
          prod);
  const P<U> s = select(greater(area2, zero), q, neg(q));
  const P<U> clamped = select(is_nan(s), set<U>(-1.0), max_of(set<U>(-1.0), min_of(one, s)));
  return select(not_greater(prod, zero) | equal(area2, zero), zero, clamped);
}

// Corner i of the eight lanes: x and y in lane order. Each corner's (x, y) is 16 contiguous
// bytes; lanes 0, 2, 4, 6 fill one register and 1, 3, 5, 7 another, so that the unpacks give x
// and y in lane order.
MS_ALWAYS_INLINE void load_corner(const LaneCorners& in, int i, V* x, V* y) {
  auto pair = [&](int l) { return _mm_loadu_pd(in.coords + in.stride * in.nodes[3 * l + i]); };
  V even = _mm512_castpd128_pd512(pair(0));
  even = _mm512_insertf64x2(even, pair(2), 1);
  even = _mm512_insertf64x2(even, pair(4), 2);
  even = _mm512_insertf64x2(even, pair(6), 3);
  V odd = _mm512_castpd128_pd512(pair(1));
  odd = _mm512_insertf64x2(odd, pair(3), 1);
  odd = _mm512_insertf64x2(odd, pair(5), 2);
  odd = _mm512_insertf64x2(odd, pair(7), 3);
  *x = _mm512_unpacklo_pd(even, odd);
  *y = _mm512_unpackhi_pd(even, odd);
}

// load_corner reversed: corner i of every lane from registers to its place.
MS_ALWAYS_INLINE void store_corner(V x, V y, int i, LaneOutput out) {
  const V even = _mm512_unpacklo_pd(x, y), odd = _mm512_unpackhi_pd(x, y);
  auto put = [&](int l, __m128d pair) { _mm_storeu_pd(&out[3 * l + i].x, pair); };
  put(0, _mm512_castpd512_pd128(even));
  put(1, _mm512_castpd512_pd128(odd));
  put(2, _mm512_extractf64x2_pd(even, 1));
  put(3, _mm512_extractf64x2_pd(odd, 1));
  put(4, _mm512_extractf64x2_pd(even, 2));
  put(5, _mm512_extractf64x2_pd(odd, 2));
  put(6, _mm512_extractf64x2_pd(even, 3));
  put(7, _mm512_extractf64x2_pd(odd, 3));
}

// The kernel on U blocks: the portable loop, line by line, on each.
template <int U>
MS_ALWAYS_INLINE void deform(const LaneBlock* blocks, double sigma_value) {
  const P<U> zero = set<U>(0.0), one = set<U>(1.0), three = set<U>(3.0), third = set<U>(1.0 / 3);
  const P<U> sigma = set<U>(sigma_value);
  P<U> p0x, p0y, p1x, p1y, p2x, p2y;
  MS_EACH(load_corner(blocks[u].in, 0, &p0x.v[u], &p0y.v[u]));
  MS_EACH(load_corner(blocks[u].in, 1, &p1x.v[u], &p1y.v[u]));
  MS_EACH(load_corner(blocks[u].in, 2, &p2x.v[u], &p2y.v[u]));
  const P<U> d0x = sub(p2x, p1x), d0y = sub(p2y, p1y);
  const P<U> d1x = sub(p0x, p2x), d1y = sub(p0y, p2y);
  const P<U> d2x = sub(p1x, p0x), d2y = sub(p1y, p0y);
  const P<U> la = length(d0x, d0y), lb = length(d1x, d1y), lc = length(d2x, d2y);
  const P<U> area2 = sub(mul(d2x, sub(p2y, p0y)), mul(d2y, sub(p2x, p0x)));
  const P<U> q = radius_ratio(la, lb, lc, area2);
  const P<U> l_mean = div(add(add(add(zero, lc), la), lb), three);
  const P<U> lambda = mul(mul(sigma, sub(one, q)), l_mean);
  const P<U> i0 = div(one, la), i1 = div(one, lb), i2 = div(one, lc);
  // lambda * (len > 0 ? inv * a : 0.0).
  auto step = [&](P<U> len, P<U> inv, P<U> a) {
    return mul(lambda, mul_or_zero(greater(len, zero), inv, a));
  };
  const P<U> s0x = add(p0x, step(la, i0, neg(d0y))), s0y = add(p0y, step(la, i0, d0x));
  const P<U> s1x = add(p1x, step(lb, i1, neg(d1y))), s1y = add(p1y, step(lb, i1, d1x));
  const P<U> s2x = add(p2x, step(lc, i2, neg(d2y))), s2y = add(p2y, step(lc, i2, d2x));
  const P<U> cx = mul(third, add(add(add(zero, p0x), p1x), p2x));
  const P<U> cy = mul(third, add(add(add(zero, p0y), p1y), p2y));
  const P<U> csx = mul(third, add(add(add(zero, s0x), s1x), s2x));
  const P<U> csy = mul(third, add(add(add(zero, s0y), s1y), s2y));
  const P<U> l_stretched = div(add(add(add(zero, length(sub(s1x, s0x), sub(s1y, s0y))),
                                       length(sub(s2x, s1x), sub(s2y, s1y))),
                                   length(sub(s0x, s2x), sub(s0y, s2y))),
                               three);
  const P<U> k = select(greater(l_stretched, zero), div(l_mean, l_stretched), one);
  const PM<U> keep = not_greater(l_mean, zero);  // a triangle of zero perimeter stays as it is
  auto shrink = [&](P<U> c, P<U> s, P<U> cs, P<U> p) {
    return select(keep, p, add(c, mul(k, sub(s, cs))));
  };
  const P<U> r0x = shrink(cx, s0x, csx, p0x), r0y = shrink(cy, s0y, csy, p0y);
  const P<U> r1x = shrink(cx, s1x, csx, p1x), r1y = shrink(cy, s1y, csy, p1y);
  const P<U> r2x = shrink(cx, s2x, csx, p2x), r2y = shrink(cy, s2y, csy, p2y);
  MS_EACH(store_corner(r0x.v[u], r0y.v[u], 0, blocks[u].shrunk));
  MS_EACH(store_corner(r1x.v[u], r1y.v[u], 1, blocks[u].shrunk));
  MS_EACH(store_corner(r2x.v[u], r2y.v[u], 2, blocks[u].shrunk));
  MS_EACH(_mm512_storeu_pd(blocks[u].q_before, q.v[u]));
  // Blocks of one pass share their outputs' kinds: verdicts for all or none, q_after likewise.
  if (blocks[0].valid) {
    // polygon_is_valid's other two corner crosses (the first is area2).
    const P<U> c1 = sub(mul(sub(p2x, p1x), sub(p0y, p1y)), mul(sub(p2y, p1y), sub(p0x, p1x)));
    const P<U> c2 = sub(mul(sub(p0x, p2x), sub(p1y, p2y)), mul(sub(p0y, p2y), sub(p1x, p2x)));
    const PM<U> ok = greater(area2, zero) & greater(c1, zero) & greater(c2, zero);
    for (int u = 0; u < U; ++u)
      for (int l = 0; l < kTriangleLanes; ++l) blocks[u].valid[l] = uint8_t((ok.m[u] >> l) & 1);
  }
  if (blocks[0].q_after) {
    // The portable kernel's shrunk radius ratio; for a kept triangle this is q_before again.
    const P<U> e0x = sub(r2x, r1x), e0y = sub(r2y, r1y);
    const P<U> e1x = sub(r0x, r2x), e1y = sub(r0y, r2y);
    const P<U> e2x = sub(r1x, r0x), e2y = sub(r1y, r0y);
    const P<U> shrunk_area2 = sub(mul(e2x, sub(r2y, r0y)), mul(e2y, sub(r2x, r0x)));
    const P<U> q_after =
        radius_ratio(length(e0x, e0y), length(e1x, e1y), length(e2x, e2y), shrunk_area2);
    MS_EACH(_mm512_storeu_pd(blocks[u].q_after, q_after.v[u]));
  }
}

#undef MS_EACH
#undef MS_ALWAYS_INLINE

}  // namespace

void sso_deform_triangle_lanes_avx512(const LaneBlock& block, double sigma) {
  deform<1>(&block, sigma);
}

void sso_deform_triangle_lane_pair_avx512(const LaneBlock* pair, double sigma) {
  deform<2>(pair, sigma);
}

}  // namespace meshsmooth::detail

#pragma GCC diagnostic pop
#pragma GCC pop_options
#endif
