// Work that runs off the UI thread so that the window never freezes: a run of smoothing cycles,
// the whole default run (cycles, worst-element pass, polish), the worst-element pass alone, or
// reading a mesh. One job at a time; the document adopts a finished job's result (document.h
// poll_job()). GL-free.
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/geometric_error.h"
#include "app/studio/history.h"
#include "app/studio/method_comparison.h"
#include "core/io/io.h"
#include "core/mesh/mesh.h"
#include "core/smoother/smoother.h"

namespace meshsmooth::studio {

enum class JobKind {
  Open,     ///< reads a mesh
  Cycles,   ///< n cycles, each its own undo step
  Run,      ///< Smoother::run(): the cycles under the stopping rules, then finish and polish
  Finish,   ///< Smoother::finish(): the worst-element pass
  Compare,  ///< every method's default run from the same start (method_comparison.h)
};

/// What a finished job hands back.
struct JobResult {
  JobKind kind = JobKind::Open;
  std::string open_path;  ///< an open job: the file it read
  Mesh opened;
  ReadReport read_report;
  std::unique_ptr<Smoother> smoother;     ///< an engine job: the engine, handed back
  std::vector<CycleReport> reports;       ///< one per cycle run
  std::vector<double> errors;             ///< the geometric error after each cycle (surfaces)
  std::vector<double> quality;            ///< element quality after the job
  std::vector<Vec3> points;               ///< the engine's positions after the job (a copy)
  CycleSnapshots snapshots;               ///< the positions after the intermediate cycles
  RunReport run;                          ///< a run job's report
  FinishReport finish;                    ///< a finish job's report
  std::vector<MethodOutcome> comparison;  ///< a compare job's methods
  bool cancelled = false;
  std::string error;  ///< what went wrong; empty when nothing did
};

/// Builds the engine a job runs, or brings it up to date with the document, on the worker: the
/// first thing an engine job does, so that pressing Step never holds a frame for building or
/// syncing a big mesh's engine. Throws MeshError when the engine refuses the mesh.
using EngineSetup = std::function<void(std::unique_ptr<Smoother>&)>;

class JobRunner {
 public:
  JobRunner();
  ~JobRunner();  ///< cancels a running job and waits for it
  JobRunner(const JobRunner&) = delete;
  JobRunner& operator=(const JobRunner&) = delete;

  /// What an engine job runs on, and how it measures: `setup` first makes `engine` ready; after
  /// each cycle `meter` (if any) measures the geometric error, after the job the element quality
  /// is measured under `metric`.
  struct Engine {
    std::unique_ptr<Smoother> engine;
    EngineSetup setup;
    std::shared_ptr<const GeometricErrorMeter> meter;
    Metric metric = Metric::Auto;
  };
  /// Runs `cycles` cycles; `snapshots` keeps the positions after the intermediate ones. Only
  /// when !busy().
  void start_cycles(Engine e, int cycles, CycleSnapshots snapshots);
  /// The whole default run (Smoother::run: at most `cycle_limit` cycles, the options' own,
  /// then the passes). Only when !busy().
  void start_run(Engine e, int cycle_limit);
  /// The worst-element pass alone (Smoother::finish). Only when !busy().
  void start_finish(Engine e);
  /// Every method's default run from `start` (compare_methods), which the worker reads while
  /// the job runs: the caller keeps it unchanged until then. Only when !busy().
  void start_compare(const Mesh* start, SmoothOptions options, Metric metric);
  /// Reads the mesh at `path` on a worker thread. Only when !busy().
  void start_open(const std::string& path);
  /// A job runs or has finished and waits to be taken.
  bool busy() const { return job_ != nullptr; }
  /// Cycles done and asked for ({0, 0} without a job; an open or finish job counts as one
  /// step, a compare job's steps are its methods; a run job's second figure is its cycle limit: it
  /// may stop before, and its passes follow the cycles).
  std::array<int, 2> progress() const;
  /// What the job does, for the progress line: "reading PATH", "cycles", "default run",
  /// "worst-element pass", "methods side by side" ("" without a job).
  std::string label() const;
  /// True when the job has no partial progress to show (reading, the worst-element pass).
  bool indeterminate() const;
  /// Asks a cycles or run job to stop after its current cycle (the cycles done are kept; a run
  /// then runs its passes), an open job to be dropped when it ends; the worst-element pass
  /// runs to its end.
  void cancel();
  /// Waits until the job (if any) has ended; take_finished() then returns it.
  void wait();
  /// The finished job's result, after which there is no job; nullopt while it runs or without
  /// one.
  std::optional<JobResult> take_finished();

 private:
  struct Job;
  void start_engine_job(JobKind kind, Engine& e, int total);
  void launch(std::function<void(Job&)> work);
  std::unique_ptr<Job> job_;
};

}  // namespace meshsmooth::studio
