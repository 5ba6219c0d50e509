// Classes of nodes no two of which share an element (a distance-1 colouring of the node-element
// graph), for Gauss-Seidel passes that move the nodes of one class at once: a node's update reads
// and writes only its own elements, so nodes of one class never see each other's moves and the
// result does not depend on how many threads share the class.
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshsmooth {

/// The nodes of each class in ascending order, classes one after another (CSR).
struct NodeColouring {
  std::vector<uint32_t> offsets{0};  ///< class c is nodes[offsets[c], offsets[c + 1])
  std::vector<uint32_t> nodes;
  size_t num_classes() const { return offsets.size() - 1; }
};

/// Greedy colouring of the nodes with `active[i]` set, in index order: each takes the lowest class
/// none of the active nodes sharing an element with it has (at most its neighbour count + 1
/// classes). Deterministic. Cost O(sum over nodes of their elements' corners).
NodeColouring colour_nodes(const Mesh& mesh, const std::vector<uint8_t>& active);

}  // namespace meshsmooth
