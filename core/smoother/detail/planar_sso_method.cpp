// The planar SSO cycle method (Algorithm 1, eq. 3-7) in cache-sized blocks
// (core/planar/detail/sso_blocks.h), with the validity guard (core/passes/guard.h) and, on a
// tangled mesh that stopped untangling, the node search.
#include <vector>

#include "core/detail/corner_scratch.h"
#include "core/detail/huge_pages.h"
#include "core/passes/guard.h"
#include "core/passes/node_search.h"
#include "core/planar/detail/sso_blocks.h"
#include "core/smoother/cycle_method.h"
#include "core/smoother/smoother.h"

namespace meshsmooth {

namespace {

// Puts node i at x in both position stores: the proposal and the mesh.
void place_node(Mesh& mesh, std::vector<Vec2>& proposal, size_t i, Vec2 x) {
  proposal[i] = x;
  mesh.points[i].x = x.x;
  mesh.points[i].y = x.y;
}

// The planar cycle's part of the shared guard: validity (strictly convex counter-clockwise), and
// a pulled node that slides goes back onto the boundary.
class PlanarGuard final : public GuardedCycle<Vec2> {
 public:
  PlanarGuard(Mesh& mesh, std::vector<Vec2>& proposal, const BoundarySlide& slide)
      : mesh_(mesh), proposal_(proposal), slide_(slide) {}
  bool accepts(size_t e) const override {
    const uint32_t* v = mesh_.element(e);
    const int n = mesh_.element_size(e);
    CornerScratch p;  // not zero-filled: the fill was most of a validity pass
    for (int i = 0; i < n; ++i) p[i] = xy(mesh_.points[v[i]]);
    return polygon_is_valid(p, n);
  }
  Vec2 constrain(size_t node, Vec2 x, Vec2) const override {
    return slide_.slides(node) ? slide_.project(node, x) : x;
  }
  void place(size_t node, Vec2 x) override { place_node(mesh_, proposal_, node, x); }

 private:
  Mesh& mesh_;
  std::vector<Vec2>& proposal_;
  const BoundarySlide& slide_;
};

// What the step knows of its proposal after the pass that checked it.
struct Checked {
  size_t invalid = 0;
  MeanMin summary;             ///< mean and minimum quality
  bool moves_measured = true;  ///< false once a node moved after the pass
};

class PlanarSso final : public CycleMethod {
 public:
  explicit PlanarSso(const Mesh& mesh) : blocks_(build_sso_blocks(mesh)) {}

  CycleReport step(SmootherState& s) override {
    CycleReport r;
    const SsoCycleParams params = sso_cycle_params(s.options);
    pack_positions(s.mesh);
    size_t invalid_before = 0;
    MoveSummary moves = propose(s, params, &invalid_before);
    prepared_ = false;
    // The guard protects validity; while the mesh is tangled it would freeze the very moves that
    // untangle it, so it only acts from the first valid state on.
    r.guarded = s.options.guard.enabled && invalid_before == 0;
    // The proposal checked (validity: valid_, and the report's quality), written into
    // mesh.points, and the next cycle computed from it, in one pass; the next cycle is kept if
    // the proposal stays as it is.
    Checked c;
    const SsoBlockedCycle ahead =
        sso_cycle_blocked(s.mesh, blocks_, params, s.movable, proposal_, block_buffers_, ahead_,
                          &s.slide, SsoBlockCheck{&valid_, &c.summary}, &s.mesh.points);
    c.invalid = ahead.invalid;
    if (r.guarded && c.invalid > 0) guard(s, params, r, c);
    if (!r.guarded && s.options.sso.variant == SsoVariant::Default) untangle(s, params, r, c);
    if (!c.moves_measured)
      moves = sso_block_moves(blocks_, s.movable, xy_, proposal_, block_buffers_);
    r.max_move = moves.max;
    r.mean_move = moves.count ? moves.sum / double(moves.count) : 0.0;
    r.mean_quality = c.summary.mean;
    r.min_quality = c.summary.min;
    r.invalid = c.invalid;
    // The cycle after is the one ahead_ holds unless a node moved after the pass computed it.
    prepared_ = c.moves_measured;
    prepared_params_ = params;
    ahead_moves_ = ahead.moves;
    invalid_now_ = c.invalid;
    std::swap(xy_, proposal_);  // the positions now are the ones proposed and kept
    return r;
  }

  bool has_finish() const override { return true; }
  FinishReport finish(SmootherState& s) override {
    const SmoothOptions& o = s.options;
    return finish_worst_elements(s.mesh, s.movable, any_slides(o.boundary) ? &s.slide : nullptr,
                                 o.metric, o.sso.stretch, o.passes.finish_pass);
  }
  bool keeps_best_state(const SmoothOptions& effective) const override {
    // The paper variant ends as eq. 3-7 leave it: keeping only valid states would be a guard.
    return effective.sso.variant == SsoVariant::Default;
  }
  std::string device_refusal(const SmoothOptions& effective) const override {
    if (effective.boundary.mode == BoundaryMode::Slide) return "boundary slide runs on the CPU";
    return effective.boundary.slide_edges.empty() ? "" : "curve slide runs on the CPU";
  }
  void constraints_changed(const SmoothOptions&, const Mesh&, std::vector<uint8_t>&) override {
    prepared_ = false;  // the cycle computed ahead moved nodes under the old constraints
  }
  void positions_changed() override { prepared_ = xy_synced_ = false; }
  void restarted() override {
    positions_changed();
    last_invalid_ = kNone;  // the untangling progress measure belongs to the old state
  }
  void release_buffers() override {
    positions_changed();
    block_buffers_ = SsoBlockBuffers();
    std::vector<Vec2>().swap(xy_);
    std::vector<Vec2>().swap(proposal_);
    std::vector<Vec2>().swap(ahead_);
    std::vector<uint8_t>().swap(valid_);
    guard_buffers_ = GuardBuffers();
  }

