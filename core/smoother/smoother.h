// The Smoother: owns a mesh being smoothed (planar, or a surface in space), its options, the
// constraints and a history of position snapshots, and orchestrates: step() has the selected cycle
// method (core/smoother/cycle_method.h: planar or surface SSO, a baseline, or SSO on a device,
// core/smoother/cycle_backend.h) run one cycle; run() loops steps under the stopping rules, keeps
// the best valid state and runs the finish rounds. The CLI and the editor (one step per click or
// frame, live tuning of options, undo / jump to cycle) sit behind this interface.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/passes/explain.h"
#include "core/passes/finish.h"
#include "core/passes/polish.h"
#include "core/planar/boundary.h"
#include "core/planar/sso.h"
#include "core/quality/quality.h"
#include "core/smoother/option_table.h"
#include "core/smoother/options.h"
#include "core/surface/tolerance.h"

namespace meshsmooth {

class CycleBackend;
class CycleMethod;
class DeviceSso;
class SurfaceSso;
struct SmootherState;

/// The least stopping tolerance (mean quality gain per cycle) on surfaces: each surface cycle
/// runs the geometric guard, and below 1e-4 the gains only move the fourth decimal of the mean.
constexpr double kSurfaceTol = 1e-4;

struct CycleReport {
  int cycle = 0;            ///< 1-based count of cycles done
  double mean_quality = 0;  ///< after the cycle, SmoothOptions::metric
  double min_quality = 0;
  size_t invalid = 0;          ///< elements that are not strictly convex counter-clockwise
  size_t nodes_reset = 0;      ///< nodes the guard pulled back (partially or fully)
  int guard_rounds = 0;        ///< rounds of pulling back
  bool guarded = false;        ///< the guard was active (mesh valid before the cycle)
  size_t nodes_untangled = 0;  ///< tangled, stalled: nodes moved by the node search
  double max_move = 0;         ///< largest node displacement in the cycle
  double mean_move = 0;        ///< mean displacement over movable nodes
  double seconds = 0;
};

struct RunReport {
  std::vector<CycleReport> cycles;
  size_t initial_invalid = 0;
  bool was_tangled = false;    ///< the input had invalid elements
  bool untangled = false;      ///< ... and a valid state was reached
  int untangled_at_cycle = 0;  ///< first cycle whose result was valid (0: none / not tangled)
  int best_cycle = 0;          ///< cycle whose state was kept (0 = the input)
  std::string stop_reason;
  bool finished = false;  ///< a finish pass ran
  FinishReport finish;
  int finish_rounds = 0;  ///< rounds of (finish pass, polish) run
  bool polished = false;  ///< the polish ran (after the finish pass)
  PolishReport polish;
  ToleranceReport tolerance;  ///< surfaces: the result brought within max_deviation
  double mean_before = 0, min_before = 0;
  double mean_after = 0, min_after = 0;
  size_t invalid_after = 0;
  double seconds = 0;
};

using ProgressCallback = std::function<void(const CycleReport&)>;

/// Where run() is after its cycles, for a progress line: a pass beginning (sweep 0) or, for the
/// planar polish, a sweep done.
struct PassProgress {
  const char* pass = "";  ///< "finish pass" or "polish"
  int round = 1;          ///< the round of (finish pass, polish), 1-based
  int sweep = 0;          ///< polish sweeps done in this round
};
using PassCallback = std::function<void(const PassProgress&)>;

/// Where the Smoother's cycles ran and what moving the positions cost (options().device).
struct DeviceStatus {
  std::string backend;          ///< the device backend's name; empty when none is in use
  bool last_on_device = false;  ///< the last cycle ran on the device (before any: it will)
  /// Why the cycles run on the CPU although options().device asks for a device; empty otherwise.
  std::string cpu_reason;
  int cycles_on_device = 0;
  double device_ms = 0;    ///< the backend's own clock over its cycles (CUDA events)
  double transfer_ms = 0;  ///< wall clock of uploads and downloads
  size_t uploads = 0;      ///< position uploads (the first, with the mesh, included)
  size_t downloads = 0;    ///< position downloads
};

class Smoother {
 public:
  /// Takes a planar mesh, or a surface mesh (dim 3: SSO-QEM, core/surface/sso_surface.h; method sso
  /// only; the surface finish pass, core/surface/surface_finish.h; no polish, which works in the
  /// plane), validate_mesh done. Throws MeshError for options validate() refuses, a baseline method
  /// on a surface or a pin id out of range.
  Smoother(Mesh mesh, SmoothOptions options = {});
  ~Smoother();
  Smoother(Smoother&&) noexcept;
  Smoother& operator=(Smoother&&) noexcept;

