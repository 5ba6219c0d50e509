// Delaunay triangulation of a planar point set (Bowyer-Watson), for the unstructured generators.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/geometry.h"

namespace meshsmooth {

struct DelaunayTriangulation {
  /// Counter-clockwise triangles covering the convex hull of the input points (indices into them).
  std::vector<std::array<uint32_t, 3>> triangles;
  /// neighbors[t][i]: the triangle across the edge opposite corner i of triangle t, or -1 on the
  /// hull.
  std::vector<std::array<int32_t, 3>> neighbors;
};

/// Bowyer-Watson insertion in Hilbert-curve order with a walking point location, so the expected
/// cost is O(n log n) (the sort) plus O(n) for the insertions; memory O(n). Predicates are plain
/// double precision: the input must not contain duplicate points, and nearly degenerate input
/// (many exactly co-circular points) may give a triangulation that is valid but not exactly
/// Delaunay. Each cavity is grown until it is star-shaped from the new point, so the result is
/// always a valid triangulation of the hull.
DelaunayTriangulation delaunay_triangulate(const std::vector<Vec2>& points);

}  // namespace meshsmooth
