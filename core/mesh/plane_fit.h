// Planar or surface, decided by the best-fit plane: a mesh is planar when every node lies on one
// plane within a tolerance relative to its size, whatever the plane (the same plate in the xz
// plane, or with one node at z = 1e-12, is still a plate). A planar mesh off the xy plane is held
// in the coordinates of its plane's frame (x, y in the plane, z the distance off it), so that the
// planar engine sees an xy mesh as always; the writers map it back to where it was.
#pragma once
#include <vector>

#include "core/mesh/geometry.h"

namespace meshsmooth {

/// An orthonormal frame of a plane: `origin` on it, `u` and `v` along it, `normal` = u x v.
struct MeshPlane {
  Vec3 origin{0, 0, 0};
  Vec3 u{1, 0, 0}, v{0, 1, 0}, normal{0, 0, 1};
  /// False for the identity (the world xy frame): points are held as loaded.
  bool rotated = false;
};

/// World point -> frame coordinates (along u, along v, distance along the normal).
inline Vec3 to_frame(const MeshPlane& f, Vec3 p) {
  const Vec3 d = p - f.origin;
  return {dot(d, f.u), dot(d, f.v), dot(d, f.normal)};
}

/// Frame coordinates -> world point.
inline Vec3 to_world(const MeshPlane& f, Vec3 q) {
  return f.origin + q.x * f.u + q.y * f.v + q.z * f.normal;
}

struct PlaneFitOptions {
  /// Largest distance of a node from the plane, as a fraction of the bounding-box diagonal, for
  /// the points to count as planar (1e-9: far above rounding, far below any real curvature).
  double relative_tolerance = 1e-9;
};

struct PlaneFit {
  bool planar = false;
  Vec3 centroid{0, 0, 0};
  Vec3 normal{0, 0, 1};     ///< unit normal of the best-fit plane (sign arbitrary)
  double max_distance = 0;  ///< largest |distance| of a point from that plane
  double diagonal = 0;      ///< of the axis-aligned bounding box
  /// 0, 1 or 2 when the points also lie within the tolerance of a plane x, y or z = const (the
  /// flattest such axis), else -1: such a mesh needs no rotation, only its axes renamed.
  int axis = -1;
};

/// The least-squares plane through the centroid: its normal is the eigenvector of the smallest
/// eigenvalue of the points' covariance (Jacobi rotations on the 3x3 matrix). Chosen over the
/// Newell normal of the elements because it needs no elements and no orientation: a tangled or
/// folded planar mesh, whose signed areas cancel, still gets its plane. Points are taken
/// relative to the centroid, so the result does not depend on where the mesh lies. Cost: two
/// passes over the points; an empty set is planar.
PlaneFit fit_plane(const std::vector<Vec3>& points, const PlaneFitOptions& options = {});

/// The frame of the plane through `origin` with unit normal `normal`: u is the world axis least
/// aligned with the normal, projected into the plane (so the xy plane gets u = x, v = y, and an
/// axis plane gets world axes), v = normal x u.
MeshPlane frame_of_plane(Vec3 origin, Vec3 normal);

}  // namespace meshsmooth
