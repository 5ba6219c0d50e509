#include "app/studio/document.h"

#include <algorithm>
#include <cstdio>

#include "core/smoother/cycle_backend.h"
#include "core/quality/stats.h"

namespace ms::studio {

namespace {
// The undo history keeps at most this many bytes of snapshots; the oldest go first.
constexpr size_t kHistoryBytes = size_t(1) << 30;
constexpr size_t kLogLines = 2000;

bool same_points(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Vec3& p, const Vec3& q) {
    return p.x == q.x && p.y == q.y && p.z == q.z;
  });
}
}  // namespace

std::array<Vec2, 2> mesh_bounds(const Mesh& mesh) {
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  for (const Vec3& p : mesh.points) {
    lo.x = std::min(lo.x, p.x);
    lo.y = std::min(lo.y, p.y);
    hi.x = std::max(hi.x, p.x);
    hi.y = std::max(hi.y, p.y);
  }
  if (mesh.points.empty()) return {Vec2{0, 0}, Vec2{1, 1}};
  return {lo, hi};
}

std::pair<Vec3, double> bounding_sphere(const Mesh& mesh) {
  if (mesh.points.empty()) return {Vec3{}, 1.0};
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Vec3& p : mesh.points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double r = 0.5 * norm(hi - lo);
  return {0.5 * (lo + hi), r > 0 ? r : 1.0};
}

void Document::load(Mesh mesh, std::string path) {
  mesh_ = std::move(mesh);
  path_ = std::move(path);
  original_ = mesh_->points;
  mean_edge_ = mean_edge_length(*mesh_);
  selected_.assign(mesh_->num_nodes(), 0);
  num_selected_ = 0;
  highlight.reset();
  inspected.reset();
  cycle_ = 0;
  undo_.clear();
  redo_.clear();
  dirty_ = false;
  pin_boundary();
  smoother_.reset();
  smoother_stale_ = true;
  playing = false;
  // Until the engine decides (at the first cycle), what the machine offers.
  if (smooth_.device == CycleDevice::Cpu || cycle_backend_factory) {
    cycle_device_ = smooth_.device == CycleDevice::Cpu ? "CPU" : "";
  } else {
    static const CudaProbe probe = probe_cuda();  // one probe per process: it may take a while
    cycle_device_ = probe.available ? "GPU " + probe.message : "CPU (no CUDA device: " + probe.message + ")";
  }
  quality_change_.assign(mesh_->num_elements(), 0.0);
  recompute_quality(false);
  refresh_auto_range();
  meter_.reset();
  if (mesh_->dim == 3 && mesh_->num_elements() > 0)
    meter_ = std::make_shared<const GeometricErrorMeter>(*mesh_);
  convergence_.clear();
  record_convergence();
  if (meter_) convergence_.back().geometric_error = 0.0;  // the loaded surface against itself
  ++rev_.topology;
  ++rev_.points;
  ++rev_.flags;
  fit_requested = true;
}

void Document::set_metric(Metric m) {
  metric_ = m;
  smooth_.metric = m;
  if (has_mesh()) {
    quality_change_.assign(mesh_->num_elements(), 0.0);
    recompute_quality(false);
    refresh_auto_range();
  }
}

void Document::refresh_auto_range() {
  auto_range_ = render::robust_range(quality_);
}

std::array<double, 2> Document::color_range() const {
  return view.range.mode == render::ColorRange::Mode::Auto
             ? auto_range_
             : render::resolve_range(view.range, quality_);
}

void Document::recompute_quality(bool as_cycle) {
  const size_t ne = mesh_->num_elements();
  std::vector<double> q(ne);
  for (size_t e = 0; e < ne; ++e) q[e] = element_quality(*mesh_, e, metric_);
  if (as_cycle && quality_.size() == ne)
    for (size_t e = 0; e < ne; ++e) quality_change_[e] = q[e] - quality_[e];
  quality_ = std::move(q);
  ++rev_.quality;
}

void Document::set_pinned(size_t node, bool pinned) {
  if (mesh_->pinned[node] == uint8_t(pinned)) return;
  mesh_->pinned[node] = pinned;
  smoother_stale_ = true;
  dirty_ = true;
  ++rev_.flags;
}

void Document::pin_boundary() {
  for (size_t i = 0; i < mesh_->num_nodes(); ++i)
    if (mesh_->boundary[i]) mesh_->pinned[i] = 1;
  smoother_stale_ = true;
  ++rev_.flags;
}

