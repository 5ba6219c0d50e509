// The surface cycle (SSO-QEM, core/surface/sso_surface.h): equivalence with the planar engine on a
// planar mesh placed anywhere in space, the sphere staying within its chord error, feature lines
// kept, validity (orientation), pinned nodes, the geometric guard.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "core/smoother/smoother.h"
#include "core/surface/features.h"
#include "core/surface/sso_surface.h"
#include "generate/generate_surface.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

struct Rigid {
  double r[3][3];
  Vec3 t;
  Vec3 apply(Vec3 p) const {
    return Vec3{r[0][0] * p.x + r[0][1] * p.y + r[0][2] * p.z,
                r[1][0] * p.x + r[1][1] * p.y + r[1][2] * p.z,
                r[2][0] * p.x + r[2][1] * p.y + r[2][2] * p.z} +
           t;
  }
  Vec3 inverse(Vec3 p) const {
    const Vec3 q = p - t;
    return {r[0][0] * q.x + r[1][0] * q.y + r[2][0] * q.z,
            r[0][1] * q.x + r[1][1] * q.y + r[2][1] * q.z,
            r[0][2] * q.x + r[1][2] * q.y + r[2][2] * q.z};
  }
};

// A rotation from a random unit quaternion, and a random translation.
Rigid random_rigid(uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n;
  double w = n(rng), x = n(rng), y = n(rng), z = n(rng);
  const double l = std::sqrt(w * w + x * x + y * y + z * z);
  w /= l, x /= l, y /= l, z /= l;
  Rigid g{{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
           {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
           {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}},
          {n(rng), n(rng), n(rng)}};
  return g;
}

Mesh embedded(const Mesh& planar, const Rigid& g) {
  Mesh m;
  for (const Vec3& p : planar.points) m.points.push_back(g.apply(p));
  m.elem_offsets = planar.elem_offsets;
  m.elem_nodes = planar.elem_nodes;
  testing::validate_as_surface(m, "embedded");
  return m;
}

// Eq. 3-7 on a planar mesh (the planar engine's own cycle) and the surface cycle on the same mesh
// rotated into space must agree: in a flat neighbourhood the surface SSO is the planar one.
TEST(SurfaceSso, PlanarMeshInSpaceMatchesPlanarEngine) {
  struct Case {
    Mesh mesh;
    const char* name;
  };
  std::vector<Case> cases;
  // Jitter 0.25: no triangle of the split grid is inverted (an inverted element in space would
  // meet its neighbours at 180 degrees, a feature edge, where the planar engine untangles).
  cases.push_back(
      {testing::grid_mesh({8, 8, testing::GridCells::Triangles, 0.25, 1}), "triangles"});
  cases.push_back({testing::grid_mesh({8, 8, testing::GridCells::Quads, 0.35, 2}), "quads"});
  cases.push_back({testing::grid_mesh({8, 8, testing::GridCells::MixedRandom, 0.25, 3,
                                       testing::GridLayout::UnitSquare, 0.5}),
                   "mixed"});
  cases.push_back({testing::honeycomb(4, 4, 0.2, 4), "hexagons"});
  for (WeightMode weights : {WeightMode::Equal, WeightMode::QualityGain}) {
    for (Case& c : cases) {
      for (uint32_t seed : {1u, 2u}) {
        ASSERT_EQ(count_invalid_elements(c.mesh), 0u) << c.name;
        const Rigid g = random_rigid(seed);
        Mesh surface = embedded(c.mesh, g);
        ASSERT_EQ(surface.dim, 3);
        SurfaceSsoOptions o;
        o.cycle.weights = weights;
        o.guard = false;  // the planar reference below is the bare cycle
        SurfaceSso sso(surface, o);
        std::vector<uint8_t> movable(c.mesh.num_nodes());
        for (size_t i = 0; i < movable.size(); ++i) movable[i] = c.mesh.is_fixed(i) ? 0 : 1;
        for (size_t i = 0; i < movable.size(); ++i)
          ASSERT_EQ(sso.movable()[i], movable[i])
              << c.name << " node " << i << " kind " << int(sso.features().kind(i));
        Mesh planar = c.mesh;
        const std::vector<uint32_t> slots = incidence_corner_slots(planar);
        SsoCycleBuffers buffers;
        std::vector<Vec2> out;
        for (int cycle = 0; cycle < 10; ++cycle) {
          sso_cycle_positions(planar, slots, o.cycle, movable, buffers, out);
          for (size_t i = 0; i < out.size(); ++i)
            planar.points[i].x = out[i].x, planar.points[i].y = out[i].y;
          const SurfaceCycleReport r = sso.cycle(surface);
          EXPECT_EQ(r.flat_elements, surface.num_elements());
        }
        double worst = 0;
        for (size_t i = 0; i < planar.num_nodes(); ++i)
          worst = std::max(worst, norm(g.inverse(surface.points[i]) - planar.points[i]));
        EXPECT_LT(worst, 1e-9) << c.name << " seed " << seed << " " << weight_mode_name(weights);
      }
    }
  }
}

// With every node on the unit sphere, each original triangle's plane is sqrt(1 - R_t^2) from the
// centre (R_t its circumradius), so every point of the original mesh has radius in
// [min_t sqrt(1 - R_t^2), 1]. Projected nodes lie on the original mesh: after any number of cycles
// they are within the chord error 1 - min_t sqrt(1 - R_t^2) of the sphere.
TEST(SurfaceSso, SphereNodesStayWithinChordError) {
  NoisySphereOptions so;
  so.subdivisions = 3;
  const Mesh original = generate_noisy_sphere(so).mesh;
  double chord = 0;
  for (size_t e = 0; e < original.num_elements(); ++e) {
    const uint32_t* v = original.element(e);
    const Vec3 a = original.points[v[0]], b = original.points[v[1]], c = original.points[v[2]];
    const double la = norm(b - c), lb = norm(c - a), lc = norm(a - b);
    const double R = la * lb * lc / (2 * norm(cross(b - a, c - a)));
    chord = std::max(chord, 1 - std::sqrt(1 - R * R));
  }
  for (const Vec3& p : original.points) ASSERT_NEAR(norm(p), 1.0, 1e-14);
  double mean0, min0;
  mean_min_quality(original, Metric::Auto, &mean0, &min0);
  Mesh m = original;
  SurfaceSso sso(m, SurfaceSsoOptions{});
  for (int cycle = 0; cycle < 50; ++cycle) {
    sso.cycle(m);
    ASSERT_EQ(count_invalid_surface_elements(m), 0u) << "cycle " << cycle;
  }
  for (const Vec3& p : m.points) {
    EXPECT_LE(norm(p), 1.0 + 1e-12);
    EXPECT_GE(norm(p), 1.0 - chord - 1e-12);
  }
  double mean, min;
  mean_min_quality(m, Metric::Auto, &mean, &min);
  EXPECT_GT(mean, mean0 + 0.1);
  EXPECT_GT(min, min0);
}

// The holed block's feature lines: outline edges (z = 0 or h, and x = +-a or y = +-a), vertical
// box edges (x = +-a and y = +-a) and the rims (z = 0 or h on the hole's circle). Each coordinate
// equation a Line node satisfies as generated must still hold after smoothing; corners are
// bit-identical; face nodes stay in their face's plane.
TEST(SurfaceSso, HoledBlockFeatureNodesStayOnTheirLines) {
  HoledBlockOptions bo;
  bo.around = 32, bo.radial = 4, bo.vertical = 4;
  const Mesh original = generate_holed_block(bo).mesh;
  const double a = 0.5 * bo.width, h = bo.height;
  Mesh m = original;
  SurfaceSso sso(m, SurfaceSsoOptions{});
  const FeatureLines& f = sso.features();
  EXPECT_EQ(f.num_corners(), 8u);  // the box corners; rim nodes turn by 360/32 < 20 degrees
  size_t line_nodes = 0;
  for (size_t i = 0; i < m.num_nodes(); ++i) line_nodes += f.kind(i) == FeatureNodeKind::Line;
  // Outline: 4 * (32 - 4) non-corner nodes at the top and bottom... counted by kind.
  EXPECT_EQ(line_nodes, f.num_line_nodes());
  EXPECT_EQ(line_nodes, 2u * (32 - 4) + 4u * (4 - 1) + 2u * 32);
  for (int cycle = 0; cycle < 30; ++cycle) {
    sso.cycle(m);
    ASSERT_EQ(count_invalid_surface_elements(m), 0u);
  }
  auto equations = [&](Vec3 p) {
    const double eps = 1e-12;
    return std::array<bool, 6>{std::fabs(p.x - a) < eps, std::fabs(p.x + a) < eps,
                               std::fabs(p.y - a) < eps, std::fabs(p.y + a) < eps,
                               std::fabs(p.z) < eps,     std::fabs(p.z - h) < eps};
  };
  double innermost_rim_chord = bo.hole_radius;
  for (size_t k = 0; k < f.edges().size(); k += 2) {
    const Vec3 s = original.points[f.edges()[k]], t = original.points[f.edges()[k + 1]];
    if (std::fabs(std::hypot(s.x, s.y) - bo.hole_radius) < 1e-9 &&
        std::fabs(std::hypot(t.x, t.y) - bo.hole_radius) < 1e-9) {
      const Vec3 axis_point{0, 0, s.z};
      innermost_rim_chord = std::min(innermost_rim_chord,
                                     norm(closest_point_on_segment(axis_point, s, t) - axis_point));
    }
  }
  EXPECT_LT(innermost_rim_chord, bo.hole_radius);
  size_t moved_on_line = 0;
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    const Vec3 p0 = original.points[i], p = m.points[i];
    switch (f.kind(i)) {
      case FeatureNodeKind::Fixed:
        EXPECT_EQ(p.x, p0.x);
        EXPECT_EQ(p.y, p0.y);
        EXPECT_EQ(p.z, p0.z);
        break;
      case FeatureNodeKind::Line: {
        const auto e0 = equations(p0), e = equations(p);
        for (int k = 0; k < 6; ++k) {
          if (e0[k]) {
            EXPECT_TRUE(e[k]) << "node " << i << " left equation " << k;
          }
        }
        const double r0 = std::hypot(p0.x, p0.y);
        if (std::fabs(r0 - bo.hole_radius) < 1e-9) {
          // A rim node: on the original rim polygon, so inside the circle and outside the
          // innermost of the rim's original chords.
          EXPECT_LE(std::hypot(p.x, p.y), bo.hole_radius + 1e-12);
          EXPECT_GE(std::hypot(p.x, p.y), innermost_rim_chord - 1e-12);
        }
        moved_on_line += norm(p - p0) > 1e-6;
        break;
      }
      case FeatureNodeKind::Free: {
        // Top and bottom face nodes keep their z; wall nodes keep their wall.
        const auto e0 = equations(p0), e = equations(p);
        for (int k = 0; k < 6; ++k) {
          if (e0[k]) {
            EXPECT_TRUE(e[k]) << "node " << i;
          }
        }
        break;
      }
    }
  }
  EXPECT_GT(moved_on_line, line_nodes / 2);  // the lines do slide
}

