#include "core/mesh/plane_fit.h"

#include <algorithm>
#include <cmath>

namespace meshsmooth {

namespace {

// Eigenvector of the smallest eigenvalue of the symmetric 3x3 matrix `a` (row-major), by cyclic
// Jacobi rotations: each zeroes one off-diagonal entry; a few sweeps reach machine precision.
Vec3 smallest_eigenvector(double a[3][3]) {
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 32; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-36 * diag || off == 0) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0) continue;
        // The rotation angle that zeroes a[p][q] (Golub & Van Loan, the symmetric Schur step).
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 3; ++k) {  // a = J^T a J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (a[k][k] < a[best][best]) best = k;
  return normalized(Vec3{v[0][best], v[1][best], v[2][best]});
}

}  // namespace

PlaneFit fit_plane(const std::vector<Vec3>& points, const PlaneFitOptions& options) {
  PlaneFit fit;
  if (points.empty()) {
    fit.planar = true;
    return fit;
  }
  const double n = double(points.size());
  Vec3 lo = points[0], hi = points[0], sum{0, 0, 0};
  for (const Vec3& p : points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    sum += p;
  }
  fit.centroid = (1.0 / n) * sum;
  fit.diagonal = norm(hi - lo);
  double cov[3][3] = {};
  for (const Vec3& p : points) {
    const Vec3 d = p - fit.centroid;
    const double c[3] = {d.x, d.y, d.z};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) cov[i][j] += c[i] * c[j];
  }
  fit.normal = smallest_eigenvector(cov);
  for (const Vec3& p : points)
    fit.max_distance = std::max(fit.max_distance, std::fabs(dot(p - fit.centroid, fit.normal)));
  const double tolerance = options.relative_tolerance * fit.diagonal;
  fit.planar = fit.max_distance <= tolerance;
  const double spread[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
  for (int k = 0; k < 3; ++k)
    if (spread[k] / 2 <= tolerance && (fit.axis < 0 || spread[k] < spread[fit.axis])) fit.axis = k;
  return fit;
}

MeshPlane frame_of_plane(Vec3 origin, Vec3 normal) {
  MeshPlane f;
  f.origin = origin;
  f.normal = normal;
  const double c[3] = {std::fabs(normal.x), std::fabs(normal.y), std::fabs(normal.z)};
  const int k = c[0] <= c[1] && c[0] <= c[2] ? 0 : c[1] <= c[2] ? 1 : 2;
  const Vec3 axis{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
  f.u = normalized(axis - dot(axis, normal) * normal);
  f.v = cross(normal, f.u);
  f.rotated = true;
  return f;
}

}  // namespace meshsmooth
