// The 3-D SSO (core/volume/sso_volume.h): fixed point, one-cycle gains per cell type, and the
// cycle's properties over several volume meshes.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/volume/sso_volume.h"
#include "generate/generate_volume.h"
#include "tests/volume/volume_cells.h"

namespace meshsmooth {
namespace {

VolumeMesh single_cell(CellType t, const std::vector<Vec3>& p) {
  VolumeMesh mesh;
  mesh.points = p;
  std::vector<uint32_t> nodes(p.size());
  for (size_t i = 0; i < p.size(); ++i) nodes[i] = uint32_t(i);
  mesh.add_cell(t, nodes.data());
  validate_volume_mesh(mesh, "cell");
  return mesh;
}

std::vector<VolumeMesh> property_meshes() {
  std::vector<VolumeMesh> meshes;
  for (VolumeGridKind kind :
       {VolumeGridKind::Tetrahedra, VolumeGridKind::Hexahedra, VolumeGridKind::PrismTet}) {
    VolumeGridOptions o;
    o.kind = kind;
    o.nx = 5, o.ny = 4, o.nz = 4;
    o.jitter = 0.35;
    o.seed = 11;
    meshes.push_back(generate_volume_grid(o));
  }
  return meshes;
}

std::vector<uint8_t> interior_nodes(const VolumeMesh& mesh) {
  std::vector<uint8_t> movable(mesh.num_nodes());
  for (size_t i = 0; i < mesh.num_nodes(); ++i) movable[i] = !mesh.is_fixed(i);
  return movable;
}

TEST(VolumeSso, RegularCellIsAFixedPoint) {
  for (CellType t : kCellTypes) {
    const std::vector<Vec3> p = regular_cell(t);
    Vec3 out[8];
    const VolumeSsoFactors f =
        sso_deform_cell(t, p.data(), VolumeMetric::MeanRatio, 1.0, out, nullptr);
    EXPECT_NEAR(f.lambda, 0.0, 1e-14) << cell_type_name(t);
    EXPECT_NEAR(f.k, 1.0, 1e-14);
    for (size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(norm(out[i] - p[i]), 0.0, 1e-14);
  }
}

TEST(VolumeSso, DeformationKeepsCentroidAndMeanEdgeLength) {
  for (CellType t : kCellTypes) {
    const std::vector<Vec3> p = distorted_cell(t, 5);
    const int n = int(p.size());
    Vec3 out[8];
    sso_deform_cell(t, p.data(), VolumeMetric::MeanRatio, 1.0, out);
    Vec3 c0{}, c1{};
    for (int i = 0; i < n; ++i) c0 += (1.0 / n) * p[i], c1 += (1.0 / n) * out[i];
    EXPECT_NEAR(norm(c1 - c0), 0.0, 1e-14) << cell_type_name(t);
    EXPECT_NEAR(cell_mean_edge_length(t, out), cell_mean_edge_length(t, p.data()), 1e-14);
  }
}

TEST(VolumeSso, OneCycleRaisesTheQualityOfADistortedCellOfEachType) {
  for (CellType t : kCellTypes) {
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      const VolumeMesh mesh = single_cell(t, distorted_cell(t, seed));
      const std::vector<uint8_t> all(mesh.num_nodes(), 1);
      VolumeSsoBuffers buffers;
      std::vector<Vec3> next;
      sso_volume_cycle(mesh, {}, all, mesh.points, buffers, next);
      const double before = cell_quality(mesh, 0, VolumeMetric::MeanRatio);
      Vec3 p[8];
      for (int i = 0; i < mesh.cell_size(0); ++i) p[i] = next[i];
      EXPECT_GT(cell_mean_ratio(t, p), before) << cell_type_name(t) << " seed " << seed;
    }
  }
}

TEST(VolumeSso, CyclesKeepValidityBoundaryAndPinsAndRaiseTheMean) {
  for (VolumeMesh mesh : property_meshes()) {
    ASSERT_EQ(summarize_volume_quality(mesh, VolumeMetric::MeanRatio).invalid, 0u);
    // Pin every seventh interior node.
    for (size_t i = 0; i < mesh.num_nodes(); i += 7) mesh.pinned[i] = !mesh.boundary[i];
    const std::vector<uint8_t> movable = interior_nodes(mesh);
    const double mean_before = summarize_volume_quality(mesh, VolumeMetric::MeanRatio).mean;
    std::vector<Vec3> x = mesh.points, next;
    VolumeSsoBuffers buffers;
    for (int cycle = 0; cycle < 20; ++cycle) {
      sso_volume_cycle(mesh, {}, movable, x, buffers, next);
      const VolumeQualitySummary before =
          summarize_volume_quality(mesh, VolumeMetric::MeanRatio, &x);
      const VolumeQualitySummary after =
          summarize_volume_quality(mesh, VolumeMetric::MeanRatio, &next);
      ASSERT_EQ(after.invalid, 0u);
      ASSERT_GE(after.min, before.min);  // the guard's floor
      x.swap(next);
    }
    for (size_t i = 0; i < mesh.num_nodes(); ++i)
      if (!movable[i]) {
        EXPECT_EQ(std::memcmp(&x[i], &mesh.points[i], sizeof(Vec3)), 0) << i;
      }
    EXPECT_GT(summarize_volume_quality(mesh, VolumeMetric::MeanRatio, &x).mean, mean_before);
  }
}

TEST(VolumeSso, BitIdenticalForOneAndTwoThreads) {
  VolumeGridOptions o;
  o.kind = VolumeGridKind::PrismTet;
  o.nx = o.ny = o.nz = 12;  // above the parallel threshold: the threads really split the work
  const VolumeMesh mesh = generate_volume_grid(o);
  const std::vector<uint8_t> movable = interior_nodes(mesh);
  std::vector<Vec3> result[2];
  for (int threads : {1, 2}) {
    VolumeSsoParams params;
    params.threads = threads;
    std::vector<Vec3> x = mesh.points, next;
    VolumeSsoBuffers buffers;
    for (int cycle = 0; cycle < 5; ++cycle) {
      sso_volume_cycle(mesh, params, movable, x, buffers, next);
      x.swap(next);
    }
    result[threads - 1] = x;
  }
  ASSERT_EQ(result[0].size(), result[1].size());
  EXPECT_EQ(std::memcmp(result[0].data(), result[1].data(), result[0].size() * sizeof(Vec3)), 0);
}

TEST(VolumeSso, GuardPullsBackAMoveThatWouldInvert) {
  // A proposal that pushes an interior node far through its neighbours: the guard must leave no
  // cell inverted that was valid.
  VolumeGridOptions o;
  o.kind = VolumeGridKind::Hexahedra;
  o.nx = o.ny = o.nz = 3;
  o.jitter = 0;
  const VolumeMesh mesh = generate_volume_grid(o);
  const std::vector<uint8_t> movable = interior_nodes(mesh);
  std::vector<Vec3> next = mesh.points;
  size_t moved = 0;
  for (size_t i = 0; i < mesh.num_nodes(); ++i)
    if (movable[i]) next[i] += Vec3{0.9, 0.0, 0.0}, moved = i;
  next[moved] += Vec3{0.5, 0.5, 0.5};
  VolumeSsoBuffers buffers;
  const VolumeGuardReport r =
      guard_volume_cycle(mesh, movable, mesh.points, VolumeMetric::MeanRatio, 3, 0, buffers, next);
  EXPECT_GT(r.nodes_reset, 0u);
  EXPECT_EQ(summarize_volume_quality(mesh, VolumeMetric::MeanRatio, &next).invalid, 0u);
}

}  // namespace
}  // namespace meshsmooth