void Document::unpin_all() {
  std::fill(mesh_->pinned.begin(), mesh_->pinned.end(), uint8_t(0));
  smoother_stale_ = true;
  ++rev_.flags;
}

void Document::set_selected(size_t node, bool on) {
  if (selected_[node] == uint8_t(on)) return;
  selected_[node] = on;
  num_selected_ += on ? 1 : size_t(-1);
  ++rev_.flags;
}

void Document::clear_selection() {
  std::fill(selected_.begin(), selected_.end(), uint8_t(0));
  num_selected_ = 0;
  ++rev_.flags;
}

std::vector<uint8_t> Document::node_flags() const {
  const size_t nn = mesh_->num_nodes();
  std::vector<uint8_t> f(nn);
  for (size_t i = 0; i < nn; ++i)
    f[i] = uint8_t((mesh_->boundary[i] ? kNodeBoundary : 0) | (mesh_->pinned[i] ? kNodePinned : 0) |
                   (selected_[i] ? kNodeSelected : 0));
  return f;
}

void Document::set_points(std::vector<Vec3> points, bool as_cycle) {
  mesh_->points = std::move(points);
  dirty_ = true;
  smoother_stale_ = true;
  recompute_quality(as_cycle);
  ++rev_.points;
}

Snapshot Document::snapshot(std::string label) const {
  return Snapshot{mesh_->points, mesh_->pinned, cycle_, std::move(label)};
}

void Document::push_undo(std::string label) {
  undo_.push_back(snapshot(std::move(label)));
  redo_.clear();
  trim_history();
}

void Document::trim_history() {
  const size_t per = mesh_->num_nodes() * (sizeof(Vec3) + 1) + 64;
  while (undo_.size() > 1 && undo_.size() * per > kHistoryBytes) undo_.pop_front();
}

void Document::restore(const Snapshot& s) {
  const bool moved = !same_points(s.points, mesh_->points);
  mesh_->pinned = s.pinned;
  cycle_ = s.cycle;
  smoother_stale_ = true;
  ++rev_.flags;
  if (moved) {
    mesh_->points = s.points;
    quality_change_.assign(mesh_->num_elements(), 0.0);
    recompute_quality(false);
    ++rev_.points;
  }
  dirty_ = true;
}

bool Document::undo() {
  if (undo_.empty()) return false;
  Snapshot back = std::move(undo_.back());
  undo_.pop_back();
  redo_.push_back(snapshot(back.label));
  restore(back);
  return true;
}

bool Document::redo() {
  if (redo_.empty()) return false;
  Snapshot fwd = std::move(redo_.back());
  redo_.pop_back();
  undo_.push_back(snapshot(fwd.label));
  restore(fwd);
  return true;
}

Smoother& Document::smoother() {
  if (!smoother_) {
    // Built once per loaded mesh, from the positions as loaded: its original is the reference a
    // surface projects onto (and slide mode's boundary), whatever the document's state is now.
    SmoothOptions o = smooth_;
    o.keep_history = false;
    Mesh as_loaded = *mesh_;
    as_loaded.points = original_;
    smoother_ = std::make_unique<Smoother>(std::move(as_loaded), o);
    if (cycle_backend_factory) smoother_->use_backend(cycle_backend_factory());
    smoother_stale_ = true;
  }
  if (smoother_stale_) {
    // Pins or positions changed other than by the engine's own cycles (undo, pin edits, reset).
    if (smoother_->mesh().pinned != mesh_->pinned) smoother_->set_pinned_flags(mesh_->pinned);
    if (!same_points(smoother_->mesh().points, mesh_->points)) smoother_->set_positions(mesh_->points);
    smoother_stale_ = false;
  }
  SmoothOptions& live = smoother_->options();
  const bool constraints = live.boundary.mode != smooth_.boundary.mode ||
                           live.boundary.corner_angle_deg != smooth_.boundary.corner_angle_deg ||
                           live.surface.feature_angle_deg != smooth_.surface.feature_angle_deg;
  live = smooth_;
  live.keep_history = false;
  if (constraints) smoother_->refresh_constraints();
  return *smoother_;
}

void Document::note_cycle_device() {
  const std::string label = smoother_->device_label();
  if (label == cycle_device_) return;
  cycle_device_ = label;
  log(LogLine::Level::Info, "cycles on " + label);
}

