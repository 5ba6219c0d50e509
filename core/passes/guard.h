// The validity guard of the SSO cycles, one implementation for the planar cycle
// (core/planar) and the surface cycle (core/surface/sso_surface.h); the CUDA backend
// (core/cuda/cuda_sso.cu) mirrors it kernel by kernel. A cycle has proposed new positions; every
// movable node of an element the guard rejects there is pulled back towards its position before
// the cycle: halfway first (then put back on its boundary, surface or feature line), up to
// `partial_rounds` rounds, then fully. Only the elements around the nodes just pulled are tested
// again. A full round puts every node it touches at its previous position, where the elements
// passed, so each full round clears at least one rejected element and the loop ends.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshsmooth {

/// What the guard did to a cycle's proposal.
struct GuardReport {
  int rounds = 0;          ///< rounds of pulling back
  size_t nodes_reset = 0;  ///< nodes pulled back (partially or fully)
  size_t rejected = 0;     ///< elements still rejected at the end: they have no movable node
};

/// Offenders that element verdicts do not hold, found afresh before each round (the surface's
/// geometric guard): elements[e] or nodes[i] nonzero offends; either may be null.
struct GuardExtraOffenders {
  const uint8_t* elements = nullptr;
  const uint8_t* nodes = nullptr;
  size_t count = 0;  ///< how many offences were found (0: none)
};

/// The cycle method's part of the guard. Point is Vec2 (planar) or Vec3 (surface).
template <class Point>
class GuardedCycle {
 public:
  virtual ~GuardedCycle() = default;
  /// Whether element e passes at the current positions (planar: strictly convex
  /// counter-clockwise; surface: valid in its plane and above the quality floor).
  virtual bool accepts(size_t e) const = 0;
  /// Where a node pulled halfway back to x goes (its boundary, the surface, its feature line).
  virtual Point constrain(size_t node, Point x, Point previous) const = 0;
  /// Puts node at x, in the current positions and in every copy of them the method keeps.
  /// Called concurrently for distinct nodes.
  virtual void place(size_t node, Point x) = 0;
  /// Offenders beyond the element verdicts before each round; none by default.
  virtual GuardExtraOffenders extra_offenders() { return {}; }
  /// A full round moved nothing while offenders were left (only extra offenders can do that):
  /// the guard has put every movable node back where the cycle started.
  virtual void restored_all() {}
};

/// Buffers the guard keeps across cycles (no allocation per cycle).
struct GuardBuffers {
  std::vector<uint8_t> offending, pulled;
  /// Elements around the nodes pulled in a round, each once: recheck_mark[e] == stamp.
  std::vector<uint32_t> recheck_mark, recheck;
  uint32_t stamp = 0;
};

/// Runs the guard on the proposal `current` (one position per node; changed only through
/// cycle.place) against `previous`, the positions the cycle started from. `accepted[e]` is
/// cycle.accepts(e) at `current` on entry and is kept up to date; `rejected` counts its zeros.
/// Never moves a node with movable[i] == 0. Cost per round O(nodes + corners of the pulled
/// nodes' elements); the same result for any thread count.
template <class Point>
GuardReport pull_back_rejected(const Mesh& mesh, const std::vector<uint8_t>& movable,
                               const std::vector<Point>& previous,
                               const std::vector<Point>& current, std::vector<uint8_t>& accepted,
                               size_t rejected, int partial_rounds, GuardedCycle<Point>& cycle,
                               GuardBuffers& buffers);

}  // namespace meshsmooth
