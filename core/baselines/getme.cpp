#include "core/baselines/getme.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/baselines/laplace.h"
#include "core/detail/corner_scratch.h"
#include "core/detail/min_tree.h"
#include "core/quality/quality.h"

namespace meshsmooth {

double getme_default_theta(int n) {
  // The base angles of [34] for the generalised transformation: pi/4 for triangles, pi/6 for
  // quadrilaterals, pi/n for larger polygons.
  if (n == 3) return kPi / 4;
  if (n == 4) return kPi / 6;
  return kPi / double(n);
}

void getme_transform_polygon(const Vec2* in, int n, Vec2* out, const GetmeTransformParams& params) {
  // The generalised GETMe transformation [34] is the composition of two circulant steps, each
  // erecting similar triangles with base angle theta on the polygon's sides: with the complex
  // weight w = lambda + i (1 - lambda) tan(theta),
  //   step 1: a_k = w z_{k-1} + (1 - w) z_k          (a clockwise turn, as the paper's eq. (1)),
  //   step 2: z'_k = (1 - conj(w)) a_k + conj(w) a_{k+1}   (the counter-clockwise turn of eq. (2)
  //           that cancels the rotation).
  // Expanding gives the real form used here, a Hermitian circulant map:
  //   z'_k = c1 R(z_{k+1} - z_{k-1}) + c2 (z_{k-1} + z_{k+1}) + c3 z_k,  R = multiplication by -i,
  //   c1 = Im w = (1 - lambda) tan(theta),
  //   c2 = Re w - |w|^2 = lambda (1 - lambda) - c1^2,
  //   c3 = 1 - 2 c2 (the coefficients sum to 1, so the centroid is kept).
  // At lambda = 0 this is exactly the paper's triangle transformation, eqs. (1)-(2) with
  // w = i tan(theta): z'_k = tan(theta) R(z_{k+1} - z_{k-1}) - tan^2(theta) (z_{k-1} + z_{k+1})
  // + (1 + 2 tan^2(theta)) z_k. The eigenvalue of the regular counter-clockwise n-gon's Fourier
  // mode is |(1 - w) + w e^{-2 pi i / n}|^2 > 0, the largest of all modes for these parameters,
  // so repeated application regularises a counter-clockwise polygon.
  const double theta = params.theta > 0 ? params.theta : getme_default_theta(n);
  const double lambda = params.lambda;
  const double c1 = (1 - lambda) * std::tan(theta);
  const double c2 = lambda * (1 - lambda) - c1 * c1;
  const double c3 = 1 - 2 * c2;
  // Work relative to the centroid so that rounding does not depend on where the polygon lies.
  Vec2 c{};
  for (int k = 0; k < n; ++k) c += in[k];
  c = (1.0 / n) * c;
  for (int k = 0; k < n; ++k) {
    const Vec2 prev = in[(k + n - 1) % n] - c, next = in[(k + 1) % n] - c, self = in[k] - c;
    const Vec2 d = next - prev;
    const Vec2 r{d.y, -d.x};  // R(x, y) = (y, -x)
    out[k] = c + (c1 * r + c2 * (prev + next) + c3 * self);
  }
}

namespace {

double perimeter(const Vec2* p, int n) {
  double s = 0;
  for (int k = 0; k < n; ++k) s += norm(p[(k + 1) % n] - p[k]);
  return s;
}

}  // namespace

void getme_transform_element(const Vec2* in, int n, Vec2* out, const GetmeTransformParams& params) {
  getme_transform_polygon(in, n, out, params);
  Vec2 c{};
  for (int k = 0; k < n; ++k) c += in[k];
  c = (1.0 / n) * c;
  const double p_in = perimeter(in, n), p_out = perimeter(out, n);
  if (!(p_out > 0) || !std::isfinite(p_out)) {
    std::copy(in, in + n, out);
    return;
  }
  // Scale about the original centroid to the original perimeter ([33], and paper section 2).
  const double s = p_in / p_out;
  for (int k = 0; k < n; ++k) out[k] = c + s * (out[k] - c);
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void check_planar(const Mesh& mesh, const char* who) {
  if (mesh.dim != 2)
    throw std::invalid_argument(std::string(who) + ": planar meshes only (mesh.dim == 2)");
  const size_t nn = mesh.num_nodes();
  if (mesh.node_elem_offsets.size() != nn + 1 || mesh.boundary.size() != nn ||
      mesh.pinned.size() != nn)
    throw std::invalid_argument(std::string(who) + ": topology not built (call build_topology)");
}

double mean_ratio_of(const Mesh& mesh, size_t e) {
  return element_quality(mesh, e, Metric::MeanRatio);
}

void load_corners(const Mesh& mesh, size_t e, Vec2* p) {
  const uint32_t* v = mesh.element(e);
  for (int k = 0; k < mesh.element_size(e); ++k) p[k] = xy(mesh.points[v[k]]);
}

int corner_of(const Mesh& mesh, size_t e, uint32_t node) {
  const uint32_t* v = mesh.element(e);
  for (int k = 0; k < mesh.element_size(e); ++k)
    if (v[k] == node) return k;
  return -1;
}

struct QualityStats {
  double mean = 0, min = 0;
  size_t invalid = 0;
};

QualityStats mean_ratio_stats(const Mesh& mesh, std::vector<double>* per_element = nullptr) {
  QualityStats s;
  const size_t ne = mesh.num_elements();
  if (per_element) per_element->resize(ne);
  double sum = 0, qmin = 2.0;
  for (size_t e = 0; e < ne; ++e) {
    const double q = mean_ratio_of(mesh, e);
    if (per_element) (*per_element)[e] = q;
    sum += q;
    qmin = std::min(qmin, q);
    if (!(q > 0)) ++s.invalid;
  }
  s.mean = ne ? sum / double(ne) : 0.0;
  s.min = ne ? qmin : 0.0;
  return s;
}

void copy_xy(const std::vector<Vec2>& from, Mesh& mesh) {
  for (size_t i = 0; i < mesh.num_nodes(); ++i) {
    mesh.points[i].x = from[i].x;
    mesh.points[i].y = from[i].y;
  }
}

std::vector<Vec2> snapshot_xy(const Mesh& mesh) {
  std::vector<Vec2> s(mesh.num_nodes());
  for (size_t i = 0; i < mesh.num_nodes(); ++i) s[i] = xy(mesh.points[i]);
  return s;
}

}  // namespace

GetmeCycleReport getme_simultaneous_cycle(Mesh& mesh, const GetmeSimultaneousOptions& options) {
  check_planar(mesh, "getme_simultaneous_cycle");
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();

  // Per element: quality before, weight, transformed corners into a per-corner buffer.
  std::vector<double> q_before(ne), weight(ne);
  std::vector<Vec2> transformed(mesh.elem_nodes.size());
  CornerScratch local;
  for (size_t e = 0; e < ne; ++e) {
    const int n = mesh.element_size(e);
    load_corners(mesh, e, local);
    q_before[e] = mean_ratio(local, n);
    weight[e] = std::pow(std::max(0.0, 1.0 - q_before[e]), options.eta);
    getme_transform_element(local, n, transformed.data() + mesh.elem_offsets[e], options.transform);
  }

  // Per node: weighted mean of its transformed copies, gathered in CSR order.
  const std::vector<Vec2> previous = snapshot_xy(mesh);
  std::vector<uint8_t> moved(nn, 0);
  for (size_t i = 0; i < nn; ++i) {
    if (!is_free_node(mesh, i)) continue;
    Vec2 sum{};
    double wsum = 0;
    for (uint32_t k = mesh.node_elem_offsets[i]; k < mesh.node_elem_offsets[i + 1]; ++k) {
      const uint32_t e = mesh.node_elems[k];
      const int c = corner_of(mesh, e, uint32_t(i));
      sum += weight[e] * transformed[mesh.elem_offsets[e] + uint32_t(c)];
      wsum += weight[e];
    }
    if (!(wsum > 0)) continue;  // all incident elements regular under eta > 0: stay put
    const Vec2 x = (1.0 / wsum) * sum;
    if (x.x == previous[i].x && x.y == previous[i].y) continue;
    mesh.points[i].x = x.x;
    mesh.points[i].y = x.y;
    moved[i] = 1;
  }

  // Guard: reset the nodes of elements turned invalid, until none is left. Each pass first marks
  // from the current state, then resets, so the result is independent of element order.
  GetmeCycleReport report;
  std::vector<uint32_t> candidates(ne), flagged, reset_nodes;
  for (size_t e = 0; e < ne; ++e) candidates[e] = uint32_t(e);
  std::vector<uint32_t> stamp(ne, 0);
  uint32_t pass = 0;
  while (!candidates.empty()) {
    flagged.clear();
    for (uint32_t e : candidates)
      if (q_before[e] > 0 && !(mean_ratio_of(mesh, e) > 0)) flagged.push_back(e);
    if (flagged.empty()) break;
    ++pass;
    reset_nodes.clear();
    for (uint32_t e : flagged) {
      const uint32_t* v = mesh.element(e);
      for (int k = 0; k < mesh.element_size(e); ++k) {
        if (!moved[v[k]]) continue;
        moved[v[k]] = 0;
        mesh.points[v[k]].x = previous[v[k]].x;
        mesh.points[v[k]].y = previous[v[k]].y;
        reset_nodes.push_back(v[k]);
      }
    }
    report.nodes_reset += reset_nodes.size();
    // Only elements around nodes just reset can have changed.
    candidates.clear();
    for (uint32_t i : reset_nodes)
      for (uint32_t k = mesh.node_elem_offsets[i]; k < mesh.node_elem_offsets[i + 1]; ++k) {
        const uint32_t e = mesh.node_elems[k];
        if (stamp[e] == pass) continue;
        stamp[e] = pass;
        candidates.push_back(e);
      }
  }
  report.guard_passes = int(pass);

  double move_sum = 0;
  size_t free_nodes = 0;
  for (size_t i = 0; i < nn; ++i) {
    if (!is_free_node(mesh, i)) continue;
    ++free_nodes;
    if (!moved[i]) continue;
    const double d = norm(xy(mesh.points[i]) - previous[i]);
    ++report.nodes_moved;
    move_sum += d;
    report.max_move = std::max(report.max_move, d);
  }
  report.mean_move = free_nodes ? move_sum / double(free_nodes) : 0.0;
  const QualityStats after = mean_ratio_stats(mesh);
  report.mean_quality = after.mean;
  report.min_quality = after.min;
  report.invalid_elements = after.invalid;
  return report;
}

GetmeResult getme_simultaneous(Mesh& mesh, const GetmeSimultaneousOptions& options) {
  check_planar(mesh, "getme_simultaneous");
  const auto t0 = Clock::now();
  GetmeResult result;
  const QualityStats before = mean_ratio_stats(mesh);
  result.mean_before = before.mean;
  result.min_before = before.min;

  std::vector<Vec2> best = snapshot_xy(mesh);
  QualityStats best_stats = before;
  double last_mean = before.mean;
  for (int cycle = 0; cycle < options.max_cycles; ++cycle) {
    const GetmeCycleReport r = getme_simultaneous_cycle(mesh, options);
    ++result.cycles;
    result.nodes_reset += r.nodes_reset;
    const bool better =
        r.invalid_elements < best_stats.invalid ||
        (r.invalid_elements == best_stats.invalid && r.mean_quality > best_stats.mean);
    if (better) {
      best = snapshot_xy(mesh);
      best_stats = {r.mean_quality, r.min_quality, r.invalid_elements};
    }
    const double gain = r.mean_quality - last_mean;
    last_mean = r.mean_quality;
    if (!(gain >= options.tol)) break;
  }
  copy_xy(best, mesh);
  result.mean_after = best_stats.mean;
  result.min_after = best_stats.min;
  result.invalid_after = best_stats.invalid;
  result.seconds = seconds_since(t0);
  return result;
}

namespace {

// The sequential GETMe relaxation: the worst element of a min-heap is transformed, its free nodes
// move by rho towards the transformed element, and the move is undone (the element set aside
// until a neighbour moves) if it makes a valid element invalid. The state with the best minimum at
// a round's end is kept as an undo log: the position each node had at the last best state,
// recorded when the node first moves after it, so a round costs O(moves), not O(nodes).
class GetmeSequential {
 public:
  GetmeSequential(Mesh& mesh, const GetmeSequentialOptions& options, std::vector<double> q,
                  double min_before)
      : mesh_(mesh),
        options_(options),
        q_(std::move(q)),
        qmin_(q_),
        version_(mesh.num_elements(), 0),
        set_aside_(mesh.num_elements(), 0),
        stamp_(mesh.num_elements(), 0),
        best_min_(min_before),
        saved_(mesh.num_nodes()),
        dirty_(mesh.num_nodes(), 0) {
    // Elements with at least one free node are the only ones a step can change.
    for (size_t e = 0; e < mesh.num_elements(); ++e) {
      const uint32_t* v = mesh.element(e);
      bool movable = false;
      for (int k = 0; k < mesh.element_size(e); ++k) movable |= is_free_node(mesh, v[k]);
      if (movable) heap_.push({q_[e], uint32_t(e), 0});
    }
  }

