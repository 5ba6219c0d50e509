// One cycle method behind the Smoother (core/smoother/smoother.h). The Smoother keeps the state
// (mesh, original positions, options, constraints, history) and the run policy (stopping rules,
// best state, finish rounds); a method steps that state and owns only what it needs for that:
// planar SSO (the blocked cycle, its buffers and the cycle computed ahead), surface SSO (the
// SurfaceSso), the Laplacian, the smart Laplacian, GETMe, and the device SSO
// (core/smoother/detail/smoother_device.h). Internal to the Smoother.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/passes/finish.h"
#include "core/passes/polish.h"
#include "core/planar/boundary.h"
#include "core/smoother/options.h"
#include "core/surface/tolerance.h"

namespace meshsmooth {

struct CycleReport;
class SurfaceSso;

/// The Smoother's state, lent to a method for one call.
struct SmootherState {
  Mesh& mesh;                           ///< the current positions are mesh.points
  const std::vector<uint8_t>& movable;  ///< the nodes a method may move
  const BoundarySlide& slide;           ///< boundary nodes that slide (none unless boundary slide)
  const SmoothOptions& options;         ///< effective_options() of the Smoother's options
  const SweepCallback* on_sweep = nullptr;  ///< polish(): called after each sweep when set
};

class CycleMethod {
 public:
  virtual ~CycleMethod() = default;
  /// One cycle on state.mesh. Fills every CycleReport field but `cycle` and `seconds`, which the
  /// Smoother sets.
  virtual CycleReport step(SmootherState& state) = 0;
  /// Whether finish() is a worst-element pass of this method's own (SSO: core/passes/finish.h,
  /// GETMe: its sequential pass).
  virtual bool has_finish() const { return false; }
  /// The worst-element pass; without one, a skipped report.
  virtual FinishReport finish(SmootherState& state);
  /// Brings the result within the geometric tolerance (surfaces: core/surface/tolerance.h); the
  /// Smoother calls it once a run, after the passes. Default: nothing to do (ran = false).
  virtual ToleranceReport conclude(SmootherState& state);
  /// Whether polish() applies: the mean-raising polish works in the plane.
  virtual bool has_polish() const { return true; }
  /// The mean-raising polish (core/passes/polish.h) with the state's metric and stretch.
  virtual PolishReport polish(SmootherState& state);
  /// Whether run() returns the best state its cycles reached rather than the last.
  virtual bool keeps_best_state(const SmoothOptions& effective) const;
  /// Why this method's cycles cannot run on a device backend (empty: they can).
  virtual std::string device_refusal(const SmoothOptions& effective) const;
  /// The pins, boundary or feature options changed. Surfaces narrow `movable` (set from the
  /// planar rules) by their feature lines; `options` are the Smoother's as set.
  virtual void constraints_changed(const SmoothOptions& /*options*/, const Mesh& /*mesh*/,
                                   std::vector<uint8_t>& /*movable*/) {}
  /// Something other than this method's last step moved the nodes (another method, a pass, an
  /// undo): what it computed from them is stale.
  virtual void positions_changed() {}
  /// The state starts again from new positions (reset, set_positions): progress measures go too.
  virtual void restarted() { positions_changed(); }
  /// Frees the per-cycle buffers (the next step allocates them again).
  virtual void release_buffers() {}
  /// A surface method's constraints (feature lines, where a moved node lands); nullptr for the
  /// planar methods.
  virtual const SurfaceSso* surface() const { return nullptr; }
};

/// The CPU method for `method` on `mesh` (topology built). For a surface mesh (dim 3): surface
/// SSO, or the tangential Laplacian for laplace; throws MeshError for the other baselines.
std::unique_ptr<CycleMethod> make_cycle_method(SmoothMethod method, const Mesh& mesh);

// In core/smoother/detail/: one file per method (the two Laplacians share laplace_method.cpp).
std::unique_ptr<CycleMethod> make_planar_sso(const Mesh& mesh);
std::unique_ptr<CycleMethod> make_surface_sso(const Mesh& mesh);
std::unique_ptr<CycleMethod> make_laplace(const Mesh& mesh);
std::unique_ptr<CycleMethod> make_surface_laplace(const Mesh& mesh);
/// A surface method's constraints from the Smoother's options: feature lines (none when
/// `feature_lines` is false: SSO's paper variant has only eq. 8-10), open boundaries as
/// features, pins; `movable` narrowed to the nodes the surface's rules let move.
void refresh_surface_constraints(const SmoothOptions& options, const Mesh& mesh, bool feature_lines,
                                 SurfaceSso& surface, std::vector<uint8_t>& movable);
std::unique_ptr<CycleMethod> make_smart_laplace(const Mesh& mesh);
std::unique_ptr<CycleMethod> make_getme();

/// Quality (under `metric`) and invalid count of the state's positions into r, in one pass;
/// `quality` is scratch.
void measure_positions(const Mesh& mesh, Metric metric, CycleReport& r,
                       std::vector<double>& quality);

}  // namespace meshsmooth
