// The editor's surface view: the 3D camera, picking by ray, the live geometric error and the
// surface smoothing options as commands. GL-free (studio_logic_tests).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "app/studio/camera3d.h"
#include "app/studio/commands.h"
#include "app/studio/document.h"
#include "app/studio/geometric_error.h"
#include "app/studio/picking.h"
#include "app/studio/script.h"
#include "generate/generate_surface.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth::studio {
namespace {

double distance_to_ray(const Ray& r, Vec3 p) {
  const Vec3 d = p - r.origin;
  return norm(d - dot(d, r.dir) * r.dir);
}

Camera3D some_camera() {
  Camera3D cam;
  cam.center = {0.3, -1.2, 2.5};
  cam.distance = 4.0;
  cam.yaw = 0.7;
  cam.pitch = -0.4;
  cam.scene_radius = 1.5;
  return cam;
}

using testing::add_square;
using testing::stacked_squares;

Command command(CommandKind k, long n) {
  Command c;
  c.kind = k;
  c.n = n;
  return c;
}

}  // namespace

TEST(StudioCamera3D, OrbitKeepsTheDistanceToTheCentre) {
  Camera3D cam = some_camera();
  const Vec3 c = cam.center;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> drag(-300, 300);
  for (int i = 0; i < 200; ++i) {
    cam.orbit(drag(rng), drag(rng));
    EXPECT_NEAR(norm(cam.eye() - c), 4.0, 1e-12);
    EXPECT_LE(std::abs(cam.pitch), Camera3D::kMaxPitch);
    Vec3 f, r, u;
    cam.basis(&f, &r, &u);  // an orthonormal frame at every pitch reached
    EXPECT_NEAR(norm(f), 1, 1e-12);
    EXPECT_NEAR(dot(f, r), 0, 1e-12);
    EXPECT_NEAR(dot(f, u), 0, 1e-12);
    EXPECT_GT(u.y, 0);  // the turntable never turns upside down
  }
  EXPECT_EQ(cam.center.x, c.x);
  EXPECT_EQ(cam.center.z, c.z);
}

TEST(StudioCamera3D, FitFramesTheBoundingSphere) {
  for (Viewport vp : {Viewport{800, 600}, Viewport{400, 900}}) {
    Camera3D cam = some_camera();
    const Vec3 c{5, -3, 2};
    const double radius = 2.5, margin = 0.05;
    cam.fit(c, radius, vp, margin);
    // The centre is at the viewport's centre; the whole sphere is inside; the silhouette reaches
    // the narrower side at (1 - 2 margin) of the half field of view's angle.
    ScreenPoint sc = cam.to_screen(c, vp);
    EXPECT_NEAR(sc.x, vp.width / 2, 1e-9);
    EXPECT_NEAR(sc.y, vp.height / 2, 1e-9);
    const double half_y = 0.5 * cam.fov_y;
    const double half_x = std::atan(std::tan(half_y) * vp.width / vp.height);
    const double half = std::min(half_x, half_y) * (1 - 2 * margin);
    EXPECT_NEAR(std::asin(radius / cam.distance), half, 1e-12);
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    for (int i = 0; i < 2000; ++i) {
      const Vec3 p = c + radius * normalized(Vec3{g(rng), g(rng), g(rng)});
      ScreenPoint s = cam.to_screen(p, vp);
      EXPECT_GT(s.depth, 0);
      EXPECT_GT(s.x, 0);
      EXPECT_LT(s.x, vp.width);
      EXPECT_GT(s.y, 0);
      EXPECT_LT(s.y, vp.height);
    }
  }
}

TEST(StudioCamera3D, RayThroughTheScreenCentreHitsTheCentre) {
  Camera3D cam = some_camera();
  const Viewport vp{640, 480};
  const Ray r = cam.ray({320, 240}, vp);
  EXPECT_LT(distance_to_ray(r, cam.center), 1e-12);
  EXPECT_NEAR(dot(cam.center - r.origin, r.dir), cam.distance, 1e-12);
  // Any pixel's ray projects back onto that pixel at every depth along it.
  for (Vec2 px : {Vec2{0, 0}, Vec2{17, 401}, Vec2{639, 479}}) {
    const Ray q = cam.ray(px, vp);
    for (double t : {0.5, 3.0, 40.0}) {
      ScreenPoint s = cam.to_screen(q.origin + t * q.dir, vp);
      EXPECT_NEAR(s.x, px.x, 1e-9);
      EXPECT_NEAR(s.y, px.y, 1e-9);
    }
  }
}