  void run(GetmeResult& result) {
    while (rounds_no_gain_ < options_.rounds_without_gain && result.steps < options_.max_steps &&
           !exhausted_) {
      for (int s = 0; s < options_.steps_per_round && result.steps < options_.max_steps; ++s) {
        uint32_t e;
        if (!pop_worst(&e)) {
          exhausted_ = true;
          break;
        }
        ++result.steps;
        if (step(e)) ++result.steps_accepted;
      }
      ++result.rounds;
      end_round();
    }
    restore_best();
  }

 private:
  // Min-heap on (quality, element) with lazy deletion: an entry is current only if its version
  // matches the element's; set-aside elements are re-queued when one of their nodes moves.
  struct Entry {
    double q;
    uint32_t e;
    uint32_t version;
  };
  struct WorseLast {
    bool operator()(const Entry& a, const Entry& b) const {
      return a.q != b.q ? a.q > b.q : a.e > b.e;
    }
  };

  bool pop_worst(uint32_t* e) {
    while (!heap_.empty() &&
           (heap_.top().version != version_[heap_.top().e] || set_aside_[heap_.top().e]))
      heap_.pop();
    if (heap_.empty()) return false;
    *e = heap_.top().e;
    heap_.pop();
    return true;
  }

  // One transformation of element e; false when it was undone.
  bool step(uint32_t e) {
    const int n = mesh_.element_size(e);
    const uint32_t* v = mesh_.element(e);
    load_corners(mesh_, e, local_);
    getme_transform_element(local_, n, target_, options_.transform);
    for (int k = 0; k < n; ++k) {
      if (!is_free_node(mesh_, v[k])) continue;
      if (!dirty_[v[k]]) {
        dirty_[v[k]] = 1;
        saved_[v[k]] = local_[k];
        dirty_nodes_.push_back(v[k]);
      }
      const Vec2 x = (1 - options_.rho) * local_[k] + options_.rho * target_[k];
      mesh_.points[v[k]].x = x.x;
      mesh_.points[v[k]].y = x.y;
    }
    collect_touched(v, n);
    if (!touched_stay_valid()) {
      for (int k = 0; k < n; ++k) {
        if (!is_free_node(mesh_, v[k])) continue;
        mesh_.points[v[k]].x = local_[k].x;
        mesh_.points[v[k]].y = local_[k].y;
      }
      set_aside_[e] = 1;
      return false;
    }
    for (size_t t = 0; t < touched_.size(); ++t) {
      const uint32_t f = touched_[t];
      q_[f] = touched_q_[t];
      qmin_.set(f, q_[f]);
      set_aside_[f] = 0;
      heap_.push({q_[f], f, ++version_[f]});
    }
    return true;
  }

