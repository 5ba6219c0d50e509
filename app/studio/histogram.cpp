#include "app/studio/histogram.h"

#include <algorithm>
#include <cmath>

namespace meshsmooth::studio {

double tick_step(double lo, double hi, int target) {
  const double span = hi - lo;
  if (!(span > 0) || target < 1) return 1.0;
  const double raw = span / target;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw * (1 - 1e-9)) return m * decade;
  return 10 * decade;
}

std::vector<double> axis_ticks(double lo, double hi, int target) {
  const double step = tick_step(lo, hi, target);
  std::vector<double> ticks;
  const double eps = 1e-6 * step;
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1) {
    const double t = k * step;
    ticks.push_back(std::fabs(t) < eps ? 0.0 : t);  // no "-0.00" label
  }
  return ticks;
}

QualityHistogram bin_quality(const std::vector<double>& quality, bool fit_to_data, int bins) {
  QualityHistogram h;  // its span; bin_quality_over() counts
  double qmin = 2, qmax = -1;
  for (double q : quality) {
    if (!(q > 0)) continue;
    qmin = std::min(qmin, q);
    qmax = std::max(qmax, q);
  }
  if (fit_to_data && qmax > 0) {
    if (qmax - qmin < 1e-12) {
      h.lo = std::max(0.0, qmin - 0.05);
      h.hi = std::min(1.0, qmax + 0.05);
    } else {
      // Round out to the ticks the axis will show (about 4 across the data).
      const double step = tick_step(qmin, qmax, 4);
      h.lo = std::max(0.0, std::floor(qmin / step) * step);
      h.hi = std::min(1.0, std::ceil(qmax / step) * step);
    }
    if (!(h.hi > h.lo)) {  // values above 1 (no metric gives them)
      h.lo = 0;
      h.hi = 1;
    }
  }
  return bin_quality_over(quality, h.lo, h.hi, bins);
}

QualityHistogram bin_quality_over(const std::vector<double>& quality, double lo, double hi,
                                  int bins) {
  QualityHistogram h;
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(size_t(std::max(1, bins)), 0);
  const double scale = double(h.counts.size()) / (h.hi - h.lo);
  const long last = long(h.counts.size()) - 1;
  for (double q : quality) {
    if (!(q > 0)) {
      ++h.invalid;
      continue;
    }
    const long b = std::clamp(long(std::floor((q - h.lo) * scale)), 0L, last);
    ++h.counts[size_t(b)];
  }
  return h;
}

}  // namespace meshsmooth::studio