void Document::record_convergence() {
  ConvergencePoint p;
  p.cycle = cycle_;
  double sum = 0, lo = 1e300;
  for (double q : quality_) {
    sum += q;
    lo = std::min(lo, q);
    if (!(q > 0)) ++p.invalid;
  }
  p.mean = quality_.empty() ? 0 : sum / double(quality_.size());
  p.min = quality_.empty() ? 0 : lo;
  if (convergence_.size() > size_t(cycle_)) convergence_.resize(size_t(cycle_));
  while (convergence_.size() < size_t(cycle_)) convergence_.push_back(p);  // gaps: jumped history
  convergence_.push_back(p);
}

void Document::CycleSnapshots::keep(const std::vector<Vec3>& p, int c) {
  if (max_keep == 0) return;
  if (points.size() == max_keep) {
    points.pop_front();
    cycle.pop_front();
  }
  points.push_back(p);
  cycle.push_back(c);
}

Document::CycleSnapshots Document::make_cycle_snapshots() const {
  CycleSnapshots s;
  s.max_keep = kHistoryBytes / 2 / std::max<size_t>(1, mesh_->num_nodes() * sizeof(Vec3));
  return s;
}

void Document::adopt_cycles(const std::vector<CycleReport>& reports, std::vector<double> quality,
                            CycleSnapshots snapshots, const std::vector<double>& errors) {
  const int n = int(reports.size());
  const long c0 = cycle_;
  // Every cycle is its own undo step: the state before, then each kept intermediate state.
  push_undo("cycle " + std::to_string(c0 + 1));
  for (size_t i = 0; i < snapshots.points.size(); ++i) {
    const long at = c0 + snapshots.cycle[i];
    undo_.push_back(Snapshot{std::move(snapshots.points[i]), mesh_->pinned, at,
                             "cycle " + std::to_string(at + 1)});
  }
  trim_history();
  // The one read of the engine's positions after the last cycle (with a GPU, its download; the
  // intermediate cycles were read once each for their undo steps).
  mesh_->points = smoother_->mesh().points;
  note_cycle_device();
  // The convergence plot gets every cycle, from the engine's own measurements.
  if (convergence_.size() > size_t(cycle_) + 1) convergence_.resize(size_t(cycle_) + 1);
  const auto error_after = [&](int i) { return size_t(i) < errors.size() ? errors[size_t(i)] : -1.0; };
  for (int i = 0; i + 1 < n; ++i)
    convergence_.push_back({cycle_ + i + 1, reports[size_t(i)].mean_quality,
                            reports[size_t(i)].min_quality, reports[size_t(i)].invalid,
                            error_after(i)});
  cycle_ += n;
  dirty_ = true;
  const size_t ne = mesh_->num_elements();
  if (quality.size() == ne && quality_.size() == ne && smooth_.metric == metric_) {
    for (size_t e = 0; e < ne; ++e) quality_change_[e] = quality[e] - quality_[e];
    quality_ = std::move(quality);
    ++rev_.quality;
  } else {
    recompute_quality(true);
  }
  ++rev_.points;
  record_convergence();
  convergence_.back().geometric_error = error_after(n - 1);
}

std::vector<CycleReport> Document::step(int n) {
  Smoother& s = smoother();  // may throw (surface mesh): nothing has changed yet
  std::vector<CycleReport> reports;
  CycleSnapshots snapshots = make_cycle_snapshots();
  std::vector<double> errors;
  for (int i = 0; i < n; ++i) {
    reports.push_back(s.step());
    if (meter_) errors.push_back(meter_->measure(s.mesh()));
    // Each kept cycle is an undo step, shown: the one read of its positions (with a GPU, the
    // one download); a cycle the history budget cannot keep is not read at all.
    if (i + 1 < n && snapshots.max_keep > 0) snapshots.keep(s.mesh().points, i + 1);
  }
  adopt_cycles(reports, {}, std::move(snapshots), errors);
  return reports;
}

void Document::start_step_job(int n) {
  if (job_) return;
  smoother();  // builds or syncs the engine; may throw before anything starts
  job_ = std::make_unique<Job>();
  job_->smoother = std::move(smoother_);
  job_->total = n;
  job_->snapshots = make_cycle_snapshots();
  job_->meter = meter_;
  Job* job = job_.get();
  job_->worker = std::thread([job, metric = metric_] {
    try {
      for (int i = 0; i < job->total && !job->cancel.load(); ++i) {
        job->reports.push_back(job->smoother->step());
        if (job->meter) job->errors.push_back(job->meter->measure(job->smoother->mesh()));
        if (i + 1 < job->total && job->snapshots.max_keep > 0)
          job->snapshots.keep(job->smoother->mesh().points, i + 1);
        job->done.store(i + 1);
      }
      if (!job->reports.empty()) job->quality = element_qualities(job->smoother->mesh(), metric);
    } catch (const std::exception& e) {
      job->error = e.what();
    }
    job->finished.store(true);
  });
}

