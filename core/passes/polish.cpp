#include "core/passes/polish.h"

#include <algorithm>
#include <chrono>

#include "core/detail/corner_scratch.h"
#include "core/detail/threads.h"
#include "core/mesh/node_colouring.h"
#include "core/passes/node_search.h"
#include "core/planar/detail/sso_triangle.h"
#include "core/planar/sso.h"
#include "core/quality/stats.h"

namespace meshsmooth {

namespace {

bool valid_with(const Mesh& mesh, size_t e, uint32_t node, Vec2 at) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  CornerScratch p;
  for (int i = 0; i < n; ++i) p[i] = v[i] == node ? at : xy(mesh.points[v[i]]);
  return polygon_is_valid(p, n);
}

void mean_min(const Mesh& mesh, Metric metric, double* mean, double* mn, bool* valid) {
  double s = 0, m = 2.0;
  *valid = true;
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const double q = element_quality(mesh, e, metric);
    s += q;
    m = std::min(m, q);
    const uint32_t* v = mesh.element(e);
    *valid = *valid && valid_with(mesh, e, v[0], xy(mesh.points[v[0]]));
  }
  *mean = s / double(mesh.num_elements());
  *mn = m;
}

// Below this many nodes in a class, the class runs on one thread (the team costs more).
constexpr size_t kParallelMin = 2048;

// The polish as Gauss-Seidel sweeps over the free nodes, one class of the node colouring
// (core/mesh/node_colouring.h) at a time and the nodes of a class in parallel: each node tries
// up to seven candidates (its eq. 7 update with equal weights and its edge-neighbour mean, each
// also halfway; the eq. 7 update three times as far; its own last move repeated once and twice)
// and keeps the one that raises the sum of its elements' qualities most
// without pushing an element below the floor or out of validity. Nodes of one class share no
// element, so a node's candidates, its scores and what it writes (its position, its elements'
// qualities) are the same whichever thread runs it and whenever.
class Polish {
 public:
  Polish(Mesh& mesh, const std::vector<uint8_t>& movable, const BoundarySlide* slide, Metric metric,
         double stretch, const PolishOptions& options, double min_before)
      : mesh_(mesh),
        slide_(slide),
        metric_(metric),
        stretch_(stretch),
        floor_(min_before),
        protect_(min_before + options.protect_band),
        triangle_kernel_(metric == Metric::Auto || metric == Metric::RadiusRatio),
        q_(mesh.num_elements()),
        moved_at_(mesh.num_nodes(), 1),
        tried_at_(mesh.num_nodes(), 0),
        last_move_(mesh.num_nodes()),
        scratch_(size_t(detail::max_threads())) {
    // Current quality of every element, updated when a node moves: a candidate is compared
    // against these instead of re-evaluating the node's elements at the old position.
    for (size_t e = 0; e < q_.size(); ++e) q_[e] = element_quality(mesh, e, metric);
    std::vector<uint8_t> active(mesh.num_nodes(), 0);
    for (uint32_t i = 0; i < mesh.num_nodes(); ++i)
      active[i] = movable[i] && mesh.node_elem_offsets[i + 1] > mesh.node_elem_offsets[i];
    classes_ = colour_nodes(mesh, active);
  }

  // One sweep over the nodes, class by class; returns the moves made.
  size_t sweep() {
    size_t moves = 0;
    for (size_t c = 0; c < classes_.num_classes(); ++c) {
      // Stamps: a class's tries get an even stamp, its moves the odd one after it, so a node's
      // own move and every move around it after its try are newer than the try.
      stamp_ += 2;
      const long begin = long(classes_.offsets[c]), end = long(classes_.offsets[c + 1]);
#pragma omp parallel for schedule(dynamic, 512) reduction(+ : moves) if (end - begin >= long(kParallelMin))
      for (long k = begin; k < end; ++k) moves += try_node(classes_.nodes[size_t(k)]);
    }
    return moves;
  }

  // Every element's current quality.
  const std::vector<double>& qualities() const {
    return q_;
  }

 private:
  struct Scratch {
    CornerScratch corners, shrunk;
    std::vector<double> trial, best_q;
  };

  // Tries node i; 1 when it moved. A node none of whose element corners moved since it last found
  // no better candidate finds none again: skipped (identical results, most nodes skipped in
  // later sweeps).
  size_t try_node(uint32_t i) {
    const uint32_t begin = mesh_.node_elem_offsets[i], end = mesh_.node_elem_offsets[i + 1];
    if (!changed_since_tried(i, begin, end)) return 0;
    tried_at_[i] = stamp_;
    Scratch& s = scratch_[size_t(detail::thread_index())];
    Vec2 best_x;
    if (!best_candidate(i, begin, end, s, &best_x)) return 0;
    move(i, begin, end, best_x, s);
    return 1;
  }

  bool changed_since_tried(uint32_t i, uint32_t begin, uint32_t end) const {
    for (uint32_t j = begin; j < end; ++j) {
      const uint32_t e = mesh_.node_elems[j];
      const uint32_t* v = mesh_.element(e);
      for (int k = 0; k < mesh_.element_size(e); ++k)
        if (moved_at_[v[k]] > tried_at_[i]) return true;
    }
    return false;
  }

