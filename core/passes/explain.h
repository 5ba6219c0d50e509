// Explaining the worst elements: which elements are worst, and whether moving nodes can improve
// them at all. An element whose nodes are all fixed (boundary or pinned) cannot change; an element
// with a single free node can reach at most what that node alone attains (computed here by
// optimising the node). When an element sits at such a ceiling the mesh needs a topology change
// (a split, a swap, a different boundary sampling), not more smoothing.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/quality/quality.h"

namespace ms {

enum class WorstVerdict {
  AllNodesFixed,   ///< no node of the element can move: no smoothing can change it
  AtCeiling,       ///< a single free node, already (within 1e-3) at its best attainable quality,
                   ///< and that ceiling is exact (the node's elements have no other free corner)
  SingleFreeNode,  ///< a single free node, below its ceiling or with a ceiling that moving
                   ///< neighbouring nodes could raise
  Improvable,      ///< two or more free nodes
};

const char* verdict_name(WorstVerdict v);  ///< "all-nodes-fixed", "at-ceiling", ...

struct WorstElement {
  uint32_t element = 0;
  double quality = 0;
  std::vector<uint32_t> nodes;
  int free_nodes = 0;
  WorstVerdict verdict = WorstVerdict::Improvable;
  /// For a single free node: the best minimum quality over that node's elements it can reach on its
  /// own (its element's ceiling); -2 when not computed.
  double ceiling = -2;
  /// The ceiling is exact: every other corner of the free node's elements is fixed, so nothing
  /// else in the mesh can change this element's neighbourhood.
  bool ceiling_exact = false;
  std::string message;  ///< one sentence for a user
};

/// The k lowest-quality elements (ties by index), each classified. `movable` says which nodes the
/// smoother may move (Smoother::movable()). Cost O(E log k + k * a node search).
std::vector<WorstElement> explain_worst_elements(const Mesh& mesh,
                                                 const std::vector<uint8_t>& movable, Metric metric,
                                                 size_t k);

}  // namespace ms
