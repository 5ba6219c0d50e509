// Space-filling-curve renumbering (core/mesh/reorder.h): a bijection of nodes and elements, the
// same geometry under the new numbers (every element's quality bit-identical), an exact round trip
// of positions into the user's numbering, smoothing that commutes with the renumbering, and better
// locality than a shuffled numbering.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>

#include "core/mesh/reorder.h"
#include "core/quality/quality.h"
#include "core/smoother/smoother.h"
#include "generate/generate.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

std::vector<Mesh> meshes() {
  std::vector<Mesh> out;
  GearPlateOptions g;
  g.target_elements = 3000;
  g.distortion = 0.3;
  out.push_back(generate_plate_unstructured(g).mesh);
  MixedOptions m;
  m.target_elements = 800;
  m.target_mean = 0.5;
  out.push_back(generate_mixed(m).mesh);
  QuadGridOptions q;
  q.nx = 30;
  q.ny = 20;
  out.push_back(generate_quad_grid(q).mesh);
  return out;
}

// Mean |i - j| over element edges (i, j): how far apart in memory an element's corners lie.
double mean_edge_index_gap(const Mesh& mesh) {
  double sum = 0;
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i) sum += std::fabs(double(v[i]) - double(v[(i + 1) % n]));
  }
  return sum / double(mesh.elem_nodes.size());
}

TEST(Reorder, IsABijectionKeepingGeometryAndFlags) {
  for (Mesh mesh : meshes()) {
    mesh.pinned[mesh.num_nodes() / 2] = 1;
    const Reordering r = spatial_order(mesh);
    std::vector<uint32_t> nodes = r.node_user, elems = r.elem_user;
    std::sort(nodes.begin(), nodes.end());
    std::sort(elems.begin(), elems.end());
    for (size_t k = 0; k < nodes.size(); ++k) ASSERT_EQ(nodes[k], k);
    for (size_t k = 0; k < elems.size(); ++k) ASSERT_EQ(elems[k], k);
    const Mesh out = apply_order(mesh, r);
    ASSERT_EQ(out.num_nodes(), mesh.num_nodes());
    ASSERT_EQ(out.num_elements(), mesh.num_elements());
    for (size_t k = 0; k < out.num_nodes(); ++k) {
      EXPECT_EQ(out.boundary[k], mesh.boundary[r.node_user[k]]);
      EXPECT_EQ(out.pinned[k], mesh.pinned[r.node_user[k]]);
    }
    for (size_t k = 0; k < out.num_elements(); ++k) {
      const double a = element_quality(out, k, Metric::Auto);
      const double b = element_quality(mesh, r.elem_user[k], Metric::Auto);
      EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "element " << k;
    }
    // Elements grouped by size (the cycle's lane kernel takes runs of triangles).
    for (size_t k = 1; k < out.num_elements(); ++k)
      EXPECT_LE(out.element_size(k - 1), out.element_size(k)) << "element " << k;
  }
}

TEST(Reorder, RoundTripAndSmoothingCommute) {
  for (const Mesh& mesh : meshes()) {
    const Reordering r = spatial_order(mesh);
    const Mesh renumbered = apply_order(mesh, r);
    Mesh back = mesh;
    for (Vec3& p : back.points) p = {};
    restore_positions(renumbered, r, back);
    ASSERT_EQ(
        std::memcmp(back.points.data(), mesh.points.data(), mesh.points.size() * sizeof(Vec3)), 0);
    // 20 default cycles in either numbering: the same positions up to the order in which a
    // node's copies are summed (the CSR order follows the element numbers).
    SmoothOptions o;
    o.stop.cycles = 20;
    o.stop.tol = 0;
    o.passes.finish = o.passes.polish = false;
    o.keep_history = false;
    Smoother a(mesh, o), b(renumbered, o);
    a.run();
    b.run();
    Mesh result = mesh;
    restore_positions(b.mesh(), r, result);
    for (size_t i = 0; i < mesh.num_nodes(); ++i) {
      EXPECT_NEAR(result.points[i].x, a.mesh().points[i].x, 1e-12);
      EXPECT_NEAR(result.points[i].y, a.mesh().points[i].y, 1e-12);
    }
  }
}

TEST(Reorder, CurveOrderIsMoreLocalThanAShuffle) {
  for (const Mesh& mesh : meshes()) {
    const Mesh mixed_up = testing::shuffled(mesh, 3);
    const Mesh ordered = apply_order(mixed_up, spatial_order(mixed_up));
    // A random numbering puts an element's corners about N/3 apart; a Hilbert curve about
    // sqrt(N).
    EXPECT_LT(mean_edge_index_gap(ordered), 0.2 * mean_edge_index_gap(mixed_up));
  }
}

}  // namespace
}  // namespace meshsmooth
