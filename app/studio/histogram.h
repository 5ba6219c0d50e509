// The quality histogram's model: bins over [0, 1] or over the data's own span, and the "nice"
// tick values of its axis (and of the convergence plot's). GL-free: the panel draws it, tests
// check it.
#pragma once
#include <cstddef>
#include <vector>

namespace meshsmooth::studio {

struct QualityHistogram {
  double lo = 0, hi = 1;  ///< the span the bins cover
  /// counts[b]: valid elements (q > 0) with lo + b w <= q < lo + (b + 1) w, w = (hi - lo) / bins;
  /// the last bin also takes q == hi.
  std::vector<size_t> counts;
  size_t invalid = 0;  ///< elements with q <= 0 (the magenta bar; not in any bin)
  double bin_width() const { return (hi - lo) / double(counts.size()); }
};

/// Bins the valid qualities into `bins` bins over [0, 1], or, with `fit_to_data`, over the span
/// of the valid values rounded out to the axis's tick step (so that a good mesh's [0.8, 1] fills
/// the plot instead of its rightmost fifth). A span of zero width is widened by 0.05 each way,
/// within [0, 1]. Cost O(n), no allocation beyond the counts.
QualityHistogram bin_quality(const std::vector<double>& quality, bool fit_to_data, int bins);

/// Bins the valid qualities into `bins` bins over [lo, hi] (lo < hi; values outside go to the
/// end bins), the invalid ones counted apart: the methods' histograms overlaid on one span.
QualityHistogram bin_quality_over(const std::vector<double>& quality, double lo, double hi,
                                  int bins);

/// The tick step of an axis over [lo, hi] with about `target` ticks: 1, 2 or 5 times a power of
/// ten (the axis labels then have few digits).
double tick_step(double lo, double hi, int target);

/// The multiples of tick_step(lo, hi, target) in [lo, hi] (within a millionth of a step).
std::vector<double> axis_ticks(double lo, double hi, int target);

}  // namespace meshsmooth::studio
