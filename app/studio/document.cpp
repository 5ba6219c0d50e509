#include "app/studio/document.h"

#include <algorithm>
#include <atomic>
#include <cstdio>

#include "core/mesh/error.h"
#include "core/quality/stats.h"
#include "core/smoother/cycle_backend.h"
#include "core/smoother/option_table.h"
#include "core/surface/sso_surface.h"

namespace meshsmooth::studio {

namespace {
constexpr size_t kLogLines = 2000;

bool same_points(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Vec3& p, const Vec3& q) {
    return p.x == q.x && p.y == q.y && p.z == q.z;
  });
}
}  // namespace

std::string describe(const FinishReport& r) {
  char line[200];
  std::snprintf(line, sizeof line, "worst-element pass: %zu moves accepted, min %.4f -> %.4f%s",
                r.accepted, r.min_before, r.min_after, r.skipped ? " (skipped: tangled)" : "");
  return line;
}

std::string describe(const RunReport& r) {
  char line[260];
  std::snprintf(line, sizeof line,
                "default run: %zu cycles (%s), worst-element pass%s; mean %.4f -> %.4f, min %.4f "
                "-> %.4f, %zu invalid; %.2f s",
                r.cycles.size(), r.stop_reason.c_str(), r.polished ? " and polish" : "",
                r.mean_before, r.mean_after, r.min_before, r.min_after, r.invalid_after, r.seconds);
  return line;
}

std::string describe(const std::vector<MethodOutcome>& methods, long from_cycle) {
  std::string line = "methods side by side from cycle " + std::to_string(from_cycle) + ":";
  for (const MethodOutcome& o : methods) {
    char item[200];
    if (o.error.empty())
      std::snprintf(item, sizeof item, " %s mean %.4f min %.4f invalid %zu;", method_name(o.method),
                    o.stats.total.mean, o.stats.total.min, o.stats.total.invalid);
    else
      std::snprintf(item, sizeof item, " %s not run (%s);", method_name(o.method), o.error.c_str());
    line += item;
  }
  line.pop_back();
  return line;
}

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
  view.highlight.reset();
  view.inspected.reset();
  inspected_explanation_.clear();
  inspected_known_ = false;
  worst_.clear();
  worst_known_ = false;
  comparison_.clear();
  cycle_ = 0;
  history_.clear();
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
    cycle_device_ =
        probe.available ? "GPU " + probe.message : "CPU (no CUDA device: " + probe.message + ")";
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
  view.fit_requested = true;
  refresh_feature_lines();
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

const char* Document::option_not_settable(std::string_view key) {
  return key == "pins" ? "pins: the editor pins nodes with pin, unpin, pin-selection and load-pins"
                       : nullptr;
}

std::string Document::set_option(std::string_view key, std::string_view value) {
  if (const char* why = option_not_settable(key)) return why;
  SmoothOptions o = smooth_;
  if (std::string error = meshsmooth::set_option(o, key, value); !error.empty()) return error;
  const Metric metric = o.metric;
  smooth_ = std::move(o);
  if (metric != metric_) set_metric(metric);
  // Feature angle and quality floor, boundary mode, variant, pins: the constraints, so the
  // feature lines shown, may change.
  if (has_mesh() && find_option(key)->rebuilds_constraints) refresh_feature_lines();
  return "";
}

void Document::refresh_feature_lines() {
  if (busy()) {
    feature_lines_stale_ = true;  // the engine is the job's: read once the job has ended
    return;
  }
  feature_lines_stale_ = false;
  FeatureLineView lines;
  if (mesh_->dim == 3) {
    try {
      if (const SurfaceSso* surface = smoother().surface_constraints()) {
        const FeatureLines& f = surface->features();
        lines.edges = f.edges();
        std::vector<uint8_t> on_line(mesh_->num_nodes(), 0);
        for (uint32_t v : lines.edges) on_line[v] = 1;
        for (size_t i = 0; i < on_line.size(); ++i) {
          if (f.kind(i) == FeatureNodeKind::Line) lines.line_nodes.push_back(uint32_t(i));
          if (f.kind(i) == FeatureNodeKind::Fixed && on_line[i])
            lines.corners.push_back(uint32_t(i));
        }
      }
    } catch (const MeshError& e) {
      log(LogLine::Level::Error, std::string("feature lines: ") + e.what());
    }
  }
  feature_lines_ = std::move(lines);
  ++rev_.features;
}

