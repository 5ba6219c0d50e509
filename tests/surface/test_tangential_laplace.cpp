// The tangential Laplacian (`--method laplace` on surfaces, core/surface/tangential_laplace.h):
// never flipping (the guard on a fan whose mean would flip), pins and feature corners kept,
// feature-line nodes on their lines, nodes on the input surface, the mean raised, the same bytes
// for any thread count, and the fan's centre for a symmetric flat fan.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/io/io.h"
#include "core/smoother/smoother.h"
#include "core/surface/sso_surface.h"
#include "core/surface/tangential_laplace.h"
#include "generate/generate_surface.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

struct NamedMesh {
  std::string name;
  Mesh mesh;
};

std::vector<NamedMesh> surfaces() {
  NoisySphereOptions so;
  so.subdivisions = 3;
  HoledBlockOptions bo;
  bo.around = 32, bo.radial = bo.vertical = 4;
  return {{"noisy sphere", generate_noisy_sphere(so).mesh},
          {"bunny", read_mesh(std::string(MESHSMOOTH_SOURCE_DIR) + "/assets/bunny.obj")},
          {"holed block", generate_holed_block(bo).mesh}};
}

SmoothOptions laplace_options() {
  SmoothOptions o;
  o.method = SmoothMethod::Laplace;
  o.stop.tol = 0;  // every cycle asked for
  return o;
}

TEST(TangentialLaplace, NeverFlipsAfter10And50Cycles) {
  for (const NamedMesh& s : surfaces()) {
    ASSERT_EQ(count_invalid_surface_elements(s.mesh), 0u) << s.name;
    Smoother smoother(s.mesh, laplace_options());
    for (int c = 1; c <= 50; ++c) {
      const CycleReport r = smoother.step();
      EXPECT_EQ(r.invalid, 0u) << s.name << " cycle " << c;
      if (c == 10 || c == 50) {
        EXPECT_EQ(count_invalid_surface_elements(smoother.mesh()), 0u) << s.name << " " << c;
      }
    }
  }
}

TEST(TangentialLaplace, PinnedNodesAreBitIdentical) {
  for (const NamedMesh& s : surfaces()) {
    SmoothOptions o = laplace_options();
    o.stop.cycles = 20;
    for (uint32_t i = 0; i < s.mesh.num_nodes(); i += 7) o.boundary.pins.push_back(i);
    Smoother smoother(s.mesh, o);
    smoother.run();
    size_t moved = 0;
    for (size_t i = 0; i < s.mesh.num_nodes(); ++i) {
      const Vec3 a = smoother.mesh().points[i], b = s.mesh.points[i];
      if (i % 7 == 0) {
        EXPECT_TRUE(a.x == b.x && a.y == b.y && a.z == b.z) << s.name << " node " << i;
      } else {
        moved += !(a.x == b.x && a.y == b.y && a.z == b.z);
      }
    }
    EXPECT_GT(moved, s.mesh.num_nodes() / 2) << s.name;  // the other nodes did move
  }
}

TEST(TangentialLaplace, FeatureCornersStayAndLineNodesStayOnTheirLines) {
  HoledBlockOptions bo;
  bo.around = 32, bo.radial = bo.vertical = 4;
  const Mesh block = generate_holed_block(bo).mesh;
  const SurfaceSso reference(block, SurfaceSsoOptions{});  // the default feature rules
  const FeatureLines& lines = reference.features();
  ASSERT_GT(lines.num_line_nodes(), 0u);
  SmoothOptions o = laplace_options();
  o.stop.cycles = 30;
  Smoother smoother(block, o);
  smoother.run();
  size_t corners = 0, line_moved = 0;
  const double edge = mean_edge_length(block);
  for (size_t i = 0; i < block.num_nodes(); ++i) {
    const Vec3 p = smoother.mesh().points[i];
    if (lines.kind(i) == FeatureNodeKind::Fixed) {
      corners++;
      EXPECT_TRUE(p.x == block.points[i].x && p.y == block.points[i].y && p.z == block.points[i].z)
          << "corner " << i;
    } else if (lines.kind(i) == FeatureNodeKind::Line) {
      EXPECT_LT(norm(lines.project(i, p) - p), 1e-12 * edge) << "line node " << i;
      line_moved += norm(p - block.points[i]) > 1e-6 * edge;
    }
  }
  EXPECT_EQ(corners, 8u);  // the box corners
  EXPECT_GT(line_moved, 0u);
}

TEST(TangentialLaplace, RaisesTheNoisySphereMean) {
  NoisySphereOptions so;
  so.subdivisions = 3;
  SmoothOptions o = laplace_options();
  o.stop.cycles = 10;
  Smoother smoother(generate_noisy_sphere(so).mesh, o);
  const RunReport r = smoother.run();
  EXPECT_GT(r.mean_after, r.mean_before + 0.1);
  EXPECT_EQ(r.invalid_after, 0u);
}

