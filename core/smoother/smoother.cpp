#include "core/smoother/smoother.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/baselines/getme.h"
#include "core/baselines/laplace.h"
#include "core/detail/corner_scratch.h"
#include "core/detail/huge_pages.h"
#include "core/mesh/error.h"
#include "core/passes/guard.h"
#include "core/passes/node_search.h"
#include "core/planar/detail/sso_element_pass.h"
#include "core/quality/stats.h"
#include "core/smoother/detail/smoother_device.h"
#include "core/surface/sso_surface.h"
#include "core/surface/surface_finish.h"

namespace ms {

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

// The planar cycle's part of the shared guard (core/passes/guard.h): validity, and a pulled
// node that slides goes back onto the boundary.
class PlanarGuard final : public GuardedCycle<Vec2> {
 public:
  PlanarGuard(Mesh& mesh, std::vector<Vec2>& proposal, const BoundarySlide& slide)
      : mesh_(mesh), proposal_(proposal), slide_(slide) {}
  bool accepts(size_t e) const override { return element_is_valid(mesh_, e); }
  Vec2 constrain(size_t node, Vec2 x, Vec2) const override {
    return slide_.slides(node) ? slide_.project(node, x) : x;
  }
  void place(size_t node, Vec2 x) override {  // both position stores
    proposal_[node] = x;
    mesh_.points[node].x = x.x;
    mesh_.points[node].y = x.y;
  }