  // The node's eq. 7 update with equal weights (sso) and its edge-neighbour mean (ring).
  void targets(uint32_t i, uint32_t begin, uint32_t end, Scratch& s, Vec2* sso, Vec2* ring) const {
    *sso = Vec2{};
    *ring = Vec2{};
    int ring_count = 0;
    for (uint32_t j = begin; j < end; ++j) {
      const uint32_t e = mesh_.node_elems[j];
      const uint32_t* v = mesh_.element(e);
      const int n = mesh_.element_size(e);
      int local = 0;
      for (int k = 0; k < n; ++k) {
        s.corners[k] = xy(mesh_.points[v[k]]);
        if (v[k] == i) local = k;
      }
      if (n == 3 && triangle_kernel_) {  // bit-identical to sso_deform, a third of its cost
        double q_before = 0;
        sso_deform_triangle(s.corners, stretch_, s.shrunk, &q_before, nullptr);
      } else {
        sso_deform(s.corners, n, metric_, metric_, stretch_, s.shrunk);
      }
      *sso += s.shrunk[local];
      *ring += s.corners[(local + 1) % n];
      *ring += s.corners[(local + n - 1) % n];
      ring_count += 2;
    }
    *sso = (1.0 / double(end - begin)) * *sso;
    *ring = (1.0 / ring_count) * *ring;
  }

  // The winning candidate of node i, if one raises its elements' quality sum.
  bool best_candidate(uint32_t i, uint32_t begin, uint32_t end, Scratch& s, Vec2* best_x) const {
    const Vec2 x = xy(mesh_.points[i]);
    Vec2 sso, ring;
    targets(i, begin, end, s, &sso, &ring);
    // Also three times as far (over-relaxation, as in SOR), and the node's last move again, once
    // and twice (momentum): a Gauss-Seidel node update creeps towards the optimum in ever smaller
    // steps, mostly in the direction it last went (docs/tuning.md, Polish).
    const Vec2 d = last_move_[i];
    const Vec2 candidates[7] = {
        sso, ring, 0.5 * (x + sso), 0.5 * (x + ring), x + 3.0 * (sso - x), x + d, x + 2.0 * d};
    const int count = d.x == 0 && d.y == 0 ? 5 : 7;  // never moved: no momentum to follow
    double base = 0;
    for (uint32_t j = begin; j < end; ++j) base += q_[mesh_.node_elems[j]];
    double best = base;
    *best_x = x;
    for (int k = 0; k < count; ++k) {
      Vec2 c = candidates[k];
      if (slide_ && slide_->slides(i)) c = slide_->project(i, c);
      double sum = 0;
      if (scores(i, begin, end, c, s, &sum) && sum > best && wins(i, begin, end, c)) {
        best = sum;
        *best_x = c;
        s.best_q = s.trial;
      }
    }
    return best > base;
  }

  // The node's elements with node i at c into s.trial and their sum; false when an element would
  // fall below the floor or out of validity. Validity is tested last, and only for a candidate
  // that could win: most lose on the sum, and the validity test costs as much as the quality.
  bool scores(uint32_t i, uint32_t begin, uint32_t end, Vec2 c, Scratch& s, double* sum) const {
    bool ok = true;
    s.trial.clear();
    for (uint32_t j = begin; j < end && ok; ++j) {
      const uint32_t e = mesh_.node_elems[j];
      const double qe = element_quality_with(mesh_, e, i, c, metric_);
      // Elements near the minimum may only improve; the others may give way down to the band.
      // A floor at the mesh minimum alone let the sum trade elements just above it away.
      ok = qe >= floor_ && qe >= std::min(q_[e], protect_);
      *sum += qe;
      s.trial.push_back(qe);
    }
    return ok;
  }

  // scores() passed and the sum wins only if every element stays valid too.
  bool wins(uint32_t i, uint32_t begin, uint32_t end, Vec2 c) const {
    for (uint32_t j = begin; j < end; ++j)
      if (!valid_with(mesh_, mesh_.node_elems[j], i, c)) return false;
    return true;
  }

  void move(uint32_t i, uint32_t begin, uint32_t end, Vec2 to, const Scratch& s) {
    last_move_[i] = to - xy(mesh_.points[i]);
    mesh_.points[i].x = to.x;
    mesh_.points[i].y = to.y;
    moved_at_[i] = stamp_ + 1;
    for (uint32_t j = begin; j < end; ++j) q_[mesh_.node_elems[j]] = s.best_q[j - begin];
  }

  Mesh& mesh_;
  const BoundarySlide* slide_;
  Metric metric_;
  double stretch_;
  double floor_, protect_;
  bool triangle_kernel_;
  std::vector<double> q_;
  NodeColouring classes_;
  // moved_at_[i]: stamp of node i's last move; tried_at_[i]: of its last try. Each written only
  // by the thread that runs node i.
  std::vector<uint64_t> moved_at_, tried_at_;
  std::vector<Vec2> last_move_;  ///< each node's last move in this polish (zero before the first)
  uint64_t stamp_ = 2;
  std::vector<Scratch> scratch_;  ///< one per thread
};

}  // namespace

PolishReport polish_mean(Mesh& mesh, const std::vector<uint8_t>& movable,
                         const BoundarySlide* slide, Metric metric, double stretch,
                         const PolishOptions& options, const SweepCallback& on_sweep) {
  const auto t0 = std::chrono::steady_clock::now();
  PolishReport r;
  bool valid = true;
  mean_min(mesh, metric, &r.mean_before, &r.min_before, &valid);
  r.mean_after = r.mean_before;
  r.min_after = r.min_before;
  if (!valid) return r;
  Polish polish(mesh, movable, slide, metric, stretch, options, r.min_before);
  double previous_mean = r.mean_before;
  for (int sweep = 0; sweep < options.max_sweeps; ++sweep) {
    r.sweeps++;
    r.moves += polish.sweep();
    // Every move kept every element valid, and the polish keeps every element's quality.
    mean_and_min(polish.qualities(), &r.mean_after, &r.min_after);
    if (on_sweep) on_sweep(r.sweeps);
    if (r.mean_after - previous_mean < options.tol) break;
    previous_mean = r.mean_after;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace meshsmooth