TEST(StudioCamera3D, MatricesAgreeWithToScreen) {
  Camera3D cam = some_camera();
  const Viewport vp{800, 500};
  const auto v = cam.view_matrix(), p = cam.projection_matrix(vp);
  auto apply = [](const std::array<double, 16>& m, const std::array<double, 4>& x) {
    std::array<double, 4> y{};
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < 4; ++k) y[size_t(row)] += m[size_t(4 * k + row)] * x[size_t(k)];
    return y;
  };
  for (Vec3 w : {cam.center, Vec3{0.9, -0.5, 2.0}, Vec3{-0.2, -1.9, 3.1}}) {
    const auto clip = apply(p, apply(v, {w.x, w.y, w.z, 1}));
    const ScreenPoint s = cam.to_screen(w, vp);
    EXPECT_NEAR(clip[3], s.depth, 1e-9);  // w_clip is the eye-space depth
    EXPECT_NEAR((clip[0] / clip[3] + 1) * vp.width / 2, s.x, 1e-9);
    EXPECT_NEAR((1 - clip[1] / clip[3]) * vp.height / 2, s.y, 1e-9);
    EXPECT_GT(clip[2] / clip[3], -1);  // within the scene radius: inside near and far
    EXPECT_LT(clip[2] / clip[3], 1);
  }
}

TEST(StudioCamera3D, ZoomKeepsThePointUnderTheCursorAndPanFollowsIt) {
  Camera3D cam = some_camera();
  const Viewport vp{800, 600};
  for (Vec2 cursor : {Vec2{400, 300}, Vec2{100, 500}, Vec2{790, 10}}) {
    // The point under the cursor on the plane through the centre facing the eye.
    Vec3 f, r, u;
    cam.basis(&f, &r, &u);
    const Ray ray = cam.ray(cursor, vp);
    const Vec3 p = ray.origin + (cam.distance / dot(ray.dir, f)) * ray.dir;
    const double before = cam.distance;
    cam.zoom_at(cursor, 1.6, vp);
    EXPECT_NEAR(cam.distance, before / 1.6, 1e-12);
    ScreenPoint s = cam.to_screen(p, vp);
    EXPECT_NEAR(s.x, cursor.x, 1e-7);
    EXPECT_NEAR(s.y, cursor.y, 1e-7);
  }
  const Vec3 grabbed = cam.center;
  cam.pan(25, -40, vp);
  ScreenPoint s = cam.to_screen(grabbed, vp);
  EXPECT_NEAR(s.x, 400 + 25, 1e-9);
  EXPECT_NEAR(s.y, 300 - 40, 1e-9);
}

TEST(StudioPicking3D, RayCastFindsTheNearestElementAndHidesNodesBehindIt) {
  const Mesh m = stacked_squares();  // elements 0, 1 at z = 0; 2, 3 at z = 1
  const Ray down{{0.7, 0.2, 5}, {0, 0, -1}};
  auto hit = ray_cast(m, down);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->element, 2u);  // (0.7, 0.2) lies in triangle (0, 1, 2) of the upper square
  EXPECT_NEAR(hit->t, 4.0, 1e-12);
  const Ray up{{0.2, 0.7, -5}, {0, 0, 1}};
  hit = ray_cast(m, up);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->element, 1u);  // from below, the lower square first, triangle (0, 2, 3)
  EXPECT_NEAR(hit->t, 5.0, 1e-12);
  EXPECT_FALSE(ray_cast(m, Ray{{2, 2, 5}, {0, 0, -1}}));

  // Looking down -z at the squares' middle: the lower square's nodes are behind the upper one.
  // At node 0's pixel the upper square is in front, so the visible node nearest to that pixel is
  // the upper corner above it, node 4 (about 22 px away), never node 0 itself.
  Camera3D cam;
  cam.center = {0.5, 0.5, 0.5};
  cam.distance = 4;
  const Viewport vp{400, 400};
  const ScreenPoint s0 = cam.to_screen(m.points[0], vp);
  const Vec2 px{s0.x, s0.y};
  hit = ray_cast(m, cam.ray(px, vp));
  ASSERT_TRUE(hit);
  EXPECT_GE(hit->element, 2u);
  auto node = nearest_node_3d(m, cam, vp, px, 40, hit->t, 1e-6);
  ASSERT_TRUE(node);
  EXPECT_EQ(*node, 4u);
  // Without the surface in front (depth +inf), node 0 itself is nearest.
  node = nearest_node_3d(m, cam, vp, px, 40, std::numeric_limits<double>::infinity(), 1e-6);
  ASSERT_TRUE(node);
  EXPECT_EQ(*node, 0u);
  EXPECT_FALSE(nearest_node_3d(m, cam, vp, {-500, -500}, 5, hit->t, 1e-6));
}

TEST(StudioGeometricError, ZeroForItselfAndTheShiftForAShiftedPlane) {
  Mesh a;
  a.dim = 3;
  add_square(a, 0.0);
  build_topology(a);
  GeometricErrorMeter meter(a);
  EXPECT_NEAR(meter.measure(a), 0.0, 1e-12);
  // The square moved along its normal by d: every point's closest point is its own translate,
  // both ways, so the Hausdorff distance is d; mean edge length over the triangles' edges
  // (1, 1, sqrt 2 each): (2 + sqrt 2) / 3.
  Mesh b = a;
  const double d = 0.03;
  for (Vec3& p : b.points) p.z += d;
  const double mean_edge = (2 + std::sqrt(2.0)) / 3;
  EXPECT_NEAR(mean_edge_length(a), mean_edge, 1e-12);
  EXPECT_NEAR(meter.measure(b), d / mean_edge, 1e-12);
}

