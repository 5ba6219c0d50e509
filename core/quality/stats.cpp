#include "core/quality/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace meshsmooth {

std::vector<double> element_qualities(const Mesh& mesh, Metric metric) {
  const long long ne = static_cast<long long>(mesh.num_elements());
  std::vector<double> q(static_cast<size_t>(ne));
#ifdef _OPENMP
#pragma omp parallel for schedule(static)
#endif
  for (long long e = 0; e < ne; ++e) q[size_t(e)] = element_quality(mesh, size_t(e), metric);
  return q;
}

namespace {

// Bin of a valid quality q in (0, 1] such that edges[b] <= q < edges[b+1] (q == 1: last bin).
// floor(q * bins) can land one bin off the edges b / bins after rounding, so it is corrected
// against the very edges that are reported.
size_t bin_of(double q, const std::vector<double>& edges) {
  const size_t bins = edges.size() - 1;
  double scaled = std::floor(q * double(bins));
  size_t b = scaled <= 0 ? 0 : std::min(bins - 1, size_t(scaled));
  while (b > 0 && q < edges[b]) --b;
  while (b + 1 < bins && q >= edges[b + 1]) ++b;
  return b;
}

// Fills count, mean, min, max, invalid, histogram and worst for the elements `ids`.
QualitySummary summarize(const std::vector<double>& quality, std::vector<uint32_t>& ids,
                         const std::vector<double>& edges, size_t worst) {
  QualitySummary s;
  s.count = ids.size();
  s.histogram.assign(edges.size() - 1, 0);
  if (ids.empty()) {
    s.mean = s.min = s.max = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double sum = 0;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -std::numeric_limits<double>::infinity();
  for (uint32_t e : ids) {
    const double q = quality[e];
    sum += q;
    s.min = std::min(s.min, q);
    s.max = std::max(s.max, q);
    if (q > 0)
      s.histogram[bin_of(q, edges)]++;
    else
      s.invalid++;
  }
  s.mean = sum / double(ids.size());

  const size_t k = std::min(worst, ids.size());
  auto lower = [&quality](uint32_t a, uint32_t b) {
    return quality[a] != quality[b] ? quality[a] < quality[b] : a < b;
  };
  std::partial_sort(ids.begin(), ids.begin() + std::ptrdiff_t(k), ids.end(), lower);
  s.worst.assign(ids.begin(), ids.begin() + std::ptrdiff_t(k));
  return s;
}

}  // namespace

QualityStats quality_stats(const Mesh& mesh, const std::vector<double>& quality,
                           const StatsOptions& options) {
  const size_t ne = mesh.num_elements();
  if (quality.size() != ne)
    throw std::invalid_argument("quality_stats: " + std::to_string(quality.size()) +
                                " values for " + std::to_string(ne) + " elements");
  if (options.bins < 1)
    throw std::invalid_argument("quality_stats: bins must be at least 1, not " +
                                std::to_string(options.bins));
  for (size_t e = 0; e < ne; ++e)
    if (std::isnan(quality[e]))
      throw std::invalid_argument("quality_stats: quality of element " + std::to_string(e) +
                                  " is NaN");

  QualityStats stats;
  stats.edges.resize(size_t(options.bins) + 1);
  for (int b = 0; b <= options.bins; ++b) stats.edges[size_t(b)] = double(b) / options.bins;

  // Element ids grouped by size, in a vector indexed by size (a map lookup per element costs
  // more than the rest of the statistics on a million elements).
  std::vector<uint32_t> all(ne);
  int largest = 0;
  for (size_t e = 0; e < ne; ++e) largest = std::max(largest, mesh.element_size(e));
  std::vector<std::vector<uint32_t>> ids_by_size(size_t(largest) + 1);
  for (size_t e = 0; e < ne; ++e) {
    all[e] = uint32_t(e);
    ids_by_size[size_t(mesh.element_size(e))].push_back(uint32_t(e));
  }
  stats.total = summarize(quality, all, stats.edges, options.worst);
  for (size_t size = 0; size < ids_by_size.size(); ++size)
    if (!ids_by_size[size].empty())
      stats.by_size[int(size)] = summarize(quality, ids_by_size[size], stats.edges, options.worst);
  return stats;
}

QualityStats compute_quality_stats(const Mesh& mesh, Metric metric, const StatsOptions& options) {
  return quality_stats(mesh, element_qualities(mesh, metric), options);
}

void combine_quality_chunks(const std::vector<QualityChunk>& chunks, size_t count, double* mean,
                            double* min) {
  double sum = 0, lowest = 2.0;
  for (const QualityChunk& c : chunks) {
    sum += c.sum;
    lowest = std::min(lowest, c.min);
  }
  *mean = count == 0 ? 0.0 : sum / double(count);
  *min = count == 0 ? 0.0 : lowest;
}

void mean_and_min(const std::vector<double>& quality, double* mean, double* min) {
  // Summed in fixed chunks (in parallel), then the chunk sums in order: the same bits for any
  // thread count, and no serial pass over a million elements after every cycle.
  constexpr size_t kChunk = kQualitySumChunk;
  const size_t n = quality.size();
  std::vector<QualityChunk> chunks((n + kChunk - 1) / kChunk);
#ifdef _OPENMP
#pragma omp parallel for schedule(static) if (chunks.size() >= 4)
#endif
  for (long long c = 0; c < (long long)chunks.size(); ++c)
    for (size_t k = size_t(c) * kChunk; k < std::min(n, size_t(c + 1) * kChunk); ++k)
      chunks[size_t(c)].add(quality[k]);
  combine_quality_chunks(chunks, n, mean, min);
}

}  // namespace meshsmooth
