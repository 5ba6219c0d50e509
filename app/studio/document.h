// The editor's document: what the user works on (the mesh, its pins and selection, the smoothing
// options and the engine, the convergence series, the log), with its undo history (history.h),
// its background jobs (job_runner.h) and how it is shown (view_state.h). The UI reads it and
// changes it only through commands (commands.h). GL-free: tests drive it without a window.
#pragma once
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "app/studio/geometric_error.h"
#include "app/studio/history.h"
#include "app/studio/job_runner.h"
#include "app/studio/view_state.h"
#include "core/io/io.h"
#include "core/mesh/mesh.h"
#include "core/quality/quality.h"
#include "core/smoother/smoother.h"

namespace meshsmooth::studio {

struct Command;

struct LogLine {
  enum class Level { Info, Warning, Error } level = Level::Info;
  std::string text;
};

/// Mean and minimum quality after a cycle (cycle 0: as loaded), for the convergence plot.
struct ConvergencePoint {
  long cycle = 0;
  double mean = 0, min = 0;
  size_t invalid = 0;
  /// Surfaces: Hausdorff distance to the surface as loaded / its mean edge length, from the
  /// editor's coarse sampling (GeometricErrorMeter); negative where not measured (planar meshes).
  double geometric_error = -1;
};

/// A surface's feature lines as the engine keeps them under the current options
/// (Smoother::surface_constraints()): the feature edges as node pairs, the fixed nodes on them
/// (corners: lines meet, end or turn sharply) and the nodes that slide along one.
struct FeatureLineView {
  std::vector<uint32_t> edges, corners, line_nodes;
};

/// Bits of the per-node flags the renderer draws.
enum NodeFlag : uint8_t { kNodeBoundary = 1, kNodePinned = 2, kNodeSelected = 4 };

class Document {
 public:
  bool has_mesh() const { return mesh_.has_value(); }
  const Mesh& mesh() const { return *mesh_; }
  const std::string& path() const { return path_; }
  const std::vector<Vec3>& original_points() const { return original_; }
  /// Mean edge length as loaded: the viewport hides edges closer than a few pixels.
  double mean_edge() const { return mean_edge_; }

  /// Replaces the document's mesh (already read and validated): pins all boundary nodes (as the
  /// paper does), clears history and selection, computes quality.
  void load(Mesh mesh, std::string path);

  Metric metric() const { return metric_; }
  void set_metric(Metric m);
  /// Quality of every element under metric(), and its change in the last cycle (0 before any).
  const std::vector<double>& quality() const { return quality_; }
  const std::vector<double>& quality_change() const { return quality_change_; }
  /// The colour range currently in effect. The auto range is the robust range of the quality as
  /// loaded (or when the metric or the range mode last changed), and is then held while
  /// smoothing, so that improving elements visibly change colour.
  std::array<double, 2> color_range() const;
  /// Re-takes the auto range from the current quality.
  void refresh_auto_range();

  // --- pins and selection (callers push_undo() first when the change is a user step) ---
  void set_pinned(size_t node, bool pinned);
  void pin_boundary();
  void unpin_all();
  const std::vector<uint8_t>& selected() const { return selected_; }
  void set_selected(size_t node, bool on);
  void clear_selection();
  size_t num_selected() const { return num_selected_; }
  /// Per-node flags for drawing (kNodeBoundary | kNodePinned | kNodeSelected).
  std::vector<uint8_t> node_flags() const;

  // --- positions ---
  /// Positions changed (a cycle, an undo): recomputes quality; `as_cycle` records the change per
  /// element for the tooltip.
  void set_points(std::vector<Vec3> points, bool as_cycle);
  long cycle() const { return cycle_; }
  void set_cycle(long c) { cycle_ = c; }

