#include "core/quality/quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/detail/corner_scratch.h"

namespace meshsmooth {

const char* metric_name(Metric m) {
  switch (m) {
    case Metric::Auto:
      return "auto";
    case Metric::RadiusRatio:
      return "radius-ratio";
    case Metric::MeanRatio:
      return "mean-ratio";
    case Metric::ScaledJacobian:
      return "scaled-jacobian";
    case Metric::MinAngle:
      return "min-angle";
  }
  return "?";
}

std::optional<Metric> parse_metric(const std::string& name) {
  for (Metric m : {Metric::Auto, Metric::RadiusRatio, Metric::MeanRatio, Metric::ScaledJacobian,
                   Metric::MinAngle})
    if (name == metric_name(m)) return m;
  return std::nullopt;
}

namespace {

// Clamps to [-1, 1]. A NaN (from coordinates that overflowed during smoothing, say) maps to -1:
// std::min/std::max would silently turn it into +1, a perfect score for a broken element.
double clamp1(double q) {
  if (std::isnan(q)) return -1.0;
  return std::max(-1.0, std::min(1.0, q));
}

// Interior angle (n-2) pi / n of the regular n-gon with its cosine and sine, tabulated once since
// every metric evaluation needs them.
struct RegularCorner {
  double angle = 0, cos = 0, sin = 0;
};
const RegularCorner& regular_corner(int n) {
  static const auto table = [] {
    std::array<RegularCorner, kMaxElementSize + 1> t{};
    for (int k = kMinElementSize; k <= kMaxElementSize; ++k) {
      double a = kPi * double(k - 2) / double(k);
      t[size_t(k)] = {a, std::cos(a), std::sin(a)};
    }
    return t;
  }();
  // The table covers the sizes a Mesh can hold; outside them there is no regular corner to
  // compare with (and reading past the table would be undefined).
  if (n < kMinElementSize || n > kMaxElementSize)
    throw std::invalid_argument("quality metric: polygon with " + std::to_string(n) +
                                " corners (expected 3 to 64)");
  return table[size_t(n)];
}

}  // namespace

double regular_corner_cos(int n) {
  return regular_corner(n).cos;
}
double regular_corner_sin(int n) {
  return regular_corner(n).sin;
}

double radius_ratio(Vec2 a, Vec2 b, Vec2 c) {
  // Side lengths opposite each corner; 2r/R = (b+c-a)(c+a-b)(a+b-c)/(abc) (from r = A/s and
  // R = abc/(4A) with Heron's formula), signed by the orientation.
  double la = norm(c - b), lb = norm(a - c), lc = norm(b - a);
  double prod = la * lb * lc;
  if (!(prod > 0)) return 0.0;
  double area2 = cross(b - a, c - a);
  if (area2 == 0) return 0.0;
  double q = std::max(0.0, (lb + lc - la)) * std::max(0.0, (lc + la - lb)) *
             std::max(0.0, (la + lb - lc)) / prod;
  return clamp1(area2 > 0 ? q : -q);
}

double mean_ratio(const Vec2* p, int n) {
  // W = [(1, 0), (cos a, sin a)] as columns (unit-edge regular corner, interior angle a);
  // W^-1 = [[1, -cot a], [0, 1/sin a]].
  const double ca = regular_corner(n).cos, sa = regular_corner(n).sin;
  double sum = 0, qmin = 2.0;
  bool all_positive = true;
  for (int k = 0; k < n; ++k) {
    Vec2 e1 = p[(k + 1) % n] - p[k];
    Vec2 e2 = p[(k + n - 1) % n] - p[k];
    // S = D W^-1 with D = [e1 e2]: first column e1, second column (e2 - cos a * e1) / sin a.
    Vec2 s1 = e1;
    Vec2 s2 = (1.0 / sa) * (e2 - ca * e1);
    double det = cross(s1, s2);
    double fro2 = dot(s1, s1) + dot(s2, s2);
    double qk = fro2 > 0 ? 2.0 * det / fro2 : 0.0;
    if (!(det > 0)) all_positive = false;
    sum += qk;
    if (!(qk >= qmin)) qmin = qk;  // keeps a NaN, as in scaled_jacobian
    if (std::isnan(qmin)) break;
  }
  if (std::isnan(qmin)) return -1.0;
  return clamp1(all_positive ? sum / n : std::min(qmin, 0.0));
}

double scaled_jacobian(const Vec2* p, int n) {
  const double sa = regular_corner(n).sin;
  double qmin = 2.0;
  for (int k = 0; k < n; ++k) {
    Vec2 e1 = p[(k + 1) % n] - p[k];
    Vec2 e2 = p[(k + n - 1) % n] - p[k];
    double l = norm(e1) * norm(e2);
    double q = l > 0 ? cross(e1, e2) / l : 0.0;
    // `!(q >= qmin)` also takes a NaN, which std::min would drop; clamp1 then maps it to -1.
    if (!(q >= qmin)) qmin = q;
    if (std::isnan(qmin)) break;
  }
  return clamp1(qmin / sa);
}

double min_angle(const Vec2* p, int n) {
  double amin = 10.0;
  for (int k = 0; k < n; ++k) {
    Vec2 e1 = p[(k + 1) % n] - p[k];
    Vec2 e2 = p[(k + n - 1) % n] - p[k];
    // Interior angle measured counter-clockwise from e1 to e2; a reflex or inverted corner has a
    // negative cross product and so a negative angle here. Adding +0.0 turns a -0.0 cross product
    // (a straight corner whose products happened to round to negative zero) into +0.0, so that
    // atan2 reports a straight corner as +pi, not -pi.
    double c = cross(e1, e2) + 0.0;
    double a = (c == 0 && dot(e1, e2) == 0) ? 0.0 : std::atan2(c, dot(e1, e2));
    if (!(a >= amin)) amin = a;  // keeps a NaN, as in scaled_jacobian
    if (std::isnan(amin)) break;
  }
  return clamp1(amin / regular_corner(n).angle);
}

double polygon_quality(Metric metric, const Vec2* p, int n) {
  switch (metric) {
    case Metric::Auto:
    case Metric::RadiusRatio:
      if (n == 3) return radius_ratio(p[0], p[1], p[2]);
      return mean_ratio(p, n);
    case Metric::MeanRatio:
      return mean_ratio(p, n);
    case Metric::ScaledJacobian:
      return scaled_jacobian(p, n);
    case Metric::MinAngle:
      return min_angle(p, n);
  }
  return 0.0;
}

double radius_ratio_3d(Vec3 a, Vec3 b, Vec3 c, Vec3 ref_normal) {
  // As radius_ratio: the lengths are the same in the triangle's plane.
  const double la = norm(c - b), lb = norm(a - c), lc = norm(b - a);
  const double prod = la * lb * lc;
  if (!(prod > 0)) return 0.0;
  const Vec3 nrm = cross(b - a, c - a);
  // Zero (or NaN) exactly when the squared length is, except that this does not underflow.
  if (!(std::fabs(nrm.x) + std::fabs(nrm.y) + std::fabs(nrm.z) > 0)) return 0.0;
  const double q = std::max(0.0, (lb + lc - la)) * std::max(0.0, (lc + la - lb)) *
                   std::max(0.0, (la + lb - lc)) / prod;
  return clamp1(dot(nrm, ref_normal) < 0 ? -q : q);
}

bool project_to_own_plane(const Vec3* p, int n, Vec3 ref_normal, Vec2* out, double* sign) {
  Vec3 c{};
  for (int i = 0; i < n; ++i) c += p[i];
  c = (1.0 / n) * c;
  Vec3 nrm{};
  if (n == 3) {
    nrm = cross(p[1] - p[0], p[2] - p[0]);  // the Newell sum, for a triangle
  } else {
    for (int i = 0; i < n; ++i) nrm += cross(p[i] - c, p[i + 1 < n ? i + 1 : 0] - c);
  }
  double len = norm(nrm);
  *sign = 1.0;
  if (!(len > 0)) return false;
  nrm = (1.0 / len) * nrm;
  *sign = dot(nrm, ref_normal) < 0 ? -1.0 : 1.0;
  // An orthonormal frame (u, v, nrm); u along the first edge's projection.
  Vec3 u = p[n > 1 ? 1 : 0] - p[0];
  u = u - dot(u, nrm) * nrm;
  if (!(norm(u) > 0)) {
    u = std::fabs(nrm.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    u = u - dot(u, nrm) * nrm;
  }
  u = normalized(u);
  Vec3 v = cross(nrm, u);
  for (int i = 0; i < n; ++i) out[i] = {dot(p[i] - c, u), dot(p[i] - c, v)};
  return true;
}

double element_quality(const Mesh& mesh, size_t e, Metric metric) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  if (n < kMinElementSize || n > kMaxElementSize)  // before filling the fixed-size buffers
    throw std::invalid_argument("element " + std::to_string(e) + " has " + std::to_string(n) +
                                " nodes (expected 3 to 64)");
  CornerScratch local;  // not zero-filled: the fill was most of a quality pass
  if (mesh.dim == 2) {
    for (int i = 0; i < n; ++i) local[i] = xy(mesh.points[v[i]]);
    return polygon_quality(metric, local, n);
  }
  Vec3 corners[kMaxElementSize];
  for (int i = 0; i < n; ++i) corners[i] = mesh.points[v[i]];
  double sign = 1.0;
  Vec3 ref = e < mesh.ref_normals.size() ? mesh.ref_normals[e] : Vec3{0, 0, 1};
  // A triangle's radius ratio needs only its edge lengths and the side it faces (the most common
  // surface case, and a fifth of a surface cycle spent mapping elements into their planes).
  if (n == 3 && (metric == Metric::Auto || metric == Metric::RadiusRatio))
    return radius_ratio_3d(corners[0], corners[1], corners[2], ref);
  if (!project_to_own_plane(corners, n, ref, local, &sign)) return 0.0;
  // A flipped element is seen from the side of its loaded normal: mirrored, it runs clockwise, so
  // it scores exactly what the same clockwise polygon scores in a planar mesh (<= 0).
  if (sign < 0)
    for (int i = 0; i < n; ++i) local[i].y = -local[i].y;
  return polygon_quality(metric, local, n);
}

}  // namespace meshsmooth