  // The elements around the free nodes of v[0..n), each once.
  void collect_touched(const uint32_t* v, int n) {
    ++step_id_;
    touched_.clear();
    for (int k = 0; k < n; ++k) {
      if (!is_free_node(mesh_, v[k])) continue;
      for (uint32_t j = mesh_.node_elem_offsets[v[k]]; j < mesh_.node_elem_offsets[v[k] + 1]; ++j) {
        const uint32_t f = mesh_.node_elems[j];
        if (stamp_[f] == step_id_) continue;
        stamp_[f] = step_id_;
        touched_.push_back(f);
      }
    }
  }

  // Measures the touched elements; false when one that was valid is not any more.
  bool touched_stay_valid() {
    touched_q_.resize(touched_.size());
    bool valid = true;
    for (size_t t = 0; t < touched_.size(); ++t) {
      touched_q_[t] = mean_ratio_of(mesh_, touched_[t]);
      if (q_[touched_[t]] > 0 && !(touched_q_[t] > 0)) valid = false;
    }
    return valid;
  }

  // The best state is kept on any rise; only a rise of more than min_gain restarts the count.
  void end_round() {
    const double current_min = q_.empty() ? 0.0 : qmin_.min();
    if (current_min > best_min_) {
      rounds_no_gain_ = current_min > best_min_ + options_.min_gain ? 0 : rounds_no_gain_ + 1;
      best_min_ = current_min;
      for (uint32_t i : dirty_nodes_) dirty_[i] = 0;
      dirty_nodes_.clear();
    } else {
      ++rounds_no_gain_;
    }
  }

