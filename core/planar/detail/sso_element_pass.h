// The per-element half of an SSO cycle (Algorithm 1, step 2: every element deformed on its own,
// eq. 3-6, with its eq. 7 weight), and the per-element check of a state (validity and quality),
// over a range of elements. Shared by the cycle in element order (core/planar/sso.cpp) and the
// blocked cycle (core/planar/detail/sso_blocks.cpp), which differ only in where the deformed
// corners are stored: the caller passes that as `place(corner)`, the address of a corner's copy,
// consecutive for consecutive corners (the lane kernels write a block's corners from place(first
// corner) on). Internal to core.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/detail/corner_scratch.h"
#include "core/mesh/mesh.h"
#include "core/planar/detail/sso_triangle.h"
#include "core/planar/detail/triangle_lanes.h"
#include "core/planar/sso.h"

namespace meshsmooth::detail {

inline bool radius_ratio_metric(Metric m) {
  return m == Metric::Auto || m == Metric::RadiusRatio;
}

/// Every weight is 1 (the gather can skip the weight reads: 1 * x == x, and counts sum exactly).
inline bool unit_weights(const SsoCycleParams& params) {
  return params.weights == WeightMode::Equal && params.gain_floor <= 1.0;
}

/// 1.0 / n for n = 0 .. 63 (entry 0 unused), folded by the compiler with the same IEEE rounding
/// as the division at run time.
constexpr std::array<double, 64> make_reciprocals() {
  std::array<double, 64> r{};
  for (size_t n = 1; n < r.size(); ++n) r[n] = 1.0 / double(n);
  return r;
}
inline constexpr std::array<double, 64> kReciprocals = make_reciprocals();

/// Eq. 7 for one node whose copies are incidences begin .. end - 1 of node_elems: the weighted
/// mean of copy(j), weights weight(j), summed in that (CSR) order. Both gathers use it, so their
/// bits agree.
template <class Copy, class Weight>
Vec2 node_mean(uint32_t begin, uint32_t end, bool unit, Copy&& copy, Weight&& weight) {
  Vec2 sum{};
  double wsum = 0;
  if (unit) {
    // Every weight is exactly 1: 1 * x == x and the count sums exactly, so skipping the weight
    // reads gives the same bits; and 1 / count comes from a table of correctly rounded
    // reciprocals, the very value the division gives, without a division per node.
    for (uint32_t j = begin; j < end; ++j) sum += copy(j);
    const uint32_t count = end - begin;
    return (count < kReciprocals.size() ? kReciprocals[count] : 1.0 / double(count)) * sum;
  } else {
    for (uint32_t j = begin; j < end; ++j) {
      const double w = weight(j);
      sum += w * copy(j);
      wsum += w;
    }
  }
  return (1.0 / wsum) * sum;
}

class ElementPass {
 public:
  /// `positions` (one per node) or, when null, mesh.points.
  ElementPass(const Mesh& mesh, const SsoCycleParams& params, const Vec2* positions)
      : mesh_(mesh), params_(params), positions_(positions) {
    // Triangles under the radius ratio take the specialised kernel (bit-identical to
    // sso_deform); with equal weights the shrunk quality is not needed at all.
    triangle_kernel_ =
        radius_ratio_metric(params.metric) && radius_ratio_metric(params.lambda_metric);
    // Quadrilaterals: under auto, radius ratio and mean ratio alike their quality is the mean
    // ratio.
    auto mean_ratio_for_quads = [](Metric m) {
      return radius_ratio_metric(m) || m == Metric::MeanRatio;
    };
    quad_kernel_ =
        mean_ratio_for_quads(params.metric) && mean_ratio_for_quads(params.lambda_metric);
    need_q_after_ = params.weights == WeightMode::QualityGain;
    weighted_ = !unit_weights(params);
  }

