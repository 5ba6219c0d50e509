#include "core/passes/surface_node_search.h"

#include <algorithm>
#include <cmath>

#include "core/detail/corner_scratch.h"

namespace meshsmooth {

double surface_element_quality_with(const Mesh& mesh, size_t e, uint32_t node, Vec3 at,
                                    Metric metric) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  Vec3 corners[kMaxElementSize];
  for (int i = 0; i < n; ++i) corners[i] = v[i] == node ? at : mesh.points[v[i]];
  const Vec3 ref = e < mesh.ref_normals.size() ? mesh.ref_normals[e] : Vec3{0, 0, 1};
  if (n == 3 && (metric == Metric::Auto || metric == Metric::RadiusRatio))
    return radius_ratio_3d(corners[0], corners[1], corners[2], ref);  // as element_quality
  CornerScratch local;
  double sign = 1.0;
  if (!project_to_own_plane(corners, n, ref, local, &sign)) return 0.0;
  // As element_quality: a flipped element is seen mirrored from its loaded side (scores <= 0).
  if (sign < 0)
    for (int i = 0; i < n; ++i) local[i].y = -local[i].y;
  const double q = polygon_quality(metric, local, n);
  return std::isfinite(q) ? q : -1.0;
}

SurfaceNodeSearchResult best_surface_position_for_node(
    const Mesh& mesh, uint32_t node, Metric metric,
    const std::function<Vec3(uint32_t, Vec3)>& place, const SurfaceNodeSearchOptions& options) {
  SurfaceNodeSearchResult r;
  r.position = mesh.points[node];
  const uint32_t begin = mesh.node_elem_offsets[node], end = mesh.node_elem_offsets[node + 1];
  if (begin == end) return r;

  // Scale, the neighbour mean (a Laplacian start) and the tangent plane the probes span.
  double len_sum = 0;
  int len_count = 0;
  Vec3 ring{}, normal{};
  int ring_count = 0;
  for (uint32_t j = begin; j < end; ++j) {
    const uint32_t e = mesh.node_elems[j];
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    Vec3 newell = newell_normal(mesh, e);
    if (e < mesh.ref_normals.size() && dot(newell, mesh.ref_normals[e]) < 0) newell = -newell;
    normal += newell;
    for (int i = 0; i < n; ++i) {
      len_sum += norm(mesh.points[v[(i + 1) % n]] - mesh.points[v[i]]);
      len_count++;
      if (v[i] == node) {
        ring += mesh.points[v[(i + 1) % n]];
        ring += mesh.points[v[(i + n - 1) % n]];
        ring_count += 2;
      }
    }
  }
  normal = normalized(normal);
  if (norm(normal) == 0) return r;  // a degenerate neighbourhood: no tangent plane
  // Any unit vector orthogonal to the normal, then the third of a right-handed frame.
  const Vec3 axis = std::fabs(normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalized(cross(normal, axis)), w = cross(normal, u);
  const double scale = len_sum / len_count;
  const auto placed = [&](Vec3 p) { return place ? place(node, p) : p; };
  const auto min_quality_at = [&](Vec3 at, double reject_below) {
    double q = 2.0;
    for (uint32_t j = begin; j < end && q >= reject_below; ++j)
      q = std::min(q, surface_element_quality_with(mesh, mesh.node_elems[j], node, at, metric));
    return q;
  };
  r.min_quality = min_quality_at(r.position, -1e300);
  r.evaluations = 1;
  // Whether `at` (placed) beats the best so far; on success it becomes the best. Most probes
  // fail on one of the node's first elements (early rejection).
  const auto try_position = [&](Vec3 probe) {
    r.evaluations++;
    const Vec3 at = placed(probe);
    const double q = min_quality_at(at, r.min_quality);
    if (!(q > r.min_quality)) return false;
    r.position = at;
    r.min_quality = q;
    return true;
  };
  try_position((1.0 / ring_count) * ring);

  static const double kDiagonal = 0.7071067811865476;
  static const double kDirections[8][2] = {{1, 0},
                                           {0, 1},
                                           {-1, 0},
                                           {0, -1},
                                           {kDiagonal, kDiagonal},
                                           {-kDiagonal, kDiagonal},
                                           {-kDiagonal, -kDiagonal},
                                           {kDiagonal, -kDiagonal}};
  double step = options.initial_step * scale;
  const double final_step = options.final_step * scale;
  while (step > final_step && r.evaluations < options.max_evaluations) {
    bool improved = false;
    for (const auto& d : kDirections) {
      if (try_position(r.position + (step * d[0]) * u + (step * d[1]) * w)) {
        improved = true;
        break;
      }
    }
    if (!improved) step *= 0.5;
  }
  return r;
}

}  // namespace meshsmooth