  // --- smoothing ---
  /// Options of the next cycle (live: a change applies from the next step). The metric is kept
  /// equal to metric(). keep_history is off: the document keeps its own undo history. The
  /// device is auto: the cycles run on the GPU when one is present and the options are
  /// supported there, else on the CPU (cycle_device() says which).
  const SmoothOptions& smooth_options() const { return smooth_; }
  /// Sets option `key` of the option table (core/smoother/option_table.h) from its text form:
  /// "" when done, else the table's one-line error (or option_not_settable()'s), the options
  /// unchanged. The metric goes through set_metric(), so the quality shown follows it.
  std::string set_option(std::string_view key, std::string_view value);
  /// Why set_option() refuses `key`, or nullptr when it takes it: the pins are the document's
  /// own (the pin commands, shown in the view), not an option of its engine.
  static const char* option_not_settable(std::string_view key);
  /// Where the cycles run, one line for the UI: "GPU <name>", "CPU" or "CPU (<why not the
  /// GPU>)". Before the first cycle: what the machine offers; then where the last cycle ran.
  const std::string& cycle_device() const { return cycle_device_; }
  /// Makes the backend the engine runs its cycles on instead of the CUDA one (tests: a CPU
  /// backend standing in for the GPU). Applies from the next engine built (load()).
  std::function<std::unique_ptr<CycleBackend>()> cycle_backend_factory;
  /// Runs n cycles as one undoable step. Throws MeshError when the engine refuses the mesh
  /// (a surface mesh).
  std::vector<CycleReport> step(int n);
  /// Background smoothing, so that the window never freezes: start_step_job() runs n cycles on a
  /// worker thread (the engine moves to the job; the document keeps showing the state before),
  /// poll_job() adopts the result as one undoable step once the worker is done. While a job runs
  /// busy() is true and state-changing commands are refused. Throws MeshError like step().
  void start_step_job(int n);
  /// The whole default run in the background (Smoother::run: the cycles under the stopping
  /// rules, the worst-element pass and the polish, as `meshsmooth smooth` runs them), adopted as
  /// one undoable step; and the worst-element pass alone, the same way. The engine is built or
  /// brought up to date on the worker, so the frame that starts a job never waits for it.
  void start_run_job();
  void start_finish_job();
  /// Methods side by side (method_comparison.h): every method's whole default run from the
  /// current positions, pins and options, in the background in the window (start_compare_job)
  /// or now (compare). comparison() holds the results once adopted, with the cycle they started
  /// from; keep_method() takes one method's result as one undoable step (false when the
  /// comparison has no result for it).
  void start_compare_job();
  void compare();
  const std::vector<MethodOutcome>& comparison() const { return comparison_; }
  long comparison_cycle() const { return comparison_cycle_; }
  /// Counts the comparisons adopted (the panel opens on a new one).
  uint64_t comparison_revision() const { return comparison_revision_; }
  bool keep_method(SmoothMethod method);
  /// Adopts a finished job; returns what it was (nullopt when none was adopted this call).
  struct AdoptedJob {
    JobKind kind;
    bool cancelled;
  };
  std::optional<AdoptedJob> poll_job();
  bool busy() const { return jobs_.busy(); }
  /// Cycles done and asked for by the running job (0, 0 when none).
  std::array<int, 2> job_progress() const { return jobs_.progress(); }
  /// Asks the running job to stop after its current cycle; the cycles done so far are kept.
  void cancel_job();
  /// Waits for a running job and adopts it (quit, destruction).
  void finish_job();
  /// Reads a mesh on a worker thread; poll_job() then loads it (or logs the error, keeping the
  /// current mesh). Returns at once.
  void start_open_job(const std::string& path);
  /// What the running job does, for the progress line ("reading x.off", "cycles",
  /// "default run", "worst-element pass").
  std::string job_label() const { return jobs_.label(); }
  /// The running job has no partial progress to show (JobRunner::indeterminate()).
  bool job_indeterminate() const { return jobs_.indeterminate(); }
  /// True in the interactive window: Step and Open run as background jobs. Script runs and
  /// tests leave it off and work synchronously.
  bool background_jobs = false;

