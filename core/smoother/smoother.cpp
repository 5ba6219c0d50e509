#include "core/smoother/smoother.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/detail/corner_scratch.h"
#include "core/mesh/error.h"
#include "core/mesh/material_interface.h"
#include "core/planar/detail/sso_element_pass.h"
#include "core/quality/stats.h"
#include "core/smoother/cycle_method.h"
#include "core/smoother/detail/smoother_device.h"
#include "core/surface/sso_surface.h"

namespace meshsmooth {

// ---- mesh-wide measures -------------------------------------------------------------------------

namespace {

bool element_is_valid(const Mesh& mesh, size_t e) {
  if (mesh.dim == 3) return surface_element_is_valid(mesh, e);  // orientation, own plane
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  CornerScratch p;  // not zero-filled: the fill was most of a validity pass
  for (int i = 0; i < n; ++i) p[i] = xy(mesh.points[v[i]]);
  return polygon_is_valid(p, n);
}

}  // namespace

size_t check_elements(const Mesh& mesh, Metric metric, std::vector<uint8_t>* valid,
                      std::vector<double>* quality) {
  const long ne = long(mesh.num_elements());
  std::vector<uint8_t> own_valid;
  std::vector<uint8_t>& verdicts = valid ? *valid : own_valid;
  verdicts.resize(size_t(ne));
  if (quality) quality->resize(size_t(ne));
  size_t invalid = 0;  // an integer sum: the same for any thread count
  if (mesh.dim == 2) {
    // Planar: the cycle's own check (core/planar/detail/sso_element_pass.h), triangles eight at a
    // time.
    SsoCycleParams params;
    params.metric = metric;
    const detail::ElementPass pass(mesh, params, nullptr);
    double* q = quality ? quality->data() : nullptr;
    auto keep = [q](size_t e, double value) {
      if (q) q[e] = value;
    };
    constexpr long kRun = 1024;
    const long runs = (ne + kRun - 1) / kRun;
#pragma omp parallel for schedule(static) reduction(+ : invalid) if (ne >= kParallelMinItems)
    for (long r = 0; r < runs; ++r)
      invalid +=
          pass.check(size_t(r * kRun), size_t(std::min(ne, (r + 1) * kRun)), verdicts.data(), keep);
    return invalid;
  }
#pragma omp parallel for schedule(static) reduction(+ : invalid) if (ne >= kParallelMinItems)
  for (long e = 0; e < ne; ++e) {
    const uint8_t v = element_is_valid(mesh, size_t(e)) ? 1 : 0;
    invalid += v ? 0 : 1;
    verdicts[size_t(e)] = v;
    if (quality) (*quality)[size_t(e)] = element_quality(mesh, size_t(e), metric);
  }
  return invalid;
}

size_t count_invalid_elements(const Mesh& mesh) {
  return check_elements(mesh, Metric::Auto, nullptr, nullptr);
}

void mean_min_quality(const Mesh& mesh, Metric metric, double* mean, double* min) {
  std::vector<double> q;
  check_elements(mesh, metric, nullptr, &q);
  mean_and_min(q, mean, min);  // serial, in element order: the same bits for any thread count
}

// ---- Smoother -----------------------------------------------------------------------------------

Smoother::Smoother(Mesh mesh, SmoothOptions options)
    : mesh_(std::move(mesh)), options_(std::move(options)) {
  if (const std::string error = validate(options_); !error.empty()) throw MeshError(error);
  if (mesh_.node_elem_offsets.size() != mesh_.num_nodes() + 1) build_topology(mesh_);
  original_points_ = mesh_.points;
  cpu_method(options_.method);  // throws for a baseline on a surface
  refresh_constraints();
  if (options_.keep_history) {
    history_.push_back(mesh_.points);
    history_cycles_.push_back(0);
  }
  // Device cuda: refuses now, before any work, when no device can run the cycles.
  if (options_.device != CycleDevice::Cpu) pick(effective_options(options_));
}

Smoother::~Smoother() = default;
Smoother::Smoother(Smoother&&) noexcept = default;
Smoother& Smoother::operator=(Smoother&&) noexcept = default;

SmootherState Smoother::state(const SmoothOptions& effective) {
  return SmootherState{mesh_, movable_, slide_, effective};
}

CycleMethod& Smoother::cpu_method(SmoothMethod method) {
  std::unique_ptr<CycleMethod>& m = methods_[size_t(method)];
  if (!m) {
    m = make_cycle_method(method, mesh_);
    // A method made after the constructor (another method chosen) takes the current
    // constraints, as the ones made before did in refresh_constraints().
    if (!movable_.empty()) m->constraints_changed(options_, mesh_, movable_);
  }
  return *m;
}

CycleMethod& Smoother::pick(const SmoothOptions& effective) {
  CycleMethod& cpu = cpu_method(effective.method);
  if (!device_ && options_.device == CycleDevice::Cpu) return cpu;
  if (!device_) device_ = std::make_unique<DeviceSso>();
  SmootherState s = state(effective);
  return device_->runs_next_cycle(s, cpu, options_.device, known_invalid_) ? *device_ : cpu;
}

void Smoother::refresh_constraints() {
  const size_t nn = mesh_.num_nodes();
  for (uint32_t id : options_.boundary.pins) {
    if (id >= nn)
      throw MeshError("pin: node " + std::to_string(id) + " out of range (mesh has " +
                      std::to_string(nn) + " nodes)");
    mesh_.pinned[id] = 1;
  }
  const bool boundary_slides = options_.boundary.mode == BoundaryMode::Slide;
  if (mesh_.dim == 3 && !options_.boundary.slide_edges.empty())
    throw MeshError("slide curves: planar meshes only (on a surface, give them as feature edges)");
  if (any_slides(options_.boundary)) {
    // The boundary as loaded: the original positions on the same connectivity (swapped in
    // rather than copied, so the Smoother keeps no second mesh).
    std::swap(mesh_.points, original_points_);
    slide_ = BoundarySlide(mesh_, options_.boundary.corner_angle_deg, boundary_slides,
                           options_.boundary.slide_edges);
    std::swap(mesh_.points, original_points_);
  } else {
    slide_ = BoundarySlide();
  }
  // A material interface is an internal boundary: held fixed unless a slide curve runs along it.
  const std::vector<uint8_t> interface = options_.boundary.hold_interfaces
                                             ? material_interface_nodes(mesh_)
                                             : std::vector<uint8_t>(nn, 0);
  movable_.assign(nn, 0);
  for (size_t i = 0; i < nn; ++i) {
    const bool used = mesh_.node_elem_offsets[i + 1] > mesh_.node_elem_offsets[i];
    const bool boundary_ok = !mesh_.boundary[i] || slide_.slides(i);
    const bool free = slide_.on_curve(i) ? slide_.slides(i) : boundary_ok && !interface[i];
    movable_[i] = used && !mesh_.pinned[i] && free ? 1 : 0;
  }
  for (std::unique_ptr<CycleMethod>& m : methods_)
    if (m) m->constraints_changed(options_, mesh_, movable_);  // surfaces: feature lines
  if (device_) device_->constraints_changed(options_, mesh_, movable_);
}

void Smoother::set_options(SmoothOptions options) {
  if (const std::string error = validate(options); !error.empty()) throw MeshError(error);
  const bool rebuild = constraints_change(options_, options);
  options_ = std::move(options);
  if (rebuild) refresh_constraints();
}

void Smoother::set_pinned(uint32_t node, bool pinned) {
  if (node >= mesh_.num_nodes())
    throw MeshError("pin: node " + std::to_string(node) + " out of range");
  mesh_.pinned[node] = pinned ? 1 : 0;
  if (!pinned)
    options_.boundary.pins.erase(
        std::remove(options_.boundary.pins.begin(), options_.boundary.pins.end(), node),
        options_.boundary.pins.end());
  refresh_constraints();
}

void Smoother::set_pinned_flags(const std::vector<uint8_t>& pinned) {
  if (pinned.size() != mesh_.num_nodes())
    throw MeshError("pin flags: " + std::to_string(pinned.size()) + " entries for " +
                    std::to_string(mesh_.num_nodes()) + " nodes");
  mesh_.pinned = pinned;
  // options_.boundary.pins would pin its nodes again in refresh_constraints: these flags replace
  // them.
  options_.boundary.pins.clear();
  refresh_constraints();
}

void Smoother::set_positions(std::vector<Vec3> points) {
  if (points.size() != mesh_.num_nodes())
    throw MeshError("positions: " + std::to_string(points.size()) + " points for " +
                    std::to_string(mesh_.num_nodes()) + " nodes");
  mesh_.points = std::move(points);
  restarted();
  history_.clear();
  history_cycles_.clear();
  snapshot();
}

std::vector<double> Smoother::qualities() const {
  sync_host();
  std::vector<double> q(mesh_.num_elements());
  for (size_t e = 0; e < q.size(); ++e) q[e] = element_quality(mesh_, e, options_.metric);
  return q;
}

void Smoother::release_cycle_buffers() {
  positions_changed();
  for (std::unique_ptr<CycleMethod>& m : methods_)
    if (m) m->release_buffers();
}

void Smoother::positions_changed() {
  known_invalid_ = kInvalidUnknown;
  for (std::unique_ptr<CycleMethod>& m : methods_)
    if (m) m->positions_changed();
  if (device_) device_->positions_changed();
}

void Smoother::restarted() {
  positions_changed();
  for (std::unique_ptr<CycleMethod>& m : methods_)
    if (m) m->restarted();
}

CycleReport Smoother::step() {
  const auto t0 = std::chrono::steady_clock::now();
  const SmoothOptions eff = effective_options(options_);
  CycleMethod& method = pick(eff);
  if (&method != device_.get()) host_takes_positions();  // the CPU continues from the device's
  SmootherState s = state(eff);
  CycleReport r = method.step(s);
  // What every other method computed from the positions before this cycle is stale.
  for (std::unique_ptr<CycleMethod>& m : methods_)
    if (m && m.get() != &method) m->positions_changed();
  known_invalid_ = r.invalid;  // measured on the positions the step leaves
  r.cycle = ++cycle_;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  snapshot();
  return r;
}

FinishReport Smoother::finish() {
  sync_host();
  positions_changed();  // the pass moves nodes
  const SmoothOptions eff = effective_options(options_);
  CycleMethod& method = cpu_method(eff.method);
  SmootherState s = state(eff);
  FinishReport f = method.finish(s);
  if (method.has_finish()) snapshot();
  return f;
}

PolishReport Smoother::polish(const SweepCallback& on_sweep) {
  sync_host();
  positions_changed();
  const SmoothOptions eff = effective_options(options_);
  CycleMethod& method = cpu_method(eff.method);
  if (!method.has_polish()) return PolishReport{};
  SmootherState s = state(eff);
  if (on_sweep) s.on_sweep = &on_sweep;
  PolishReport p = method.polish(s);
  snapshot();
  return p;
}

RunReport Smoother::run(const ProgressCallback& progress, const std::atomic<bool>* cancel,
                        const PassCallback& on_pass) {
  const auto t0 = std::chrono::steady_clock::now();
  SmoothOptions eff = effective_options(options_);
  RunReport rep;
  if (!cpu_method(eff.method).has_polish()) eff.passes.polish = false;
  // Surfaces stop once the mean gains less than kSurfaceTol per cycle: measured on the four
  // surface meshes of docs/results-surface.md, the cycles past that point (each one full guard
  // pass) gained at most 0.0006 in mean together on the bunny, 0.0003 on the jittered bunny, and
  // cost about half of the bunnies' run time.
  if (mesh_.dim == 3 && eff.stop.tol > 0) eff.stop.tol = std::max(eff.stop.tol, kSurfaceTol);
  sync_host();
  mean_min_quality(mesh_, options_.metric, &rep.mean_before, &rep.min_before);
  rep.initial_invalid = count_invalid_elements(mesh_);
  rep.was_tangled = rep.initial_invalid > 0;
  run_cycles(eff, rep, progress, cancel);
  // No cycles asked for, none run: the mesh stays as it is (the passes would move it, and a user
  // who says --cycles 0 measures the input).
  if (eff.stop.cycles > 0) run_passes(eff, rep, on_pass);
  {
    positions_changed();
    SmootherState s = state(eff);
    rep.tolerance = cpu_method(eff.method).conclude(s);
    if (rep.tolerance.ran) snapshot();
  }
  mean_min_quality(mesh_, options_.metric, &rep.mean_after, &rep.min_after);
  rep.invalid_after = count_invalid_elements(mesh_);
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

void Smoother::run_cycles(const SmoothOptions& eff, RunReport& rep,
                          const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  // The best state: fewest invalid elements, then the highest mean quality.
  BestState best;  // on the device after device cycles: no transfer per improving cycle
  remember_best(best);
  size_t best_invalid = rep.initial_invalid;
  double best_mean = rep.mean_before;
  double previous_mean = rep.mean_before;
  size_t previous_invalid = rep.initial_invalid;
  rep.stop_reason = "cycle limit";
  for (int c = 0; c < eff.stop.cycles; ++c) {
    if (cancel && cancel->load()) {
      rep.stop_reason = "cancelled";
      break;
    }
    CycleReport r = step();
    rep.cycles.push_back(r);
    if (progress) progress(r);
    if (rep.was_tangled && !rep.untangled && r.invalid == 0) {
      rep.untangled = true;
      rep.untangled_at_cycle = r.cycle;
    }
    if (r.invalid < best_invalid || (r.invalid == best_invalid && r.mean_quality > best_mean)) {
      remember_best(best);
      best_invalid = r.invalid;
      best_mean = r.mean_quality;
      rep.best_cycle = int(rep.cycles.size());
    }
    const bool was_valid = previous_invalid == 0 && r.invalid == 0;
    if (eff.stop.tol > 0 && was_valid && r.mean_quality - previous_mean < eff.stop.tol) {
      rep.stop_reason = "mean quality gain below tol";
      break;
    }
    previous_mean = r.mean_quality;
    previous_invalid = r.invalid;
  }
  // The Laplacian baselines are reported as they end (plain Laplacian must be able to show its
  // inversions); SSO returns its best state, and GETMe too, as its authors do.
  if (cpu_method(eff.method).keeps_best_state(eff) && rep.best_cycle != int(rep.cycles.size())) {
    restore_best(best);
    known_invalid_ = best_invalid;
    snapshot();
  }
  // Neither the best state nor the cycle's buffers are needed past the cycles: freed before the
  // finish pass and the polish allocate theirs (the corners alone are 48 bytes per triangle).
  best = BestState();
  sync_host();  // the one download of a run: the finish pass and the polish work on the host
  release_cycle_buffers();
}

void Smoother::run_passes(const SmoothOptions& eff, RunReport& rep, const PassCallback& on_pass) {
  // Finish first (it lifts the minimum), then the polish, whose floor is that lifted minimum:
  // polishing first measured a lower final minimum (the finish pass then had less room).
  for (int round = 0; round < std::max(1, eff.passes.rounds); ++round) {
    double min_start = 0, mean_start = 0;
    mean_min_quality(mesh_, options_.metric, &mean_start, &min_start);
    if (eff.passes.finish) {
      if (on_pass) on_pass({"finish pass", round + 1, 0});
      const FinishReport f = finish();
      if (round == 0) {
        rep.finish = f;
      } else {
        rep.finish.attempts += f.attempts;
        rep.finish.evaluations += f.evaluations;
        rep.finish.accepted += f.accepted;
        rep.finish.sso_moves += f.sso_moves;
        rep.finish.node_moves += f.node_moves;
        rep.finish.relax_steps += f.relax_steps;
        rep.finish.relax_accepted += f.relax_accepted;
        rep.finish.min_after = f.min_after;
        rep.finish.mean_after = f.mean_after;
        rep.finish.seconds += f.seconds;
        rep.finish.stop_reason = f.stop_reason;
      }
      rep.finished = true;
    }
    if (eff.passes.polish) {
      if (on_pass) on_pass({"polish", round + 1, 0});
      const SweepCallback on_sweep = [&](int sweep) { on_pass({"polish", round + 1, sweep}); };
      const PolishReport p = polish(on_pass ? on_sweep : SweepCallback());
      if (round == 0) {
        rep.polish = p;
      } else {
        rep.polish.sweeps += p.sweeps;
        rep.polish.moves += p.moves;
        rep.polish.mean_after = p.mean_after;
        rep.polish.min_after = p.min_after;
        rep.polish.seconds += p.seconds;
      }
      rep.polished = true;
    }
    if (!eff.passes.finish || !eff.passes.polish) break;
    double min_end = 0, mean_end = 0;
    mean_min_quality(mesh_, options_.metric, &mean_end, &min_end);
    rep.finish_rounds = round + 1;
    // Another round only while the last one lifted the minimum noticeably.
    if (!(min_end > min_start + 1e-4)) break;
  }
}

NodePlacement Smoother::placement() const {
  const SurfaceSso* surface = surface_constraints();
  if (!surface) return {};
  return [surface](uint32_t node, Vec3 p) { return surface->constrain(node, p); };
}

std::vector<WorstElement> Smoother::explain_worst(size_t k) const {
  sync_host();
  return explain_worst_elements(mesh_, node_freedoms(), options_.metric, k, placement());
}

WorstElement Smoother::explain_element(uint32_t element) const {
  sync_host();
  return meshsmooth::explain_element(mesh_, node_freedoms(), options_.metric, element, placement());
}

std::vector<NodeFreedom> Smoother::node_freedoms() const {
  const size_t nn = mesh_.num_nodes();
  const SurfaceSso* surface = surface_constraints();
  const bool boundary_slides = options_.boundary.mode == BoundaryMode::Slide;
  std::vector<NodeFreedom> f(nn);
  for (size_t i = 0; i < nn; ++i) {
    if (movable_[i]) {
      const bool slides =
          surface ? surface->features().kind(i) == FeatureNodeKind::Line : slide_.slides(i);
      f[i] = slides ? NodeFreedom::Sliding : NodeFreedom::Free;
    } else if (mesh_.pinned[i]) {
      f[i] = NodeFreedom::Pinned;
    } else if (surface && !(mesh_.boundary[i] && !boundary_slides)) {
      // Neither pinned nor a fixed boundary node: the feature rule fixed it.
      f[i] = NodeFreedom::FeatureCorner;
    } else {
      f[i] = NodeFreedom::FixedBoundary;
    }
  }
  return f;
}

const SurfaceSso* Smoother::surface_constraints() const {
  if (mesh_.dim != 3) return nullptr;
  // The selected method's; until it is made (at its first cycle), the one made before, whose
  // constraints follow the same options.
  if (const std::unique_ptr<CycleMethod>& m = methods_[size_t(options_.method)])
    return m->surface();
  for (const std::unique_ptr<CycleMethod>& m : methods_)
    if (m && m->surface()) return m->surface();
  return nullptr;
}

void Smoother::snapshot() {
  if (!options_.keep_history) return;
  sync_host();
  history_.push_back(mesh_.points);
  history_cycles_.push_back(cycle_);
}

void Smoother::reset() {
  mesh_.points = original_points_;
  restarted();
  history_.clear();
  history_cycles_.clear();
  cycle_ = 0;
  snapshot();
}

void Smoother::jump_to(size_t index) {
  if (index >= history_.size()) throw std::out_of_range("jump_to: no such snapshot");
  mesh_.points = history_[index];
  positions_changed();
  history_.resize(index + 1);
  history_cycles_.resize(index + 1);
  cycle_ = history_cycles_[index];
}

// ---- the device side (where the positions live: core/smoother/detail/smoother_device.h) -------

const Mesh& Smoother::mesh() const {
  sync_host();
  return mesh_;
}

Mesh Smoother::release_mesh() {
  sync_host();
  return std::move(mesh_);
}

void Smoother::sync_host() const {
  // mesh_.points is a cache of the backend's positions: refilling it changes no observable state,
  // which is why mesh() and the other readers can stay const.
  if (device_) device_->sync_host(const_cast<Mesh&>(mesh_));
}

void Smoother::host_takes_positions() {
  if (device_) device_->host_takes_positions(mesh_);
}

const DeviceStatus& Smoother::device_status() const {
  static const DeviceStatus kNone;
  return device_ ? device_->status() : kNone;
}

std::string Smoother::device_label() const {
  const DeviceStatus& s = device_status();
  if (options_.device == CycleDevice::Cpu) return "CPU";
  if (s.last_on_device) return "GPU " + s.backend;
  return s.cpu_reason.empty() ? "CPU" : "CPU (" + s.cpu_reason + ")";
}

void Smoother::use_backend(std::unique_ptr<CycleBackend> backend) {
  host_takes_positions();  // the old backend's positions, if any, come back first
  if (!device_) device_ = std::make_unique<DeviceSso>();
  device_->use_backend(std::move(backend));
  // The status says where the next cycle runs (device cuda: refuses now, as the constructor).
  if (options_.device != CycleDevice::Cpu) pick(effective_options(options_));
}

void Smoother::remember_best(BestState& best) {
  // Right after a device cycle the state is on the device only: a checkpoint there costs no
  // transfer. Otherwise the host's copy is current.
  best.on_device = device_ && device_->holds_state();
  if (best.on_device)
    device_->store_checkpoint();
  else
    best.points = mesh_.points;
}

void Smoother::restore_best(BestState& best) {
  if (!best.on_device) {
    mesh_.points.swap(best.points);
    positions_changed();
    return;
  }
  positions_changed();  // the CPU's caches are out of date, the host's copy with them
  device_->restore_checkpoint();
}

}  // namespace meshsmooth