TEST(SurfaceSso, PinnedNodesAreBitIdenticalAndNoElementFlips) {
  Mesh m = generate_noisy_sphere({}).mesh;
  const Mesh original = m;
  std::vector<uint32_t> pins;
  for (uint32_t i = 0; i < m.num_nodes(); i += 7) pins.push_back(i);
  SurfaceSso sso(m, SurfaceSsoOptions{}, pins);
  for (int cycle = 0; cycle < 20; ++cycle) {
    sso.cycle(m);
    ASSERT_EQ(count_invalid_surface_elements(m), 0u);
  }
  for (uint32_t i : pins) {
    EXPECT_EQ(m.points[i].x, original.points[i].x);
    EXPECT_EQ(m.points[i].y, original.points[i].y);
    EXPECT_EQ(m.points[i].z, original.points[i].z);
  }
}

TEST(SurfaceSso, OrientationGuardRejectsFlippedElements) {
  Mesh m = testing::grid_mesh({3, 3, testing::GridCells::Triangles, 0.0, 1});
  Mesh s = embedded(m, random_rigid(5));
  EXPECT_EQ(count_invalid_surface_elements(s), 0u);
  // Push an interior node across its neighbours (in the plane): its elements turn over.
  const Rigid g = random_rigid(5);
  s.points[5] = g.apply({2.0, 2.0, 0});
  EXPECT_GT(count_invalid_surface_elements(s), 0u);
}