  /// The current state. After device cycles, the first read downloads the positions (so, like
  /// every other member, call it from one thread at a time).
  const Mesh& mesh() const;
  /// Gives the mesh away at the current positions (downloaded first after device cycles), without
  /// a copy; the Smoother is left with no mesh, and only destruction may follow.
  Mesh release_mesh();
  /// The positions as constructed: reset() goes back to them, slide mode slides along their
  /// boundary, set_positions() never changes them.
  const std::vector<Vec3>& original_points() const { return original_points_; }
  /// Changes apply from the next cycle (live tuning in the editor). Unchecked: set_options()
  /// validates, and rebuilds the constraints when a change needs it.
  SmoothOptions& options() { return options_; }
  const SmoothOptions& options() const { return options_; }
  /// Replaces the options, from the next cycle. Throws MeshError with validate()'s message (the
  /// options stay as they were); calls refresh_constraints() only when a changed option needs it
  /// (OptionInfo::rebuilds_constraints).
  void set_options(SmoothOptions options);
  /// Re-reads pins, boundary mode and corner angle from options() and mesh pins.
  void refresh_constraints();
  /// Pins or unpins a node (the editor): kept in mesh().pinned.
  void set_pinned(uint32_t node, bool pinned);
  /// Replaces every node's pin flag at once (the editor's undo of a pin edit), one
  /// refresh_constraints() for all of them. `pinned` has one entry per node.
  void set_pinned_flags(const std::vector<uint8_t>& pinned);
  /// Moves the nodes to `points` (the editor's undo, redo, or a state restored from elsewhere)
  /// and restarts the history there, at the current cycle count. The original stays the positions
  /// as constructed: surfaces keep projecting onto the loaded surface and slide mode keeps the
  /// loaded boundary, so undoing and smoothing again never lets the reference drift.
  void set_positions(std::vector<Vec3> points);

  /// One cycle of the selected method on the current state.
  CycleReport step();
  /// Loops step() under the stopping rules (cycles, tol; `cancel` checked before each cycle),
  /// keeps the best state seen (fewest invalid elements, then highest mean quality; for SSO),
  /// then the finish pass when enabled. `progress` is called after each cycle, `on_pass` as each
  /// pass begins and after each polish sweep.
  RunReport run(const ProgressCallback& progress = {}, const std::atomic<bool>* cancel = nullptr,
                const PassCallback& on_pass = {});
  /// The worst-element pass on the current state (SSO: finish_worst_elements; GETMe: sequential).
  FinishReport finish();
  /// The mean-raising polish on the current state (SSO); `on_sweep` after each planar sweep.
  PolishReport polish(const SweepCallback& on_sweep = {});
  /// The k worst elements, each with what limits it (explain.h): on a surface, whose nodes are
  /// feature corners or slide on a feature line, and single free nodes searched on the surface.
  std::vector<WorstElement> explain_worst(size_t k) const;
  /// One element, classified as explain_worst() classifies each (the editor's inspector).
  WorstElement explain_element(uint32_t element) const;
  /// What each node may do under the current constraints, and why not when it cannot move.
  std::vector<NodeFreedom> node_freedoms() const;
  /// Surfaces: the constraints the selected method moves nodes under (its feature lines, and
  /// SurfaceSso::constrain), kept up to date with the options; nullptr for a planar mesh.
  const SurfaceSso* surface_constraints() const;

  /// Back to the original positions; clears the history.
  void reset();
  /// Position snapshots (with keep_history; empty without), oldest first: [0] is the original
  /// (or the set_positions() state), then one after every step(), after run() restores its best
  /// state, and after finish().
  /// history_cycle(i) is the number of cycles done at snapshot i.
  const std::vector<std::vector<Vec3>>& history() const { return history_; }
  int history_cycle(size_t index) const { return history_cycles_.at(index); }
  /// Restores snapshot `index` and drops the later ones (undo / jump to cycle).
  void jump_to(size_t index);
  int cycles_done() const { return cycle_; }