  /// The worst-element pass, as one undoable step.
  FinishReport finish();
  /// The whole default run (cycles, worst-element pass, polish), as one undoable step.
  RunReport run();
  /// Back to the positions as loaded (pins kept), as one undoable step.
  void reset_to_original();
  /// Goes back or forward through the history to the state at `cycle`; false if none has it.
  bool jump_to_cycle(long cycle);
  /// Mean/min quality per cycle done (index = cycle number) on the current branch of history.
  const std::vector<ConvergencePoint>& convergence() const { return convergence_; }
  bool playing = false;  ///< cycles run continuously, one per frame

  /// Surfaces: the feature lines of the engine's constraints (empty for a planar mesh, or until
  /// a running job has ended after a feature option changed); revisions().features counts
  /// their changes.
  const FeatureLineView& feature_lines() const { return feature_lines_; }

  /// Why element e has its quality and whether smoothing can change it (core/passes/explain.h),
  /// under the engine's current constraints and options; nullopt while a job runs (the engine is
  /// the job's) or when the engine refuses the mesh.
  std::optional<WorstElement> explain_element(size_t e);
  /// What an explanation of element e depends on: e, and the revisions of the topology, the
  /// positions, the pins, the quality (the metric) and the constraints (features).
  std::array<uint64_t, 6> explanation_key(size_t e) const {
    return {e, rev_.topology, rev_.points, rev_.flags, rev_.quality, rev_.features};
  }
  /// The inspected element's explanation (view.inspected), for the inspector: "" when none is
  /// inspected or it could not be explained (a job runs).
  const std::string& inspected_explanation() const { return inspected_explanation_; }
  /// Re-explains the inspected element when it, the positions, the pins or the options changed
  /// since the last call (the Inspect command, and the window once a frame); returns the
  /// sentence.
  const std::string& update_inspection();

  /// The k worst elements with what limits each (Smoother::explain_worst), for the list of
  /// worst elements; recomputed when k, the positions, the pins, the quality or the constraints
  /// changed since the last call. Kept as it was while a job runs (the engine is the job's).
  /// Cost O(E log k + k node searches) when recomputed.
  const std::vector<WorstElement>& update_worst(size_t k);
  const std::vector<WorstElement>& worst_elements() const { return worst_; }

  /// Surfaces: the geometric error is measured after every cycle (on the thread that runs it).
  bool measures_geometric_error() const { return meter_ != nullptr; }
  /// The live figure's sample spacing as a fraction of the loaded mean edge length.
  double geometric_error_spacing_fraction() const {
    return GeometricErrorMeter::kLiveSpacingFraction;
  }

  // --- history (history.h) ---
  Snapshot snapshot(std::string label) const;
  /// Records the current state as the one to go back to, before an undoable change.
  void push_undo(std::string label);
  bool undo();
  bool redo();
  size_t undo_depth() const { return history_.undo_depth(); }
  size_t redo_depth() const { return history_.redo_depth(); }
  const std::deque<Snapshot>& undo_stack() const { return history_.undo_stack(); }

  // --- unsaved work ---
  bool dirty() const { return dirty_; }
  void mark_saved() { dirty_ = false; }

  // --- messages ---
  void log(LogLine::Level level, std::string text);
  const std::vector<LogLine>& log_lines() const { return log_; }

  /// Revision counters: the renderer re-uploads only what changed since it last looked.
  struct Revisions {
    uint64_t topology = 0, points = 0, quality = 0, flags = 0, features = 0;
  };
  const Revisions& revisions() const { return rev_; }

  ViewState view;  ///< how the document is shown: display settings, cameras, highlight
  /// Called by apply() after every command that succeeded (the session recorder, recorder.h).
  std::function<void(const Command&)> command_applied;
  /// Set by commands, fulfilled by the window after the next frame is drawn.
  std::optional<std::string> pending_screenshot;
  bool quit_requested = false;

