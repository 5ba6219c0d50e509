// Quality statistics of a mesh: for the whole mesh and per element size (3, 4, 5, ...), the count,
// mean, min, max, number of invalid elements (quality <= 0), a histogram over [0, 1] and the ids of
// the worst elements. The per-element quality vector is computed once (element_qualities) and the
// statistics are taken from it, so a caller that also needs the values (a VTK export, a smoothing
// report) evaluates the metric only once.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/quality/quality.h"

namespace meshsmooth {

struct StatsOptions {
  int bins = 20;  ///< histogram bins of equal width over [0, 1]; at least 1
  size_t worst =
      10;  ///< how many of the lowest-quality elements to list (fewer if the set is smaller)
};

/// Statistics of one set of elements (the whole mesh, or the elements of one size).
struct QualitySummary {
  size_t count = 0;
  /// Mean, min and max over all elements of the set, invalid ones included. NaN for an empty set.
  double mean = 0, min = 0, max = 0;
  size_t invalid = 0;  ///< elements with quality <= 0 (degenerate or inverted)
  /// histogram[b] counts the valid elements (quality > 0) with edges[b] <= q < edges[b+1]; the
  /// last bin also takes q == 1. Invalid elements are counted in `invalid` only.
  std::vector<size_t> histogram;
  /// Element indices (0-based, file order) of the lowest-quality elements, lowest first, ties
  /// broken by the smaller index.
  std::vector<uint32_t> worst;
};

struct QualityStats {
  std::vector<double> edges;  ///< bins + 1 histogram bin edges, edges[b] = b / bins
  QualitySummary total;
  std::map<int, QualitySummary> by_size;  ///< keyed by element size; only sizes present
};

/// Quality of every element under `metric` (element_quality), in element order. Cost O(corners),
/// parallel over elements when OpenMP is available.
std::vector<double> element_qualities(const Mesh& mesh, Metric metric);

/// Statistics of a given per-element quality vector. Throws std::invalid_argument when
/// quality.size() != mesh.num_elements(), when options.bins < 1, or when a value is NaN (which
/// element_quality never returns). Cost O(E log k) for the worst k, memory O(E).
QualityStats quality_stats(const Mesh& mesh, const std::vector<double>& quality,
                           const StatsOptions& options = {});

/// mean_and_min sums in chunks of this many elements (each in order, then the chunk sums in
/// order): the same bits for any thread count. The cycle's checks (sso_check_positions,
/// sso_cycle_blocked) sum the same way through QualityChunk, without a quality array.
constexpr size_t kQualitySumChunk = 8192;

/// The sum and minimum of one chunk's qualities, added in element order.
struct QualityChunk {
  double sum = 0, min = 2.0;
  void add(double q) {
    sum += q;
    min = std::min(min, q);
  }
};

/// Mean and minimum of `count` qualities from their chunks' sums and minima, the chunks in
/// order (0 and 0 when count is 0): mean_and_min's bits.
void combine_quality_chunks(const std::vector<QualityChunk>& chunks, size_t count, double* mean,
                            double* min);

/// Mean and minimum of a quality vector (0 and 0 when empty). Cost O(size).
void mean_and_min(const std::vector<double>& quality, double* mean, double* min);

/// element_qualities() then quality_stats().
QualityStats compute_quality_stats(const Mesh& mesh, Metric metric,
                                   const StatsOptions& options = {});

}  // namespace meshsmooth
