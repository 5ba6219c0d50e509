#include "app/studio/job_runner.h"

#include <atomic>
#include <exception>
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

JobRunner::JobRunner() = default;

JobRunner::~JobRunner() {
  if (!job_) return;
  job_->cancel.store(true);
  if (job_->worker.joinable()) job_->worker.join();
}

void JobRunner::start_cycles(std::unique_ptr<Smoother> smoother, int cycles,
                             std::shared_ptr<const GeometricErrorMeter> meter, Metric metric,
                             CycleSnapshots snapshots) {
  job_ = std::make_unique<Job>();
  job_->result.smoother = std::move(smoother);
  job_->result.snapshots = std::move(snapshots);
  job_->total = cycles;
  Job* job = job_.get();
  job_->worker = std::thread([job, meter = std::move(meter), metric] {
    JobResult& r = job->result;
    try {
      for (int i = 0; i < job->total && !job->cancel.load(); ++i) {
        r.reports.push_back(r.smoother->step());
        if (meter) r.errors.push_back(meter->measure(r.smoother->mesh()));
        if (i + 1 < job->total && r.snapshots.max_keep > 0)
          r.snapshots.keep(r.smoother->mesh().points, i + 1);
        job->done.store(i + 1);
      }
      if (!r.reports.empty()) r.quality = element_qualities(r.smoother->mesh(), metric);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    job->finished.store(true);
  });
}

void JobRunner::start_open(const std::string& path) {
  job_ = std::make_unique<Job>();
  job_->result.open_path = path;
  job_->total = 1;
  Job* job = job_.get();
  job_->worker = std::thread([job] {
    JobResult& r = job->result;
    try {
      r.opened = read_mesh(r.open_path, &r.read_report);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    job->done.store(1);
    job->finished.store(true);
  });
}

std::array<int, 2> JobRunner::progress() const {
  if (!job_) return {0, 0};
  return {job_->done.load(), job_->total};
}

std::string JobRunner::label() const {
  if (!job_) return "";
  return job_->result.open_path.empty() ? "cycles" : "reading " + job_->result.open_path;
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
