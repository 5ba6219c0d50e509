// The walking projection (core/surface/surface_walk.h, SurfaceSso::project_from_foot) against the
// BVH's exact closest points on random points near several surfaces, the clearances against
// point samples of the triangles they rule out, and the surface cycle's bytes for 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/io/io.h"
#include "core/smoother/smoother.h"
#include "core/surface/sso_surface.h"
#include "generate/generate_surface.h"

namespace meshsmooth {
namespace {

struct NamedMesh {
  std::string name;
  Mesh mesh;
};

std::vector<NamedMesh> surfaces(int sphere_subdivisions, int block_around) {
  NoisySphereOptions so;
  so.subdivisions = sphere_subdivisions;
  HoledBlockOptions bo;
  bo.around = block_around;
  std::vector<NamedMesh> out = {
      {"noisy sphere", generate_noisy_sphere(so).mesh},
      {"bunny", read_mesh(std::string(MESHSMOOTH_SOURCE_DIR) + "/assets/bunny.obj")},
      {"holed block", generate_holed_block(bo).mesh}};
  for (NamedMesh& s : out)
    if (s.mesh.node_elem_offsets.size() != s.mesh.num_nodes() + 1) build_topology(s.mesh);
  return out;
}

// The fan triangles of the mesh, numbered as TriangleBvh::from_mesh and SurfaceWalk number them.
std::vector<uint32_t> fan_triangles(const Mesh& mesh) {
  std::vector<uint32_t> tris;
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    for (int i = 1; i + 1 < mesh.element_size(e); ++i)
      tris.insert(tris.end(), {v[0], v[i], v[i + 1]});
  }
  return tris;
}

double relative_gap(double a, double b) {
  return std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), 1e-300});
}

// Random points near the surface: a random point of a random triangle, moved in its plane by up to
// `tangential` along each of two directions and off it by up to `normal` (in mean edge lengths);
// the walk starts from that triangle, as a node's from its last foot.
TEST(SurfaceWalk, MatchesTheBvhNearSeveralSurfaces) {
  for (const NamedMesh& s : surfaces(4, 32)) {
    const TriangleBvh bvh = TriangleBvh::from_mesh(s.mesh);
    const SurfaceWalk walk(s.mesh, bvh);
    SurfaceSsoOptions options;
    const SurfaceSso sso(s.mesh, options);
    const std::vector<uint32_t> tris = fan_triangles(s.mesh);
    const double edge = mean_edge_length(s.mesh);
    std::mt19937 rng(7);
    std::uniform_int_distribution<uint32_t> pick(0, uint32_t(tris.size() / 3 - 1));
    std::uniform_real_distribution<double> u(0, 1), sym(-1, 1);
    size_t exact = 0, near_queries = 0;
    const int queries = 4000;
    for (int k = 0; k < queries; ++k) {
      const uint32_t t = pick(rng);
      const Vec3 a = s.mesh.points[tris[3 * t]], b = s.mesh.points[tris[3 * t + 1]],
                 c = s.mesh.points[tris[3 * t + 2]];
      double x = u(rng), y = u(rng);
      if (x + y > 1) x = 1 - x, y = 1 - y;
      const Vec3 n = normalized(cross(b - a, c - a)), e1 = normalized(b - a), e2 = cross(n, e1);
      const bool near = k % 4 != 3 && k % 5 != 4;
      const double tangential = k % 4 == 3 ? 2.0 : 0.2, normal = k % 5 == 4 ? 0.5 : 0.01;
      const Vec3 p = a + x * (b - a) + y * (c - a) + (tangential * edge * sym(rng)) * e1 +
                     (tangential * edge * sym(rng)) * e2 + (normal * edge * sym(rng)) * n;
      near_queries += near ? 1 : 0;
      const ClosestPoint truth = bvh.closest_point(p);
      const SurfaceWalkResult w = walk.walk(p, t);
      // Always: a point of the surface, no nearer than the closest, no farther than the start.
      EXPECT_GE(w.closest.distance, truth.distance * (1 - 1e-12)) << s.name;
      EXPECT_LE(w.closest.distance, norm(closest_point_on_triangle(p, a, b, c) - p) * (1 + 1e-12))
          << s.name;
      if (w.exact) {
        exact += near ? 1 : 0;
        EXPECT_LE(relative_gap(w.closest.distance, truth.distance), 1e-12) << s.name << " " << k;
      }
      // The projection the cycle uses is exact from any foot, near or far.
      const ClosestPoint from_foot = sso.project_from_foot(p, t, 1e300);
      EXPECT_LE(relative_gap(from_foot.distance, truth.distance), 1e-12) << s.name << " " << k;
      const ClosestPoint from_far = sso.project_from_foot(p, pick(rng), 1e300);
      EXPECT_LE(relative_gap(from_far.distance, truth.distance), 1e-12) << s.name << " " << k;
    }
    // Most short moves near the surface are settled by the walk alone (else it saves nothing).
    EXPECT_GT(exact, near_queries * 9 / 10) << s.name;
  }
}

