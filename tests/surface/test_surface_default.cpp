// The default surface pipeline (SSO-QEM cycles, the guarded polish, the worst-element pass with
// its surface node search, the tolerance pass) as properties on several surfaces: nothing flips,
// the Hausdorff distance that compare measures stays within --max-deviation, the minimum never
// falls below the input's and rises where it can, feature lines are real and kept. Plus the
// sliver-sphere regression of issue 13: slivers' noisy normals no longer freeze nodes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/io/io.h"
#include "core/mesh/error.h"
#include "core/quality/stats.h"
#include "core/smoother/option_table.h"
#include "core/smoother/smoother.h"
#include "core/surface/features.h"
#include "core/surface/sso_surface.h"
#include "core/surface/surface_distance.h"
#include "core/surface/tolerance.h"
#include "generate/generate_surface.h"

namespace meshsmooth {
namespace {

struct NamedMesh {
  std::string name;
  Mesh mesh;
};

Mesh validated(Mesh m) {
  build_topology(m);
  return m;
}

Mesh bunny() {
  return validated(read_mesh(std::string(MESHSMOOTH_SOURCE_DIR) + "/assets/bunny.obj"));
}

// The bunny jittered along itself to about the paper's starting quality (docs/results-surface.md):
// its slivers' edges made feature loops, and the tolerance pass's pull-backs lowered what the
// finish pass had lifted.
Mesh jittered_bunny() {
  SurfaceJitterOptions j;
  j.jitter = 0.8;
  return generate_jittered_surface(bunny(), j).mesh;
}

std::vector<NamedMesh> surfaces() {
  NoisySphereOptions sphere;
  sphere.subdivisions = 3;
  NoisySphereOptions slivers = sphere;
  slivers.jitter = 0.6;
  slivers.quality_floor = 1e-4;
  slivers.seed = 2;
  HoledBlockOptions block;
  block.around = 32, block.radial = block.vertical = 4;
  HoledBlockOptions quads = block;
  quads.quads = true;
  return {{"noisy sphere", generate_noisy_sphere(sphere).mesh},
          {"sliver sphere", generate_noisy_sphere(slivers).mesh},
          {"holed block", generate_holed_block(block).mesh},
          {"quad holed block", generate_holed_block(quads).mesh},
          {"bunny", bunny()},
          {"jittered bunny", jittered_bunny()}};
}

double min_quality(const Mesh& m) {
  double mean = 0, min = 0;
  mean_min_quality(m, Metric::Auto, &mean, &min);
  return min;
}

// The edges of a feature-line set, as sorted pairs.
std::set<std::pair<uint32_t, uint32_t>> edge_set(const FeatureLines& f) {
  std::set<std::pair<uint32_t, uint32_t>> s;
  for (size_t k = 0; k + 1 < f.edges().size(); k += 2) s.insert({f.edges()[k], f.edges()[k + 1]});
  return s;
}

// Every edge of `truth` is in `found`, and at most `extra_allowed` edges of `found` are not.
void expect_edges(const std::set<std::pair<uint32_t, uint32_t>>& truth,
                  const std::set<std::pair<uint32_t, uint32_t>>& found, size_t extra_allowed,
                  const char* what) {
  std::vector<std::pair<uint32_t, uint32_t>> missing, extra;
  std::set_difference(truth.begin(), truth.end(), found.begin(), found.end(),
                      std::back_inserter(missing));
  std::set_difference(found.begin(), found.end(), truth.begin(), truth.end(),
                      std::back_inserter(extra));
  std::string list;
  for (const auto& e : missing)
    list += " -" + std::to_string(e.first) + "-" + std::to_string(e.second);
  for (const auto& e : extra)
    list += " +" + std::to_string(e.first) + "-" + std::to_string(e.second);
  EXPECT_TRUE(missing.empty() && extra.size() <= extra_allowed) << what << ":" << list;
}

TEST(SurfaceDefault, NoFlipErrorWithinToleranceMinNeverFalls) {
  for (const double tolerance : {0.05, 0.02}) {
    for (const NamedMesh& s : surfaces()) {
      SmoothOptions o;
      o.surface.max_deviation = tolerance;
      Smoother smoother(s.mesh, o);
      const RunReport r = smoother.run();
      const Mesh& out = smoother.mesh();
      EXPECT_EQ(count_invalid_surface_elements(out), 0u) << s.name;
      EXPECT_GE(min_quality(out), min_quality(s.mesh)) << s.name;
      EXPECT_GT(r.mean_after, r.mean_before + 0.01) << s.name;
      // The promise: compare's own measure within the tolerance.
      const SurfaceDistance d = surface_distance(s.mesh, out);
      EXPECT_LE(d.hausdorff_relative, tolerance) << s.name << " at " << tolerance;
      EXPECT_TRUE(r.tolerance.ran) << s.name;
    }
  }
}

TEST(SurfaceDefault, TheMinimumRisesOnEverySurfaceWithFreeNodes) {
  for (const NamedMesh& s : surfaces()) {
    Smoother smoother(s.mesh, SmoothOptions{});
    const RunReport r = smoother.run();
    const std::vector<WorstElement> worst = smoother.explain_worst(1);
    ASSERT_EQ(worst.size(), 1u);
    // Either it rose, or the report says why it could not.
    if (!(r.min_after > r.min_before + 1e-3)) {
      EXPECT_TRUE(worst[0].verdict == WorstVerdict::AllNodesFixed ||
                  worst[0].verdict == WorstVerdict::AtCeiling)
          << s.name << ": " << worst[0].message;
    }
  }
}

// Issue 13's regression: a jittered sphere whose worst triangles are slivers (radius ratio below
// 0.001). Their normals are noise; judged as they are they made feature lines that froze their
// nodes, and the minimum stayed at 0.0006. With trusted normals and chains the sphere has no
// feature line and the default lifts the minimum past 0.9.
TEST(SurfaceDefault, SliverSphereMinimumExceeds09) {
  NoisySphereOptions so;
  so.jitter = 0.6;
  so.quality_floor = 1e-4;
  so.seed = 2;
  const Mesh sphere = generate_noisy_sphere(so).mesh;
  ASSERT_LT(min_quality(sphere), 1e-3);
  EXPECT_TRUE(FeatureLines(sphere, FeatureOptions{}).edges().empty());
  Smoother smoother(sphere, SmoothOptions{});
  const RunReport r = smoother.run();
  EXPECT_GT(r.min_after, 0.9);
  EXPECT_GT(r.mean_after, 0.99);
  EXPECT_EQ(count_invalid_surface_elements(smoother.mesh()), 0u);
}

// The holed block's sharp edges (90 degrees: the outline, the box's vertical edges, the hole's
// rims) are found on the unjittered block, where every dihedral angle is exact. The jittered
// block (nodes moved along their faces, and feature nodes along their edges: jitter along the
// line) gives exactly the same feature edges, before and after smoothing. With slivers (radius
// ratio down to 1e-4) every sharp edge is still found; a sliver folded against a crease can add
// a two-edge bypass beside it (2 edges on this block), which is counted, not hidden.
TEST(SurfaceFeatures, HoledBlockKeepsEverySharpEdgeUnderJitterAndSlivers) {
  HoledBlockOptions exact;
  exact.around = 32, exact.radial = exact.vertical = 4;
  exact.jitter = 0;
  const std::set<std::pair<uint32_t, uint32_t>> truth =
      edge_set(FeatureLines(generate_holed_block(exact).mesh, FeatureOptions{}));
  // 4 x 32 segments around the outline and the rims (2 each), 4 vertical edges of 4 segments.
  ASSERT_EQ(truth.size(), size_t(4 * 32 + 4 * 4));
  HoledBlockOptions jittered = exact;
  jittered.jitter = 0.45;
  HoledBlockOptions slivers = exact;
  slivers.jitter = 0.6;
  slivers.quality_floor = 1e-4;
  for (const auto& [o, extra] : {std::pair{jittered, size_t(0)}, std::pair{slivers, size_t(2)}}) {
    const Mesh block = generate_holed_block(o).mesh;
    expect_edges(truth, edge_set(FeatureLines(block, FeatureOptions{})), extra, "input");
    // And smoothing keeps them: the result has the same sharp edges.
    Smoother smoother(block, SmoothOptions{});
    smoother.run();
    expect_edges(truth, edge_set(FeatureLines(smoother.mesh(), FeatureOptions{})), extra, "result");
  }
}

// The tolerance pass ends even where it cannot succeed: a node pinned far from where it was
// loaded (as the editor allows) keeps its elements over the limit; the pass puts every other node
// back as needed, stops, and says how many elements stay over.
TEST(SurfaceTolerance, EndsAndReportsElementsItCannotFix) {
  NoisySphereOptions so;
  so.subdivisions = 3;
  const Mesh sphere = generate_noisy_sphere(so).mesh;
  const uint32_t pinned = 7;
  const SurfaceSso sso(sphere, SurfaceSsoOptions{}, {pinned});
  Mesh moved = sphere;
  moved.points[pinned] = 1.2 * moved.points[pinned];  // off the surface, and may not move
  ToleranceOptions o;
  o.max_deviation = 0.05;
  const ToleranceReport r = enforce_tolerance(moved, sso, Metric::Auto, o);
  EXPECT_TRUE(r.ran);
  EXPECT_GT(r.elements_over, 0u);
  EXPECT_GT(r.elements_left, 0u);
  EXPECT_EQ(norm(moved.points[pinned] - 1.2 * sphere.points[pinned]), 0.0);
  // And on a mesh it can fix it fixes everything: the same move on a free node.
  const SurfaceSso free_sso(sphere, SurfaceSsoOptions{});
  Mesh fixable = sphere;
  fixable.points[pinned] = 1.2 * fixable.points[pinned];
  const ToleranceReport fixed = enforce_tolerance(fixable, free_sso, Metric::Auto, o);
  EXPECT_EQ(fixed.elements_left, 0u);
  EXPECT_LE(surface_distance(sphere, fixable).hausdorff_relative, 0.05);
}

// Every node off the surface by up to 1.1 times the limit, in and out along its radius (the
// sphere's normal), so that many samples lie near the limit on both sides. The elements the pass
// finds over the limit are exactly those a brute-force measurement finds (every compare sample of
// their fan triangles against the other surface's BVH), and after the pass compare measures
// within the limit.
// LocalTolerance, the repair climb's check, agrees: never true for an element over the limit.
TEST(SurfaceTolerance, FindsExactlyTheElementsOverTheLimit) {
  NoisySphereOptions so;
  so.subdivisions = 3;
  const Mesh sphere = generate_noisy_sphere(so).mesh;
  const SurfaceSso sso(sphere, SurfaceSsoOptions{});
  const double edge = mean_edge_length(sphere), limit = 0.05 * edge;
  Mesh moved = sphere;
  for (size_t i = 0; i < moved.num_nodes(); ++i) {
    const double off = 1.1 * limit * std::sin(double(i) * 2.39996);
    moved.points[i] = moved.points[i] + off * normalized(moved.points[i]);
  }
  const TriangleBvh original_bvh = TriangleBvh::from_mesh(sphere);
  const TriangleBvh moved_bvh = TriangleBvh::from_mesh(moved);
  const double spacing = SurfaceDistanceOptions{}.spacing_fraction * edge;
  size_t expected = 0, held_locally = 0;
  LocalTolerance local(sso, 0.05);  // the repair climb's check: never true where compare is over
  for (size_t e = 0; e < moved.num_elements(); ++e) {
    const uint32_t* v = moved.element(e);
    bool over = false;
    auto check = [&](const Mesh& from, const TriangleBvh& to) {
      for_each_triangle_sample(
          from.points[v[0]], from.points[v[1]], from.points[v[2]], spacing,
          [&](Vec3 p) { over = over || to.closest_point(p).distance >= limit; });
    };
    check(moved, original_bvh);
    check(sphere, moved_bvh);
    expected += over ? 1 : 0;
    const bool holds = local.holds(moved, {uint32_t(e)});
    EXPECT_FALSE(over && holds) << "element " << e;
    held_locally += holds ? 1 : 0;
  }
  // Local, so it may refuse a few elements compare would let through, not many.
  EXPECT_GE(held_locally, (moved.num_elements() - expected) * 9 / 10);
  ASSERT_GT(expected, moved.num_elements() / 10);
  ASSERT_LT(expected, moved.num_elements() * 9 / 10);
  ToleranceOptions o;
  o.max_deviation = 0.05;
  const ToleranceReport r = enforce_tolerance(moved, sso, Metric::Auto, o);
  EXPECT_EQ(r.elements_over, expected);
  EXPECT_EQ(r.elements_left, 0u);
  EXPECT_LE(surface_distance(sphere, moved).hausdorff_relative, 0.05);
}

// A quad-dominant CAD surface from Gmsh's recombination (tests/data/surface): its quads are
// warped, so their own centroids lie off the fan triangles compare measures. The geometric guard
// sampled those centroids, found every element too far before anything moved and reset 1,170 of
// 1,194 nodes in every cycle. With the fan triangles' samples the cycles move the nodes.
TEST(SurfaceQuads, WarpedGmshQuadsMove) {
  const Mesh part = validated(
      read_mesh(std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/surface/gmsh-quad-part.obj"));
  ASSERT_GT(part.num_elements(), 1000u);
  SmoothOptions o;
  o.stop.tol = 0;
  Smoother smoother(part, o);
  size_t reset = 0;
  for (int c = 0; c < 3; ++c) reset += smoother.step().nodes_reset;
  EXPECT_LT(reset, part.num_nodes() / 10);
  Smoother full(part, SmoothOptions{});
  const RunReport r = full.run();
  EXPECT_GT(r.mean_after, r.mean_before + 0.01);
  EXPECT_GT(r.min_after, r.min_before);
  EXPECT_EQ(count_invalid_surface_elements(full.mesh()), 0u);
  EXPECT_LE(surface_distance(part, full.mesh()).hausdorff_relative, 0.05);
}

TEST(SurfaceFeatures, NoisySpheresHaveNoFeatureLine) {
  for (const NamedMesh& s : surfaces()) {
    if (s.name.find("sphere") != std::string::npos) {
      EXPECT_TRUE(FeatureLines(s.mesh, FeatureOptions{}).edges().empty()) << s.name;
    }
  }
}

// A scan's coarse tessellation has sharp edges that zigzag and stop in the open: the bundled
// bunny had 57 feature edges with 53 corners among their 67 nodes, every one fixed. A CAD part's
// hole rim of 8 segments turns by 45 degrees at every node too, but closes a loop: it stays.
TEST(SurfaceFeatures, ScanZigzagsAreDroppedCoarseRimsKept) {
  const FeatureLines scan(bunny(), FeatureOptions{});
  EXPECT_LE(scan.edges().size() / 2, 20u);
  EXPECT_LE(scan.num_corners(), 12u);
  const Mesh part = validated(
      read_mesh(std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/surface/gmsh-quad-part.obj"));
  const std::set<std::pair<uint32_t, uint32_t>> found =
      edge_set(FeatureLines(part, FeatureOptions{}));
  // The rim at z = 0.3 (nodes 0, 12..18) and at z = 0.6 (8, 124..130).
  for (const auto& e : std::vector<std::pair<uint32_t, uint32_t>>{{0, 12},
                                                                  {12, 13},
                                                                  {13, 14},
                                                                  {14, 15},
                                                                  {15, 16},
                                                                  {16, 17},
                                                                  {17, 18},
                                                                  {0, 18},
                                                                  {8, 124},
                                                                  {124, 125},
                                                                  {125, 126},
                                                                  {126, 127},
                                                                  {127, 128},
                                                                  {128, 129},
                                                                  {129, 130},
                                                                  {8, 130}})
    EXPECT_TRUE(found.count(e)) << e.first << "-" << e.second;
}

TEST(SurfaceFeatures, UserEdgesAreKeptAndBadOnesNamed) {
  NoisySphereOptions so;
  so.subdivisions = 3;
  so.jitter = 0;  // the icosphere: through a node of valence 6 its opposite neighbours line up
  Mesh sphere = generate_noisy_sphere(so).mesh;
  // The straightest path b - a - c through node a: a is a line node, b and c the line's ends.
  const uint32_t a = 100;
  std::vector<uint32_t> ring;
  for (uint32_t j = sphere.node_elem_offsets[a]; j < sphere.node_elem_offsets[a + 1]; ++j)
    for (int i = 0; i < 3; ++i)
      if (sphere.element(sphere.node_elems[j])[i] != a)
        ring.push_back(sphere.element(sphere.node_elems[j])[i]);
  uint32_t b = 0, c = 0;
  double straightest = -2;
  for (uint32_t p : ring)
    for (uint32_t q : ring) {
      const double along = dot(normalized(sphere.points[a] - sphere.points[p]),
                               normalized(sphere.points[q] - sphere.points[a]));
      if (p != q && along > straightest) straightest = along, b = p, c = q;
    }
  ASSERT_GT(straightest, std::cos(20.0 * kPi / 180));
  FeatureOptions o;
  o.user_edges = {b, a, a, c};
  const FeatureLines lines(sphere, o);
  EXPECT_EQ(lines.edges().size(), 4u);
  EXPECT_EQ(lines.kind(a), FeatureNodeKind::Line);
  EXPECT_EQ(lines.kind(b), FeatureNodeKind::Fixed);  // the line's ends
  EXPECT_EQ(lines.kind(c), FeatureNodeKind::Fixed);
  // Through the Smoother, on a jittered copy: the ends stay, the line node stays on the line.
  so.jitter = 0.45;
  const Mesh jittered = generate_noisy_sphere(so).mesh;
  SmoothOptions options;
  options.surface.feature_edges = o.user_edges;
  Smoother smoother(jittered, options);
  smoother.run();
  const Mesh& out = smoother.mesh();
  for (uint32_t end : {b, c}) {
    EXPECT_EQ(norm(out.points[end] - jittered.points[end]), 0.0);
  }
  const Vec3 p = out.points[a];
  const double off_line =
      std::min(norm(closest_point_on_segment(p, jittered.points[b], jittered.points[a]) - p),
               norm(closest_point_on_segment(p, jittered.points[a], jittered.points[c]) - p));
  EXPECT_LT(off_line, 1e-12);
  // Two nodes no edge joins: an error naming the pair.
  FeatureOptions bad;
  bad.user_edges = {b, c};
  EXPECT_THROW(FeatureLines(sphere, bad), MeshError);
}

}  // namespace
}  // namespace meshsmooth
