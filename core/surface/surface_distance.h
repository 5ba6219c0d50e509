// Distances between two surface meshes, the measure behind `meshsmooth compare` and the paper's
// "geometric error" (Table 3: Hausdorff distance divided by the mean edge length). Each surface is
// sampled densely (a barycentric grid on every triangle) and every sample's exact distance to the
// other surface is found through a BVH (core/surface/bvh.h).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/mesh/mesh.h"
#include "core/surface/bvh.h"

namespace meshsmooth {

struct SurfaceDistanceOptions {
  /// Sample spacing in ORIGINAL mean edge lengths (0.05): a one-sided maximum is exact to within
  /// it (distance is 1-Lipschitz), the level that matters, at about 400 samples per triangle.
  double spacing_fraction = 0.05;
};

/// Distances from the samples of one surface to the other surface.
struct OneSidedDistance {
  double max = 0;   ///< largest sample distance
  double mean = 0;  ///< area-weighted mean
  double rms = 0;   ///< area-weighted root mean square
  double area = 0;  ///< area of the sampled surface
  size_t samples = 0;
};

struct SurfaceDistance {
  OneSidedDistance original_to_result, result_to_original;
  /// Two-sided: Hausdorff = the larger maximum; mean and RMS over the samples of both surfaces
  /// together, each side weighted by its area.
  double hausdorff = 0, mean = 0, rms = 0;
  double reference_length = 0;  ///< the original's mean edge length
  /// hausdorff / reference_length etc.: the paper's geometric error for hausdorff. 0 when the
  /// reference length is 0.
  double hausdorff_relative = 0, mean_relative = 0, rms_relative = 0;
  double spacing = 0;  ///< absolute sample spacing used (the sampling error bound of the maxima)
};

/// Calls f(p) for every sample of triangle (a, b, c) at `spacing`: the grid uniform in barycentric
/// coordinates with m = ceil(longest edge / spacing) steps per side, (m + 1)(m + 2) / 2 points.
/// compare and the tolerance pass (core/surface/tolerance.h) sample through this one function,
/// so they see the same points.
template <class F>
void for_each_triangle_sample(Vec3 a, Vec3 b, Vec3 c, double spacing, F&& f) {
  const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
  const int m = std::max(1, int(std::ceil(longest / spacing)));
  for (int i = 0; i <= m; ++i)
    for (int j = 0; i + j <= m; ++j) {
      const double u = double(i) / m, v = double(j) / m;
      f(a + u * (b - a) + v * (c - a));
    }
}

/// Samples `from` with the given spacing and measures each sample's distance to `to`.
/// Precondition: spacing > 0, !to.empty(). Cost O(samples log T); memory O(1) beyond the BVH.
OneSidedDistance one_sided_distance(const Mesh& from, const TriangleBvh& to, double spacing);

/// Both directions between `original` and `result` (any connectivity each; polygons are fanned).
/// Throws MeshError when either has no element or the original's mean edge length is 0.
SurfaceDistance surface_distance(const Mesh& original, const Mesh& result,
                                 const SurfaceDistanceOptions& options = {});

}  // namespace meshsmooth
