// A mean-raising polish after the SSO cycles: Gauss-Seidel sweeps over the free nodes; each node
// tries a few candidate positions (the mean of its SSO-deformed copies, eq. 3-7
// for that node alone, also halfway and three times as far; the mean of its edge neighbours and
// halfway to it; its own last move repeated once and twice) and
// takes the one that most raises the summed quality of its elements, provided every one of them
// stays valid and at or above the mesh's minimum quality at the start of the polish, and
// (optionally) no element within `protect_band` of that minimum gets worse. So the mean rises and
// the minimum never falls. The sweep goes class by class of a node colouring, the nodes of a class
// (which share no element) in parallel: deterministic and the same for any thread count. A node
// none of whose element corners moved since it last found nothing better is skipped (same
// result, less work). Measurements behind the defaults: docs/tuning.md, section Polish.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/planar/boundary.h"
#include "core/quality/quality.h"

namespace meshsmooth {

struct PolishOptions {
  int max_sweeps = 60;  ///< sweeps over all free nodes at most
  /// Stop once a sweep raises the mean quality by less than this (3e-5: with the momentum
  /// candidates, 1e-5 cost a third more sweeps for at most 0.0004 of mean; 1e-4 lost 0.002 on the
  /// curved quads).
  double tol = 3e-5;
  /// Elements within this of the starting minimum may not get worse (0, off: the minimum came out
  /// the same with a band, and the mean lower).
  double protect_band = 0.0;
};

struct PolishReport {
  int sweeps = 0;
  size_t moves = 0;
  double mean_before = 0, mean_after = 0, min_before = 0, min_after = 0;
  double seconds = 0;
};

/// Called after each sweep with the sweeps done so far (a progress line).
using SweepCallback = std::function<void(int sweeps_done)>;

/// Runs the polish in place on a valid mesh (an invalid one is left untouched, sweeps = 0), raising
/// the mean of `metric`; `stretch` is the SSO candidate's sigma (eq. 4).
/// Cost O(sweeps * corners * candidates).
PolishReport polish_mean(Mesh& mesh, const std::vector<uint8_t>& movable,
                         const BoundarySlide* slide, Metric metric, double stretch,
                         const PolishOptions& options = {}, const SweepCallback& on_sweep = {});

}  // namespace meshsmooth
