// The volume baselines (core/volume/laplace_volume.h, getme_volume.h) and the whole run
// (smooth_volume.h): GETMe's transformation has the regular cell as a fixed point and, iterated
// on its own, regularises a distorted tetrahedron and hexahedron (Vartziotis & Wipper's result);
// smart Laplacian never lowers the minimum; every method keeps boundary and pins.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/volume/getme_volume.h"
#include "core/volume/laplace_volume.h"
#include "core/volume/smooth_volume.h"
#include "generate/generate_volume.h"
#include "tests/volume/volume_cells.h"

namespace meshsmooth {
namespace {

TEST(VolumeGetme, RegularCellIsAFixedPointAndPrismsAndPyramidsAreKept) {
  for (CellType t : kCellTypes) {
    const std::vector<Vec3> p = t == CellType::Tetrahedron || t == CellType::Hexahedron
                                    ? regular_cell(t)
                                    : distorted_cell(t, 2);
    Vec3 out[8];
    getme_transform_cell(t, p.data(), 1.0, out);
    for (size_t i = 0; i < p.size(); ++i)
      EXPECT_NEAR(norm(out[i] - p[i]), 0.0, 1e-12) << cell_type_name(t) << " corner " << i;
  }
}

TEST(VolumeGetme, IteratedTransformationRegularisesTetrahedraAndHexahedra) {
  // The known answer: repeated transformation of a single cell converges to a regular one.
  for (CellType t : {CellType::Tetrahedron, CellType::Hexahedron}) {
    for (uint64_t seed = 1; seed <= 10; ++seed) {
      std::vector<Vec3> p = distorted_cell(t, seed);
      const double before = cell_mean_ratio(t, p.data());
      Vec3 out[8];
      for (int k = 0; k < 200; ++k) {
        getme_transform_cell(t, p.data(), 1.0, out);
        p.assign(out, out + p.size());
      }
      EXPECT_GT(cell_mean_ratio(t, p.data()), std::max(before, 0.99))
          << cell_type_name(t) << " seed " << seed;
    }
  }
}

TEST(VolumeLaplace, NeighboursAreTheCellEdges) {
  VolumeGridOptions o;
  o.kind = VolumeGridKind::Hexahedra;
  o.nx = o.ny = o.nz = 2;
  o.jitter = 0;
  const VolumeMesh mesh = generate_volume_grid(o);
  const VolumeNeighbours n = build_volume_neighbours(mesh);
  // The centre node of a 2x2x2 grid (index 13) has its six axis neighbours, no diagonals.
  EXPECT_EQ(std::vector<uint32_t>(n.nodes.begin() + n.offsets[13], n.nodes.begin() + n.offsets[14]),
            (std::vector<uint32_t>{4, 10, 12, 14, 16, 22}));
}

TEST(VolumeSmooth, EveryMethodKeepsBoundaryAndPinsAndTheGuardedOnesStayValid) {
  for (VolumeGridKind kind :
       {VolumeGridKind::Tetrahedra, VolumeGridKind::Hexahedra, VolumeGridKind::PrismTet}) {
    VolumeGridOptions g;
    g.kind = kind;
    g.nx = g.ny = g.nz = 4;
    g.jitter = 0.4;
    const VolumeMesh input = generate_volume_grid(g);
    for (VolumeMethod method : {VolumeMethod::Sso, VolumeMethod::Laplace,
                                VolumeMethod::SmartLaplace, VolumeMethod::Getme}) {
      VolumeMesh mesh = input;
      VolumeSmoothOptions o;
      o.method = method;
      o.cycles = 10;
      for (uint32_t i = 0; i < mesh.num_nodes(); i += 5) o.pins.push_back(i);
      const VolumeSmoothReport r = smooth_volume(mesh, o);
      const std::string what =
          std::string(volume_grid_kind_name(kind)) + " " + volume_method_name(method);
      for (size_t i = 0; i < mesh.num_nodes(); ++i)
        if (mesh.boundary[i] || i % 5 == 0) {
          ASSERT_EQ(std::memcmp(&mesh.points[i], &input.points[i], sizeof(Vec3)), 0) << what;
        }
      if (method != VolumeMethod::Laplace) {
        EXPECT_EQ(r.after.invalid, 0u) << what;
      }
      if (method == VolumeMethod::SmartLaplace) {
        EXPECT_GE(r.after.min, r.before.min) << what;
      }
      EXPECT_GT(r.after.mean, r.before.mean) << what;
    }
  }
}

TEST(VolumeSmooth, MethodNamesRoundTrip) {
  for (VolumeMethod m :
       {VolumeMethod::Sso, VolumeMethod::Laplace, VolumeMethod::SmartLaplace, VolumeMethod::Getme})
    EXPECT_EQ(parse_volume_method(volume_method_name(m)), m);
  EXPECT_FALSE(parse_volume_method("paper"));
}

}  // namespace
}  // namespace meshsmooth
