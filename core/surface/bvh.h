// A bounding-volume hierarchy over triangles for exact closest-point queries in double precision:
// the projection of smoothed nodes back onto the surface as loaded, and the point-to-surface
// distances of `meshsmooth compare`.
//
// Why our own (about 200 lines) rather than a Debian package: Embree (libembree-dev) builds its
// BVH in single precision and leaves the point-triangle distance to the caller anyway, which would
// cap the projection at ~1e-7 relative error where the tests check 1e-9; CGAL's AABB_tree
// (libcgal-dev) is exact and well kept but pulls Boost and GMP headers into every translation unit
// that uses it (minutes of build time on the project's two cores) for one query type; nanoflann
// (libnanoflann-dev) indexes points only, and the closest vertex is not the closest point on the
// surface.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"

namespace meshsmooth {

/// Closest point to p on the triangle (a, b, c), exact in the sense of the Voronoi regions of the
/// triangle's vertices, edges and face (Ericson, Real-Time Collision Detection, 5.1.5). A
/// degenerate triangle (collinear corners) gives the closest point on its longest edge.
Vec3 closest_point_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c);

/// Squared distance from p to the axis-aligned bounding box of the triangle (a, b, c): a lower
/// bound of the squared distance to the triangle (0 inside the box), a few comparisons against
/// closest_point_on_triangle's dozens of operations, so searches skip the triangles it puts
/// beyond their bound without the exact test.
inline double triangle_box_distance2(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  auto gap = [](double x, double u, double v, double w) {
    const double lo = std::min(u, std::min(v, w)), hi = std::max(u, std::max(v, w));
    return x < lo ? lo - x : (x > hi ? x - hi : 0.0);
  };
  const double dx = gap(p.x, a.x, b.x, c.x), dy = gap(p.y, a.y, b.y, c.y),
               dz = gap(p.z, a.z, b.z, c.z);
  return dx * dx + dy * dy + dz * dz;
}

/// The fan triangles (corner triples (v0, vi, vi+1), as TriangleBvh::from_mesh takes them) of
/// element e and of every other element around its nodes, into `out`: where a point near e,
/// moved a fraction of an edge, finds a triangle of `mesh` close to it.
void ring_fan_triangles(const Mesh& mesh, uint32_t e, std::vector<uint32_t>& out);

/// True when one of the triangles `corners` (triples into `points`) lies closer than
/// sqrt(limit2) to p, by the BVH's own test (the box bound, then the exact distance, strict), so
/// a true answer is one closest_point_below would give. Triangle *first is tried first and set
/// to the one found: neighbouring queries share it.
bool any_triangle_below(Vec3 p, const std::vector<Vec3>& points,
                        const std::vector<uint32_t>& corners, double limit2, size_t* first);

struct ClosestPoint {
  Vec3 point;
  double distance = 0;    ///< |point - query|
  uint32_t triangle = 0;  ///< index into TriangleBvh's triangles
};

class TriangleBvh {
 public:
  TriangleBvh() = default;
  /// Builds over the given triangles (corner indices into `points`, three per triangle). Median
  /// split on the longest axis of the centroid bounds, leaves of at most 4 triangles. Cost
  /// O(T log T), memory about 100 bytes per triangle. The points are copied.
  TriangleBvh(std::vector<Vec3> points, std::vector<uint32_t> triangles);
  /// Over every element of the mesh, polygons fanned from their first corner.
  static TriangleBvh from_mesh(const Mesh& mesh);

  /// Moves the triangles' corners to `points` (same size and meaning as at construction) and
  /// recomputes every box bottom-up, keeping the tree. Cost O(T); queries stay exact, and stay fast
  /// while the corners move less than a few triangle sizes (the smoother's cycles).
  void refit(const std::vector<Vec3>& points);

  bool empty() const { return triangles_.empty(); }
  size_t num_triangles() const { return triangles_.size() / 3; }
  /// The closest point of the triangles to p (nearest child first, boxes farther than the best
  /// found are skipped). Precondition: !empty(). Typical cost O(log T).
  ClosestPoint closest_point(Vec3 p) const;
  /// The same, given that some triangle lies within `bound` of p (e.g. p moved by `bound` from a
  /// point on the surface): boxes farther than that are never opened, which makes the query
  /// nearly O(1) for small moves. Falls back to the unbounded query when nothing is found within
  /// the bound after all.
  ClosestPoint closest_point_within(Vec3 p, double bound) const;
  /// The closest point among the triangles closer than `bound`; false (out untouched) when there
  /// is none. Only boxes within the bound are opened: a cheap "is p within bound?" test.
  bool closest_point_below(Vec3 p, double bound, ClosestPoint* out) const {
    return search(p, bound * bound, out);
  }
  /// Calls visit(t, distance) for every triangle t closer to p than `radius`, in the tree's
  /// order; only boxes within the radius are opened.
  template <class Visit>
  void for_each_within(Vec3 p, double radius, Visit visit) const;
  /// Triangle t's corners.
  void triangle(uint32_t t, Vec3* a, Vec3* b, Vec3* c) const;

 private:
  struct Node {
    Vec3 lo, hi;
    uint32_t first = 0;  ///< leaf: first triangle in order_; inner: index of the left child
    uint32_t count = 0;  ///< leaf: number of triangles; inner: 0
    uint32_t right = 0;  ///< inner: index of the right child
  };
  uint32_t build(uint32_t begin, uint32_t end, std::vector<Vec3>& centroids);
  bool search(Vec3 p, double best_d2, ClosestPoint* out) const;

  std::vector<Vec3> points_;
  std::vector<uint32_t> triangles_;
  std::vector<uint32_t> order_;  ///< triangle indices, grouped by leaf
  std::vector<Node> nodes_;
};

template <class Visit>
void TriangleBvh::for_each_within(Vec3 p, double radius, Visit visit) const {
  if (nodes_.empty()) return;
  const double r2 = radius * radius;
  auto box_gap2 = [&](const Node& n) {
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = k == 0 ? p.x : (k == 1 ? p.y : p.z);
      const double lo = k == 0 ? n.lo.x : (k == 1 ? n.lo.y : n.lo.z);
      const double hi = k == 0 ? n.hi.x : (k == 1 ? n.hi.y : n.hi.z);
      const double g = x < lo ? lo - x : (x > hi ? x - hi : 0.0);
      s += g * g;
    }
    return s;
  };
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (box_gap2(node) >= r2) continue;
    if (node.count == 0) {
      stack[top++] = node.right;
      stack[top++] = node.first;
      continue;
    }
    for (uint32_t k = node.first; k < node.first + node.count; ++k) {
      Vec3 a, b, c;
      triangle(order_[k], &a, &b, &c);
      if (triangle_box_distance2(p, a, b, c) >= r2) continue;
      const Vec3 q = closest_point_on_triangle(p, a, b, c);
      const double d2 = dot(q - p, q - p);
      if (d2 < r2) visit(order_[k], std::sqrt(d2));
    }
  }
}

}  // namespace meshsmooth
