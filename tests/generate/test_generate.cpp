// Properties of the seeded generators (generate/generate.h), the Delaunay triangulation behind the
// unstructured ones, and `meshsmooth generate`. Each property is checked over several seeds;
// expected values are derived by hand from the generators' documented domains.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>

#include "core/io/io.h"
#include "core/quality/quality.h"
#include "core/quality/stats.h"
#include "generate/delaunay.h"
#include "generate/distort.h"
#include "generate/generate.h"
#include "generate/random.h"

namespace meshsmooth {
namespace {

const uint64_t kSeeds[] = {1, 2, 3, 7, 12345};

std::vector<double> coordinates(const Mesh& m) {
  std::vector<double> c;
  for (const Vec3& p : m.points) c.insert(c.end(), {p.x, p.y, p.z});
  return c;
}

bool same_bytes(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

std::map<int, size_t> size_histogram(const Mesh& m) {
  std::map<int, size_t> h;
  for (size_t e = 0; e < m.num_elements(); ++e) h[m.element_size(e)]++;
  return h;
}

struct Generator {
  const char* name;
  std::function<GeneratedMesh(uint64_t)> make;
};

// Small instances of every valid (untangled) generator, fast enough to loop over seeds.
std::vector<Generator> valid_generators() {
  return {
      {"quad-grid",
       [](uint64_t s) {
         QuadGridOptions o;
         o.seed = s, o.nx = 12, o.ny = 9, o.distortion = 0.4;
         return generate_quad_grid(o);
       }},
      {"plate",
       [](uint64_t s) {
         StructuredPlateOptions o;
         o.seed = s, o.tiles_x = 2, o.tiles_y = 1, o.cells = 4, o.layers = 3;
         return generate_plate_structured(o);
       }},
      {"plate-unstructured",
       [](uint64_t s) {
         GearPlateOptions o;
         o.seed = s, o.target_elements = 3000, o.grading = 3, o.distortion = 0.3;
         return generate_plate_unstructured(o);
       }},
      {"curved-quad",
       [](uint64_t s) {
         CurvedQuadOptions o;
         o.seed = s, o.n_radial = 12, o.n_angular = 10;
         return generate_curved_quad(o);
       }},
      {"mixed",
       [](uint64_t s) {
         MixedOptions o;
         o.seed = s, o.target_elements = 600, o.target_mean = 0.5;
         return generate_mixed(o);
       }},
      {"default", [](uint64_t s) { return generate_default_mesh(s); }},
  };
}

TEST(GenerateRandom, EngineIsTheStandardsAndDistributionsStayInRange) {
  // The standard fixes mt19937_64's 10000th output for the default seed ([rand.predef]).
  std::mt19937_64 e;
  e.discard(9999);
  EXPECT_EQ(e(), 9981545732273789042ull);
  SeededRandom r(42);
  for (int i = 0; i < 10000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_LT(r.below(7), 7u);
    ASSERT_LE(norm(r.in_unit_disc()), 1.0);
  }
}

TEST(GenerateDelaunay, RandomPointsGiveAnEmptyCircleTriangulationOfTheHull) {
  for (uint64_t seed : kSeeds) {
    SeededRandom r(seed);
    std::vector<Vec2> pts(400);
    for (Vec2& p : pts) p = {r.uniform(), r.uniform()};
    const DelaunayTriangulation dt = delaunay_triangulate(pts);
    size_t hull_edges = 0;
    for (size_t t = 0; t < dt.triangles.size(); ++t) {
      const auto& v = dt.triangles[t];
      const Vec2 a = pts[v[0]], b = pts[v[1]], c = pts[v[2]];
      ASSERT_GT(cross(b - a, c - a), 0) << "triangle " << t << " not counter-clockwise";
      // Empty circumcircle, with a relative tolerance for round-off.
      const double d = 2 * cross(b - a, c - a);
      const Vec2 ab = b - a, ac = c - a;
      const Vec2 centre{a.x + (ac.y * dot(ab, ab) - ab.y * dot(ac, ac)) / d,
                        a.y + (ab.x * dot(ac, ac) - ac.x * dot(ab, ab)) / d};
      const double radius = norm(a - centre);
      for (size_t i = 0; i < pts.size(); ++i)
        if (i != v[0] && i != v[1] && i != v[2]) {
          ASSERT_GE(norm(pts[i] - centre), radius * (1 - 1e-9)) << "point " << i << " in " << t;
        }
      for (int k = 0; k < 3; ++k) hull_edges += dt.neighbors[t][size_t(k)] < 0 ? 1 : 0;
    }
    // Euler: a triangulation of n points whose hull has h vertices has 2n - 2 - h triangles.
    EXPECT_EQ(dt.triangles.size(), 2 * pts.size() - 2 - hull_edges);
  }
}

TEST(GenerateDelaunay, CocircularGridPointsStillTileTheSquare) {
  // A regular grid is maximally degenerate (every cell's four corners are co-circular): the result
  // must still be a valid triangulation, whose areas add up to the square's.
  std::vector<Vec2> pts;
  for (int j = 0; j <= 20; ++j)
    for (int i = 0; i <= 20; ++i) pts.push_back({i / 20.0, j / 20.0});
  const DelaunayTriangulation dt = delaunay_triangulate(pts);
  double area = 0;
  for (const auto& v : dt.triangles) {
    const double a2 = cross(pts[v[1]] - pts[v[0]], pts[v[2]] - pts[v[0]]);
    ASSERT_GT(a2, 0);
    area += 0.5 * a2;
  }
  EXPECT_NEAR(area, 1.0, 1e-12);
  EXPECT_EQ(dt.triangles.size(), 2u * 20 * 20);
}

TEST(Generate, EveryGeneratorIsValidDeterministicAndSeedDependent) {
  for (const Generator& g : valid_generators()) {
    std::vector<double> previous;
    for (uint64_t seed : kSeeds) {
      SCOPED_TRACE(std::string(g.name) + " seed " + std::to_string(seed));
      GeneratedMesh m = g.make(seed);
      EXPECT_EQ(m.kind, g.name);
      Mesh copy = m.mesh;
      const ValidationReport report = validate_mesh(copy, g.name);
      EXPECT_EQ(report.inverted_elements, 0u);
      EXPECT_FALSE(report.flipped);
      EXPECT_EQ(report.unreferenced_nodes, 0u);
      const QualitySummary q = compute_quality_stats(m.mesh, Metric::Auto, {1, 0}).total;
      EXPECT_GT(q.min, 0.0) << "an element has non-positive quality";
      EXPECT_EQ(q.invalid, 0u);
      const std::vector<double> c = coordinates(m.mesh);
      EXPECT_TRUE(same_bytes(c, coordinates(g.make(seed).mesh))) << "not deterministic";
      EXPECT_FALSE(same_bytes(c, previous)) << "same mesh as the previous seed";
      previous = c;
    }
  }
}

TEST(Generate, QuadGridBoundaryIsExactlyTheRectangleAndJitterIsBounded) {
  for (uint64_t seed : kSeeds) {
    QuadGridOptions o;
    o.seed = seed, o.nx = 10, o.ny = 5, o.width = 2.0, o.height = 0.7, o.distortion = 0.3;
    const Mesh m = generate_quad_grid(o).mesh;
    ASSERT_EQ(m.num_elements(), 50u);
    ASSERT_EQ(m.num_nodes(), 66u);
    const double hx = 0.2, hy = 0.14;
    size_t moved = 0;
    for (int j = 0; j <= 5; ++j)
      for (int i = 0; i <= 10; ++i) {
        const size_t k = size_t(j * 11 + i);
        const Vec3 p = m.points[k];
        if (m.boundary[k]) {
          EXPECT_TRUE(p.x == 0 || p.x == 2.0 || p.y == 0 || p.y == 0.7) << "node " << k;
          // Boundary nodes are not moved at all: exactly the regular grid's position.
          EXPECT_NEAR(p.x, i * hx, 1e-15);
          EXPECT_NEAR(p.y, j * hy, 1e-15);
          continue;
        }
        // Jitter radius: distortion times the mean edge length at the node, (hx + hy) / 2 on the
        // regular grid.
        const double d = std::hypot(p.x - i * hx, p.y - j * hy);
        EXPECT_LE(d, 0.3 * 0.5 * (hx + hy) * (1 + 1e-12));
        moved += d > 0 ? 1 : 0;
      }
    EXPECT_EQ(moved, 4u * 9u) << "every interior node should have moved";
  }
}

// The gear curve of GearPlateOptions' defaults: r(t) = 1 + 0.12 tanh(2.5 sin 12t) / tanh 2.5.
double default_gear_radius(double t) {
  return 1 + 0.12 * std::tanh(2.5 * std::sin(12 * t)) / std::tanh(2.5);
}

// Every boundary node lies on the outer boundary or on one hole circle, and each circle has nodes.
void expect_on_boundary(const GeneratedMesh& g, const std::function<bool(Vec2)>& on_outer) {
  std::vector<size_t> per_hole(g.holes.size(), 0);
  for (size_t i = 0; i < g.mesh.num_nodes(); ++i) {
    const Vec2 p = xy(g.mesh.points[i]);
    for (const Circle& c : g.holes)
      ASSERT_GE(norm(p - c.center), c.radius - 1e-12) << "node " << i << " inside a hole";
    if (!g.mesh.boundary[i]) continue;
    bool found = on_outer(p);
    for (size_t h = 0; h < g.holes.size() && !found; ++h)
      if (std::fabs(norm(p - g.holes[h].center) - g.holes[h].radius) <= 1e-12) {
        found = true;
        per_hole[h]++;
      }
    EXPECT_TRUE(found) << "boundary node " << i << " (" << p.x << ", " << p.y
                       << ") is on no boundary curve";
  }
  for (size_t h = 0; h < per_hole.size(); ++h) EXPECT_GE(per_hole[h], 8u) << "hole " << h;
}

TEST(Generate, PlateBoundaryNodesLieOnTheRectangleAndTheHoles) {
  for (uint64_t seed : kSeeds) {
    StructuredPlateOptions o;
    o.seed = seed, o.tiles_x = 3, o.tiles_y = 2, o.cells = 4, o.layers = 3;
    const GeneratedMesh g = generate_plate_structured(o);
    // 6 tiles x 4 blocks x cells x layers quads, two triangles each.
    EXPECT_EQ(g.mesh.num_elements(), 6u * 4 * 4 * 3 * 2);
    ASSERT_EQ(g.holes.size(), 6u);
    expect_on_boundary(g, [](Vec2 p) { return p.x == 0 || p.x == 3 || p.y == 0 || p.y == 2; });
  }
}

TEST(Generate, UnstructuredPlateBoundaryNodesLieOnTheGearAndTheHoles) {
  for (uint64_t seed : kSeeds) {
    GearPlateOptions o;
    o.seed = seed, o.target_elements = 4000, o.grading = 4, o.pin_holes = 4, o.distortion = 0.3;
    const GeneratedMesh g = generate_plate_unstructured(o);
    EXPECT_NEAR(double(g.mesh.num_elements()), 4000.0, 400.0);
    ASSERT_EQ(g.holes.size(), 9u);  // central, four bolt holes, four pins
    expect_on_boundary(g, [](Vec2 p) {
      return std::fabs(norm(p) - default_gear_radius(std::atan2(p.y, p.x))) <= 1e-12;
    });
  }
}

TEST(Generate, CurvedQuadHasThePapersCountsAndTargetQuality) {
  for (uint64_t seed : {1, 2, 3}) {
    CurvedQuadOptions o;
    o.seed = seed;
    const GeneratedMesh g = generate_curved_quad(o);
    ASSERT_EQ(g.mesh.num_nodes(), 1089u);
    ASSERT_EQ(g.mesh.num_elements(), 1024u);
    const QualitySummary q = compute_quality_stats(g.mesh, Metric::Auto, {1, 0}).total;
    // The distortion stops at the first node move that reaches the target mean, so the mean is
    // within one move's change (a few elements' worth) of it; two bad elements are planted at
    // 0.03 +- 10%.
    EXPECT_NEAR(q.mean, 0.4, 0.005);
    EXPECT_GE(q.min, 0.027);
    EXPECT_LE(q.min, 0.033);
    for (size_t i = 0; i < g.mesh.num_nodes(); ++i) {
      if (!g.mesh.boundary[i]) continue;
      const Vec2 p = xy(g.mesh.points[i]);
      const double r = norm(p), t = std::atan2(p.y, p.x);
      EXPECT_TRUE(p.x == 0 || p.y == 0 || std::fabs(r - 1) <= 1e-12 ||
                  std::fabs(r - (2 + 0.2 * std::sin(4 * t))) <= 1e-12)
          << "boundary node " << i;
    }
  }
}

TEST(Generate, MixedHasEverySizeFromThreeToEightOnAnExactRectangle) {
  for (uint64_t seed : {1, 2, 3}) {
    MixedOptions o;
    o.seed = seed, o.target_elements = 2000;
    const GeneratedMesh g = generate_mixed(o);
    const auto sizes = size_histogram(g.mesh);
    for (int n = 3; n <= 8; ++n) EXPECT_GT(sizes.count(n) ? sizes.at(n) : 0, 0u) << "size " << n;
    EXPECT_EQ(sizes.begin()->first, 3);
    EXPECT_EQ(sizes.rbegin()->first, 8);
    EXPECT_NEAR(double(g.mesh.num_elements()), 2000.0, 200.0);
    for (size_t i = 0; i < g.mesh.num_nodes(); ++i) {
      const Vec3 p = g.mesh.points[i];
      if (g.mesh.boundary[i]) {
        EXPECT_TRUE(p.x == 0 || p.x == 1.6 || p.y == 0 || p.y == 1.0) << "node " << i;
      }
    }
    // No near-zero edges: Voronoi edges under a tenth of the point spacing are merged.
    const double spacing = std::sqrt(1.6 / (2000 / 1.25));
    for (size_t e = 0; e < g.mesh.num_elements(); ++e)
      for (int k = 0; k < g.mesh.element_size(e); ++k) {
        const uint32_t* v = g.mesh.element(e);
        const double l =
            norm(g.mesh.points[v[(k + 1) % g.mesh.element_size(e)]] - g.mesh.points[v[k]]);
        ASSERT_GE(l, 0.01 * spacing) << "element " << e;
      }
  }
  MixedOptions six;
  six.max_size = 6;
  EXPECT_EQ(size_histogram(generate_mixed(six).mesh).rbegin()->first, 6);
}

TEST(Generate, TangledInvertsMoreThanAThirdAndKeepsConnectivityAndBoundary) {
  for (uint64_t seed : kSeeds) {
    TangledOptions o;
    o.seed = seed, o.target_elements = 800;
    const GeneratedMesh t = generate_tangled(o);
    MixedOptions m;
    m.seed = seed, m.target_elements = 800;
    const GeneratedMesh base = generate_mixed(m);
    Mesh copy = t.mesh;
    const ValidationReport report = validate_mesh(copy, "tangled");
    EXPECT_FALSE(report.flipped);
    EXPECT_GT(double(report.inverted_elements), 0.3 * double(t.mesh.num_elements()));
    EXPECT_EQ(t.mesh.elem_nodes, base.mesh.elem_nodes);
    for (size_t i = 0; i < t.mesh.num_nodes(); ++i)
      if (base.mesh.boundary[i]) {
        EXPECT_EQ(t.mesh.points[i].x, base.mesh.points[i].x);
        EXPECT_EQ(t.mesh.points[i].y, base.mesh.points[i].y);
      }
  }
}

TEST(Generate, HardPlateMatchesThePapersTableOneMesh) {
  const GeneratedMesh g = generate_hard_plate(1);
  // Paper: 7,229 nodes / 13,942 triangles, mean radius ratio 0.77, min 0.002. The pin holes' fine
  // sampling adds boundary nodes, so ours has about 7,800 nodes for its 14,000 triangles.
  EXPECT_NEAR(double(g.mesh.num_elements()), 14000.0, 700.0);
  EXPECT_NEAR(double(g.mesh.num_nodes()), 7800.0, 500.0);
  const QualitySummary q = compute_quality_stats(g.mesh, Metric::Auto, {1, 0}).total;
  EXPECT_NEAR(q.mean, 0.77, 0.005);
  EXPECT_GE(q.min, 0.0018);
  EXPECT_LE(q.min, 0.0022);
  EXPECT_EQ(q.invalid, 0u);
  EXPECT_EQ(g.holes.size(), 11u);  // central, four bolt holes, six pins
}

TEST(Generate, DefaultMeshIsAPoorMixedMeshOfThreeToSixGons) {
  const GeneratedMesh g = generate_default_mesh(1);
  const auto sizes = size_histogram(g.mesh);
  for (int n = 3; n <= 6; ++n) EXPECT_GT(sizes.count(n) ? sizes.at(n) : 0, 0u) << "size " << n;
  EXPECT_EQ(sizes.rbegin()->first, 6);
  EXPECT_GE(g.mesh.num_elements(), 300u);
  EXPECT_LE(g.mesh.num_elements(), 2000u);
  const QualitySummary q = compute_quality_stats(g.mesh, Metric::Auto, {1, 0}).total;
  EXPECT_LT(q.mean, 0.5);
  EXPECT_GT(q.min, 0.0);
}

TEST(Generate, DistortionKeepsItsFloorAndReachesItsTarget) {
  for (uint64_t seed : kSeeds) {
    QuadGridOptions o;
    o.seed = seed, o.distortion = 0;
    Mesh m = generate_quad_grid(o).mesh;
    SeededRandom r(seed);
    DistortOptions d;
    d.target_mean = 0.6, d.min_quality = 0.2;
    const double reached = distort_to_mean_quality(m, d, r);
    const QualitySummary q = compute_quality_stats(m, Metric::Auto, {1, 0}).total;
    EXPECT_NEAR(q.mean, reached, 1e-9);
    EXPECT_LE(q.mean, 0.6);
    EXPECT_GT(q.mean, 0.59);
    EXPECT_GE(q.min, 0.2);
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(GenerateCli, WritesTheMeshAndRejectsBadKinds) {
  const std::string cli = MESHSMOOTH_CLI;
  const std::string dir = testing::TempDir();
  const std::string a = dir + "/gen_a.off", b = dir + "/gen_b.off";
  ASSERT_EQ(std::system(
                (cli + " generate quad-grid --size 100 --seed 5 -o " + a + " 2>/dev/null").c_str()),
            0);
  ASSERT_EQ(std::system(
                (cli + " generate quad-grid --size 100 --seed 5 -o " + b + " 2>/dev/null").c_str()),
            0);
  EXPECT_EQ(read_file(a), read_file(b));
  const Mesh m = read_mesh(a);
  EXPECT_EQ(m.num_elements(), 100u);
  EXPECT_EQ(m.num_nodes(), 121u);
  auto status = [&](const std::string& args) {
    const int rc = std::system((cli + " generate " + args + " 2>/dev/null").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  };
  EXPECT_EQ(status("no-such-kind -o " + a), 2);
  EXPECT_EQ(status("hard-plate --size 10 -o " + a), 2);
  EXPECT_EQ(status("mixed --distortion 0.3 -o " + a), 2);
}

}  // namespace
}  // namespace meshsmooth
