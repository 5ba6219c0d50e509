#include "core/passes/polish.h"

#include <algorithm>
#include <chrono>

#include "core/detail/corner_scratch.h"
#include "core/passes/node_search.h"
#include "core/planar/detail/sso_triangle.h"
#include "core/planar/sso.h"
#include "core/quality/stats.h"

namespace ms {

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

// The polish as a Gauss-Seidel sweep over the free nodes: each node tries six candidates (its
// eq. 7 update with equal weights, its edge-neighbour mean, each halfway and three times as far)
// and keeps the one that raises the sum of its elements' qualities most without pushing an
// element below the floor or out of validity.
class Polish {
 public:
  Polish(Mesh& mesh, const std::vector<uint8_t>& movable, const BoundarySlide* slide, Metric metric,
         double stretch, const PolishOptions& options, double min_before)
      : mesh_(mesh),
        movable_(movable),
        slide_(slide),
        metric_(metric),
        stretch_(stretch),
        floor_(min_before),
        protect_(min_before + options.protect_band),
        triangle_kernel_(metric == Metric::Auto || metric == Metric::RadiusRatio),
        q_(mesh.num_elements()),
        changed_(mesh.num_nodes(), 1),
        tried_(mesh.num_nodes(), 0) {
    // Current quality of every element, updated when a node moves: a candidate is compared
    // against these instead of re-evaluating the node's elements at the old position.
    for (size_t e = 0; e < q_.size(); ++e) q_[e] = element_quality(mesh, e, metric);
  }

  // One sweep over the nodes; returns the moves made.
  size_t sweep() {
    size_t moves = 0;
    for (uint32_t i = 0; i < mesh_.num_nodes(); ++i) {
      // A node's candidates and their scores depend only on the corners of its elements. A node
      // that found no better candidate, and none of whose element corners moved since, finds none
      // again: skip it (changed_[i]: stamp of the last move in i's elements; tried_[i]: when i
      // was last tried). Identical results, most nodes skipped in later sweeps.
      if (!movable_[i] || changed_[i] <= tried_[i]) continue;
      const uint32_t begin = mesh_.node_elem_offsets[i], end = mesh_.node_elem_offsets[i + 1];
      if (begin == end) continue;
      tried_[i] = stamp_;
      Vec2 best_x;
      if (best_candidate(i, begin, end, &best_x)) {
        move(i, begin, end, best_x);
        ++moves;
      }
    }
    return moves;
  }

 private:
  // The node's eq. 7 update with equal weights (sso) and its edge-neighbour mean (ring).
  void targets(uint32_t i, uint32_t begin, uint32_t end, Vec2* sso, Vec2* ring) {
    *sso = Vec2{};
    *ring = Vec2{};
    int ring_count = 0;
    for (uint32_t j = begin; j < end; ++j) {
      const uint32_t e = mesh_.node_elems[j];
      const uint32_t* v = mesh_.element(e);
      const int n = mesh_.element_size(e);
      int local = 0;
      for (int k = 0; k < n; ++k) {
        corners_[k] = xy(mesh_.points[v[k]]);
        if (v[k] == i) local = k;
      }
      if (n == 3 && triangle_kernel_) {  // bit-identical to sso_deform, a third of its cost
        double q_before = 0;
        sso_deform_triangle(corners_, stretch_, shrunk_, &q_before, nullptr);
      } else {
        sso_deform(corners_, n, metric_, metric_, stretch_, shrunk_);
      }
      *sso += shrunk_[local];
      *ring += corners_[(local + 1) % n];
      *ring += corners_[(local + n - 1) % n];
      ring_count += 2;
    }
    *sso = (1.0 / double(end - begin)) * *sso;
    *ring = (1.0 / ring_count) * *ring;
  }

  // The winning candidate of node i, if one raises its elements' quality sum.
  bool best_candidate(uint32_t i, uint32_t begin, uint32_t end, Vec2* best_x) {
    const Vec2 x = xy(mesh_.points[i]);
    Vec2 sso, ring;
    targets(i, begin, end, &sso, &ring);
    // Also three times as far (over-relaxation, as in SOR): a Gauss-Seidel node update creeps
    // towards the optimum in ever smaller steps (docs/tuning.md, Polish).
    const Vec2 candidates[6] = {
        sso, ring, 0.5 * (x + sso), 0.5 * (x + ring), x + 3.0 * (sso - x), x + 3.0 * (ring - x)};
    double base = 0;
    for (uint32_t j = begin; j < end; ++j) base += q_[mesh_.node_elems[j]];
    double best = base;
    *best_x = x;
    for (Vec2 c : candidates) {
      if (slide_ && slide_->slides(i)) c = slide_->project(i, c);
      double sum = 0;
      if (scores(i, begin, end, c, &sum) && sum > best && wins(i, begin, end, c)) {
        best = sum;
        *best_x = c;
        best_q_ = trial_;
      }
    }
    return best > base;
  }

  // The node's elements with node i at c into trial_ and their sum; false when an element would
  // fall below the floor or out of validity. Validity is tested last, and only for a candidate
  // that could win: most lose on the sum, and the validity test costs as much as the quality.
  bool scores(uint32_t i, uint32_t begin, uint32_t end, Vec2 c, double* sum) {
    bool ok = true;
    trial_.clear();
    for (uint32_t j = begin; j < end && ok; ++j) {
      const uint32_t e = mesh_.node_elems[j];
      const double qe = element_quality_with(mesh_, e, i, c, metric_);
      // Elements near the minimum may only improve; the others may give way down to the band.
      // A floor at the mesh minimum alone let the sum trade elements just above it away.
      ok = qe >= floor_ && qe >= std::min(q_[e], protect_);
      *sum += qe;
      trial_.push_back(qe);
    }
    return ok;
  }

  // scores() passed and the sum wins only if every element stays valid too.
  bool wins(uint32_t i, uint32_t begin, uint32_t end, Vec2 c) const {
    for (uint32_t j = begin; j < end; ++j)
      if (!valid_with(mesh_, mesh_.node_elems[j], i, c)) return false;
    return true;
  }

  void move(uint32_t i, uint32_t begin, uint32_t end, Vec2 to) {
    mesh_.points[i].x = to.x;
    mesh_.points[i].y = to.y;
    ++stamp_;
    for (uint32_t j = begin; j < end; ++j) {
      const uint32_t e = mesh_.node_elems[j];
      q_[e] = best_q_[j - begin];
      const uint32_t* v = mesh_.element(e);
      for (int k = 0; k < mesh_.element_size(e); ++k) changed_[v[k]] = stamp_;
    }
  }

  Mesh& mesh_;
  const std::vector<uint8_t>& movable_;
  const BoundarySlide* slide_;
  Metric metric_;
  double stretch_;
  double floor_, protect_;
  bool triangle_kernel_;
  std::vector<double> q_;
  std::vector<uint64_t> changed_, tried_;
  uint64_t stamp_ = 1;
  CornerScratch corners_, shrunk_;
  std::vector<double> trial_, best_q_;
};

}  // namespace

PolishReport polish_mean(Mesh& mesh, const std::vector<uint8_t>& movable,
                         const BoundarySlide* slide, Metric metric, double stretch,
                         const PolishOptions& options) {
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
    // Every move kept every element valid: only the mean and minimum need measuring.
    mean_and_min(element_qualities(mesh, metric), &r.mean_after, &r.min_after);
    if (r.mean_after - previous_mean < options.tol) break;
    previous_mean = r.mean_after;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace ms
