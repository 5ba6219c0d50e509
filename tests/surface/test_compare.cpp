// Surface distances (core/surface/surface_distance.h) on cases with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/error.h"
#include "core/surface/surface_distance.h"
#include "generate/generate_surface.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

Mesh tilted_square_grid(int n) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      // The plane z = 0.25 x: a surface in space, not a planar mesh.
      m.points.push_back({double(i) / n, double(j) / n, 0.25 * double(i) / n});
    }
  auto id = [&](int i, int j) { return uint32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.add_element({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.add_element({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  testing::validate_as_surface(m, "grid");
  return m;
}

TEST(Compare, MeshAgainstItselfIsZero) {
  NoisySphereOptions so;
  so.subdivisions = 3;
  HoledBlockOptions bo;
  bo.around = 32, bo.radial = bo.vertical = 4;
  for (const Mesh& m : {generate_noisy_sphere(so).mesh, generate_holed_block(bo).mesh}) {
    const SurfaceDistance d = surface_distance(m, m);
    // Zero up to the rounding of the closest-point arithmetic on coordinates of size 1.
    EXPECT_LT(d.hausdorff, 1e-13);
    EXPECT_LT(d.mean, 1e-14);
    EXPECT_GT(d.original_to_result.samples, 100 * m.num_elements());
  }
}

// Two copies of the tilted plane z = 0.25 x, the second shifted along the plane's normal by delta:
// every point of either is exactly delta from the other (each point's foot lies inside the other
// square, which is the same square moved straight along the normal).
TEST(Compare, ShiftedPlaneGivesTheShift) {
  const Mesh a = tilted_square_grid(6);
  const Vec3 normal = normalized(Vec3{-0.25, 0, 1});
  const double delta = 0.0375;
  Mesh b = a;
  for (Vec3& p : b.points) p += delta * normal;
  const SurfaceDistance d = surface_distance(a, b);
  EXPECT_NEAR(d.hausdorff, delta, 1e-12);
  EXPECT_NEAR(d.mean, delta, 1e-12);
  EXPECT_NEAR(d.rms, delta, 1e-12);
  EXPECT_NEAR(d.hausdorff_relative, delta / mean_edge_length(a), 1e-12);
}

// Two icospheres inscribed in the unit sphere (every node on it). A triangle with circumradius R
// lies in a plane sqrt(1 - R^2) from the centre, so each mesh is between the radii
// 1 - s and 1, s = 1 - sqrt(1 - R_max^2) its chord error. Both are convex and contain the centre,
// so the ray from the centre through a point of one crosses the other within that band: the
// Hausdorff distance is at most max(s_coarse, s_fine).
TEST(Compare, SphereAgainstFinerSphereBelowChordError) {
  auto chord_error = [](const Mesh& m) {
    double s = 0;
    for (size_t e = 0; e < m.num_elements(); ++e) {
      const uint32_t* v = m.element(e);
      const Vec3 a = m.points[v[0]], b = m.points[v[1]], c = m.points[v[2]];
      const double R = norm(b - c) * norm(c - a) * norm(a - b) / (2 * norm(cross(b - a, c - a)));
      s = std::max(s, 1 - std::sqrt(1 - R * R));
    }
    return s;
  };
  NoisySphereOptions coarse_o, fine_o;
  coarse_o.subdivisions = 1;
  fine_o.subdivisions = 3;
  coarse_o.jitter = fine_o.jitter = 0;
  const Mesh coarse = generate_noisy_sphere(coarse_o).mesh,
             fine = generate_noisy_sphere(fine_o).mesh;
  const double sc = chord_error(coarse), sf = chord_error(fine);
  SurfaceDistanceOptions dense;
  dense.spacing_fraction = 0.02;
  const SurfaceDistance d = surface_distance(coarse, fine, dense);
  EXPECT_LE(d.hausdorff, std::max(sc, sf) + 1e-12);
  // The circumcentre of the coarse triangle with the largest circumradius is 1 - sc from the
  // centre, the fine mesh at least 1 - sf: the distance there is at least sc - sf, and the samples
  // come within the spacing of it (distance is 1-Lipschitz).
  EXPECT_GT(d.hausdorff, sc - sf - d.spacing);
  EXPECT_GT(sc - sf - d.spacing, 0.5 * sc);  // the bound above says something
  EXPECT_GT(d.mean, 0);
  EXPECT_LT(d.mean, d.hausdorff);
}

TEST(Compare, RejectsEmptyMeshes) {
  Mesh empty;
  const Mesh m = generate_noisy_sphere({}).mesh;
  EXPECT_THROW(surface_distance(empty, m), MeshError);
  EXPECT_THROW(surface_distance(m, empty), MeshError);
}

}  // namespace
}  // namespace meshsmooth
