#include "core/mesh/geometry.h"

#include <cmath>

namespace meshsmooth {

namespace {

// `a` times the power of two that brings its largest component near 1, and that power's
// exponent; `a` itself and 0 when the largest component is zero, infinite or NaN.
Vec3 rescaled(Vec3 a, int* exponent) {
  const double m = std::fmax(std::fabs(a.x), std::fmax(std::fabs(a.y), std::fabs(a.z)));
  *exponent = m > 0 && std::isfinite(m) ? std::ilogb(m) : 0;
  return std::ldexp(1.0, -*exponent) * a;
}

}  // namespace

double norm_rescaled(Vec3 a) {
  int e = 0;
  const Vec3 b = rescaled(a, &e);
  return std::ldexp(std::sqrt(dot(b, b)), e);
}

Vec3 normalized_rescaled(Vec3 a) {
  int e = 0;
  const Vec3 b = rescaled(a, &e);
  const double n = std::sqrt(dot(b, b));
  return n > 0 ? (1.0 / n) * b : Vec3{};
}

}  // namespace meshsmooth
