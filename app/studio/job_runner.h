// Work that runs off the UI thread so that the window never freezes: a run of smoothing cycles,
// or reading a mesh. One job at a time; the document adopts a finished job's result (document.h
// poll_job()). GL-free.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/geometric_error.h"
#include "app/studio/history.h"
#include "core/io/io.h"
#include "core/mesh/mesh.h"
#include "core/smoother/smoother.h"

namespace meshsmooth::studio {

/// What a finished job hands back.
struct JobResult {
  std::string open_path;  ///< an open job: the file it read (empty for a cycles job)
  Mesh opened;
  ReadReport read_report;
  std::unique_ptr<Smoother> smoother;  ///< a cycles job: the engine, handed back
  std::vector<CycleReport> reports;    ///< one per cycle run
  std::vector<double> errors;          ///< the geometric error after each cycle (surfaces)
  std::vector<double> quality;         ///< element quality after the last cycle
  CycleSnapshots snapshots;            ///< the positions after the intermediate cycles
  bool cancelled = false;
  std::string error;  ///< what went wrong; empty when nothing did
};

class JobRunner {
 public:
  JobRunner();
  ~JobRunner();  ///< cancels a running job and waits for it
  JobRunner(const JobRunner&) = delete;
  JobRunner& operator=(const JobRunner&) = delete;

  /// Runs `cycles` cycles of `smoother` on a worker thread; after each, `meter` (if any)
  /// measures the geometric error and `snapshots` keeps the positions; after the last, element
  /// quality under `metric`. Only when !busy().
  void start_cycles(std::unique_ptr<Smoother> smoother, int cycles,
                    std::shared_ptr<const GeometricErrorMeter> meter, Metric metric,
                    CycleSnapshots snapshots);
  /// Reads the mesh at `path` on a worker thread. Only when !busy().
  void start_open(const std::string& path);
  /// A job runs or has finished and waits to be taken.
  bool busy() const { return job_ != nullptr; }
  /// Cycles done and asked for ({0, 0} without a job; an open job counts as one).
  std::array<int, 2> progress() const;
  /// What the job does, for the progress line: "reading PATH", "cycles" ("" without a job).
  std::string label() const;
  /// Asks a cycles job to stop after its current cycle (the cycles done are kept), an open job
  /// to be dropped when it ends.
  void cancel();
  /// Waits until the job (if any) has ended; take_finished() then returns it.
  void wait();
  /// The finished job's result, after which there is no job; nullopt while it runs or without
  /// one.
  std::optional<JobResult> take_finished();

 private:
  struct Job;
  std::unique_ptr<Job> job_;
};

}  // namespace meshsmooth::studio
