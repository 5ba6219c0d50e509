// The tangential Laplacian on surface meshes: the baseline every surface result is reported
// against (docs/baselines.md). Each movable node goes to the uniform mean of its edge neighbours,
// minus the part of that move along its vertex normal (the area-weighted normal of its elements),
// and is then constrained as surface SSO constrains its nodes (SurfaceSso::constrain_from: along
// its feature line, else onto the surface as loaded when projecting). Jacobi: every move is
// computed from the positions the cycle started from. Never flipping: the shared validity guard
// (core/passes/guard.h) pulls back the nodes of any element the move would make invalid.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/baselines/laplace.h"
#include "core/mesh/mesh.h"
#include "core/passes/guard.h"
#include "core/surface/sso_surface.h"

namespace meshsmooth {

struct TangentialLaplaceOptions {
  /// Validity guard: once the mesh is valid, no cycle leaves an element invalid
  /// (surface_element_is_valid). On by default: the baseline is "never flipping".
  bool guard = true;
  /// Rounds that pull offending nodes halfway back before pulling them fully; 2, as surface SSO.
  int guard_partial_rounds = 2;
};

struct TangentialLaplaceReport {
  bool guarded = false;  ///< the guard ran (on, and the mesh was valid before the cycle)
  size_t nodes_reset = 0;
  int guard_rounds = 0;
  double max_move = 0, mean_move = 0;  ///< over the movable nodes
};

/// What a cycle keeps between calls, so that it allocates nothing once sized.
struct TangentialLaplaceBuffers {
  std::vector<Vec3> previous;     ///< the positions the cycle started from
  std::vector<uint8_t> accepted;  ///< the guard's verdict per element
  GuardBuffers guard;
};

/// One tangential Laplacian cycle on `mesh` (a surface with the connectivity of
/// constraints.original(), topology built) in place. Only nodes with movable[i] != 0 move;
/// `constraints` supplies their feature lines and the surface as loaded. The same result for any
/// thread count. Cost O(corners) plus one bounded closest-point query per moved node, and the
/// guard's rounds; memory O(nodes + elements) in `buffers`.
TangentialLaplaceReport tangential_laplace_cycle(Mesh& mesh, const std::vector<uint8_t>& movable,
                                                 const NodeNeighbours& neighbours,
                                                 const SurfaceSso& constraints,
                                                 const TangentialLaplaceOptions& options,
                                                 TangentialLaplaceBuffers& buffers);

}  // namespace meshsmooth
