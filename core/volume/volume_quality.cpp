#include "core/volume/volume_quality.h"

#include <algorithm>
#include <cmath>

namespace meshsmooth {

namespace {

// Column-major 3x3: col[j] is the j-th column.
struct Mat3 {
  Vec3 col[3];
};

double det(const Mat3& m) {
  return dot(m.col[0], cross(m.col[1], m.col[2]));
}

Mat3 inverse(const Mat3& m) {
  // Rows of the inverse are the cross products of pairs of columns over the determinant.
  const double inv_det = 1.0 / det(m);
  const Vec3 r0 = inv_det * cross(m.col[1], m.col[2]);
  const Vec3 r1 = inv_det * cross(m.col[2], m.col[0]);
  const Vec3 r2 = inv_det * cross(m.col[0], m.col[1]);
  return {{{r0.x, r1.x, r2.x}, {r0.y, r1.y, r2.y}, {r0.z, r1.z, r2.z}}};
}

Vec3 apply(const Mat3& m, Vec3 v) {
  return v.x * m.col[0] + v.y * m.col[1] + v.z * m.col[2];
}

// The regular cell's corner frame for each type (unit edges): the W of the mean ratio.
Mat3 regular_corner(CellType t) {
  const double s3 = std::sqrt(3.0);
  switch (t) {
    case CellType::Tetrahedron:
      return {{{1, 0, 0}, {0.5, s3 / 2, 0}, {0.5, s3 / 6, std::sqrt(2.0 / 3.0)}}};
    case CellType::Hexahedron:
      return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    case CellType::Prism:
      return {{{1, 0, 0}, {0.5, s3 / 2, 0}, {0, 0, 1}}};
    case CellType::Pyramid:
      return {{{1, 0, 0}, {0, 1, 0}, {0.5, 0.5, std::sqrt(0.5)}}};
  }
  return {};
}

struct RegularCorners {
  Mat3 inverse[4];
  double det[4];  // det W: the scaled Jacobian of the regular cell (unit edges)
  RegularCorners() {
    for (int t = 0; t < 4; ++t) {
      const Mat3 w = regular_corner(CellType(t));
      inverse[t] = meshsmooth::inverse(w);
      det[t] = meshsmooth::det(w);
    }
  }
};

const RegularCorners& regular_corners() {
  static const RegularCorners r;
  return r;
}

// The corners relative to the first one, divided by their largest coordinate: every metric is
// invariant under translation and scaling, and this keeps squares and cubes of coordinates in
// range (1e150 or 1e-150 cells, 1e9 offsets). 0 for a cell collapsed to a point, -1 for a
// non-finite one; 1 otherwise.
int relative_corners(const Vec3* p, int n, Vec3* e) {
  double extent = 0;
  for (int i = 0; i < n; ++i) {
    e[i] = p[i] - p[0];
    extent = std::max({extent, std::fabs(e[i].x), std::fabs(e[i].y), std::fabs(e[i].z)});
  }
  if (!std::isfinite(extent)) return -1;
  if (!(extent > 0)) return 0;
  const double s = 1.0 / extent;
  for (int i = 0; i < n; ++i) e[i] = s * e[i];
  return 1;
}

Mat3 corner_jacobian(const Vec3* e, const int* row) {
  const Vec3 k = e[row[0]];
  return {{e[row[1]] - k, e[row[2]] - k, e[row[3]] - k}};
}

// 3 det(S)^(2/3) / |S|_F^2, signed: 1 exactly when S is a scaled rotation.
double corner_mean_ratio(const Mat3& s) {
  const double d = det(s);
  const double f2 = dot(s.col[0], s.col[0]) + dot(s.col[1], s.col[1]) + dot(s.col[2], s.col[2]);
  if (!(f2 > 0)) return 0;
  const double q = 3.0 * std::cbrt(d * d) / f2;
  return d > 0 ? q : -q;
}

double tet_mean_ratio_relative(const Vec3* e) {
  // 6V = det[e1 e2 e3]; 12 (3V)^(2/3) = 12 (det / 2)^(2/3).
  const double d = dot(e[1], cross(e[2], e[3]));
  const EdgeTable& edges = cell_edge_table(CellType::Tetrahedron);
  double l2 = 0;
  for (int k = 0; k < edges.count; ++k) {
    const Vec3 v = e[edges.edge[k][1]] - e[edges.edge[k][0]];
    l2 += dot(v, v);
  }
  if (!(l2 > 0)) return 0;
  const double q = 12.0 * std::cbrt(0.25 * d * d) / l2;
  return d > 0 ? q : -q;
}

}  // namespace

const char* volume_metric_name(VolumeMetric m) {
  switch (m) {
    case VolumeMetric::MeanRatio:
      return "mean-ratio";
    case VolumeMetric::ScaledJacobian:
      return "scaled-jacobian";
    case VolumeMetric::RadiusRatio:
      return "radius-ratio";
  }
  return "?";
}

std::optional<VolumeMetric> parse_volume_metric(const std::string& name) {
  for (VolumeMetric m :
       {VolumeMetric::MeanRatio, VolumeMetric::ScaledJacobian, VolumeMetric::RadiusRatio})
    if (name == volume_metric_name(m)) return m;
  return std::nullopt;
}

double tet_mean_ratio(const Vec3* p) {
  Vec3 e[4];
  const int ok = relative_corners(p, 4, e);
  return ok <= 0 ? double(ok) : tet_mean_ratio_relative(e);
}

double cell_mean_ratio(CellType t, const Vec3* p) {
  Vec3 e[8];
  const int ok = relative_corners(p, cell_type_nodes(t), e);
  if (ok <= 0) return double(ok);
  if (t == CellType::Tetrahedron) return tet_mean_ratio_relative(e);
  const CornerTable& corners = cell_corner_table(t);
  const Mat3& w_inv = regular_corners().inverse[int(t)];
  double sum = 0, min_q = 1;
  bool all_positive = true;
  for (int k = 0; k < corners.count; ++k) {
    const Mat3 d = corner_jacobian(e, corners.corner[k]);
    const Mat3 s{{apply(d, w_inv.col[0]), apply(d, w_inv.col[1]), apply(d, w_inv.col[2])}};
    const double q = corner_mean_ratio(s);
    all_positive = all_positive && det(s) > 0;
    sum += q;
    min_q = std::min(min_q, q);
  }
  return all_positive ? sum / corners.count : min_q;
}

double cell_scaled_jacobian(CellType t, const Vec3* p) {
  Vec3 e[8];
  const int ok = relative_corners(p, cell_type_nodes(t), e);
  if (ok <= 0) return double(ok);
  const CornerTable& corners = cell_corner_table(t);
  double min_sj = 1;
  for (int k = 0; k < corners.count; ++k) {
    const Mat3 d = corner_jacobian(e, corners.corner[k]);
    const double lengths = norm(d.col[0]) * norm(d.col[1]) * norm(d.col[2]);
    const double sj = lengths > 0 ? det(d) / lengths : 0;
    min_sj = std::min(min_sj, sj);
  }
  return std::clamp(min_sj / regular_corners().det[int(t)], -1.0, 1.0);
}

double tet_radius_ratio(const Vec3* p) {
  Vec3 e[4];
  const int ok = relative_corners(p, 4, e);
  if (ok <= 0) return double(ok);
  const Vec3 a = e[1], b = e[2], c = e[3];
  const double six_v = dot(a, cross(b, c));
  // Twice the total face area; the circumcentre is N / (2 det[a b c]) from corner 0.
  const double area2 =
      norm(cross(a, b)) + norm(cross(b, c)) + norm(cross(c, a)) + norm(cross(b - a, c - a));
  const Vec3 n = dot(a, a) * cross(b, c) + dot(b, b) * cross(c, a) + dot(c, c) * cross(a, b);
  const double n_len = norm(n);
  if (!(area2 > 0) || !(n_len > 0)) return 0;
  // r = 3V / A = six_v / area2, R = |N| / |2 six_v|: 3 r / R = 6 six_v^2 / (area2 |N|).
  const double q = 6.0 * six_v * std::fabs(six_v) / (area2 * n_len);
  return std::clamp(q, -1.0, 1.0);
}

double cell_quality(VolumeMetric metric, CellType t, const Vec3* p) {
  double q;
  if (metric == VolumeMetric::ScaledJacobian)
    q = cell_scaled_jacobian(t, p);
  else if (metric == VolumeMetric::RadiusRatio && t == CellType::Tetrahedron)
    q = tet_radius_ratio(p);
  else
    q = cell_mean_ratio(t, p);
  return std::isfinite(q) ? q : -1.0;
}

double cell_quality(const VolumeMesh& mesh, size_t c, VolumeMetric metric) {
  Vec3 p[8];
  gather_cell(mesh, c, p);
  return cell_quality(metric, mesh.cell_types[c], p);
}

double min_cell_quality(const VolumeMesh& mesh, const uint32_t* cells, size_t count,
                        VolumeMetric metric, const std::vector<Vec3>& x) {
  double q = 1;
  for (size_t k = 0; k < count; ++k) {
    const uint32_t c = cells[k];
    Vec3 p[8];
    const uint32_t* v = mesh.cell(c);
    for (int i = 0; i < mesh.cell_size(c); ++i) p[i] = x[v[i]];
    q = std::min(q, cell_quality(metric, mesh.cell_types[c], p));
  }
  return q;
}

bool cell_is_valid(CellType t, const Vec3* p) {
  Vec3 e[8];
  if (relative_corners(p, cell_type_nodes(t), e) <= 0) return false;
  const CornerTable& corners = cell_corner_table(t);
  for (int k = 0; k < corners.count; ++k)
    if (!(det(corner_jacobian(e, corners.corner[k])) > 0)) return false;
  return true;
}

VolumeQualitySummary summarize_volume_quality(const VolumeMesh& mesh, VolumeMetric metric,
                                              const std::vector<Vec3>* points) {
  const std::vector<Vec3>& x = points ? *points : mesh.points;
  VolumeQualitySummary s;
  s.min = 1;
  double sum = 0;
  for (size_t c = 0; c < mesh.num_cells(); ++c) {
    Vec3 p[8];
    const uint32_t* v = mesh.cell(c);
    for (int i = 0; i < mesh.cell_size(c); ++i) p[i] = x[v[i]];
    const double q = cell_quality(metric, mesh.cell_types[c], p);
    sum += q;
    s.min = std::min(s.min, q);
    s.invalid += !cell_is_valid(mesh.cell_types[c], p);
  }
  s.mean = mesh.num_cells() ? sum / double(mesh.num_cells()) : 0;
  if (!mesh.num_cells()) s.min = 0;
  return s;
}

}  // namespace meshsmooth