TEST(StudioDocument, SurfaceCyclesRecordTheGeometricErrorAndPlanarOnesDoNot) {
  NoisySphereOptions o;
  o.subdivisions = 2;
  Document doc;
  doc.load(generate_noisy_sphere(o).mesh, "sphere");
  ASSERT_TRUE(doc.measures_geometric_error());
  ASSERT_EQ(doc.convergence().size(), 1u);
  EXPECT_EQ(doc.convergence()[0].geometric_error, 0.0);
  ASSERT_TRUE(apply(doc, command(CommandKind::Step, 3)).ok);
  ASSERT_EQ(doc.convergence().size(), 4u);
  for (size_t i = 1; i < 4; ++i) {
    EXPECT_GT(doc.convergence()[i].geometric_error, 0.0) << i;  // nodes moved off the facets
    EXPECT_LT(doc.convergence()[i].geometric_error, 0.5) << i;  // projection keeps the shape
  }
  EXPECT_GT(doc.convergence()[3].mean, doc.convergence()[0].mean);
  // The background path measures too, on its worker thread.
  doc.background_jobs = true;
  ASSERT_TRUE(apply(doc, command(CommandKind::Step, 2)).ok);
  doc.finish_job();
  ASSERT_EQ(doc.convergence().size(), 6u);
  EXPECT_GT(doc.convergence()[5].geometric_error, 0.0);

  Mesh planar;
  planar.dim = 2;
  add_square(planar, 0.0);
  validate_mesh(planar, "square");
  doc.load(planar, "square");
  EXPECT_FALSE(doc.measures_geometric_error());
  EXPECT_LT(doc.convergence()[0].geometric_error, 0);
}

// Undo and pin edits hand the engine new positions and pins, but its reference stays the surface
// as loaded: smoothing on from an undone state gives exactly what smoothing on from that state
// did the first time. (The engine once was rebuilt from the undone positions, so it projected
// onto a surface that had already moved, and its quadrics came from that surface too.)
TEST(StudioDocument, UndoAndPinEditsKeepTheLoadedSurfaceAsReference) {
  NoisySphereOptions o;
  o.subdivisions = 2;
  const Mesh sphere = generate_noisy_sphere(o).mesh;
  const auto step = [](Document& d, long n) {
    ASSERT_TRUE(apply(d, command(CommandKind::Step, n)).ok);
  };
  Document straight;
  straight.load(sphere, "sphere");
  step(straight, 3);
  step(straight, 2);

  Document edited;
  edited.load(sphere, "sphere");
  step(edited, 5);
  ASSERT_TRUE(apply(edited, command(CommandKind::Undo, 0)).ok);
  ASSERT_TRUE(apply(edited, command(CommandKind::Undo, 0)).ok);
  ASSERT_EQ(edited.cycle(), 3);
  // A pin toggled on and off again changes nothing but marks the engine out of date.
  ASSERT_TRUE(apply(edited, command(CommandKind::TogglePin, 7)).ok);
  ASSERT_TRUE(apply(edited, command(CommandKind::TogglePin, 7)).ok);
  step(edited, 2);

  const std::vector<Vec3>& a = straight.mesh().points;
  const std::vector<Vec3>& b = edited.mesh().points;
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, norm(a[i] - b[i]));
  EXPECT_EQ(worst, 0.0);
  EXPECT_EQ(straight.convergence().back().geometric_error,
            edited.convergence().back().geometric_error);
}

TEST(StudioCommands, SurfaceOptionsAreCommandsAndScriptLines) {
  NoisySphereOptions o;
  o.subdivisions = 1;
  Document doc;
  doc.load(generate_noisy_sphere(o).mesh, "sphere");
  auto run = [&](const std::string& line) { return apply(doc, *parse_script_line(line)); };
  ASSERT_TRUE(run("project off").ok);
  EXPECT_FALSE(doc.smooth_options().surface.project);
  ASSERT_TRUE(run("project on").ok);
  EXPECT_TRUE(doc.smooth_options().surface.project);
  ASSERT_TRUE(run("feature-angle 45").ok);
  EXPECT_EQ(doc.smooth_options().surface.feature_angle_deg, 45.0);
  ASSERT_TRUE(run("max-deviation 0.01").ok);
  EXPECT_EQ(doc.smooth_options().surface.max_deviation, 0.01);
  EXPECT_FALSE(run("feature-angle 200").ok);
  EXPECT_EQ(doc.smooth_options().surface.feature_angle_deg,
            45.0);  // a refused value changes nothing
  EXPECT_FALSE(run("max-deviation -1").ok);
  EXPECT_THROW(parse_script_line("project maybe"), std::invalid_argument);
  EXPECT_THROW(parse_script_line("feature-angle"), std::invalid_argument);
  // The changed feature angle reaches the engine: cycles still run and keep the sphere valid.
  ASSERT_TRUE(run("step 2").ok);
  EXPECT_EQ(doc.convergence().back().invalid, 0u);
}

}  // namespace meshsmooth::studio