  void restore_best() {
    for (uint32_t i : dirty_nodes_) {
      mesh_.points[i].x = saved_[i].x;
      mesh_.points[i].y = saved_[i].y;
    }
  }

  Mesh& mesh_;
  const GetmeSequentialOptions& options_;
  std::vector<double> q_;
  detail::MinTree qmin_;  ///< the minimum over all elements, kept current as qualities change
  std::priority_queue<Entry, std::vector<Entry>, WorseLast> heap_;
  std::vector<uint32_t> version_;
  std::vector<uint8_t> set_aside_;
  std::vector<uint32_t> stamp_;
  uint32_t step_id_ = 0;
  double best_min_;
  std::vector<Vec2> saved_;
  std::vector<uint8_t> dirty_;
  std::vector<uint32_t> dirty_nodes_;
  int rounds_no_gain_ = 0;
  bool exhausted_ = false;
  CornerScratch local_, target_;
  std::vector<uint32_t> touched_;
  std::vector<double> touched_q_;
};

}  // namespace

GetmeResult getme_sequential(Mesh& mesh, const GetmeSequentialOptions& options) {
  check_planar(mesh, "getme_sequential");
  const auto t0 = Clock::now();
  GetmeResult result;
  std::vector<double> q;
  const QualityStats before = mean_ratio_stats(mesh, &q);
  result.mean_before = before.mean;
  result.min_before = before.min;
  GetmeSequential(mesh, options, std::move(q), before.min).run(result);
  const QualityStats after = mean_ratio_stats(mesh);
  result.mean_after = after.mean;
  result.min_after = after.min;
  result.invalid_after = after.invalid;
  result.seconds = seconds_since(t0);
  return result;
}

GetmeSmoothResult getme_smooth(Mesh& mesh, const GetmeOptions& options) {
  const auto t0 = Clock::now();
  GetmeSmoothResult r;
  r.simultaneous = getme_simultaneous(mesh, options.simultaneous);
  r.sequential = getme_sequential(mesh, options.sequential);
  r.mean_before = r.simultaneous.mean_before;
  r.min_before = r.simultaneous.min_before;
  r.mean_after = r.sequential.mean_after;
  r.min_after = r.sequential.min_after;
  r.invalid_after = r.sequential.invalid_after;
  r.seconds = seconds_since(t0);
  return r;
}

}  // namespace meshsmooth
