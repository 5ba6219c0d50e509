#include "core/surface/surface_distance.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/error.h"

namespace meshsmooth {

OneSidedDistance one_sided_distance(const Mesh& from, const TriangleBvh& to, double spacing) {
  // Fan triangles of every element.
  std::vector<uint32_t> tris;
  for (size_t e = 0; e < from.num_elements(); ++e) {
    const uint32_t* v = from.element(e);
    for (int i = 1; i + 1 < from.element_size(e); ++i)
      tris.insert(tris.end(), {v[0], v[i], v[i + 1]});
  }
  const long nt = long(tris.size() / 3);
  double max = 0, sum = 0, sum2 = 0, area = 0;
  size_t samples = 0;
// Parallel above a few hundred triangles: each carries hundreds of closest-point queries.
#pragma omp parallel for schedule(dynamic, 64) reduction(max : max) reduction(+ : sum, sum2, area, samples) if (nt > 256)
  for (long t = 0; t < nt; ++t) {
    const Vec3 a = from.points[tris[3 * size_t(t)]], b = from.points[tris[3 * size_t(t) + 1]],
               c = from.points[tris[3 * size_t(t) + 2]];
    const double tri_area = 0.5 * norm(cross(b - a, c - a));
    double tri_sum = 0, tri_sum2 = 0;
    size_t count = 0;
    for_each_triangle_sample(a, b, c, spacing, [&](Vec3 p) {
      const double d = to.closest_point(p).distance;
      max = std::max(max, d);
      tri_sum += d;
      tri_sum2 += d * d;
      count++;
    });
    // Every grid point stands for an equal share of the triangle's area (the grid is uniform in
    // barycentric coordinates, so this is the area-weighted average up to the edge effects).
    const double w = tri_area / double(count);
    sum += w * tri_sum;
    sum2 += w * tri_sum2;
    area += tri_area;
    samples += count;
  }
  OneSidedDistance r;
  r.max = max;
  r.area = area;
  r.samples = samples;
  r.mean = area > 0 ? sum / area : 0.0;
  r.rms = area > 0 ? std::sqrt(sum2 / area) : 0.0;
  return r;
}

SurfaceDistance surface_distance(const Mesh& original, const Mesh& result,
                                 const SurfaceDistanceOptions& options) {
  if (original.num_elements() == 0 || result.num_elements() == 0)
    throw MeshError("compare: both meshes need at least one element");
  SurfaceDistance d;
  d.reference_length = mean_edge_length(original);
  if (!(d.reference_length > 0))
    throw MeshError("compare: the original mesh's mean edge length is 0");
  if (!(options.spacing_fraction > 0)) throw MeshError("compare: sample spacing must be positive");
  d.spacing = options.spacing_fraction * d.reference_length;
  const TriangleBvh original_bvh = TriangleBvh::from_mesh(original);
  const TriangleBvh result_bvh = TriangleBvh::from_mesh(result);
  d.original_to_result = one_sided_distance(original, result_bvh, d.spacing);
  d.result_to_original = one_sided_distance(result, original_bvh, d.spacing);
  const OneSidedDistance &s = d.original_to_result, &t = d.result_to_original;
  d.hausdorff = std::max(s.max, t.max);
  const double area = s.area + t.area;
  if (area > 0) {
    d.mean = (s.mean * s.area + t.mean * t.area) / area;
    d.rms = std::sqrt((s.rms * s.rms * s.area + t.rms * t.rms * t.area) / area);
  }
  d.hausdorff_relative = d.hausdorff / d.reference_length;
  d.mean_relative = d.mean / d.reference_length;
  d.rms_relative = d.rms / d.reference_length;
  return d;
}

}  // namespace meshsmooth
