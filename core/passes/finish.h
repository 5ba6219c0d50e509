// The worst-element pass (`--finish`): after the simultaneous cycles, repeatedly take the currently
// worst element, apply SSO to that element alone and blend its free nodes towards the result, or
// move one of its free nodes to its own best position; keep a move only when the minimum quality
// over every element it touches rises. The simultaneous cycles raise the mean; this pass lifts the
// minimum, where a mean over the whole mesh cannot see one bad element.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/planar/boundary.h"
#include "core/mesh/mesh.h"
#include "core/passes/node_search.h"
#include "core/quality/quality.h"

namespace ms {

struct FinishOptions {
  /// Blend factors rho in x <- (1 - rho) x + rho x'' tried for each SSO move, largest first: a
  /// full SSO step often overshoots against the fixed neighbours, a quarter step rarely does.
  std::vector<double> blends{1.0, 0.5, 0.25, 0.125};
  /// Also try moving each free interior node of the worst element to the position that maximises
  /// the minimum quality of its own elements (core/passes/node_search.h). On by default: it is what
  /// reaches the ceiling of a node whose neighbours cannot move.
  bool node_search = true;
  /// The single-node search's own options; its `leximin` (on) is also the climb's acceptance
  /// rule (see below). Final step 1e-4 of the local edge length instead of the search's 1e-6: on
  /// the curved quad mesh it cut the pass's time by 40% at the same minimum (0.5733 vs 0.5731, seed
  /// 1); the pass comes back to the same element when a finer step would pay.
  NodeSearchOptions search{0.25, 1e-4, 600, true, 1e-12};
  /// Stop after this many attempts in a row that did not raise the mesh's minimum quality (a
  /// refused move also sets its element aside until a neighbour moves). 1000 measured a higher
  /// minimum than 200 on the curved quad mesh at a cost of well under a second.
  int max_failures_in_row = 1000;
  /// Hard cap on attempts, as a multiple of the number of elements (keeps the pass O(E)).
  double max_attempts_per_element = 6.0;
  /// A move counts as a gain only when the touched minimum rises by more than this (or, with
  /// search.leximin, the sorted touched qualities rise by more than this at their first
  /// difference). With leximin, a move is accepted when the sorted qualities of the touched
  /// elements rise in leximin order (the minimum first, then the next lowest, ...), and the node
  /// search uses the same order: the minimum alone stalls on plateaus of equally bad neighbours;
  /// leximin keeps the minimum from ever falling and still makes progress there.
  double min_gain = 1e-9;
  /// Relaxation after the climb (on), one phase per step size of relax_rhos.
  bool relax = true;
  /// The relaxation's step sizes, one phase each (empty = no relaxation): the worst element's free
  /// nodes step by this fraction towards its SSO shape whenever every touched element stays
  /// valid, and the state with the best minimum at a round's end is kept (GETMe's sequential
  /// relaxation [33] uses one step, 0.01). Measured on the curved quad mesh (seed 1), single
  /// sizes are erratic (0.01: 0.571, 0.02: 0.572, 0.03: 0.580, 0.05: 0.572, 0.1: 0.552); the
  /// pair 0.03 then 0.01 gave 0.572 / 0.573 / 0.574 on seeds 1 / 2 / 3, against 0.571 / 0.566 /
  /// 0.562 for 0.01 alone (and 0.568 for 0.05, 0.03, 0.02, 0.01 on seed 1).
  std::vector<double> relax_rhos{0.03, 0.01};
  int relax_steps_per_round = 100;
  /// Stop the relaxation after this many rounds without a rise of the minimum (20, as GETMe).
  int relax_rounds_without_gain = 20;
  /// The stopping rules (climb: attempts in a row without gain; relaxation: rounds without gain)
  /// count a rise of the mesh's minimum as progress only above this. 1e-6: smaller rises do not
  /// show in the reported fourth decimal, and on a near-regular grid they went on for hundreds of
  /// thousands of steps.
  double progress_gain = 1e-6;
  /// Hard cap on relaxation steps, per element (a safety bound; the rounds-without-gain rule is
  /// what stops it). 20 was binding on the curved quad mesh and cut the minimum there to
  /// 0.573-0.575 (seeds 1-3) against 0.586-0.589 with 100, measured.
  double relax_max_steps_per_element = 100.0;
};

struct FinishReport {
  size_t attempts = 0;
  size_t accepted = 0;
  size_t sso_moves = 0;     ///< accepted moves that were SSO blends
  size_t node_moves = 0;    ///< accepted moves that were single-node searches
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
/// elements a move touches, never makes a valid element invalid. Cost O(attempts * elements in a
/// two-ring); memory O(E).
FinishReport finish_worst_elements(Mesh& mesh, const std::vector<uint8_t>& movable,
                                   const BoundarySlide* slide, Metric metric, double stretch,
                                   const FinishOptions& options = {});

}  // namespace ms