  /// Deforms elements first .. last - 1 (first a multiple of kTriangleLanes): corner c's shrunk
  /// copy goes to *place(c), c an index into elem_nodes, and (without unit weights) its element's
  /// eq. 7 weight to *weight_place(c), consecutive for consecutive corners as place is; the gathers
  /// read a copy's weight where they read the copy. With `valid` not null, also checks the
  /// positions deformed, for free: valid[e] = polygon_is_valid and add_quality(e, q), q the
  /// element's quality under params.metric (the deform computes it anyway). Blocks of
  /// kTriangleLanes triangles or quadrilaterals go through the lane kernels (the same bits as
  /// sso_deform_triangle / sso_deform, polygon_is_valid and the quality), any other block element
  /// by element. Returns the number of invalid elements (0 without `valid`).
  template <class Place, class WeightPlace, class AddQuality>
  size_t deform(size_t first, size_t last, Place&& place, WeightPlace&& weight_place,
                uint8_t* valid, AddQuality&& add_quality) const {
    size_t invalid = 0;
    // Per lane block (two for a pair of triangle blocks): qualities and verdicts.
    double q_before[2][kTriangleLanes], q_after[2][kTriangleLanes];
    uint8_t ok[2][kTriangleLanes];
    auto lane_block = [&](int k, size_t block) {
      return LaneBlock{lane_corners(mesh_, positions_, block), place(mesh_.elem_offsets[block]),
                       q_before[k], need_q_after_ ? q_after[k] : nullptr, valid ? ok[k] : nullptr};
    };
    // A block through a lane kernel: weights, verdicts and qualities (q_before is the element's
    // quality under every metric the kernels take).
    auto block_done = [&](int k, size_t block, int n) {
      double* w = weighted_ ? weight_place(mesh_.elem_offsets[block]) : nullptr;
      for (int l = 0; l < kTriangleLanes; ++l) {
        if (w) {
          const double we = weight_of(q_before[k][l], need_q_after_ ? q_after[k][l] : 0.0);
          for (int i = 0; i < n; ++i) w[n * l + i] = we;
        }
        if (valid) {
          valid[block + size_t(l)] = ok[k][l];
          invalid += ok[k][l] ? 0 : 1;
          add_quality(block + size_t(l), q_before[k][l]);
        }
      }
    };
    for (size_t block = first; block < last; block += kTriangleLanes) {
      const Lanes kind = lanes_for(block, last);
      if (kind == Lanes::Triangles && lanes_for(block + kTriangleLanes, last) == Lanes::Triangles) {
        const LaneBlock pair[2] = {lane_block(0, block), lane_block(1, block + kTriangleLanes)};
        sso_deform_triangle_lane_pair(pair, params_.stretch);
        block_done(0, block, 3);
        block_done(1, block + kTriangleLanes, 3);
        block += kTriangleLanes;
      } else if (kind == Lanes::Triangles) {
        const LaneBlock b = lane_block(0, block);
        sso_deform_triangle_lanes(b.in, params_.stretch, b.shrunk, b.q_before, b.q_after, b.valid);
        block_done(0, block, 3);
      } else if (kind == Lanes::Quads) {
        const LaneBlock b = lane_block(0, block);
        sso_deform_quad_lanes(b.in, params_.stretch, b.shrunk, b.q_before, b.q_after, b.valid);
        block_done(0, block, 4);
      } else {
        for (size_t e = block; e < std::min(block + kTriangleLanes, last); ++e)
          invalid += deform_one(e, place, weight_place, valid, add_quality);
      }
    }
    return invalid;
  }

