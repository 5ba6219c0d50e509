// Element quality metrics. All are signed, in [-1, 1], 1 for the regular element and <= 0 for a
// degenerate or inverted one. Polygons are given counter-clockwise: a clockwise (inverted) one
// scores <= 0 under every metric. Each costs O(n) for an n-gon and allocates nothing. Formulas
// with their derivations: docs/metrics.md. Polygons have 3 to 64 corners (kMinElementSize to
// kMaxElementSize); other sizes throw std::invalid_argument.
#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"

namespace meshsmooth {

enum class Metric {
  Auto,            ///< radius ratio for triangles, mean ratio for every other element
  RadiusRatio,     ///< triangles only (the paper's q = 2r/R); other sizes fall back to mean ratio
  MeanRatio,       ///< any n-gon; the GETMe family's measure
  ScaledJacobian,  ///< min corner sine, divided by the regular n-gon's
  MinAngle,        ///< smallest interior angle divided by the regular one
};

const char* metric_name(Metric m);  ///< "auto", "radius-ratio", ...
std::optional<Metric> parse_metric(const std::string& name);

/// Radius ratio 2r/R of a triangle: (b+c-a)(c+a-b)(a+b-c)/(abc), signed by the signed area.
double radius_ratio(Vec2 a, Vec2 b, Vec2 c);
/// The cosine and sine of the regular n-gon's interior angle (n - 2) pi / n, as the mean ratio
/// uses them (one table, computed once).
double regular_corner_cos(int n);
double regular_corner_sin(int n);

/// Mean ratio of an n-gon p[0..n) (counter-clockwise). At corner k, D_k = [p_{k+1}-p_k,
/// p_{k-1}-p_k], S_k = D_k W^-1 (W the regular n-gon's corner matrix), q_k = 2 det S_k / |S_k|_F^2.
/// The mean of q_k when every det S_k > 0, else the minimum q_k.
double mean_ratio(const Vec2* p, int n);

/// min_k det D_k / (|e1| |e2|), divided by the sine of the regular n-gon's interior angle.
double scaled_jacobian(const Vec2* p, int n);

/// Smallest signed interior angle divided by the regular n-gon's interior angle (negative for a
/// reflex or inverted corner).
double min_angle(const Vec2* p, int n);

/// Quality of a planar polygon under `metric` (Auto resolved by size).
double polygon_quality(Metric metric, const Vec2* p, int n);

/// Quality of element e of the mesh. Planar meshes use xy. Surface elements are measured in their
/// own plane, seen from the side of their normal as loaded (mesh.ref_normals): an element whose
/// normal has turned against it is measured mirrored, as a clockwise polygon, and so scores what
/// that clockwise polygon scores in a planar mesh (<= 0). A degenerate surface element (zero
/// Newell normal) scores 0. Never NaN: a non-finite result (overflowed coordinates) scores -1.
double element_quality(const Mesh& mesh, size_t e, Metric metric);

/// Radius ratio of the surface triangle (a, b, c) straight from its edge lengths, signed by its
/// normal (b - a) x (c - a) against `ref_normal`: what element_quality gives a surface triangle
/// for Metric::RadiusRatio (and Auto) without mapping it into its plane (equal up to rounding).
/// 0 when degenerate.
double radius_ratio_3d(Vec3 a, Vec3 b, Vec3 c, Vec3 ref_normal);

/// Maps the corners of a surface polygon into its own plane (a 2D frame whose +z is the polygon's
/// Newell normal), returning false for a degenerate polygon (zero normal). `sign` is set to -1
/// when the polygon's normal points against `ref_normal`.
bool project_to_own_plane(const Vec3* p, int n, Vec3 ref_normal, Vec2* out, double* sign);

}  // namespace meshsmooth
