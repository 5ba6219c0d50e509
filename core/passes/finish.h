// The worst-element pass (`--finish`): after the simultaneous cycles, repeatedly take the currently
// worst element, apply SSO to that element alone and blend its free nodes towards the result, or
// move one of its free nodes to its own best position; keep a move only when the minimum quality
// over every element it touches rises. The simultaneous cycles raise the mean; this pass lifts the
// minimum, where a mean over the whole mesh cannot see one bad element. Measurements behind the
// defaults: docs/tuning.md, section Finish pass.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/passes/node_search.h"
#include "core/planar/boundary.h"
#include "core/quality/quality.h"

namespace meshsmooth {

struct FinishOptions {
  /// Blend factors rho in x <- (1 - rho) x + rho x'' tried for each SSO move, largest first: a
  /// full SSO step often overshoots against the fixed neighbours, a quarter step rarely does.
  std::vector<double> blends{1.0, 0.5, 0.25, 0.125};
  /// Also move each free interior node of the worst element to its own best place
  /// (core/passes/node_search.h; on): it reaches the ceiling of a node whose neighbours are fixed.
  bool node_search = true;
  /// The node search's options; its `leximin` (on) is the climb's acceptance order too. Final step
  /// 1e-4 of the local edge length (the search's own: 1e-6): 40% less time, same minimum.
  NodeSearchOptions search{0.25, 1e-4, 600, true, 1e-12};
  /// Stop after this many attempts in a row without a rise of the mesh's minimum (1000: a higher
  /// minimum than 200, at well under a second more). A refused element waits for a neighbour.
  int max_failures_in_row = 1000;
  /// Stop a climb once `window_attempts` attempts in a row (1000) raised the mesh's minimum by
  /// less than `window_gain` (1e-4, the reported fourth decimal) in all, however often each rose
  /// it a little: on a 10^6-quad grid the climb went on lifting a minimum of 0.9998 by 1e-6 at a
  /// time for the whole work bound.
  int window_attempts = 1000;
  double window_gain = 1e-4;
  /// The window also closes after this many element evaluations per element of the mesh (40):
  /// on the hard plate a thousand attempts at its stuck worst elements cost more than the whole
  /// work bound, so the attempts window never closed and every climb ran to the bound (20 lost
  /// 0.003 of minimum on a 15k-triangle plate; 40 kept it within 0.0002).
  double window_evaluations_per_element = 40.0;
  /// Work bound of each climb: element evaluations (FinishReport::evaluations), as a multiple of
  /// the number of elements (150). Counting evaluations rather than attempts bounds the time
  /// whatever the valence: a node search around a node of 8,000 triangles evaluates all of them a
  /// hundred times. Values between 150 and 400 gave the same results within noise; an attempt cap
  /// of 6 per element spent up to 20 times the work (docs/tuning.md).
  double max_evaluations_per_element = 150.0;
  /// Least rise (1e-9) of the touched minimum, or with search.leximin of the sorted touched
  /// qualities at their first difference, that makes a move a gain.
  double min_gain = 1e-9;
  /// Relaxation after the climb (on), one phase per step size of relax_rhos.
  bool relax = true;
  /// The relaxation's step sizes towards the worst element's SSO shape, one phase each (0.03 then
  /// 0.01: higher minima than 0.01 alone, GETMe's one step [33]; empty = no relaxation).
  std::vector<double> relax_rhos{0.03, 0.01};
  int relax_steps_per_round = 100;  ///< relaxation steps per round of the stopping rule (100)
  /// Stop the relaxation after this many rounds without a rise of the minimum (20, as GETMe).
  int relax_rounds_without_gain = 20;
  /// Least rise of the mesh's minimum (1e-6) the stopping rules count as progress: smaller rises
  /// do not show in the reported fourth decimal, and went on for 10^5 steps and more.
  double progress_gain = 1e-6;
  /// Work bound of each relaxation phase, in element evaluations per element (600; two per
  /// element a step touches): a safety bound, since the rounds-without-gain rule stops the
  /// relaxation first on every results mesh.
  double relax_max_evaluations_per_element = 600.0;
};

struct FinishReport {
  size_t attempts = 0;
  /// Element evaluations (quality or validity of one element at trial positions): the pass's
  /// work, whatever the valence. Counted as if no trial stopped early, so the count, and where the
  /// bounds stop the pass, do not depend on the order of a node's elements.
  size_t evaluations = 0;
  size_t accepted = 0;
  size_t sso_moves = 0;        ///< accepted moves that were SSO blends
  size_t node_moves = 0;       ///< accepted moves that were single-node searches
  double min_after_climb = 0;  ///< minimum after the climb, before the relaxation
  size_t relax_steps = 0, relax_accepted = 0;
  double mean_before = 0, mean_after = 0;
  double min_before = 0, min_after = 0;
  double seconds = 0;
  bool skipped = false;  ///< the mesh had invalid elements: the pass only runs on a valid mesh
  std::string stop_reason;
};

/// Runs the pass on `mesh` in place, raising the minimum of `metric` (Auto: radius ratio for
/// triangles, mean ratio otherwise); `stretch` is the single-element SSO's sigma (eq. 4). Nodes
/// with movable[i] == 0 never move; nodes for which `slide` (may be null) says slides() move only
/// along the original boundary (projected). Never lowers the minimum quality over any set of
/// elements a move touches, never makes a valid element invalid. Cost O(E): at most
/// max_evaluations_per_element evaluations per element in each climb and
/// relax_max_evaluations_per_element in each relaxation phase; memory O(E), 16 bytes per element
/// for the worst-first queue.
FinishReport finish_worst_elements(Mesh& mesh, const std::vector<uint8_t>& movable,
                                   const BoundarySlide* slide, Metric metric, double stretch,
                                   const FinishOptions& options = {});

}  // namespace meshsmooth
