// The worst-element pass on a surface mesh, the surface counterpart of core/passes/finish.h: after
// the SSO-QEM cycles, repeatedly take the currently worst element, apply SSO to it alone in its own
// plane (core/surface/sso_surface.h, eq. 3-6 with eq. 5's k), blend its free nodes towards the
// result, put them back on their feature line or the input surface (SurfaceSso::constrain), and
// keep the move only when every touched element stays valid (orientation as loaded), the geometric
// guard holds around it (SurfaceSso::local_deviation: each sample within the limit, or no farther
// out than before the move) and the minimum quality over the touched elements rises; when no blend
// does, optimise each free node alone on the surface (core/passes/surface_node_search.h) under
// the same rules. The cycles raise the mean; this lifts the minimum, which they cannot see.
#pragma once
#include <functional>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/passes/finish.h"
#include "core/passes/surface_node_search.h"
#include "core/quality/quality.h"
#include "core/surface/sso_surface.h"

namespace meshsmooth {

struct SurfaceFinishOptions {
  /// Blend factors rho in x <- (1 - rho) x + rho x'' tried per attempt, largest first: a full
  /// step often overshoots against the element's fixed neighbours (the planar pass's list).
  std::vector<double> blends{1.0, 0.5, 0.25, 0.125};
  /// Stop after this many refused attempts in a row (100; a refused element waits until a
  /// neighbour moves): the pass ends in a few milliseconds on the assets' surfaces.
  int max_failures_in_row = 100;
  /// Hard cap on attempts: this multiple of the number of elements (0.1; keeps the pass O(E)),
  /// but at least min(min_attempts, E / 2). The node searches lift slivers' neighbourhoods one
  /// node at a time, and on a large mesh past the worst tenth each attempt lifts an element the
  /// minimum no longer depends on: on an 82k-triangle noisy sphere 0.5 per element cost 4x the
  /// time of 0.1 for a lower final minimum (0.9658 against 0.9666).
  double max_attempts_per_element = 0.1;
  /// ... while small meshes keep half an attempt per element up to this many (3,000): at 0.1 per
  /// element the bunny's (3,674 triangles) minimum stopped at 0.166 instead of 0.202, the holed
  /// block's at 0.564 instead of 0.574.
  size_t min_attempts = 3000;
  /// A move counts only when the touched minimum rises by more than this.
  double min_gain = 1e-9;
  /// The single-node search tried when no blend helps (core/passes/surface_node_search.h): 30
  /// probes down to 1/100 of an edge. The pass comes back to a node as its neighbours move, so a
  /// rough optimum each time is enough; the explanation's defaults cost 2x the pass's time for
  /// the same final minimum on the results surfaces.
  SurfaceNodeSearchOptions node_search{0.25, 1e-2, 30};
  /// When set, a move is kept only when this holds for the elements it touches, in place of the
  /// geometric guard's samples: the repair climb after the tolerance pass passes compare's own
  /// measure (LocalTolerance, core/surface/tolerance.h).
  std::function<bool(const Mesh&, const std::vector<uint32_t>&)> within_tolerance;
};

/// Runs the pass on `mesh` (the connectivity `sso` was built from) in place, raising the minimum of
/// `metric` (Auto: radius ratio for triangles, mean ratio otherwise); `stretch` is the
/// single-element SSO's sigma (eq. 4), as the cycles'. Nodes sso does not
/// let move never move. Never lowers the minimum quality of the elements a move touches, so never
/// the mesh's; never makes a valid element invalid; skipped (report.skipped) when the mesh has
/// an invalid element. Cost O(attempts * elements of a two-ring); memory O(E).
FinishReport surface_finish_worst_elements(Mesh& mesh, const SurfaceSso& sso, Metric metric,
                                           double stretch,
                                           const SurfaceFinishOptions& options = {});

}  // namespace meshsmooth