  /// Per-element quality of the current state (SmoothOptions::metric).
  std::vector<double> qualities() const;
  /// Nodes the method may move (neither pinned nor fixed boundary nor unused).
  const std::vector<uint8_t>& movable() const { return movable_; }
  const BoundarySlide& slide() const { return slide_; }

  /// Which device runs the cycles, for a report or a status line.
  const DeviceStatus& device_status() const;
  /// One line: "GPU <name>", "CPU", or "CPU (<why not the GPU>)".
  std::string device_label() const;
  /// Runs the planar cycles on `backend` whenever options().device is cuda or auto (instead of
  /// the CUDA backend the Smoother makes itself; tests pass one that runs on the CPU).
  void use_backend(std::unique_ptr<CycleBackend> backend);

 private:
  /// The state lent to a method for one call, under `effective` options.
  SmootherState state(const SmoothOptions& effective);
  /// The CPU method for `method`, made on first use and kept (with what it computed) while
  /// another one runs. Throws MeshError for a baseline on a surface.
  CycleMethod& cpu_method(SmoothMethod method);
  /// The method that runs the next cycle: the device's when options().device asks for it and it
  /// can, else the CPU method (the device's status says why).
  CycleMethod& pick(const SmoothOptions& effective);
  void run_cycles(const SmoothOptions& effective, RunReport& rep, const ProgressCallback& progress,
                  const std::atomic<bool>* cancel);
  /// The finish and polish rounds.
  void run_passes(const SmoothOptions& effective, RunReport& rep, const PassCallback& on_pass);
  /// Brings mesh_.points up to date after device cycles (logically const: a cache refill).
  void sync_host() const;
  /// The host is about to move the nodes: the device's positions come back and go stale.
  void host_takes_positions();
  /// run()'s best state, kept on the host or as the backend's checkpoint.
  struct BestState {
    std::vector<Vec3> points;
    bool on_device = false;
  };
  void remember_best(BestState& best);
  void restore_best(BestState& best);
  void snapshot();
  /// Anything but a cycle moved the nodes: every method forgets what it computed from them. The
  /// host's positions are then the state (the device's are stale): callers that read them first
  /// call sync_host().
  void positions_changed();
  /// The state starts again from new positions (reset, set_positions).
  void restarted();
  /// Frees the methods' per-cycle buffers (the next step allocates them again).
  void release_cycle_buffers();
  /// Where explain_worst() puts a moved node: SurfaceSso::constrain on a surface, none in the
  /// plane.
  NodePlacement placement() const;

  Mesh mesh_;
  std::vector<Vec3> original_points_;
  SmoothOptions options_;
  std::vector<uint8_t> movable_;
  BoundarySlide slide_;
  std::vector<std::vector<Vec3>> history_;
  std::vector<int> history_cycles_;
  int cycle_ = 0;
  /// Invalid elements of the current positions, as the last step measured them; unknown
  /// (size_t(-1)) once anything else moved the nodes (finish, polish, reset, jump_to, ...).
  size_t known_invalid_ = size_t(-1);
  /// The CPU methods by SmoothMethod, made on first use (core/smoother/cycle_method.h).
  std::unique_ptr<CycleMethod> methods_[size_t(SmoothMethod::Laplace) + 1];
  /// The device SSO, made once options().device asked for one (detail/smoother_device.h).
  std::unique_ptr<DeviceSso> device_;
};

/// One pass over the elements: (*valid)[e] = 1 when element e is strictly convex
/// counter-clockwise (polygon_is_valid; on a surface, in its own plane and facing its loaded
/// normal), (*quality)[e] = element_quality under `metric`; either may be null. Returns the
/// number of invalid elements.
/// Planar triangles go eight at a time through core/planar/detail/triangle_lanes.h (the same bits).
size_t check_elements(const Mesh& mesh, Metric metric, std::vector<uint8_t>* valid,
                      std::vector<double>* quality);
/// Number of elements that are not strictly convex counter-clockwise (polygon_is_valid).
size_t count_invalid_elements(const Mesh& mesh);
/// Mean and minimum of element_quality over the mesh.
void mean_min_quality(const Mesh& mesh, Metric metric, double* mean, double* min);

}  // namespace meshsmooth