void Document::start_open_job(const std::string& path) {
  if (job_) return;
  job_ = std::make_unique<Job>();
  job_->open_path = path;
  job_->total = 1;
  Job* job = job_.get();
  job_->worker = std::thread([job] {
    try {
      job->opened = read_mesh(job->open_path, &job->read_report);
    } catch (const std::exception& e) {
      job->error = e.what();
    }
    job->done.store(1);
    job->finished.store(true);
  });
}

std::string Document::job_label() const {
  if (!job_) return "";
  return job_->open_path.empty() ? "cycles" : "reading " + job_->open_path;
}

bool Document::poll_job() {
  if (!job_ || !job_->finished.load()) return false;
  if (job_->worker.joinable()) job_->worker.join();
  if (!job_->open_path.empty()) {
    std::unique_ptr<Job> job = std::move(job_);
    if (job->cancel.load()) {
      log(LogLine::Level::Info, "open of " + job->open_path + " cancelled");
      return true;
    }
    if (!job->error.empty()) {
      log(LogLine::Level::Error,
          "cannot open: " + job->error + (has_mesh() ? " (the previous mesh stays)" : ""));
      return true;
    }
    for (const std::string& m : job->read_report.messages) log(LogLine::Level::Warning, m);
    const size_t nn = job->opened.num_nodes(), ne = job->opened.num_elements();
    load(std::move(job->opened), job->open_path);
    log(LogLine::Level::Info, "opened " + job->open_path + ": " + std::to_string(nn) + " nodes, " +
                                  std::to_string(ne) + " elements");
    return true;
  }
  std::unique_ptr<Job> job = std::move(job_);
  smoother_ = std::move(job->smoother);
  smoother_stale_ = false;
  if (!job->error.empty()) {
    playing = false;
    smoother_.reset();  // its state is unknown: the next cycle builds it again from the loaded mesh
    log(LogLine::Level::Error, "smoothing failed: " + job->error);
    return true;
  }
  if (!job->reports.empty()) {
    // A cancelled run may end with a kept snapshot equal to its final state: drop it.
    while (!job->snapshots.cycle.empty() &&
           job->snapshots.cycle.back() >= int(job->reports.size())) {
      job->snapshots.cycle.pop_back();
      job->snapshots.points.pop_back();
    }
    adopt_cycles(job->reports, std::move(job->quality), std::move(job->snapshots), job->errors);
    const CycleReport& r = job->reports.back();
    char line[160];
    std::snprintf(line, sizeof line, "cycle %ld: mean %.4f, min %.4f, %zu invalid%s", cycle_,
                  r.mean_quality, r.min_quality, r.invalid, job->cancel ? " (cancelled)" : "");
    if (!playing) log(LogLine::Level::Info, line);
  }
  return true;
}

std::array<int, 2> Document::job_progress() const {
  if (!job_) return {0, 0};
  return {job_->done.load(), job_->total};
}

void Document::cancel_job() {
  if (job_) job_->cancel.store(true);
  playing = false;
}

void Document::finish_job() {
  if (!job_) return;
  job_->worker.join();
  job_->finished.store(true);
  poll_job();
}

Document::~Document() {
  if (job_) {
    job_->cancel.store(true);
    job_->worker.join();
  }
}

FinishReport Document::finish() {
  Smoother& s = smoother();
  push_undo("worst-element pass");
  FinishReport r = s.finish();
  mesh_->points = s.mesh().points;
  dirty_ = true;
  recompute_quality(true);
  ++rev_.points;
  return r;
}

void Document::reset_to_original() {
  push_undo("reset to original");
  cycle_ = 0;
  set_points(original_, false);
  quality_change_.assign(mesh_->num_elements(), 0.0);
}

bool Document::jump_to_cycle(long target) {
  while (cycle_ > target && !undo_.empty()) undo();
  while (cycle_ < target && !redo_.empty()) redo();
  return cycle_ == target;
}

void Document::log(LogLine::Level level, std::string text) {
  log_.push_back({level, std::move(text)});
  if (log_.size() > kLogLines) log_.erase(log_.begin(), log_.begin() + long(log_.size() / 2));
}

}  // namespace ms::studio
