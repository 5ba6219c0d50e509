#include "core/surface/surface_node_search.h"

#include <cmath>

namespace ms {

namespace {

Vec3 star_normal(const Mesh& mesh, uint32_t node) {
  Vec3 n{};
  for (uint32_t j = mesh.node_elem_offsets[node]; j < mesh.node_elem_offsets[node + 1]; ++j)
    n += newell_normal(mesh, mesh.node_elems[j]);
  return normalized(n);
}

double star_mean_edge(const Mesh& mesh, uint32_t node) {
  double sum = 0;
  int count = 0;
  for (uint32_t j = mesh.node_elem_offsets[node]; j < mesh.node_elem_offsets[node + 1]; ++j) {
    const uint32_t e = mesh.node_elems[j];
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i, ++count)
      sum += norm(mesh.points[v[(i + 1) % n]] - mesh.points[v[i]]);
  }
  return count ? sum / count : 0.0;
}

}  // namespace

double surface_node_min_quality(Mesh& mesh, uint32_t node, Vec3 at, Metric metric, double needed) {
  const Vec3 keep = mesh.points[node];
  mesh.points[node] = at;
  const uint32_t b = mesh.node_elem_offsets[node], end = mesh.node_elem_offsets[node + 1];
  double q = 2.0;
  for (uint32_t j = b; j < end && q > needed; ++j)
    q = std::min(q, element_quality(mesh, mesh.node_elems[j], metric));
  // The validity test (orientation and convexity in the element's plane) costs more than the
  // quality: only for a position that would be taken.
  for (uint32_t j = b; j < end && q > needed; ++j)
    if (!surface_element_is_valid(mesh, mesh.node_elems[j])) q = -1.0;
  mesh.points[node] = keep;
  return q;
}

Vec3 tangential_neighbour_mean(const Mesh& mesh, uint32_t node) {
  // Each element adds the node's two neighbours along its boundary: on a closed ring every
  // neighbour counts twice, so this is the uniform average of the neighbours.
  Vec3 sum{};
  int count = 0;
  for (uint32_t j = mesh.node_elem_offsets[node]; j < mesh.node_elem_offsets[node + 1]; ++j) {
    const uint32_t e = mesh.node_elems[j];
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i)
      if (v[i] == node) {
        sum += mesh.points[v[(i + 1) % n]] + mesh.points[v[(i + n - 1) % n]];
        count += 2;
      }
  }
  const Vec3 x = mesh.points[node];
  if (count == 0) return x;
  const Vec3 d = (1.0 / count) * sum - x;
  const Vec3 n = star_normal(mesh, node);
  return x + (d - dot(d, n) * n);
}

SurfaceNodeSearchResult best_surface_position(Mesh& mesh, const SurfaceSso& sso, uint32_t node,
                                              Metric metric,
                                              const SurfaceNodeSearchOptions& options) {
  SurfaceNodeSearchResult r;
  const Vec3 start = mesh.points[node];
  r.position = start;
  r.min_quality = surface_node_min_quality(mesh, node, start, metric, -2.0);
  r.evaluations = 1;
  const Vec3 mean = sso.constrain_from(node, tangential_neighbour_mean(mesh, node), start);
  const double q_mean = surface_node_min_quality(mesh, node, mean, metric, r.min_quality);
  r.evaluations++;
  if (q_mean > r.min_quality) r.position = mean, r.min_quality = q_mean;

  const Vec3 n = star_normal(mesh, node);
  const double edge = star_mean_edge(mesh, node);
  if (!(norm(n) > 0) || !(edge > 0)) return r;
  // Tangent basis: the axis least aligned with n, made perpendicular.
  const Vec3 axis =
      std::abs(n.x) < 0.6 ? Vec3{1, 0, 0} : (std::abs(n.y) < 0.6 ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  const Vec3 t1 = normalized(axis - dot(axis, n) * n), t2 = cross(n, t1);
  const double s = std::sqrt(0.5);
  const double dirs[8][2] = {{1, 0}, {s, s}, {0, 1}, {-s, s}, {-1, 0}, {-s, -s}, {0, -1}, {s, -s}};
  double step = options.initial_step * edge;
  while (step > options.final_step * edge && r.evaluations < options.max_evaluations) {
    Vec3 best = r.position;
    double best_q = r.min_quality;
    for (const auto& d : dirs) {
      const Vec3 trial = sso.constrain_from(
          node, r.position + (step * d[0]) * t1 + (step * d[1]) * t2, r.position);
      const double q = surface_node_min_quality(mesh, node, trial, metric, best_q);
      r.evaluations++;
      if (q > best_q) best = trial, best_q = q;
    }
    if (best_q > r.min_quality)
      r.position = best, r.min_quality = best_q;
    else
      step *= 0.5;
  }
  return r;
}

}  // namespace ms
