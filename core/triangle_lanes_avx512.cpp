// sso_deform_triangle_lanes written for AVX-512: one 512-bit register holds one quantity of all
// eight lanes. The portable lane loop (core/triangle_lanes.cpp) is left to the compiler, and GCC
// vectorises it with 256-bit registers even where 512 bits are available (the 32-bit node ids set
// its vector width); on this machine's cores a 512-bit square root or division costs what a
// 256-bit one does, and those are most of the kernel. Every lane performs the portable loop's
// IEEE operations in the same order, each select written as the same comparison, so the bits
// are the same (tests/test_triangle_lanes.cpp runs both on the same triangles).
#include "core/triangle_lanes.h"

#if MS_TRIANGLE_LANES_AVX512
#include <immintrin.h>

#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl")
// GCC 12's own intrinsics start some results from _mm512_undefined_pd(), which -Wuninitialized
// (and -Wmaybe-uninitialized) then reports in every function that inlines them.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace ms::detail {
namespace {

using V = __m512d;
using M = __mmask8;

inline V set(double x) { return _mm512_set1_pd(x); }
inline V add(V a, V b) { return _mm512_add_pd(a, b); }
inline V sub(V a, V b) { return _mm512_sub_pd(a, b); }
inline V mul(V a, V b) { return _mm512_mul_pd(a, b); }
inline V div(V a, V b) { return _mm512_div_pd(a, b); }
inline V neg(V a) { return _mm512_xor_pd(a, set(-0.0)); }  // -a: the sign bit flipped
inline M less(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
inline M greater(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
inline M not_greater(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_NGT_UQ); }  // !(a > b)
inline M equal(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_EQ_OQ); }
inline M is_nan(V a) { return _mm512_cmp_pd_mask(a, a, _CMP_UNORD_Q); }  // a != a
inline V select(M m, V if_true, V if_false) { return _mm512_mask_blend_pd(m, if_false, if_true); }
// std::max(a, b) and std::min(a, b) exactly: (a < b) ? b : a and (b < a) ? b : a.
inline V max_of(V a, V b) { return select(less(a, b), b, a); }
inline V min_of(V a, V b) { return select(less(b, a), b, a); }
inline V length(V x, V y) { return _mm512_sqrt_pd(add(mul(x, x), mul(y, y))); }

// radius_ratio_lane (core/triangle_lanes.cpp).
inline V radius_ratio(V la, V lb, V lc, V area2) {
  const V zero = set(0.0), one = set(1.0);
  const V prod = mul(mul(la, lb), lc);
  const V q = div(mul(mul(max_of(zero, sub(add(lb, lc), la)), max_of(zero, sub(add(lc, la), lb))),
                      max_of(zero, sub(add(la, lb), lc))),
                  prod);
  const V s = select(greater(area2, zero), q, neg(q));
  const V clamped = select(is_nan(s), set(-1.0), max_of(set(-1.0), min_of(one, s)));
  return select(not_greater(prod, zero) | equal(area2, zero), zero, clamped);
}

// Corner i of the eight lanes: x and y in lane order. Each corner's (x, y) is 16 contiguous
// bytes; lanes 0, 2, 4, 6 fill one register and 1, 3, 5, 7 another, so that the unpacks give x
// and y in lane order.
inline void load_corner(const LaneCorners& in, int i, V* x, V* y) {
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
inline void store_corner(V x, V y, int i, LaneOutput out) {
  const V even = _mm512_unpacklo_pd(x, y), odd = _mm512_unpackhi_pd(x, y);
  auto put = [&](int l, __m128d pair) { _mm_storeu_pd(&out[3 * l + i]->x, pair); };
  put(0, _mm512_castpd512_pd128(even));
  put(1, _mm512_castpd512_pd128(odd));
  put(2, _mm512_extractf64x2_pd(even, 1));
  put(3, _mm512_extractf64x2_pd(odd, 1));
  put(4, _mm512_extractf64x2_pd(even, 2));
  put(5, _mm512_extractf64x2_pd(odd, 2));
  put(6, _mm512_extractf64x2_pd(even, 3));
  put(7, _mm512_extractf64x2_pd(odd, 3));
}

}  // namespace

void sso_deform_triangle_lanes_avx512(const LaneCorners& in, double sigma_value,
                                      LaneOutput out, double* q_before, double* q_after,
                                      uint8_t* valid) {
  const V zero = set(0.0), one = set(1.0), three = set(3.0), third = set(1.0 / 3);
  const V sigma = set(sigma_value);
  V p0x, p0y, p1x, p1y, p2x, p2y;
  load_corner(in, 0, &p0x, &p0y);
  load_corner(in, 1, &p1x, &p1y);
  load_corner(in, 2, &p2x, &p2y);
  // The portable loop, line by line.
  const V d0x = sub(p2x, p1x), d0y = sub(p2y, p1y);
  const V d1x = sub(p0x, p2x), d1y = sub(p0y, p2y);
  const V d2x = sub(p1x, p0x), d2y = sub(p1y, p0y);
  const V la = length(d0x, d0y), lb = length(d1x, d1y), lc = length(d2x, d2y);
  const V area2 = sub(mul(d2x, sub(p2y, p0y)), mul(d2y, sub(p2x, p0x)));
  const V q = radius_ratio(la, lb, lc, area2);
  const V l_mean = div(add(add(add(zero, lc), la), lb), three);
  const V lambda = mul(mul(sigma, sub(one, q)), l_mean);
  const V i0 = div(one, la), i1 = div(one, lb), i2 = div(one, lc);
  // lambda * (len > 0 ? inv * a : 0.0): the zero-masked product is that select.
  auto step = [&](V len, V inv, V a) {
    return mul(lambda, _mm512_maskz_mul_pd(greater(len, zero), inv, a));
  };
  const V s0x = add(p0x, step(la, i0, neg(d0y))), s0y = add(p0y, step(la, i0, d0x));
  const V s1x = add(p1x, step(lb, i1, neg(d1y))), s1y = add(p1y, step(lb, i1, d1x));
  const V s2x = add(p2x, step(lc, i2, neg(d2y))), s2y = add(p2y, step(lc, i2, d2x));
  const V cx = mul(third, add(add(add(zero, p0x), p1x), p2x));
  const V cy = mul(third, add(add(add(zero, p0y), p1y), p2y));
  const V csx = mul(third, add(add(add(zero, s0x), s1x), s2x));
  const V csy = mul(third, add(add(add(zero, s0y), s1y), s2y));
  const V l_stretched = div(add(add(add(zero, length(sub(s1x, s0x), sub(s1y, s0y))),
                                    length(sub(s2x, s1x), sub(s2y, s1y))),
                                length(sub(s0x, s2x), sub(s0y, s2y))),
                            three);
  const V k = select(greater(l_stretched, zero), div(l_mean, l_stretched), one);
  const M keep = not_greater(l_mean, zero);  // a triangle of zero perimeter stays as it is
  auto shrink = [&](V c, V s, V cs, V p) { return select(keep, p, add(c, mul(k, sub(s, cs)))); };
  const V r0x = shrink(cx, s0x, csx, p0x), r0y = shrink(cy, s0y, csy, p0y);
  const V r1x = shrink(cx, s1x, csx, p1x), r1y = shrink(cy, s1y, csy, p1y);
  const V r2x = shrink(cx, s2x, csx, p2x), r2y = shrink(cy, s2y, csy, p2y);
  store_corner(r0x, r0y, 0, out);
  store_corner(r1x, r1y, 1, out);
  store_corner(r2x, r2y, 2, out);
  _mm512_storeu_pd(q_before, q);
  if (valid) {
    // polygon_is_valid's other two corner crosses (the first is area2).
    const V c1 = sub(mul(sub(p2x, p1x), sub(p0y, p1y)), mul(sub(p2y, p1y), sub(p0x, p1x)));
    const V c2 = sub(mul(sub(p0x, p2x), sub(p1y, p2y)), mul(sub(p0y, p2y), sub(p1x, p2x)));
    const M ok = greater(area2, zero) & greater(c1, zero) & greater(c2, zero);
    for (int l = 0; l < kTriangleLanes; ++l) valid[l] = uint8_t((ok >> l) & 1);
  }
  if (q_after) {
    // The portable kernel's shrunk radius ratio; for a kept triangle this is q_before again.
    const V e0x = sub(r2x, r1x), e0y = sub(r2y, r1y);
    const V e1x = sub(r0x, r2x), e1y = sub(r0y, r2y);
    const V e2x = sub(r1x, r0x), e2y = sub(r1y, r0y);
    const V shrunk_area2 = sub(mul(e2x, sub(r2y, r0y)), mul(e2y, sub(r2x, r0x)));
    _mm512_storeu_pd(q_after, radius_ratio(length(e0x, e0y), length(e1x, e1y),
                                           length(e2x, e2y), shrunk_area2));
  }
}

}  // namespace ms::detail

#pragma GCC diagnostic pop
#pragma GCC pop_options
#endif
