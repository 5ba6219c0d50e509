#include "core/passes/node_search.h"

#include <algorithm>
#include <cmath>

#include "core/detail/corner_scratch.h"

namespace meshsmooth {

double element_quality_with(const Mesh& mesh, size_t e, uint32_t node, Vec2 at, Metric metric) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  CornerScratch p;
  for (int i = 0; i < n; ++i) p[i] = v[i] == node ? at : xy(mesh.points[v[i]]);
  return polygon_quality(metric, p, n);
}

double node_min_quality(const Mesh& mesh, uint32_t node, Vec2 at, Metric metric) {
  double q = 2.0;
  for (uint32_t j = mesh.node_elem_offsets[node]; j < mesh.node_elem_offsets[node + 1]; ++j)
    q = std::min(q, element_quality_with(mesh, mesh.node_elems[j], node, at, metric));
  return q;
}

bool leximin_better(const std::vector<double>& a, const std::vector<double>& b, double tolerance) {
  for (size_t k = 0; k < a.size() && k < b.size(); ++k) {
    if (a[k] > b[k] + tolerance) return true;
    if (a[k] < b[k] - tolerance) return false;
  }
  return false;
}

namespace {
void sorted_node_qualities(const Mesh& mesh, uint32_t node, Vec2 at, Metric metric,
                           std::vector<double>& out) {
  out.clear();
  for (uint32_t j = mesh.node_elem_offsets[node]; j < mesh.node_elem_offsets[node + 1]; ++j)
    out.push_back(element_quality_with(mesh, mesh.node_elems[j], node, at, metric));
  std::sort(out.begin(), out.end());
}
}  // namespace

NodeSearchResult best_position_for_node(const Mesh& mesh, uint32_t node, Metric metric,
                                        const NodeSearchOptions& options) {
  NodeSearchResult r;
  r.position = xy(mesh.points[node]);
  const uint32_t begin = mesh.node_elem_offsets[node], end = mesh.node_elem_offsets[node + 1];
  if (begin == end) return r;

  // Scale and the neighbour mean (a Laplacian start, often far better for a crushed node).
  double len_sum = 0;
  int len_count = 0;
  Vec2 ring{};
  int ring_count = 0;
  for (uint32_t j = begin; j < end; ++j) {
    const uint32_t e = mesh.node_elems[j];
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i) {
      len_sum += norm(xy(mesh.points[v[(i + 1) % n]]) - xy(mesh.points[v[i]]));
      len_count++;
      if (v[i] == node) {
        ring += xy(mesh.points[v[(i + 1) % n]]);
        ring += xy(mesh.points[v[(i + n - 1) % n]]);
        ring_count += 2;
      }
    }
  }
  const double scale = len_sum / len_count;
  std::vector<double> best_sorted, trial_sorted;
  sorted_node_qualities(mesh, node, r.position, metric, best_sorted);
  r.min_quality = best_sorted.front();
  r.evaluations = 1;
  // Whether `at` beats the best so far; on success it becomes the best.
  auto try_position = [&](Vec2 at) {
    r.evaluations++;
    // Early rejection: a position with any element below the best minimum loses in both orders
    // (most compass probes fail this way, after one or two of the node's elements).
    const double reject_below =
        best_sorted.front() - (options.leximin ? options.leximin_tolerance : 0.0);
    trial_sorted.clear();
    for (uint32_t j = begin; j < end; ++j) {
      const double q = element_quality_with(mesh, mesh.node_elems[j], node, at, metric);
      if (!(q >= reject_below)) return false;
      trial_sorted.push_back(q);
    }
    std::sort(trial_sorted.begin(), trial_sorted.end());
    const bool better = options.leximin
                            ? leximin_better(trial_sorted, best_sorted, options.leximin_tolerance)
                            : trial_sorted.front() > best_sorted.front();
    if (!better) return false;
    best_sorted.swap(trial_sorted);
    r.position = at;
    r.min_quality = best_sorted.front();
    return true;
  };
  try_position((1.0 / ring_count) * ring);

  static const Vec2 kDirections[8] = {{1, 0},
                                      {0, 1},
                                      {-1, 0},
                                      {0, -1},
                                      {0.7071067811865476, 0.7071067811865476},
                                      {-0.7071067811865476, 0.7071067811865476},
                                      {-0.7071067811865476, -0.7071067811865476},
                                      {0.7071067811865476, -0.7071067811865476}};
  double step = options.initial_step * scale;
  const double final_step = options.final_step * scale;
  while (step > final_step && r.evaluations < options.max_evaluations) {
    bool improved = false;
    for (const Vec2& d : kDirections) {
      if (try_position(r.position + step * d)) {
        improved = true;
        break;
      }
    }
    if (!improved) step *= 0.5;
  }
  return r;
}

}  // namespace meshsmooth