 private:
  void restore(const Snapshot& s);
  Smoother& smoother();
  void record_convergence();
  /// The current positions become an undo step labelled `label` (the step that left them),
  /// `points` the current ones.
  void take_points(std::vector<Vec3> points, std::string label);
  /// The engine's positions after a step: the ones `job` copied on its worker, or (no job)
  /// a copy of the engine's.
  std::vector<Vec3> engine_points(JobResult* job) const;
  /// Takes over `points` and the quality after `reports` cycles were run by the engine, as undo
  /// steps (the first labelled `label`, then one per kept snapshot). `errors`: the geometric
  /// error after each cycle (surfaces; empty otherwise).
  void adopt_cycles(const std::string& label, const std::vector<CycleReport>& reports,
                    std::vector<Vec3> points, std::vector<double> quality, CycleSnapshots snapshots,
                    const std::vector<double>& errors);
  void take_comparison(std::vector<MethodOutcome> methods);
  /// A finished job's result: the mesh it read, or the cycles it ran.
  void adopt_opened(JobResult& job);
  void adopt_job_cycles(JobResult& job);
  /// What an engine job runs on: the engine (moved to the job) and how the worker makes it
  /// ready (smoother()'s work, from the document's mesh, which no command changes while a job
  /// runs).
  JobRunner::Engine engine_for_job();
  /// Takes the engine's positions after a pass moved them (the worst-element pass) as one
  /// undoable step.
  void adopt_pass(const char* label, std::vector<Vec3> points, std::vector<double> quality);
  void recompute_quality(bool as_cycle);
  /// The quality a job measured after moving the nodes (recomputed when it is not of the
  /// document's metric); the change per element is against the quality before.
  void take_quality(std::vector<double> quality);
  /// Takes cycle_device_ from the engine, logging a change.
  void note_cycle_device();
  /// Re-reads the feature lines from the engine (surfaces), or marks them stale while a job
  /// holds it.
  void refresh_feature_lines();

  std::optional<Mesh> mesh_;
  std::string path_;
  std::vector<Vec3> original_;
  double mean_edge_ = 0;
  Metric metric_ = Metric::Auto;
  std::vector<double> quality_, quality_change_;
  std::array<double, 2> auto_range_{0.0, 1.0};
  std::vector<uint8_t> selected_;
  size_t num_selected_ = 0;
  long cycle_ = 0;
  History history_;
  SmoothOptions smooth_ = [] {
    SmoothOptions o;
    o.device = CycleDevice::Auto;
    return o;
  }();
  std::string cycle_device_;
  /// The engine, built once per loaded mesh from the loaded positions (its reference surface);
  /// smoother() hands it the document's pins and positions when they changed other than by its
  /// own cycles (undo, pin edits, reset): smoother_stale_.
  std::unique_ptr<Smoother> smoother_;
  bool smoother_stale_ = true;
  std::vector<ConvergencePoint> convergence_;
  std::shared_ptr<const GeometricErrorMeter> meter_;  ///< surfaces only
  FeatureLineView feature_lines_;
  bool feature_lines_stale_ = false;  ///< a feature option changed while a job ran
  std::string inspected_explanation_;
  /// What inspected_explanation_ was computed for: the element and the revisions.
  std::array<uint64_t, 6> inspected_key_{};
  bool inspected_known_ = false;
  std::vector<MethodOutcome> comparison_;
  long comparison_cycle_ = 0;
  uint64_t comparison_revision_ = 0;
  std::vector<WorstElement> worst_;
  /// What worst_ was computed for: k and the revisions of explanation_key().
  std::array<uint64_t, 6> worst_key_{};
  bool worst_known_ = false;
  bool dirty_ = false;
  std::vector<LogLine> log_;
  Revisions rev_;
  JobRunner jobs_;
};

/// One log line for a worst-element pass, and for a whole default run.
std::string describe(const FinishReport& r);
std::string describe(const RunReport& r);
/// One log line for methods side by side: each method's mean, min and invalid.
std::string describe(const std::vector<MethodOutcome>& methods, long from_cycle);

/// Bounding box of the mesh's xy: {lo, hi}.
std::array<Vec2, 2> mesh_bounds(const Mesh& mesh);

/// A sphere holding every node: the bounding box's centre and half diagonal ({0, 0, 0}, 1 for
/// no nodes).
std::pair<Vec3, double> bounding_sphere(const Mesh& mesh);

}  // namespace meshsmooth::studio