 private:
  static constexpr size_t kNone = size_t(-1);

  // Three packed position arrays: xy_ (now), proposal_ (this cycle's result) and ahead_ (the
  // cycle after, computed while the proposal was checked); mesh.points gets every change too,
  // so it is always current.
  void pack_positions(const Mesh& mesh) {
    if (xy_synced_) return;
    const long nn = long(mesh.num_nodes());
    // The step's node arrays on huge pages: first touching 4 KiB pages cost the first step of a
    // million-element mesh tens of milliseconds (core/detail/huge_pages.h).
    for (std::vector<Vec2>* v : {&xy_, &proposal_, &ahead_}) reserve_on_huge_pages(*v, size_t(nn));
    reserve_on_huge_pages(valid_, mesh.num_elements());
    xy_.resize(size_t(nn));
#pragma omp parallel for schedule(static) if (nn >= kParallelMinItems)
    for (long i = 0; i < nn; ++i) xy_[size_t(i)] = xy(mesh.points[size_t(i)]);
    xy_synced_ = true;
  }

  // The proposal (eq. 3-7 from the positions now) into proposal_: computed by the last step when
  // nothing changed since, else now, with the check of the positions now for free. Returns its
  // moves; *invalid_before gets the invalid elements of the positions now.
  MoveSummary propose(SmootherState& s, const SsoCycleParams& params, size_t* invalid_before) {
    if (prepared_ && prepared_params_ == params) {
      std::swap(proposal_, ahead_);
      *invalid_before = invalid_now_;
      return ahead_moves_;
    }
    const SsoBlockedCycle now =
        sso_cycle_blocked(s.mesh, blocks_, params, s.movable, xy_, block_buffers_, proposal_,
                          &s.slide, SsoBlockCheck{&valid_, nullptr});
    *invalid_before = now.invalid;
    return now.moves;
  }

  // The shared guard on the proposal; the pulled-back positions are measured again for the
  // report (one pass in all, however many rounds the guard took).
  void guard(SmootherState& s, const SsoCycleParams& params, CycleReport& r, Checked& c) {
    PlanarGuard part(s.mesh, proposal_, s.slide);
    const GuardReport g = pull_back_rejected(s.mesh, s.movable, xy_, proposal_, valid_, c.invalid,
                                             s.options.guard.partial_rounds, part, guard_buffers_);
    r.guard_rounds = g.rounds;
    r.nodes_reset = g.nodes_reset;
    c.invalid = g.rejected;
    if (g.rounds > 0) {
      c.moves_measured = false;
      c.invalid = sso_check_positions(s.mesh, params.metric, &proposal_, valid_, c.summary);
    }
  }

  // Tangled and no longer untangling by cycles alone (the count of invalid elements did not
  // drop): each free node of an invalid element, one at a time in index order, goes to the place
  // that maximises the minimum quality of its elements. Quality is signed, so this pushes
  // inverted and non-convex elements towards valid; a move is taken only if that minimum rises.
  void untangle(SmootherState& s, const SsoCycleParams& params, CycleReport& r, Checked& c) {
    if (c.invalid > 0 && c.invalid >= last_invalid_ && search_tangled_nodes(s, r) > 0) {
      c.moves_measured = false;
      c.invalid = sso_check_positions(s.mesh, params.metric, &proposal_, valid_, c.summary);
    }
    last_invalid_ = c.invalid;
  }

  // The node search of untangle(); returns the nodes it moved.
  size_t search_tangled_nodes(SmootherState& s, CycleReport& r) {
    Mesh& mesh = s.mesh;
    std::vector<uint8_t> touch(mesh.num_nodes(), 0);
    for (size_t e = 0; e < mesh.num_elements(); ++e)
      if (!valid_[e]) {
        const uint32_t* v = mesh.element(e);
        for (int k = 0; k < mesh.element_size(e); ++k) touch[v[k]] = s.movable[v[k]];
      }
    for (size_t i = 0; i < mesh.num_nodes(); ++i) {
      if (!touch[i] || s.slide.slides(i)) continue;
      const Vec2 x = xy(mesh.points[i]);
      const double q0 = node_min_quality(mesh, uint32_t(i), x, Metric::MeanRatio);
      const NodeSearchResult b = best_position_for_node(mesh, uint32_t(i), Metric::MeanRatio);
      if (b.min_quality > q0) {
        place_node(mesh, proposal_, i, b.position);
        r.nodes_untangled++;
      }
    }
    return r.nodes_untangled;
  }

  SsoBlocks blocks_;  ///< the planar cycle's blocks of elements (connectivity only)
  SsoBlockBuffers block_buffers_;
  std::vector<Vec2> xy_;  ///< the positions now, packed (with xy_synced_: equal to the mesh's)
  bool xy_synced_ = false;
  std::vector<Vec2> proposal_;
  /// The cycle after the current positions, computed by the last step while it checked them
  /// (prepared_: still valid; under prepared_params_, with its moves ahead_moves_ and
  /// invalid_now_ the invalid elements of the positions now).
  std::vector<Vec2> ahead_;
  bool prepared_ = false;
  SsoCycleParams prepared_params_;
  MoveSummary ahead_moves_;
  size_t invalid_now_ = 0;
  std::vector<uint8_t> valid_;  ///< per element, of the proposal
  GuardBuffers guard_buffers_;
  size_t last_invalid_ = kNone;  ///< invalid count after the last tangled default-variant cycle
};

}  // namespace

std::unique_ptr<CycleMethod> make_planar_sso(const Mesh& mesh) {
  return std::make_unique<PlanarSso>(mesh);
}

}  // namespace meshsmooth
