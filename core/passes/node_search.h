// Optimising one free node on its own: the position that maximises the minimum quality of the
// node's elements, all other nodes held. Used by the finish pass (to lift the worst element past
// what SSO reaches) and by the worst-element explanation (the ceiling a node can reach alone).
#pragma once
#include <cstdint>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"
#include "core/quality/quality.h"

namespace meshsmooth {

/// Quality of element e with node `node` placed at `at` (the mesh's other nodes as they are).
double element_quality_with(const Mesh& mesh, size_t e, uint32_t node, Vec2 at, Metric metric);

/// Minimum quality over the elements of `node` with the node placed at `at`.
double node_min_quality(const Mesh& mesh, uint32_t node, Vec2 at, Metric metric);

struct NodeSearchResult {
  Vec2 position;
  double min_quality = 0;  ///< the minimum over the node's elements at `position`
  int evaluations = 0;
};

struct NodeSearchOptions {
  /// The first step, as a fraction of the mean edge length of the node's elements: big enough to
  /// leave a poor local arrangement, small enough not to jump over the node's ring.
  double initial_step = 0.25;
  /// Stop when the step falls below this fraction of the mean edge length (1e-6: far below any
  /// change of quality that can be seen in the third decimal).
  double final_step = 1e-6;
  int max_evaluations = 600;
  /// Compare positions by the sorted qualities of the node's elements (leximin) rather than their
  /// minimum (off): on a plateau of tied minima leximin still makes room (docs/tuning.md).
  bool leximin = false;
  /// Differences below this count as ties in the leximin comparison.
  double leximin_tolerance = 1e-12;
};

/// True when the ascending-sorted `a` is leximin-better than the ascending-sorted `b` (same
/// length): at the first entry where they differ by more than `tolerance`, a's is higher.
bool leximin_better(const std::vector<double>& a, const std::vector<double>& b, double tolerance);

/// Compass (pattern) search over the plane in 8 directions, halving the step when no direction
/// improves the minimum quality; started from the better of the current position and the mean of
/// the node's edge neighbours. Deterministic. Cost O(max_evaluations * elements around the node).
NodeSearchResult best_position_for_node(const Mesh& mesh, uint32_t node, Metric metric,
                                        const NodeSearchOptions& options = {});

}  // namespace meshsmooth