  /// The check alone (no deform): valid[e] = polygon_is_valid and add_quality(e, q), q the
  /// quality under params.metric (the deform's bits), for elements first .. last - 1 in order.
  /// Returns the number of invalid elements.
  template <class AddQuality>
  size_t check(size_t first, size_t last, uint8_t* valid, AddQuality&& add_quality) const {
    size_t invalid = 0;
    const bool lanes = radius_ratio_metric(params_.metric);
    for (size_t block = first; block < last; block += kTriangleLanes) {
      if (lanes && block + kTriangleLanes <= last && triangle_block(mesh_, block)) {
        double q[kTriangleLanes];
        check_triangle_lanes(lane_corners(mesh_, positions_, block), valid + block, q);
        for (int l = 0; l < kTriangleLanes; ++l) {
          invalid += valid[block + size_t(l)] ? 0 : 1;
          add_quality(block + size_t(l), q[l]);
        }
      } else {
        for (size_t e = block; e < std::min(block + kTriangleLanes, last); ++e)
          invalid += check_one(e, valid, add_quality) ? 0 : 1;
      }
    }
    return invalid;
  }

  /// The check of element e alone (check()'s bits); returns its verdict.
  template <class AddQuality>
  bool check_one(size_t e, uint8_t* valid, AddQuality&& add_quality) const {
    const uint32_t* v = mesh_.element(e);
    const int n = mesh_.element_size(e);
    CornerScratch p;
    for (int i = 0; i < n; ++i) p[i] = corner(v[i]);
    const bool good = polygon_is_valid(p, n);
    valid[e] = good ? 1 : 0;
    add_quality(e, polygon_quality(params_.metric, p, n));
    return good;
  }

 private:
  // Which lane kernel deforms a block of kTriangleLanes elements (None: element by element).
  enum class Lanes { None, Triangles, Quads };
  Lanes lanes_for(size_t block, size_t last) const {
    if (block + kTriangleLanes > last) return Lanes::None;
    if (triangle_kernel_ && triangle_block(mesh_, block)) return Lanes::Triangles;
    if (quad_kernel_ && quad_block(mesh_, block)) return Lanes::Quads;
    return Lanes::None;
  }
  // One element through the scalar kernels; returns 1 when it is checked and invalid.
  template <class Place, class WeightPlace, class AddQuality>
  size_t deform_one(size_t e, Place& place, WeightPlace& weight_place, uint8_t* valid,
                    AddQuality& add_quality) const {
    const uint32_t* v = mesh_.element(e);
    const int n = mesh_.element_size(e);
    CornerScratch shrunk, p;
    SsoFactors f;
    for (int i = 0; i < n; ++i) p[i] = corner(v[i]);
    if (n == 3 && triangle_kernel_) {
      sso_deform_triangle(p, params_.stretch, shrunk, &f.q_before,
                          need_q_after_ ? &f.q_after : nullptr);
    } else {
      f = sso_deform(p, n, params_.metric, params_.lambda_metric, params_.stretch, shrunk);
    }
    const uint32_t c0 = mesh_.elem_offsets[e];
    for (int i = 0; i < n; ++i) *place(c0 + uint32_t(i)) = shrunk[i];
    if (weighted_) {
      double* w = weight_place(c0);
      const double we = weight_of(f.q_before, f.q_after);
      for (int i = 0; i < n; ++i) w[i] = we;
    }
    if (!valid) return 0;
    const bool good = polygon_is_valid(p, n);
    valid[e] = good ? 1 : 0;
    // q_before is polygon_quality(params.metric), element_quality of a planar element.
    add_quality(e, f.q_before);
    return good ? 0 : 1;
  }
  Vec2 corner(uint32_t node) const {
    return positions_ ? positions_[node] : xy(mesh_.points[node]);
  }
  double weight_of(double q_before, double q_after) const {
    double w = 1.0;
    switch (params_.weights) {
      case WeightMode::QualityGain:
        w = q_after - q_before;
        break;
      case WeightMode::Equal:
        w = 1.0;
        break;
      case WeightMode::OneMinusQ:
        w = std::pow(std::max(0.0, 1.0 - q_before), params_.eta);
        break;
    }
    return std::max(w, params_.gain_floor);
  }

  const Mesh& mesh_;
  const SsoCycleParams& params_;
  const Vec2* positions_;
  bool triangle_kernel_ = false, quad_kernel_ = false, need_q_after_ = false, weighted_ = false;
};

}  // namespace meshsmooth::detail