 private:
  Mesh& mesh_;
  std::vector<Vec2>& proposal_;
  const BoundarySlide& slide_;
};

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

struct Smoother::Baselines {
  NodeNeighbours neighbours;  ///< edge neighbours for the Laplacian methods, built once
};

Smoother::Smoother(Mesh mesh, SmoothOptions options)
    : mesh_(std::move(mesh)), options_(std::move(options)) {
  if (mesh_.dim != 2 && options_.method != SmoothMethod::Sso)
    throw MeshError(std::string("method ") + method_name(options_.method) +
                    " smooths planar meshes only; this mesh is a surface in space (use sso)");
  if (mesh_.node_elem_offsets.size() != mesh_.num_nodes() + 1) build_topology(mesh_);
  if (mesh_.dim != 2) surface_ = std::make_unique<SurfaceSso>(mesh_, SurfaceSsoOptions{});
  original_points_ = mesh_.points;
  if (mesh_.dim == 2) blocks_ = build_sso_blocks(mesh_);
  refresh_constraints();
  if (options_.keep_history) {
    history_.push_back(mesh_.points);
    history_cycles_.push_back(0);
  }
  // Device cuda: refuses now, before any work, when no device can run the cycles.
  if (options_.device != CycleDevice::Cpu) cycle_on_device(effective_options(options_));
}

Smoother::~Smoother() = default;
Smoother::Smoother(Smoother&&) noexcept = default;
Smoother& Smoother::operator=(Smoother&&) noexcept = default;

void Smoother::refresh_constraints() {
  prepared_ = false;  // the cycle computed ahead moved nodes under the old constraints
  const size_t nn = mesh_.num_nodes();
  for (uint32_t id : options_.boundary.pins) {
    if (id >= nn)
      throw MeshError("pin: node " + std::to_string(id) + " out of range (mesh has " +
                      std::to_string(nn) + " nodes)");
    mesh_.pinned[id] = 1;
  }
  if (options_.boundary.mode == BoundaryMode::Slide) {
    // The boundary as loaded: the original positions on the same connectivity (swapped in
    // rather than copied, so the Smoother keeps no second mesh).
    std::swap(mesh_.points, original_points_);
    slide_ = BoundarySlide(mesh_, options_.boundary.corner_angle_deg);
    std::swap(mesh_.points, original_points_);
  } else {
    slide_ = BoundarySlide();
  }
  movable_.assign(nn, 0);
  for (size_t i = 0; i < nn; ++i) {
    const bool used = mesh_.node_elem_offsets[i + 1] > mesh_.node_elem_offsets[i];
    const bool boundary_ok = !mesh_.boundary[i] || slide_.slides(i);
    movable_[i] = used && !mesh_.pinned[i] && boundary_ok ? 1 : 0;
  }
  if (surface_) {
    // Surfaces: feature lines (none in the paper variant) and open boundaries as features.
    FeatureOptions& f = surface_->options().features;
    f.feature_angle_deg =
        options_.sso.variant == SsoVariant::Paper ? 180.0 : options_.surface.feature_angle_deg;
    f.corner_angle_deg = options_.boundary.corner_angle_deg;
    f.boundary_slides = options_.boundary.mode == BoundaryMode::Slide;
    surface_->refresh_constraints(mesh_.pinned);
    movable_ = surface_->movable();
  }
  if (device_) device_->movable_current = false;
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
  positions_changed();
  last_invalid_ = size_t(-1);  // the untangling progress measure belongs to the old state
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

void Smoother::measure(CycleReport& r) {
  r.invalid = check_elements(mesh_, options_.metric, nullptr, &quality_);  // one pass for both
  mean_and_min(quality_, &r.mean_quality, &r.min_quality);
}

void Smoother::release_cycle_buffers() {
  positions_changed();
  block_buffers_ = SsoBlockBuffers();
  std::vector<Vec2>().swap(xy_);
  std::vector<Vec2>().swap(proposal_);
  std::vector<Vec2>().swap(ahead_);
  std::vector<uint8_t>().swap(valid_);
  guard_buffers_ = GuardBuffers();
  std::vector<double>().swap(quality_);
}

void Smoother::positions_changed() {
  known_invalid_ = kUnknown;
  prepared_ = false;
  xy_synced_ = false;
  if (device_) device_->positions_current = device_->host_stale = false;
}

CycleReport Smoother::step() {
  const SmoothOptions eff = effective_options(options_);
  CycleReport r;
  if (cycle_on_device(eff)) {
    r = device_step(eff);
  } else {
    host_takes_positions();  // after device cycles: the CPU continues from their positions
    if (eff.method != SmoothMethod::Sso || surface_) positions_changed();  // other code moves nodes
    r = eff.method == SmoothMethod::Sso ? sso_step(eff) : baseline_step(eff);
  }
  known_invalid_ = r.invalid;  // measured on the positions the step leaves
  r.cycle = ++cycle_;
  snapshot();
  return r;
}

CycleReport Smoother::baseline_step(const SmoothOptions& eff) {
  // The baselines move free nodes only (not boundary, not pinned): slide mode is an SSO feature.
  const auto t0 = std::chrono::steady_clock::now();
  if (!baselines_) {  // built on first use: SSO runs never pay for the neighbour lists
    baselines_ = std::make_unique<Baselines>();
    baselines_->neighbours = build_node_neighbours(mesh_);
  }
  CycleReport r;
  switch (eff.method) {
    case SmoothMethod::Laplace: {
      LaplaceCycleReport l = laplace_cycle(mesh_, baselines_->neighbours);
      r.max_move = l.max_move;
      r.mean_move = l.mean_move;
      break;
    }
    case SmoothMethod::SmartLaplace: {
      SmartLaplaceOptions so;
      so.metric = eff.metric;
      LaplaceCycleReport l = smart_laplace_cycle(mesh_, baselines_->neighbours, so);
      r.max_move = l.max_move;
      r.mean_move = l.mean_move;
      r.nodes_reset = l.nodes_rejected;
      break;
    }
    case SmoothMethod::Getme: {
      GetmeCycleReport g = getme_simultaneous_cycle(mesh_, GetmeSimultaneousOptions{});
      r.max_move = g.max_move;
      r.mean_move = g.mean_move;
      r.nodes_reset = g.nodes_reset;
      r.guard_rounds = g.guard_passes;
      r.guarded = true;
      break;
    }
    case SmoothMethod::Sso:
      break;
  }
  measure(r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

CycleReport Smoother::surface_step(const SmoothOptions& eff) {
  const auto t0 = std::chrono::steady_clock::now();
  SurfaceSsoOptions& so = surface_->options();
  so.cycle = sso_cycle_params(eff);
  so.guard = eff.guard.enabled;
  so.guard_partial_rounds = eff.guard.partial_rounds;
  // The paper's Algorithm 2: eq. 8-10 as the only shape control (no projection, raw moves, no
  // geometric guard); the default adds what SurfaceSsoOptions documents.
  const bool paper = eff.sso.variant == SsoVariant::Paper;
  const SurfaceSsoOptions defaults;
  so.project = !paper && eff.surface.project;
  so.tangential = !paper && defaults.tangential;
  so.max_deviation = paper ? 0.0 : eff.surface.max_deviation;
  so.shrink = paper ? SurfaceSsoOptions::Shrink::Qem : defaults.shrink;
  const SurfaceCycleReport s = surface_->cycle(mesh_);
  CycleReport r;
  r.guarded = s.guarded;
  r.nodes_reset = s.nodes_reset;
  r.guard_rounds = s.guard_rounds;
  r.max_move = s.max_move;
  r.mean_move = s.mean_move;
  measure(r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

CycleReport Smoother::sso_step(const SmoothOptions& eff) {
  if (surface_) return surface_step(eff);
  const auto t0 = std::chrono::steady_clock::now();
  CycleReport r;
  const long nn = long(mesh_.num_nodes());
  const long ne = long(mesh_.num_elements());
  const SsoCycleParams params = sso_cycle_params(eff);
  // Three packed position arrays: xy_ (now), proposal_ (this cycle's result) and ahead_ (the
  // cycle after, computed while the proposal was checked); mesh_.points gets every change too,
  // so it is always current.
  if (!xy_synced_) {
    // The step's node arrays on huge pages: first touching 4 KiB pages cost the first step of a
    // million-element mesh tens of milliseconds (core/detail/huge_pages.h).
    for (std::vector<Vec2>* v : {&xy_, &proposal_, &ahead_}) reserve_on_huge_pages(*v, size_t(nn));
    reserve_on_huge_pages(valid_, size_t(ne));
    xy_.resize(size_t(nn));
#pragma omp parallel for schedule(static) if (nn >= kParallelMinItems)
    for (long i = 0; i < nn; ++i) xy_[size_t(i)] = xy(mesh_.points[size_t(i)]);
    xy_synced_ = true;
  }
  // The proposal (eq. 3-7 from the positions now, core/planar/detail/sso_blocks.h): computed by the
  // last step when nothing changed since, else now, with the check of the positions now for free.
  MoveSummary moves;
  if (prepared_ && prepared_params_ == params) {
    std::swap(proposal_, ahead_);
    moves = ahead_moves_;
  } else {
    const SsoBlockedCycle now =
        sso_cycle_blocked(mesh_, blocks_, params, movable_, xy_, block_buffers_, proposal_, &slide_,
                          SsoBlockCheck{&valid_, nullptr});
    known_invalid_ = now.invalid;
    moves = now.moves;
  }
  prepared_ = false;
  // The guard protects validity; while the mesh is tangled it would freeze the very moves that
  // untangle it, so it only acts from the first valid state on.
  r.guarded = eff.guard.enabled && known_invalid_ == 0;
  known_invalid_ = kUnknown;
  // The proposal checked (validity: valid_, and the report's quality), written into mesh_.points,
  // and the next cycle computed from it, in one pass; the next cycle is kept if the proposal
  // stays as it is.
  MeanMin summary;
  const SsoBlockedCycle ahead =
      sso_cycle_blocked(mesh_, blocks_, params, movable_, proposal_, block_buffers_, ahead_,
                        &slide_, SsoBlockCheck{&valid_, &summary}, &mesh_.points);
  size_t invalid = ahead.invalid;
  bool moves_measured = true;  // false once a node moves after the cycle
  // Whether `summary` (and valid_) describe the final positions: yes as the pass checked them,
  // and again after a fresh check once nodes moved after it.
  bool measured = true;
  // Puts node i at x in both position stores.
  auto place = [this](size_t i, Vec2 x) {
    proposal_[i] = x;
    mesh_.points[i].x = x.x;
    mesh_.points[i].y = x.y;
  };

  if (r.guarded && invalid > 0) {
    PlanarGuard part(mesh_, proposal_, slide_);
    const GuardReport g = pull_back_rejected(mesh_, movable_, xy_, proposal_, valid_, invalid,
                                             eff.guard.partial_rounds, part, guard_buffers_);
    r.guard_rounds = g.rounds;
    r.nodes_reset = g.nodes_reset;
    invalid = g.rejected;
    // Pulled-back positions: one pass measures them for the report (one in all, however many
    // rounds the guard took).
    if (g.rounds > 0) {
      moves_measured = false;
      invalid = sso_check_positions(mesh_, params.metric, &proposal_, valid_, summary);
    }
  }

  // Tangled and no longer untangling by cycles alone (the count of invalid elements did not drop):
  // move each free node of an invalid element, one at a time in index order, to the place that
  // maximises the minimum quality of its elements. Quality is signed, so this pushes inverted and
  // non-convex elements towards valid; a move is taken only if that minimum rises.
  if (!r.guarded && eff.sso.variant == SsoVariant::Default) {
    if (invalid > 0 && invalid >= last_invalid_) {
      std::vector<uint8_t> touch(static_cast<size_t>(nn), 0);
      for (long e = 0; e < ne; ++e)
        if (!valid_[size_t(e)]) {
          const uint32_t* v = mesh_.element(size_t(e));
          for (int k = 0; k < mesh_.element_size(size_t(e)); ++k) touch[v[k]] = movable_[v[k]];
        }
      for (long i = 0; i < nn; ++i) {
        if (!touch[size_t(i)] || slide_.slides(size_t(i))) continue;
        const Vec2 x = xy(mesh_.points[size_t(i)]);
        const double q0 = node_min_quality(mesh_, uint32_t(i), x, Metric::MeanRatio);
        NodeSearchResult b = best_position_for_node(mesh_, uint32_t(i), Metric::MeanRatio);
        if (b.min_quality > q0) {
          place(size_t(i), b.position);
          moves_measured = false;
          measured = false;
          r.nodes_untangled++;
        }
      }
    }
    if (!measured) invalid = sso_check_positions(mesh_, params.metric, &proposal_, valid_, summary);
    last_invalid_ = invalid;
  }

  if (!moves_measured) moves = sso_block_moves(blocks_, movable_, xy_, proposal_, block_buffers_);
  r.max_move = moves.max;
  r.mean_move = moves.count ? moves.sum / double(moves.count) : 0.0;
  r.mean_quality = summary.mean;
  r.min_quality = summary.min;
  r.invalid = invalid;
  // The cycle after is the one ahead_ holds unless a node moved after the pass computed it.
  prepared_ = moves_measured;
  prepared_params_ = params;
  ahead_moves_ = ahead.moves;
  std::swap(xy_, proposal_);  // the positions now are the ones proposed and kept
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

FinishReport Smoother::finish() {
  sync_host();
  positions_changed();  // the pass moves nodes
  const SmoothOptions eff = effective_options(options_);
  if (surface_) {  // the surface worst-element pass: in each element's plane, projected, guarded
    FinishReport f = surface_finish_worst_elements(mesh_, *surface_, eff.metric, eff.sso.stretch);
    snapshot();
    return f;
  }
  if (eff.method == SmoothMethod::Getme) {
    // GETMe's own finishing stage: the sequential worst-first pass of its authors.
    FinishReport f;
    GetmeResult g = getme_sequential(mesh_, GetmeSequentialOptions{});
    f.attempts = g.steps;
    f.accepted = g.steps_accepted;
    f.sso_moves = 0;
    f.mean_before = g.mean_before;
    f.min_before = g.min_before;
    f.mean_after = g.mean_after;
    f.min_after = g.min_after;
    f.seconds = g.seconds;
    f.stop_reason = "getme sequential pass (mean ratio)";
    snapshot();
    return f;
  }
  if (eff.method != SmoothMethod::Sso) {
    FinishReport f;
    f.skipped = true;
    f.stop_reason = "no finish pass for this method";
    return f;
  }
  FinishReport f = finish_worst_elements(
      mesh_, movable_, options_.boundary.mode == BoundaryMode::Slide ? &slide_ : nullptr,
      eff.metric, eff.sso.stretch, eff.passes.finish_pass);
  snapshot();
  return f;
}

RunReport Smoother::run(const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  SmoothOptions eff = effective_options(options_);
  RunReport rep;
  if (surface_) eff.passes.polish = false;  // the polish works in the plane
  // Surfaces stop once the mean gains less than kSurfaceTol per cycle: measured on the four
  // surface meshes of docs/results-surface.md, the cycles past that point (each one full guard
  // pass) gained at most 0.0006 in mean together on the bunny, 0.0003 on the jittered bunny, and
  // cost about half of the bunnies' run time.
  if (surface_ && eff.stop.tol > 0) eff.stop.tol = std::max(eff.stop.tol, kSurfaceTol);
  sync_host();
  mean_min_quality(mesh_, options_.metric, &rep.mean_before, &rep.min_before);
  rep.initial_invalid = count_invalid_elements(mesh_);
  rep.was_tangled = rep.initial_invalid > 0;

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
  // The paper variant, too, ends as eq. 3-7 leave it: keeping only valid states would be a guard.
  const bool keep_best =
      (eff.method == SmoothMethod::Sso && eff.sso.variant == SsoVariant::Default) ||
      eff.method == SmoothMethod::Getme;
  if (keep_best && rep.best_cycle != int(rep.cycles.size())) {
    restore_best(best);
    known_invalid_ = best_invalid;
    snapshot();
  }
  // Neither the best state nor the cycle's buffers are needed past the cycles: freed before the
  // finish pass and the polish allocate theirs (the corners alone are 48 bytes per triangle).
  best = BestState();
  sync_host();  // the one download of a run: the finish pass and the polish work on the host
  release_cycle_buffers();
  // Finish first (it lifts the minimum), then the polish, whose floor is that lifted minimum:
  // polishing first measured a lower final minimum (the finish pass then had less room).
  for (int round = 0; round < std::max(1, eff.passes.rounds); ++round) {
    double min_start = 0, mean_start = 0;
    mean_min_quality(mesh_, options_.metric, &mean_start, &min_start);
    if (eff.passes.finish) {
      FinishReport f = finish();
      if (round == 0) {
        rep.finish = f;
      } else {
        rep.finish.attempts += f.attempts;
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
      PolishReport p = polish();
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
  mean_min_quality(mesh_, options_.metric, &rep.mean_after, &rep.min_after);
  rep.invalid_after = count_invalid_elements(mesh_);
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

PolishReport Smoother::polish() {
  sync_host();
  positions_changed();
  if (surface_) return PolishReport{};  // the polish moves nodes in the plane
  const SmoothOptions eff = effective_options(options_);
  PolishReport p = polish_mean(mesh_, movable_,
                               options_.boundary.mode == BoundaryMode::Slide ? &slide_ : nullptr,
                               eff.metric, eff.sso.stretch, eff.passes.polish_pass);
  snapshot();
  return p;
}

std::vector<WorstElement> Smoother::explain_worst(size_t k) const {
  sync_host();
  std::vector<WorstElement> worst = explain_worst_elements(mesh_, movable_, options_.metric, k);
  if (surface_)
    for (WorstElement& w : worst)  // the node search behind ceilings works in the plane
      if (w.verdict == WorstVerdict::AtCeiling || w.verdict == WorstVerdict::SingleFreeNode) {
        w.verdict = WorstVerdict::SingleFreeNode;
        w.ceiling = -2;
        w.ceiling_exact = false;
        w.message = "a single free node (surface mesh: no ceiling computed)";
      }
  return worst;
}

void Smoother::snapshot() {
  if (!options_.keep_history) return;
  sync_host();
  history_.push_back(mesh_.points);
  history_cycles_.push_back(cycle_);
}

void Smoother::reset() {
  mesh_.points = original_points_;
  positions_changed();
  last_invalid_ = size_t(-1);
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

}  // namespace ms