std::optional<WorstElement> Document::explain_element(size_t e) {
  if (busy() || !has_mesh() || e >= mesh_->num_elements()) return std::nullopt;
  try {
    return smoother().explain_element(uint32_t(e));
  } catch (const MeshError&) {
    return std::nullopt;  // the engine refuses the mesh (a planar-only method on a surface)
  }
}

const std::string& Document::update_inspection() {
  if (!has_mesh() || !view.inspected) {
    inspected_explanation_.clear();
    inspected_known_ = false;
    return inspected_explanation_;
  }
  const std::array<uint64_t, 6> key = explanation_key(*view.inspected);
  if (inspected_known_ && key == inspected_key_) return inspected_explanation_;
  const std::optional<WorstElement> w = explain_element(*view.inspected);
  inspected_explanation_ = w ? w->message : "";
  inspected_known_ = w.has_value();  // while a job runs: again once it has ended
  inspected_key_ = key;
  return inspected_explanation_;
}

const std::vector<WorstElement>& Document::update_worst(size_t k) {
  if (!has_mesh()) {
    worst_.clear();
    worst_known_ = false;
    return worst_;
  }
  const std::array<uint64_t, 6> key = explanation_key(k);
  if ((worst_known_ && key == worst_key_) || busy()) return worst_;
  try {
    worst_ = smoother().explain_worst(k);
  } catch (const MeshError&) {
    worst_.clear();  // the engine refuses the mesh (a planar-only method on a surface)
  }
  worst_known_ = true;
  worst_key_ = key;
  return worst_;
}

void Document::refresh_auto_range() {
  auto_range_ = render::robust_range(quality_);
}

std::array<double, 2> Document::color_range() const {
  return view.range.mode == render::ColorRange::Mode::Auto
             ? auto_range_
             : render::resolve_range(view.range, quality_);
}

void Document::take_quality(std::vector<double> quality) {
  const size_t ne = mesh_->num_elements();
  if (quality.size() != ne || quality_.size() != ne || smooth_.metric != metric_) {
    recompute_quality(true);
    return;
  }
  for (size_t e = 0; e < ne; ++e) quality_change_[e] = quality[e] - quality_[e];
  quality_ = std::move(quality);
  ++rev_.quality;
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
  history_.push(snapshot(std::move(label)));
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
  if (!history_.can_undo()) return false;
  restore(history_.undo(snapshot("")));
  return true;
}

bool Document::redo() {
  if (!history_.can_redo()) return false;
  restore(history_.redo(snapshot("")));
  return true;
}

namespace {
// Makes `engine` the document's: built once per loaded mesh, from the positions as loaded (its
// original is the reference a surface projects onto, and slide mode's boundary, whatever the
// document's state is now); `stale`: pins or positions changed other than by the engine's own
// cycles (undo, pin edits, reset); then the live options (the engine rebuilds its constraints
// when a change needs it).
void make_engine_current(std::unique_ptr<Smoother>& engine, const Mesh& mesh,
                         const std::vector<Vec3>& original, SmoothOptions options, bool stale,
                         const std::function<std::unique_ptr<CycleBackend>()>& backend_factory) {
  options.keep_history = false;
  if (!engine) {
    Mesh as_loaded = mesh;
    as_loaded.points = original;
    engine = std::make_unique<Smoother>(std::move(as_loaded), options);
    if (backend_factory) engine->use_backend(backend_factory());
    stale = true;
  }
  if (stale) {
    if (engine->mesh().pinned != mesh.pinned) engine->set_pinned_flags(mesh.pinned);
    if (!same_points(engine->mesh().points, mesh.points)) engine->set_positions(mesh.points);
  }
  engine->set_options(std::move(options));
}
}  // namespace

Smoother& Document::smoother() {
  make_engine_current(smoother_, *mesh_, original_, smooth_, smoother_stale_,
                      cycle_backend_factory);
  smoother_stale_ = false;
  return *smoother_;
}

JobRunner::Engine Document::engine_for_job() {
  JobRunner::Engine e;
  e.engine = std::move(smoother_);
  // The worker reads the document's mesh and loaded positions while the job runs: no command
  // changes them then (they are refused while busy), and load() waits for the job.
  e.setup = [mesh = &*mesh_, original = &original_, options = smooth_, stale = smoother_stale_,
             factory = cycle_backend_factory](std::unique_ptr<Smoother>& engine) {
    make_engine_current(engine, *mesh, *original, options, stale, factory);
  };
  smoother_stale_ = false;  // the job's engine comes back current
  e.meter = meter_;
  e.metric = metric_;
  return e;
}

