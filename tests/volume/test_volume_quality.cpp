// Hand-derived quality values for every cell type (docs/volume.md): regular cells score 1, a
// flattened tetrahedron 0, an inverted cell is negative, and one distorted case per type.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/volume/volume_quality.h"
#include "tests/volume/volume_cells.h"

namespace meshsmooth {
namespace {

const VolumeMetric kMetrics[] = {VolumeMetric::MeanRatio, VolumeMetric::ScaledJacobian,
                                 VolumeMetric::RadiusRatio};

TEST(VolumeQuality, RegularCellsScoreOneUnderEveryMetric) {
  for (CellType t : kCellTypes) {
    const std::vector<Vec3> p = regular_cell(t);
    for (VolumeMetric m : kMetrics)
      EXPECT_NEAR(cell_quality(m, t, p.data()), 1.0, 1e-12)
          << cell_type_name(t) << " " << volume_metric_name(m);
    EXPECT_TRUE(cell_is_valid(t, p.data()));
  }
}

TEST(VolumeQuality, FlattenedTetrahedronScoresZero) {
  const Vec3 p[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  for (VolumeMetric m : kMetrics)
    EXPECT_EQ(cell_quality(m, CellType::Tetrahedron, p), 0.0) << volume_metric_name(m);
  EXPECT_FALSE(cell_is_valid(CellType::Tetrahedron, p));
}

TEST(VolumeQuality, MirroredCellsAreNegative) {
  // A mirror image (z -> -z) turns every corner frame left-handed: each metric changes sign.
  for (CellType t : kCellTypes) {
    std::vector<Vec3> p = regular_cell(t);
    for (Vec3& v : p) v.z = -v.z;
    for (VolumeMetric m : kMetrics)
      EXPECT_NEAR(cell_quality(m, t, p.data()), -1.0, 1e-12)
          << cell_type_name(t) << " " << volume_metric_name(m);
    EXPECT_FALSE(cell_is_valid(t, p.data()));
  }
}

TEST(VolumeQuality, RightCornerTetrahedron) {
  // (0,0,0) (1,0,0) (0,1,0) (0,0,1): V = 1/6, sum l^2 = 3 + 3 * 2 = 9, so the mean ratio is
  // 12 (1/2)^(2/3) / 9. Corner 1 sees edges (-1,1,0), (-1,0,0), (-1,0,1) of lengths sqrt2, 1,
  // sqrt2 with determinant 1: sine 1/2, over the regular sqrt2/2 gives 1/sqrt2. r = 3V/A with
  // A = 3/2 + sqrt3/2, R = sqrt3/2 (circumcentre (1/2,1/2,1/2)): 3r/R = sqrt3 - 1.
  const Vec3 p[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_NEAR(tet_mean_ratio(p), 12.0 * std::cbrt(0.25) / 9.0, 1e-15);
  EXPECT_NEAR(cell_scaled_jacobian(CellType::Tetrahedron, p), 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(tet_radius_ratio(p), std::sqrt(3.0) - 1.0, 1e-15);
}

TEST(VolumeQuality, StretchedHexahedronAndPrism) {
  // A 2x1x1 box: every corner S = diag(2,1,1) up to a rotation, so q = 3 * 2^(2/3) / 6 at each
  // corner; its corners stay right angles (scaled Jacobian 1). The prism of height 2 over the
  // unit equilateral triangle has S = diag(1,1,2) at each corner: the same values.
  std::vector<Vec3> hex = regular_cell(CellType::Hexahedron);
  for (Vec3& v : hex) v.x *= 2;
  std::vector<Vec3> prism = regular_cell(CellType::Prism);
  for (Vec3& v : prism) v.z *= 2;
  const double q = std::cbrt(4.0) / 2.0;
  EXPECT_NEAR(cell_mean_ratio(CellType::Hexahedron, hex.data()), q, 1e-15);
  EXPECT_NEAR(cell_scaled_jacobian(CellType::Hexahedron, hex.data()), 1.0, 1e-15);
  EXPECT_NEAR(cell_mean_ratio(CellType::Prism, prism.data()), q, 1e-15);
  EXPECT_NEAR(cell_scaled_jacobian(CellType::Prism, prism.data()), 1.0, 1e-15);
}

TEST(VolumeQuality, HalfHeightPyramid) {
  // Apex at half the regular height h0 = 1/sqrt2: S = diag(1,1,1/2) at each base corner, so
  // q = 3 (1/4)^(1/3) / 2.25. Base corner sine: det h / (1 * 1 * sqrt(1/2 + h^2)) with
  // h = h0 / 2, over the regular sine h0: (1/2) / sqrt(0.625).
  std::vector<Vec3> p = regular_cell(CellType::Pyramid);
  p[4].z *= 0.5;
  EXPECT_NEAR(cell_mean_ratio(CellType::Pyramid, p.data()), 3.0 * std::cbrt(0.25) / 2.25, 1e-15);
  EXPECT_NEAR(cell_scaled_jacobian(CellType::Pyramid, p.data()), 0.5 / std::sqrt(0.625), 1e-15);
}

TEST(VolumeQuality, HexahedronWithOneCornerPushedThroughIsInvalidAndNonPositive) {
  std::vector<Vec3> p = regular_cell(CellType::Hexahedron);
  p[6] = {0.2, 0.2, 0.2};  // the far corner pulled past the centre
  EXPECT_FALSE(cell_is_valid(CellType::Hexahedron, p.data()));
  EXPECT_LE(cell_mean_ratio(CellType::Hexahedron, p.data()), 0.0);
  EXPECT_LE(cell_scaled_jacobian(CellType::Hexahedron, p.data()), 0.0);
}

TEST(VolumeQuality, TranslatedAndScaledCellsScoreTheSame) {
  // Issue 15: far from the origin or at extreme scales a cell scores what it scores at home.
  for (CellType t : kCellTypes) {
    const std::vector<Vec3> p = distorted_cell(t, 7);
    for (double scale : {1e-150, 1e150}) {
      for (double offset : {0.0, 1e9}) {
        std::vector<Vec3> q = p;
        for (Vec3& v : q) v = scale * v + Vec3{offset * scale, -offset * scale, offset * scale};
        for (VolumeMetric m : kMetrics)
          EXPECT_NEAR(cell_quality(m, t, q.data()), cell_quality(m, t, p.data()), 1e-6)
              << cell_type_name(t) << " scale " << scale << " offset " << offset;
        EXPECT_EQ(cell_is_valid(t, q.data()), cell_is_valid(t, p.data()));
      }
    }
  }
}

TEST(VolumeQuality, TetrahedronMeanRatioEqualsItsCornerForm) {
  // The closed form 12 (3V)^(2/3) / sum l^2 is the corner-Jacobian mean ratio of a simplex:
  // scoring a tetrahedron as a degenerate pyramid's base corner would not test that, so compare
  // with 3 det(S)^(2/3) / |S|^2 worked out here for corner 0.
  const std::vector<Vec3> p = distorted_cell(CellType::Tetrahedron, 3);
  const double s3 = std::sqrt(3.0), s23 = std::sqrt(2.0 / 3.0);
  // W^-1 for W = [(1,0,0) (1/2, s3/2, 0) (1/2, s3/6, s23)], by back substitution.
  const double w[3][3] = {
      {1, -1 / s3, -1 / std::sqrt(6.0)}, {0, 2 / s3, -1 / (3 * s23)}, {0, 0, 1 / s23}};
  const Vec3 d[3] = {p[1] - p[0], p[2] - p[0], p[3] - p[0]};
  double s[3][3], f2 = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const double dr[3] = {d[0].x, d[1].x, d[2].x};
      const double dy[3] = {d[0].y, d[1].y, d[2].y};
      const double dz[3] = {d[0].z, d[1].z, d[2].z};
      const double* row = r == 0 ? dr : r == 1 ? dy : dz;
      s[r][c] = row[0] * w[0][c] + row[1] * w[1][c] + row[2] * w[2][c];
      f2 += s[r][c] * s[r][c];
    }
  const double det = s[0][0] * (s[1][1] * s[2][2] - s[1][2] * s[2][1]) -
                     s[0][1] * (s[1][0] * s[2][2] - s[1][2] * s[2][0]) +
                     s[0][2] * (s[1][0] * s[2][1] - s[1][1] * s[2][0]);
  EXPECT_NEAR(tet_mean_ratio(p.data()), 3.0 * std::cbrt(det * det) / f2, 1e-12);
}

TEST(VolumeQuality, MetricNamesRoundTrip) {
  for (VolumeMetric m : kMetrics) EXPECT_EQ(parse_volume_metric(volume_metric_name(m)), m);
  EXPECT_FALSE(parse_volume_metric("min-angle"));
}

}  // namespace
}  // namespace meshsmooth
