// A mean-raising polish on a surface mesh, the surface counterpart of core/passes/polish.h: the
// step a tangential Laplacian takes, guarded. Two stages:
//  1. Jacobi rounds, in parallel: each is one SurfaceSso::laplace_cycle (every free node to the
//     tangential mean of its neighbours or halfway to it, when that raises the quality of its
//     elements, put back onto the surface or its feature line), through the surface cycle's
//     guards: no element invalid, none below the mesh's minimum at the start of the polish, the
//     geometric guard's samples within the tolerance. A round that lowers the mean is undone and
//     ends the stage. This does the bulk wherever the shape leaves room.
//  2. Gauss-Seidel sweeps over the free nodes in index order for what the rounds leave: where the
//     mesh sits at the tolerance (the cycles push it there on curved, graded surfaces), the
//     guard pulls back whole regions of a Jacobi round, while one node at a time can still
//     move. Each node tries the same two points and takes the one that most raises the summed
//     quality of its elements, provided every one stays valid, at or above the floor, and no
//     sample of the geometric guard leaves the tolerance or moves farther out
//     (SurfaceSso::local_deviation). A node none of whose neighbours moved since it last found
//     nothing better is skipped, so after the rounds a sweep costs little.
// So the mean rises as a tangential Laplacian's does, the minimum never falls, nothing flips,
// the shape stays within the tolerance, and the result is the same for any thread count.
#pragma once
#include <functional>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/passes/polish.h"
#include "core/quality/quality.h"
#include "core/surface/sso_surface.h"

namespace meshsmooth {

struct SurfacePolishOptions {
  /// Jacobi rounds at most, per call (10: the Smoother calls the polish in each of its finish
  /// rounds; on an 82k-triangle sphere 20 raised the mean 0.0013 more at 2.8x the time).
  int max_rounds = 10;
  /// Gauss-Seidel sweeps over all free nodes at most, per call (5: more bought 0.0002 of mean on
  /// the results surfaces at 3x the time).
  int max_sweeps = 5;
  /// A move is taken only when it raises the summed quality of the node's elements by more than
  /// this (1e-4): smaller gains kept every node moving, and sweeping, for nothing visible.
  double min_gain = 1e-4;
  /// Each stage stops once a round or sweep raises the mean quality by less than this (1e-5, the
  /// planar polish's).
  double tol = 1e-5;
  /// When set, a sweep's move is kept only when this holds for the node's elements, in place of
  /// the geometric guard's samples (after the tolerance pass: LocalTolerance,
  /// core/surface/tolerance.h; the caller sets max_rounds to 0 then, since a Jacobi round's guard
  /// is the cycle's).
  std::function<bool(const Mesh&, const std::vector<uint32_t>&)> within_tolerance;
};

/// Runs the polish in place on `mesh` (the connectivity `sso` was built from), raising the mean
/// of `metric`. An invalid mesh is left untouched (sweeps = 0). Nodes sso does not let move never
/// move. PolishReport::sweeps counts the Jacobi rounds kept and the sweeps, moves the node moves
/// of both. Cost per round: a surface SSO cycle's projections and guard, without its deformation;
/// per sweep O(nodes) plus two closest-point queries and a local guard check per node that gains.
PolishReport surface_polish_mean(Mesh& mesh, SurfaceSso& sso, Metric metric,
                                 const SurfacePolishOptions& options = {});

}  // namespace meshsmooth