// The geometric guard: no original node ends farther than max_deviation mean edge lengths from
// the smoothed surface (checked by brute force over every smoothed triangle).
TEST(SurfaceSso, GeometricGuardBoundsOriginalNodeDeviation) {
  NoisySphereOptions so;
  so.subdivisions = 3;
  so.radial_noise = 0.3;  // a bumpy surface, where sliding nodes cut the bumps
  const Mesh original = generate_noisy_sphere(so).mesh;
  Mesh m = original;
  SurfaceSsoOptions o;
  o.max_deviation = 0.01;
  SurfaceSso sso(m, o);
  for (int cycle = 0; cycle < 15; ++cycle) sso.cycle(m);
  const double limit = o.max_deviation * mean_edge_length(original);
  double worst = 0;
  for (const Vec3& p : original.points)
    worst = std::max(worst, testing::distance_to_triangles(m, p));
  EXPECT_LE(worst, limit * (1 + 1e-12));
}

TEST(SurfaceSso, NoProjectionWithoutQemDriftsFurther) {
  // The paper's claim for eq. 9-10: without projection the quadric k keeps the nodes nearer the
  // original surface than eq. 5's k.
  NoisySphereOptions so;
  so.subdivisions = 3;
  const Mesh original = generate_noisy_sphere(so).mesh;
  auto drift = [&](SurfaceSsoOptions::Shrink shrink) {
    Mesh m = original;
    SurfaceSsoOptions o;
    o.project = false;
    o.tangential = false;
    o.max_deviation = 0;
    o.shrink = shrink;
    SurfaceSso sso(m, o);
    for (int cycle = 0; cycle < 30; ++cycle) sso.cycle(m);
    double worst = 0;
    for (const Vec3& p : m.points) worst = std::max(worst, std::fabs(norm(p) - 1));
    return worst;
  };
  EXPECT_LT(drift(SurfaceSsoOptions::Shrink::Qem), drift(SurfaceSsoOptions::Shrink::MeanEdge));
}

// The jittered copy of a surface keeps its connectivity and puts every node back on the input's
// triangles; it is worse than the input and has no flipped element.
TEST(SurfaceSso, JitteredSurfaceStaysOnTheInput) {
  NoisySphereOptions so;
  so.subdivisions = 3;
  so.jitter = 0;
  const Mesh input = generate_noisy_sphere(so).mesh;
  SurfaceJitterOptions jo;
  const Mesh m = generate_jittered_surface(input, jo).mesh;
  ASSERT_EQ(m.elem_nodes, input.elem_nodes);
  const TriangleBvh bvh = TriangleBvh::from_mesh(input);
  size_t moved = 0;
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    EXPECT_LT(bvh.closest_point(m.points[i]).distance, 1e-12);
    moved += norm(m.points[i] - input.points[i]) > 1e-6;
  }
  EXPECT_GT(moved, m.num_nodes() / 2);
  double mean0, min0, mean, min;
  mean_min_quality(input, Metric::Auto, &mean0, &min0);
  mean_min_quality(m, Metric::Auto, &mean, &min);
  EXPECT_LT(mean, mean0 - 0.1);
  EXPECT_GE(min, 0.05);
}

}  // namespace
}  // namespace meshsmooth
