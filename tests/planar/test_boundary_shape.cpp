// `--boundary slide` keeps the domain's exact shape (issue 15): nodes slide only along straight
// runs of the original boundary, so its area is kept and every node where it bends (a sampled
// hole, an arc) is where it was, bit for bit; on straight sides nodes do slide.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/planar/boundary.h"
#include "core/smoother/smoother.h"
#include "generate/generate.h"
#include "tests/support/test_meshes.h"

using namespace meshsmooth;

namespace {

double area(const Mesh& m) {
  double twice = 0;
  for (size_t e = 0; e < m.num_elements(); ++e) twice += signed_area2(m, e);
  return twice / 2;
}

bool same_point(Vec3 a, Vec3 b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The generator meshes, the default `meshsmooth generate plate` (the plate) among them.
std::vector<Mesh> slide_meshes() {
  std::vector<Mesh> out = meshsmooth::testing::generator_meshes();
  out.push_back(generate_plate_structured(StructuredPlateOptions{}).mesh);
  return out;
}

}  // namespace

TEST(BoundaryShape, SlideKeepsTheAreaAndEveryBendOfTheBoundary) {
  size_t slid_meshes = 0, bent_meshes = 0;
  for (const Mesh& m : slide_meshes()) {
    SmoothOptions o;
    o.boundary.mode = BoundaryMode::Slide;
    o.stop.cycles = 10;
    Smoother s(m, o);
    s.run();
    const Mesh& after = s.mesh();
    EXPECT_NEAR(area(after), area(m), 1e-12 * std::fabs(area(m)));
    // Each boundary node either slides (then its original neighbours and itself are collinear,
    // so it stays on a straight side) or is bit-identical.
    size_t slid = 0, bends = 0;
    for (size_t i = 0; i < m.num_nodes(); ++i) {
      if (!m.boundary[i]) continue;
      if (s.slide().slides(i)) {
        slid += !same_point(after.points[i], m.points[i]);
      } else {
        bends++;
        EXPECT_TRUE(same_point(after.points[i], m.points[i])) << "bend or corner " << i;
      }
    }
    slid_meshes += slid > 0;
    bent_meshes += bends > 4;
  }
  EXPECT_GE(slid_meshes, 10u);  // the straight sides of grids and plates
  EXPECT_GE(bent_meshes, 6u);   // the plates' holes and the curved quads' arcs
}

TEST(BoundaryShape, StraightMeansOnTheChordToRounding) {
  EXPECT_TRUE(is_straight({0, 0}, {0.3, 0}, {1, 0}));
  EXPECT_TRUE(is_straight({0, 0}, {0.5, 0.5e-10}, {1, 0}));  // within 1e-9 of the chord
  EXPECT_FALSE(is_straight({0, 0}, {0.5, 1e-8}, {1, 0}));    // a bend of 2e-8 rad cuts area off
  EXPECT_FALSE(is_straight({0, 0}, {1.5, 0}, {1, 0}));       // past the end: the line turns back
  EXPECT_FALSE(is_straight({0, 0}, {0, 0}, {1, 0}));
  // Far from the origin a straight side is straight to the coordinates' last places.
  const double far = 5e6;
  EXPECT_TRUE(is_straight({far, far}, {far + 1e-4, std::nextafter(far, 1e300)}, {far + 2e-4, far}));
  // A circle sampled by 64 nodes bends by 5.6 degrees at each: never straight.
  const double t = 2 * kPi / 64;
  EXPECT_FALSE(is_straight({1, 0}, {std::cos(t), std::sin(t)}, {std::cos(2 * t), std::sin(2 * t)}));
}
