// Plane quadrics of Garland & Heckbert (SIGGRAPH '97) as the SSO paper uses them, eq. 8: for the
// plane a x + b y + c z + d = 0 with a^2 + b^2 + c^2 = 1, K_p = [a b c d]^T [a b c d]; a node's
// quadric Q_i is the sum of K_p over the planes of its incident elements, and
// Delta(p_i) = [p_i 1] Q_i [p_i 1]^T is the sum of squared distances of p_i to those planes.
#pragma once
#include <vector>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"

namespace meshsmooth {

/// A symmetric 4x4 quadric [[A, b], [b^T, c]] with A 3x3 symmetric, stored as its 10 distinct
/// entries, in coordinates relative to `origin`: Q(x) = y^T A y + 2 b.y + c with y = x - origin.
/// The origin keeps the terms small: on absolute coordinates b and c grow with the distance from
/// the origin (c = d^2 is 1e18 at 1e9) and Q(x) cancels to noise, so a node's quadric is held
/// relative to the node.
struct Quadric {
  double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0;  ///< A
  double b0 = 0, b1 = 0, b2 = 0;                                ///< b
  double c = 0;
  Vec3 origin{0, 0, 0};

  /// K_p of eq. 8 for the plane through `point` with unit normal `unit_normal`, relative to
  /// `origin`: d = -n.(point - origin).
  static Quadric plane(Vec3 unit_normal, Vec3 point, Vec3 origin = {0, 0, 0});
  /// Adds the entries of `o`, which must have the same origin (kept).
  Quadric& operator+=(const Quadric& o);
  /// [x 1] Q [x 1]^T (eq. 8's Delta); >= 0 up to rounding, for a sum of plane quadrics.
  double evaluate(Vec3 x) const;
  /// A x (a direction: no origin).
  Vec3 apply_a(Vec3 x) const;
  /// Half the gradient of Q at x: A (x - origin) + b.
  Vec3 half_gradient(Vec3 x) const { return apply_a(x - origin) + linear(); }
  /// b.
  Vec3 linear() const { return {b0, b1, b2}; }
  /// trace(A): the number of planes summed (each unit normal adds 1), weights included.
  double trace_a() const { return a00 + a11 + a22; }
};

/// Algorithm 2 steps 1-2: the quadric of every node, the sum of the plane quadrics of its incident
/// elements (each element's plane through its vertex centroid with its unit Newell normal, so a
/// non-planar polygon gets its best-fit plane), relative to the node's position in `mesh`. Nodes
/// used by no element get the zero quadric.
/// Needs the topology (build_topology). Cost O(corners), memory 10 doubles per node.
std::vector<Quadric> node_quadrics(const Mesh& mesh);

}  // namespace meshsmooth
