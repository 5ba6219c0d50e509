// The geometric tolerance as a promise: after smoothing, the two-sided Hausdorff distance between
// the surface as loaded and the result, measured exactly as `meshsmooth compare` measures it
// (core/surface/surface_distance.h: the same samples on the same triangles, divided by the same
// mean edge length), is at most SurfaceOptions::max_deviation. The cycles' and passes' own guards
// check sparser samples (they run every cycle), so they can end a little over; this pass finds
// every sample over the limit and pulls the nodes of its element back towards their positions as
// loaded (halfway, twice, then all the way), keeping every element valid and at or above the
// input's minimum quality (a node whose element would not be is put back as loaded, with its
// element's other nodes, until none is). The mesh as loaded meets any tolerance, so the pass
// ends, within the limit, in a bounded number of rounds.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/quality/quality.h"
#include "core/surface/sso_surface.h"

namespace meshsmooth {

struct ToleranceOptions {
  /// The limit: the Hausdorff distance in the original's mean edge lengths (0 = no pass).
  double max_deviation = 0.05;
  int partial_rounds = 2;  ///< halfway pull-backs before nodes are put back as loaded (2)
};

struct ToleranceReport {
  bool ran = false;
  int rounds = 0;                ///< measurements taken (1 when the result was within the limit)
  size_t elements_over = 0;      ///< elements with a sample over the limit, first measurement
  size_t nodes_pulled_back = 0;  ///< node moves undone, in part or whole, over all rounds
  /// Elements left over the limit: every node that could go back is back, the rest may not move
  /// (pinned away from where they were loaded, e.g. in the editor). 0 otherwise.
  size_t elements_left = 0;
  /// Moves after the pull-backs (enforce_tolerance_keeping_minimum): the repair climb's and the
  /// sweeps', each within the limit; 0 when they did not run.
  size_t repair_moves = 0;
  double seconds = 0;
};

/// Brings `mesh` (smoothed from sso.original(), same connectivity) within the tolerance, in
/// place. Nodes sso does not let move are never touched. Cost per round: that of `compare`
/// (samples every spacing of 0.05 mean edge lengths on both surfaces), with one early-out
/// distance query per sample.
ToleranceReport enforce_tolerance(Mesh& mesh, const SurfaceSso& sso, Metric metric,
                                  const ToleranceOptions& options = {});

/// enforce_tolerance(), then, when it pulled nodes back: the surface worst-element pass
/// (core/surface/surface_finish.h, `stretch` its sigma) once more if the minimum quality fell (by
/// more than 1e-4), and the polish's Gauss-Seidel sweeps (core/surface/surface_polish.h) for the
/// mean, every move held to compare's measure (LocalTolerance); then enforce_tolerance() again
/// for what a local check cannot see. The pull-backs undo the passes' moves element by element, the
/// worst elements' first (they moved most): on the jittered bunny of docs/results-surface.md the
/// minimum fell from 0.134 to 0.080 in them.
ToleranceReport enforce_tolerance_keeping_minimum(Mesh& mesh, SurfaceSso& sso, Metric metric,
                                                  double stretch,
                                                  const ToleranceOptions& options = {});

/// compare's measure around a local move, for a pass that must keep a result within the tolerance
/// (the repair climb after enforce_tolerance): holds() is true when every compare sample of the
/// current `elements` lies within the limit of the surface as loaded (exact, as the pass
/// measures), and every compare sample of those elements as loaded lies within the limit of the
/// current elements around them (local, so it may refuse a move the whole surface would allow).
/// Elements farther off whose nearest result point a move takes away are not seen: a run ends
/// with enforce_tolerance, which measures everything. Not thread-safe (scratch buffers).
namespace detail {
struct PrismTest;
}

class LocalTolerance {
 public:
  LocalTolerance(const SurfaceSso& sso, double max_deviation);
  ~LocalTolerance();
  bool holds(const Mesh& mesh, const std::vector<uint32_t>& elements);

 private:
  const SurfaceSso& sso_;
  double limit_ = 0, spacing_ = 0;
  std::vector<uint32_t> near_;
  std::vector<detail::PrismTest> prisms_;
};

}  // namespace meshsmooth
