// Explaining the worst elements: which elements are worst, and whether moving nodes can improve
// them at all. An element whose nodes are all fixed (boundary, pinned, or a surface's feature
// corners) cannot change; an element with a single free node can reach at most what that node
// alone attains (computed here by optimising the node: in the plane, or for a surface mesh on the
// surface or feature line the smoother keeps it on). When an element sits at such a ceiling the
// mesh needs a topology change (a split, a swap, a different boundary sampling), not more
// smoothing.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/quality/quality.h"

namespace meshsmooth {

enum class WorstVerdict {
  AllNodesFixed,   ///< no node of the element can move: no smoothing can change it
  AtCeiling,       ///< a single free node, already (within 1e-3) at its best attainable quality,
                   ///< and that ceiling is exact (the node's elements have no other free corner)
  SingleFreeNode,  ///< a single free node, below its ceiling or with a ceiling that moving
                   ///< neighbouring nodes could raise
  Improvable,      ///< two or more free nodes
};

const char* verdict_name(WorstVerdict v);  ///< "all-nodes-fixed", "at-ceiling", ...

/// What the smoother lets a node do, and why not when it cannot move.
enum class NodeFreedom : uint8_t {
  Free,           ///< moves in the plane, or on the surface
  Sliding,        ///< moves along the boundary (planar slide) or a surface's feature line
  Pinned,         ///< pinned (by the user, the mesh file or the pins option)
  FixedBoundary,  ///< on a fixed boundary (or a corner of a sliding planar boundary)
  FeatureCorner,  ///< a surface node where feature lines meet, end or turn sharply
};

/// Free or Sliding.
inline bool can_move(NodeFreedom f) {
  return f == NodeFreedom::Free || f == NodeFreedom::Sliding;
}

/// Where a moved node of a surface mesh lands: the point the smoother would put `node` at when
/// moved to `p` (SurfaceSso::constrain: onto its feature line, else onto the surface as loaded).
using NodePlacement = std::function<Vec3(uint32_t node, Vec3 p)>;

struct WorstElement {
  uint32_t element = 0;
  double quality = 0;
  std::vector<uint32_t> nodes;
  std::vector<NodeFreedom> freedom;  ///< one per entry of `nodes`
  int free_nodes = 0;                ///< nodes that can move (Free or Sliding)
  WorstVerdict verdict = WorstVerdict::Improvable;
  /// For a single free node: the best minimum quality over that node's elements it can reach on its
  /// own (its element's ceiling); -2 when not computed.
  double ceiling = -2;
  /// The ceiling is exact: every other corner of the free node's elements is fixed, so nothing
  /// else in the mesh can change this element's neighbourhood.
  bool ceiling_exact = false;
  std::string message;  ///< one sentence for a user: the verdict and why
};

/// The k lowest-quality elements (ties by index), each classified. `freedom` has one entry per
/// node (Smoother::node_freedoms()). A planar mesh's single free node is searched in the plane
/// (core/passes/node_search.h); a surface mesh's (dim 3) on the surface, every probe put through
/// `place` (core/passes/surface_node_search.h; empty: the node may go anywhere in its tangent
/// plane). Cost O(E log k + k * a node search).
std::vector<WorstElement> explain_worst_elements(const Mesh& mesh,
                                                 const std::vector<NodeFreedom>& freedom,
                                                 Metric metric, size_t k,
                                                 const NodePlacement& place = {});

/// One element (< mesh.num_elements()), classified as explain_worst_elements() classifies each
/// (the editor's inspector and hover). Cost one node search at most.
WorstElement explain_element(const Mesh& mesh, const std::vector<NodeFreedom>& freedom,
                             Metric metric, uint32_t element, const NodePlacement& place = {});

/// The same for a planar mesh given only which nodes may move (`movable`, e.g.
/// Smoother::movable() in another node order): a node that cannot move is Pinned when
/// mesh.pinned says so, else FixedBoundary; one that can is Free.
std::vector<WorstElement> explain_worst_elements(const Mesh& mesh,
                                                 const std::vector<uint8_t>& movable, Metric metric,
                                                 size_t k);

}  // namespace meshsmooth