TEST(TangentialLaplace, NodesStayOnTheInputSurface) {
  for (const NamedMesh& s : surfaces()) {
    SmoothOptions o = laplace_options();
    o.stop.cycles = 10;
    ASSERT_TRUE(o.surface.project);
    Smoother smoother(s.mesh, o);
    smoother.run();
    const SurfaceSso reference(s.mesh, SurfaceSsoOptions{});
    const double edge = mean_edge_length(s.mesh);
    double worst = 0;
    for (const Vec3& p : smoother.mesh().points)
      worst = std::max(worst, norm(reference.surface().closest_point(p).point - p));
    EXPECT_LT(worst, 1e-9 * edge) << s.name;
  }
}

TEST(TangentialLaplace, SameBytesFor1And2Threads) {
  NoisySphereOptions so;
  so.subdivisions = 5;  // 10,242 nodes: above the engine's one-thread size, so the loops split
  const Mesh sphere = generate_noisy_sphere(so).mesh;
  SmoothOptions o = laplace_options();
  o.stop.cycles = 10;
  const int saved = omp_get_max_threads();
  std::vector<Vec3> results[2];
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Smoother smoother(sphere, o);
    smoother.run();
    results[threads - 1] = smoother.mesh().points;
  }
  omp_set_num_threads(saved);
  ASSERT_EQ(results[0].size(), results[1].size());
  EXPECT_EQ(0, std::memcmp(results[0].data(), results[1].data(), results[0].size() * sizeof(Vec3)));
  EXPECT_NE(0,
            std::memcmp(results[0].data(), sphere.points.data(), results[0].size() * sizeof(Vec3)));
}

// A rotation about the axis (1, 2, 3) by 0.7 rad, then a shift: the fan's plane is not z = const,
// so the mesh is a surface in space.
Vec3 place(Vec3 p) {
  const Vec3 k = normalized(Vec3{1, 2, 3});
  const double c = std::cos(0.7), s = std::sin(0.7);
  return c * p + s * cross(k, p) + (dot(k, p) * (1 - c)) * k + Vec3{0.3, -1.2, 2.5};
}

TEST(TangentialLaplace, FreeNodeOfASymmetricFlatFanGoesToItsCentre) {
  // A regular hexagon around one free node placed off centre; the rim is the fixed boundary.
  Mesh fan;
  fan.points.push_back(place({0.3, -0.2, 0}));
  for (int k = 0; k < 6; ++k) {
    const double a = k * M_PI / 3;
    fan.points.push_back(place({std::cos(a), std::sin(a), 0}));
  }
  for (uint32_t k = 0; k < 6; ++k) {
    fan.elem_nodes.insert(fan.elem_nodes.end(), {0, 1 + k, 1 + (k + 1) % 6});
    fan.elem_offsets.push_back(uint32_t(fan.elem_nodes.size()));
  }
  testing::validate_as_surface(fan, "fan");
  ASSERT_EQ(fan.dim, 3);
  Smoother smoother(fan, laplace_options());
  smoother.step();
  EXPECT_LT(norm(smoother.mesh().points[0] - place({0, 0, 0})), 1e-12);
  for (size_t i = 1; i < 7; ++i) EXPECT_EQ(smoother.mesh().points[i].x, fan.points[i].x);
}

TEST(TangentialLaplace, GuardKeepsTheMeanOfADartFanFromFlipping) {
  // One free node at the origin of a dart-shaped fan: its neighbours' mean, (1, 0), lies inside
  // the dart's long arm but outside the fan's kernel, so the unguarded move turns the two
  // triangles at the arm's root over.
  const Vec3 ring[] = {{0.2, -0.1, 0}, {3, -0.1, 0},   {3.2, 0, 0},  {3, 0.1, 0},
                       {0.2, 0.1, 0},  {-0.5, 0.5, 0}, {-0.6, 0, 0}, {-0.5, -0.5, 0}};
  Mesh fan;
  fan.points.push_back(place({0, 0, 0}));
  for (const Vec3& p : ring) fan.points.push_back(place(p));
  for (uint32_t k = 0; k < 8; ++k) {
    fan.elem_nodes.insert(fan.elem_nodes.end(), {0, 1 + k, 1 + (k + 1) % 8});
    fan.elem_offsets.push_back(uint32_t(fan.elem_nodes.size()));
  }
  testing::validate_as_surface(fan, "dart");
  ASSERT_EQ(count_invalid_surface_elements(fan), 0u);
  for (bool guard : {false, true}) {
    SmoothOptions o = laplace_options();
    o.guard.enabled = guard;
    Smoother smoother(fan, o);
    const CycleReport r = smoother.step();
    if (guard) {
      EXPECT_EQ(r.invalid, 0u);
      EXPECT_GT(r.nodes_reset, 0u);
      EXPECT_GT(norm(smoother.mesh().points[0] - fan.points[0]), 0.01);  // it still moved
    } else {
      EXPECT_EQ(r.invalid, 2u);
      EXPECT_LT(norm(smoother.mesh().points[0] - place({1, 0, 0})), 1e-12);
    }
  }
}

}  // namespace
}  // namespace meshsmooth