// Every triangle outside a triangle's ring lies at least its clearance from it: checked on points
// of those triangles (a point of u is no nearer to t than u is).
TEST(SurfaceWalk, ClearancesHoldOnPointSamples) {
  for (const NamedMesh& s : surfaces(3, 32)) {
    const TriangleBvh bvh = TriangleBvh::from_mesh(s.mesh);
    const SurfaceWalk walk(s.mesh, bvh);
    const std::vector<uint32_t> tris = fan_triangles(s.mesh);
    const uint32_t nt = uint32_t(tris.size() / 3);
    size_t positive = 0;
    for (uint32_t t = 0; t < nt; t += 7) {
      const Vec3 a = s.mesh.points[tris[3 * t]], b = s.mesh.points[tris[3 * t + 1]],
                 c = s.mesh.points[tris[3 * t + 2]];
      positive += walk.clearance(t) > 0 ? 1 : 0;
      for (uint32_t v = 0; v < nt; ++v) {
        bool ring = false;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) ring = ring || tris[3 * v + i] == tris[3 * t + j];
        if (ring) continue;
        const Vec3 x = s.mesh.points[tris[3 * v]], y = s.mesh.points[tris[3 * v + 1]],
                   z = s.mesh.points[tris[3 * v + 2]];
        for (Vec3 q :
             {x, y, z, (1.0 / 3.0) * (x + y + z), 0.5 * (x + y), 0.5 * (y + z), 0.5 * (z + x)}) {
          const double d = norm(closest_point_on_triangle(q, a, b, c) - q);
          ASSERT_GE(d, walk.clearance(t) * (1 - 1e-12)) << s.name << " triangles " << t << " " << v;
        }
      }
    }
    EXPECT_GT(positive, size_t(nt / 7 / 2)) << s.name;
  }
}

TEST(SurfaceWalk, SurfaceCyclesSameBytesFor1And2Threads) {
  // Sphere and block above the engine's one-thread size (4,096 items), so the loops split; the
  // bunny runs on one thread either way but walks from its own feet.
  for (const NamedMesh& s : surfaces(5, 160)) {
    SmoothOptions o;
    o.stop.cycles = 8;
    o.stop.tol = 0;
    const int saved = omp_get_max_threads();
    std::vector<Vec3> results[2];
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      Smoother smoother(s.mesh, o);
      smoother.run();
      results[threads - 1] = smoother.mesh().points;
    }
    omp_set_num_threads(saved);
    ASSERT_EQ(results[0].size(), results[1].size()) << s.name;
    EXPECT_EQ(0,
              std::memcmp(results[0].data(), results[1].data(), results[0].size() * sizeof(Vec3)))
        << s.name;
    EXPECT_NE(
        0, std::memcmp(results[0].data(), s.mesh.points.data(), results[0].size() * sizeof(Vec3)))
        << s.name;
  }
}

}  // namespace
}  // namespace meshsmooth