void Document::note_cycle_device() {
  if (!smoother_) return;  // positions kept from a comparison's engine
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

void Document::take_points(std::vector<Vec3> points, std::string label) {
  // The positions before go to the history as they are (moved, not copied: at 10^6 nodes a copy
  // held the frame that adopts a cycle for a quarter of a second).
  history_.push(Snapshot{std::move(mesh_->points), mesh_->pinned, cycle_, std::move(label)});
  mesh_->points = std::move(points);
}

std::vector<Vec3> Document::engine_points(JobResult* job) const {
  // A job copied them on its worker; else the one read of the engine's positions (with a GPU,
  // its download; the intermediate cycles were read once each for their undo steps).
  return job ? std::move(job->points) : smoother_->mesh().points;
}

void Document::adopt_cycles(const std::string& label, const std::vector<CycleReport>& reports,
                            std::vector<Vec3> points, std::vector<double> quality,
                            CycleSnapshots snapshots, const std::vector<double>& errors) {
  const int n = int(reports.size());
  const long c0 = cycle_;
  // Every cycle is its own undo step: the state before, then each kept intermediate state.
  const std::vector<uint8_t> pinned = mesh_->pinned;
  take_points(std::move(points), label);
  history_.push_cycles(std::move(snapshots), pinned, c0);
  note_cycle_device();
  // The convergence plot gets every cycle, from the engine's own measurements.
  if (convergence_.size() > size_t(cycle_) + 1) convergence_.resize(size_t(cycle_) + 1);
  const auto error_after = [&](int i) {
    return size_t(i) < errors.size() ? errors[size_t(i)] : -1.0;
  };
  for (int i = 0; i + 1 < n; ++i)
    convergence_.push_back({cycle_ + i + 1, reports[size_t(i)].mean_quality,
                            reports[size_t(i)].min_quality, reports[size_t(i)].invalid,
                            error_after(i)});
  cycle_ += n;
  dirty_ = true;
  take_quality(std::move(quality));
  ++rev_.points;
  record_convergence();
  convergence_.back().geometric_error = error_after(n - 1);
}

std::vector<CycleReport> Document::step(int n) {
  Smoother& s = smoother();  // may throw (surface mesh): nothing has changed yet
  std::vector<CycleReport> reports;
  CycleSnapshots snapshots = CycleSnapshots::for_mesh(mesh_->num_nodes());
  std::vector<double> errors;
  for (int i = 0; i < n; ++i) {
    reports.push_back(s.step());
    if (meter_) errors.push_back(meter_->measure(s.mesh()));
    // Each kept cycle is an undo step, shown: the one read of its positions (with a GPU, the
    // one download); a cycle the history budget cannot keep is not read at all.
    if (i + 1 < n && snapshots.max_keep > 0) snapshots.keep(s.mesh().points, i + 1);
  }
  adopt_cycles("cycle " + std::to_string(cycle_ + 1), reports, engine_points(nullptr), {},
               std::move(snapshots), errors);
  return reports;
}

void Document::start_step_job(int n) {
  if (busy()) return;
  // The engine moves to the job; the document keeps showing the state before.
  jobs_.start_cycles(engine_for_job(), n, CycleSnapshots::for_mesh(mesh_->num_nodes()));
}

void Document::start_run_job() {
  if (!busy()) jobs_.start_run(engine_for_job(), smooth_.stop.cycles);
}

void Document::start_finish_job() {
  if (!busy()) jobs_.start_finish(engine_for_job());
}

void Document::start_compare_job() {
  if (busy()) return;
  comparison_cycle_ = cycle_;
  jobs_.start_compare(&*mesh_, smooth_, metric_);
}

void Document::compare() {
  std::atomic<bool> never{false};
  std::atomic<int> done{0};
  comparison_cycle_ = cycle_;
  take_comparison(compare_methods(*mesh_, smooth_, metric_, never, done));
}

void Document::take_comparison(std::vector<MethodOutcome> methods) {
  comparison_ = std::move(methods);
  ++comparison_revision_;
  if (background_jobs) log(LogLine::Level::Info, describe(comparison_, comparison_cycle_));
}

bool Document::keep_method(SmoothMethod method) {
  const auto o = std::find_if(comparison_.begin(), comparison_.end(), [&](const MethodOutcome& m) {
    return m.method == method && m.error.empty();
  });
  if (o == comparison_.end()) return false;
  adopt_cycles(std::string("keep ") + method_name(method), o->cycles, o->points, o->quality,
               CycleSnapshots{}, {});
  smoother_stale_ = true;  // the positions came from another engine
  return true;
}

void Document::start_open_job(const std::string& path) {
  if (!busy()) jobs_.start_open(path);
}

std::optional<Document::AdoptedJob> Document::poll_job() {
  std::optional<JobResult> job = jobs_.take_finished();
  if (!job) return std::nullopt;
  if (job->kind == JobKind::Open)
    adopt_opened(*job);
  else if (job->kind == JobKind::Compare)
    take_comparison(std::move(job->comparison));
  else
    adopt_job_cycles(*job);
  return AdoptedJob{job->kind, job->cancelled};
}

void Document::adopt_opened(JobResult& job) {
  if (job.cancelled) {
    log(LogLine::Level::Info, "open of " + job.open_path + " cancelled");
    return;
  }
  if (!job.error.empty()) {
    log(LogLine::Level::Error,
        "cannot open: " + job.error + (has_mesh() ? " (the previous mesh stays)" : ""));
    return;
  }
  for (const std::string& m : job.read_report.messages) log(LogLine::Level::Warning, m);
  const size_t nn = job.opened.num_nodes(), ne = job.opened.num_elements();
  load(std::move(job.opened), job.open_path);
  log(LogLine::Level::Info, "opened " + job.open_path + ": " + std::to_string(nn) + " nodes, " +
                                std::to_string(ne) + " elements");
}

void Document::adopt_job_cycles(JobResult& job) {
  smoother_ = std::move(job.smoother);
  smoother_stale_ = false;
  if (!job.error.empty()) {
    playing = false;
    smoother_.reset();  // its state is unknown: the next cycle builds it again from the loaded mesh
    log(LogLine::Level::Error, "smoothing failed: " + job.error);
    return;
  }
  if (feature_lines_stale_) refresh_feature_lines();
  if (job.kind == JobKind::Finish) {
    adopt_pass("worst-element pass", engine_points(&job), std::move(job.quality));
    log(LogLine::Level::Info, describe(job.finish));
    return;
  }
  if (job.kind == JobKind::Run) {
    // The cycles' own figures for the convergence plot, the result (best state, finish pass,
    // polish) as its last point; one undo step for the whole run.
    adopt_cycles("default run", job.reports, engine_points(&job), std::move(job.quality),
                 CycleSnapshots{}, job.errors);
    log(LogLine::Level::Info, describe(job.run));
    return;
  }
  if (job.reports.empty()) return;
  // A cancelled run may end with a kept snapshot equal to its final state: drop it.
  job.snapshots.drop_from(int(job.reports.size()));
  adopt_cycles("cycle " + std::to_string(cycle_ + 1), job.reports, engine_points(&job),
               std::move(job.quality), std::move(job.snapshots), job.errors);
  const CycleReport& r = job.reports.back();
  char line[160];
  std::snprintf(line, sizeof line, "cycle %ld: mean %.4f, min %.4f, %zu invalid%s", cycle_,
                r.mean_quality, r.min_quality, r.invalid, job.cancelled ? " (cancelled)" : "");
  if (!playing) log(LogLine::Level::Info, line);
}

void Document::adopt_pass(const char* label, std::vector<Vec3> points,
                          std::vector<double> quality) {
  take_points(std::move(points), label);
  dirty_ = true;
  take_quality(std::move(quality));
  ++rev_.points;
}

void Document::cancel_job() {
  jobs_.cancel();
  playing = false;
}

void Document::finish_job() {
  if (!busy()) return;
  jobs_.wait();
  poll_job();
}

FinishReport Document::finish() {
  FinishReport r = smoother().finish();
  adopt_pass("worst-element pass", engine_points(nullptr), {});
  return r;
}

RunReport Document::run() {
  RunReport r = smoother().run();
  std::vector<double> errors;
  if (meter_ && !r.cycles.empty()) {  // measured once, at the end, as the background run does
    errors.assign(r.cycles.size(), -1.0);
    errors.back() = meter_->measure(smoother_->mesh());
  }
  adopt_cycles("default run", r.cycles, engine_points(nullptr), {}, CycleSnapshots{}, errors);
  return r;
}

void Document::reset_to_original() {
  push_undo("reset to original");
  cycle_ = 0;
  set_points(original_, false);
  quality_change_.assign(mesh_->num_elements(), 0.0);
}

bool Document::jump_to_cycle(long target) {
  while (cycle_ > target && history_.can_undo()) undo();
  while (cycle_ < target && history_.can_redo()) redo();
  return cycle_ == target;
}

void Document::log(LogLine::Level level, std::string text) {
  log_.push_back({level, std::move(text)});
  if (log_.size() > kLogLines) log_.erase(log_.begin(), log_.begin() + long(log_.size() / 2));
}

}  // namespace meshsmooth::studio
