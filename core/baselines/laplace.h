// Laplacian baselines: plain Laplacian smoothing (each free node to the mean of its edge
// neighbours, all nodes at once, no guard) and smart Laplacian smoothing (a node's Laplacian move
// is kept only if it does not lower the minimum quality of its elements). These are the
// comparison methods of the paper's Tables 1-2; plain Laplacian can invert elements (Table 1:
// minimum quality -0.86).
//
// Conventions shared with the rest of the engine: planar meshes only (mesh.dim == 2; x and y move,
// z is left untouched); a node moves only if it is free: not on the boundary, not pinned and used
// by at least one element.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/quality/quality.h"

namespace meshsmooth {

/// Node-to-node adjacency over element edges, as CSR: the neighbours of node i are
/// nodes[offsets[i] .. offsets[i+1]), sorted ascending, each once. Two nodes are neighbours when
/// they are consecutive corners of some element (a quad's diagonal does not count). Depends only
/// on the connectivity, so build it once and reuse it across cycles.
struct NodeNeighbours {
  std::vector<uint32_t> offsets{0};
  std::vector<uint32_t> nodes;
  size_t count(size_t node) const { return offsets[node + 1] - offsets[node]; }
};

/// Builds the edge-neighbour CSR from mesh.node_elem_offsets/node_elems (build_topology() must
/// have run). Cost O(corners * log(valence)), memory O(corners).
NodeNeighbours build_node_neighbours(const Mesh& mesh);

/// True when node i may move: not boundary, not pinned, and used by at least one element.
bool is_free_node(const Mesh& mesh, size_t node);

/// What one Laplacian cycle did.
struct LaplaceCycleReport {
  size_t nodes_moved = 0;     ///< free nodes whose position changed
  size_t nodes_rejected = 0;  ///< smart Laplacian: moves refused because they lowered the minimum
  double max_move = 0;        ///< largest node displacement
  double mean_move = 0;       ///< mean displacement over all free nodes (0 if there are none)
};

/// One cycle of plain Laplacian smoothing (Jacobi / simultaneous): every free node moves to the
/// arithmetic mean of its edge neighbours' positions from the start of the cycle. No validity
/// guard, by definition: the result can contain inverted elements. Deterministic: new positions
/// are gathered per node in CSR order into a separate array, so the result does not depend on
/// evaluation order. Preconditions: mesh.dim == 2, `neighbours` built for this mesh's
/// connectivity (throws std::invalid_argument otherwise). Cost O(corners), memory O(nodes).
LaplaceCycleReport laplace_cycle(Mesh& mesh, const NodeNeighbours& neighbours);

struct SmartLaplaceOptions {
  /// Quality whose minimum over a node's elements may not drop; `Auto` = radius ratio for
  /// triangles, mean ratio for other elements (the project's default measure).
  Metric metric = Metric::Auto;
};

/// One cycle of smart Laplacian smoothing, sequential (Gauss-Seidel), the usual form of the
/// method (Freitag's "smart Laplacian"): free nodes are visited in increasing index order; each
/// is tentatively moved to the mean of its edge neighbours' *current* positions (earlier nodes of
/// this cycle already moved) and the move is kept only if the minimum quality of the node's
/// incident elements does not decrease. Hence the mesh's minimum quality never decreases, and a
/// valid mesh stays valid. Deterministic (fixed visiting order); not parallel by design.
/// Preconditions as laplace_cycle. Cost O(corners * mean element size), memory O(1) extra.
LaplaceCycleReport smart_laplace_cycle(Mesh& mesh, const NodeNeighbours& neighbours,
                                       const SmartLaplaceOptions& options = {});

}  // namespace meshsmooth
