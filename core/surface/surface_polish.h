// A mean-raising polish on a surface mesh, the surface counterpart of core/passes/polish.h and
// the step a tangential Laplacian would take, but guarded: Gauss-Seidel sweeps over the free nodes
// in index order; each tries its tangential neighbour mean (the uniform average of its
// neighbours, moved in its tangent plane) and the point halfway to it, each put back onto the
// surface or its feature line (SurfaceSso::constrain), and takes the one that most raises the
// summed quality of its elements, provided every one stays valid, at or above the mesh's minimum
// at the start of the polish, and the geometric guard holds around it (no sample leaves the
// tolerance or moves farther out). So the mean rises as a tangential Laplacian's does, the minimum
// never falls, nothing flips and the shape stays within the tolerance. Sequential by design
// (deterministic, independent of the thread count); a node none of whose neighbours moved since it
// last found nothing better is skipped.
#pragma once
#include <vector>

#include "core/mesh/mesh.h"
#include "core/passes/polish.h"
#include "core/quality/quality.h"
#include "core/surface/sso_surface.h"

namespace ms {

struct SurfacePolishOptions {
  /// Sweeps over all free nodes at most, per call (5: the Smoother calls it in each of its
  /// finish rounds; more sweeps bought 0.0002 of mean on the results surfaces at 3x the time).
  int max_sweeps = 5;
  /// A move is taken only when it raises the summed quality of the node's elements by more than
  /// this (1e-4): smaller gains kept every node moving, and sweeping, for nothing visible.
  double min_gain = 1e-4;
  /// Stop once a sweep raises the mean quality by less than this (1e-5, the planar polish's).
  double tol = 1e-5;
  /// Fractions of the step to the tangential neighbour mean tried, in order (full, half: the
  /// full step alone stalls where a neighbour is poor).
  std::vector<double> steps{1.0, 0.5};
};

/// Runs the polish in place on `mesh` (the connectivity `sso` was built from), raising the mean
/// of `metric`. An invalid mesh is left untouched (sweeps = 0). Nodes sso does not let move never
/// move. Cost O(sweeps * nodes * (steps closest-point queries + a guard check per move)).
PolishReport surface_polish_mean(Mesh& mesh, const SurfaceSso& sso, Metric metric,
                                 const SurfacePolishOptions& options = {});

}  // namespace ms
