#include "app/studio/job_runner.h"

#include <atomic>
#include <exception>
#include <iterator>
#include <thread>

#include "core/quality/stats.h"

namespace meshsmooth::studio {

struct JobRunner::Job {
  JobResult result;
  int total = 0;
  std::atomic<int> done{0};
  std::atomic<bool> cancel{false}, finished{false};
  std::thread worker;
};

namespace {
// What an engine job's worker keeps of JobRunner::Engine (the engine itself is in the result).
struct EngineJobParts {
  EngineSetup setup;
  std::shared_ptr<const GeometricErrorMeter> meter;
  Metric metric;
};
}  // namespace

JobRunner::JobRunner() = default;

JobRunner::~JobRunner() {
  if (!job_) return;
  job_->cancel.store(true);
  if (job_->worker.joinable()) job_->worker.join();
}

void JobRunner::launch(std::function<void(Job&)> work) {
  Job* job = job_.get();
  job_->worker = std::thread([job, work = std::move(work)] {
    try {
      work(*job);
    } catch (const std::exception& e) {
      job->result.error = e.what();
    }
    job->finished.store(true);
  });
}

void JobRunner::start_engine_job(JobKind kind, Engine& e, int total) {
  job_ = std::make_unique<Job>();
  job_->result.kind = kind;
  job_->result.smoother = std::move(e.engine);
  job_->total = total;
}

void JobRunner::start_cycles(Engine e, int cycles, CycleSnapshots snapshots) {
  start_engine_job(JobKind::Cycles, e, cycles);
  job_->result.snapshots = std::move(snapshots);
  launch([e = EngineJobParts{std::move(e.setup), std::move(e.meter), e.metric}](Job& job) {
    JobResult& r = job.result;
    e.setup(r.smoother);
    for (int i = 0; i < job.total && !job.cancel.load(); ++i) {
      r.reports.push_back(r.smoother->step());
      if (e.meter) r.errors.push_back(e.meter->measure(r.smoother->mesh()));
      if (i + 1 < job.total && r.snapshots.max_keep > 0)
        r.snapshots.keep(r.smoother->mesh().points, i + 1);
      job.done.store(i + 1);
    }
    if (r.reports.empty()) return;
    r.quality = element_qualities(r.smoother->mesh(), e.metric);
    r.points = r.smoother->mesh().points;
  });
}

void JobRunner::start_run(Engine e, int cycle_limit) {
  start_engine_job(JobKind::Run, e, cycle_limit);
  launch([e = EngineJobParts{std::move(e.setup), std::move(e.meter), e.metric}](Job& job) {
    JobResult& r = job.result;
    e.setup(r.smoother);
    r.run = r.smoother->run([&job](const CycleReport&) { job.done.fetch_add(1); }, &job.cancel);
    r.reports = r.run.cycles;
    if (e.meter) r.errors.assign(r.reports.size(), -1.0);  // measured once, at the end
    if (e.meter && !r.errors.empty()) r.errors.back() = e.meter->measure(r.smoother->mesh());
    r.quality = element_qualities(r.smoother->mesh(), e.metric);
    r.points = r.smoother->mesh().points;
  });
}

void JobRunner::start_finish(Engine e) {
  start_engine_job(JobKind::Finish, e, 1);
  launch([e = EngineJobParts{std::move(e.setup), std::move(e.meter), e.metric}](Job& job) {
    JobResult& r = job.result;
    e.setup(r.smoother);
    r.finish = r.smoother->finish();
    r.quality = element_qualities(r.smoother->mesh(), e.metric);
    r.points = r.smoother->mesh().points;
    job.done.store(1);
  });
}

void JobRunner::start_compare(const Mesh* start, SmoothOptions options, Metric metric) {
  job_ = std::make_unique<Job>();
  job_->result.kind = JobKind::Compare;
  job_->total = int(std::size(kComparedMethods));
  launch([start, options = std::move(options), metric](Job& job) {
    job.result.comparison = compare_methods(*start, options, metric, job.cancel, job.done);
  });
}

void JobRunner::start_open(const std::string& path) {
  job_ = std::make_unique<Job>();
  job_->result.kind = JobKind::Open;
  job_->result.open_path = path;
  job_->total = 1;
  launch([](Job& job) {
    JobResult& r = job.result;
    r.opened = read_mesh(r.open_path, &r.read_report);
    job.done.store(1);
  });
}

std::array<int, 2> JobRunner::progress() const {
  if (!job_) return {0, 0};
  return {job_->done.load(), job_->total};
}

std::string JobRunner::label() const {
  if (!job_) return "";
  switch (job_->result.kind) {
    case JobKind::Open:
      return "reading " + job_->result.open_path;
    case JobKind::Cycles:
      return "cycles";
    case JobKind::Run:
      return "default run";
    case JobKind::Finish:
      return "worst-element pass";
    case JobKind::Compare:
      return "methods side by side";
  }
  return "";
}

bool JobRunner::indeterminate() const {
  if (!job_) return false;
  return job_->result.kind == JobKind::Open || job_->result.kind == JobKind::Finish;
}

void JobRunner::cancel() {
  if (job_) job_->cancel.store(true);
}

void JobRunner::wait() {
  if (!job_) return;
  if (job_->worker.joinable()) job_->worker.join();
  job_->finished.store(true);
}

std::optional<JobResult> JobRunner::take_finished() {
  if (!job_ || !job_->finished.load()) return std::nullopt;
  if (job_->worker.joinable()) job_->worker.join();
  JobResult r = std::move(job_->result);
  r.cancelled = job_->cancel.load();
  job_.reset();
  return r;
}

}  // namespace meshsmooth::studio
