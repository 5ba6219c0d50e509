#include "app/cli/progress.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

namespace meshsmooth::cli {

namespace {

double steady_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace

Progress::Progress(std::string label, uint64_t total, ProgressOptions options)
    : Progress(std::move(label), total, options, std::cerr, ::isatty(STDERR_FILENO) == 1,
               steady_seconds) {}

Progress::Progress(std::string label, uint64_t total, ProgressOptions options, std::ostream& out,
                   bool enabled, Clock clock)
    : label_(std::move(label)),
      total_(total),
      options_(options),
      out_(&out),
      enabled_(enabled),
      clock_(std::move(clock)),
      start_(enabled_ ? clock_() : 0.0) {}

Progress::~Progress() {
  finish();
}

void Progress::update(uint64_t done, const std::string& detail) {
  if (!enabled_ || finished_) return;
  done_ = done;
  detail_ = detail;
  const double now = clock_();
  if (now - start_ < options_.delay_s) return;
  if (last_draw_ >= 0 && now - last_draw_ < options_.interval_s) return;
  draw(now);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (!enabled_ || last_draw_ < 0) return;  // never shown: the work was quick, stay silent
  draw(clock_());
  *out_ << '\n' << std::flush;
}

void Progress::draw(double now) {
  char counts[96];
  if (total_ > 0)
    std::snprintf(counts, sizeof counts, "%3d%% (%llu/%llu)",
                  int(100.0 * double(done_) / double(total_)),
                  static_cast<unsigned long long>(done_), static_cast<unsigned long long>(total_));
  else
    std::snprintf(counts, sizeof counts, "%llu", static_cast<unsigned long long>(done_));
  char elapsed[32];
  std::snprintf(elapsed, sizeof elapsed, "%.1f s", now - start_);
  std::string line = label_ + ": " + counts + "  " + elapsed;
  if (!detail_.empty()) line += "  " + detail_;
  const size_t width = line.size();
  // Blank out what is left of a longer previous line.
  if (width < last_width_) line.append(last_width_ - width, ' ');
  *out_ << '\r' << line << std::flush;
  last_width_ = width;
  last_draw_ = now;
}

StageProgress::StageProgress(std::string label, std::vector<std::string> stages)
    : StageProgress(std::move(label), std::move(stages), ProgressOptions{}, std::cerr,
                    ::isatty(STDERR_FILENO) == 1) {}

StageProgress::StageProgress(std::string label, std::vector<std::string> stages,
                             ProgressOptions options, std::ostream& out, bool enabled)
    : progress_(std::move(label), stages.size(), options, out, enabled, steady_seconds),
      stages_(std::move(stages)) {
  if (enabled) ticker_ = std::thread([this] { tick(); });
}

StageProgress::~StageProgress() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
  progress_.finish();
}

void StageProgress::begin(size_t index, const std::string& detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  current_ = index;
  detail_ = detail;
  progress_.update(index, current_text());
}

void StageProgress::detail(const std::string& detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  detail_ = detail;
  progress_.update(current_, current_text());
}

std::string StageProgress::current_text() const {
  std::string text = current_ < stages_.size() ? stages_[current_] : std::string();
  if (!detail_.empty()) text += ": " + detail_;
  return text;
}

void StageProgress::tick() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, std::chrono::milliseconds(100));
    if (stop_) break;
    progress_.update(current_, current_text());
  }
}

}  // namespace meshsmooth::cli
