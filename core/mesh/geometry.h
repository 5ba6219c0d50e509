// Small vector types for the engine. Plain structs of doubles so that arrays of them are
// contiguous and the same code can later be compiled for the GPU.
#pragma once
#include <cmath>

namespace meshsmooth {

struct Vec2 {
  double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(double s, Vec2 a) {
  return {s * a.x, s * a.y};
}
inline Vec2 operator*(Vec2 a, double s) {
  return {s * a.x, s * a.y};
}
inline Vec2& operator+=(Vec2& a, Vec2 b) {
  a.x += b.x;
  a.y += b.y;
  return a;
}
inline Vec2& operator-=(Vec2& a, Vec2 b) {
  a.x -= b.x;
  a.y -= b.y;
  return a;
}
inline double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
/// z-component of the 3D cross product: twice the signed area of (0, a, b).
inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm(Vec2 a) {
  return std::sqrt(dot(a, a));
}
/// Rotation by +90 degrees (counter-clockwise).
inline Vec2 rot90ccw(Vec2 a) {
  return {-a.y, a.x};
}

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator-(Vec3 a) {
  return {-a.x, -a.y, -a.z};
}
inline Vec3 operator*(double s, Vec3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline Vec3 operator*(Vec3 a, double s) {
  return {s * a.x, s * a.y, s * a.z};
}
inline Vec3& operator+=(Vec3& a, Vec3 b) {
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
inline Vec3& operator-=(Vec3& a, Vec3 b) {
  a.x -= b.x;
  a.y -= b.y;
  a.z -= b.z;
  return a;
}
inline double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// True when a squared length lies far inside the range of normal doubles, so that its square
/// root is as exact as the components: the common case, whose bits norm() and normalized() keep.
inline bool squared_length_in_range(double a2) {
  return a2 >= 0x1p-1000 && a2 <= 0x1p1000;
}
/// norm() and normalized() where the squared length is out of range (an area normal at 1e100 or
/// 1e-100 scale, whose square overflows or underflows): `a` is first scaled by the power of two
/// that brings its largest component near 1 (exact). Zero, infinite and NaN vectors give what the
/// plain formulas give. Out of line: the rare path stays out of the callers' inner loops.
double norm_rescaled(Vec3 a);
Vec3 normalized_rescaled(Vec3 a);
inline double norm(Vec3 a) {
  const double a2 = dot(a, a);
  return squared_length_in_range(a2) ? std::sqrt(a2) : norm_rescaled(a);
}
inline Vec3 normalized(Vec3 a) {
  const double a2 = dot(a, a);
  return squared_length_in_range(a2) ? (1.0 / std::sqrt(a2)) * a : normalized_rescaled(a);
}
inline Vec2 xy(Vec3 a) {
  return {a.x, a.y};
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace meshsmooth
