// Closest points on a triangle surface found by walking from a known triangle: the projection of
// a smoothed node starts from the triangle its last closest point was on (its foot) and steps to
// neighbouring triangles while they are closer, instead of descending the BVH
// (core/surface/bvh.h) from the root. A node moves a fraction of an edge per cycle, so the walk
// looks at a dozen triangles that lie next to each other in memory, where the tree's descent
// misses the cache at every level (the projection took a third of a surface cycle).
//
// The walk scans the ring of the current triangle s (the triangles sharing a corner with it),
// steps to its closest triangle while that is strictly closer, and stops at a local minimum of
// the distance over the surface. A local minimum need not be the global one (another sheet of
// the surface may pass nearer, as across a thin feature), so each triangle s carries a
// clearance c_s: every triangle outside its ring lies at least c_s from it. After a scan of s's
// ring from p at distance d_s from s, with d the best distance found: a point x of a triangle
// outside the ring has |p - x| >= c_s - d_s, so d < c_s - d_s makes the best point the closest
// point of the whole surface (exact). A node that moved a fraction of an edge is settled by the
// scan of its old foot's ring. Otherwise the caller asks the BVH, bounded by d
// (SurfaceSso::project_from_foot).
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/surface/bvh.h"

namespace meshsmooth {

struct SurfaceWalkOptions {
  /// Triangles stepped to before the walk gives up (8): a node that moved a fraction of an edge
  /// crosses one or two; more means a long move, for which the BVH is the better search.
  int max_steps = 8;
  /// The clearance searched for around each triangle, in its longest edges (0.15): a scan is
  /// exact when the node's distance from the scanned triangle plus its distance from the surface
  /// stays below it, which most moves do (a longer one is settled by the next scan, from the
  /// triangle it lands on); a larger radius costs set-up time (0.25 took 7.6 s instead of 6.0 s
  /// on one thread for 1.3M triangles).
  double clearance = 0.15;
};

/// What a walk found.
struct SurfaceWalkResult {
  ClosestPoint closest;  ///< the closest point among the triangles it looked at
  /// closest is the closest point of the whole surface (the clearance test above); else the
  /// walk gave up (step bound) or may have stopped at a local minimum only.
  bool exact = false;
};

class SurfaceWalk {
 public:
  SurfaceWalk() = default;
  /// Over every element of `mesh` (topology built), polygons fanned from their first corner: the
  /// triangle numbering of TriangleBvh::from_mesh, and `bvh` is that tree (for the clearances).
  /// Cost one BVH query per triangle (in parallel); memory 20 bytes per triangle plus 28 per
  /// node; the points are copied.
  SurfaceWalk(const Mesh& mesh, const TriangleBvh& bvh, const SurfaceWalkOptions& options = {});

  bool empty() const { return corners_.empty(); }
  /// A triangle at `node` (kNoTriangle for a node of no element): where a walk from the node's
  /// position as loaded starts.
  uint32_t node_triangle(uint32_t node) const {
    return node_offsets_[node] < node_offsets_[node + 1] ? node_triangles_[node_offsets_[node]]
                                                         : kNoTriangle;
  }
  /// Walks from triangle `start` towards p's closest point. Deterministic (the same steps for
  /// the same arguments) and read-only, so queries may run concurrently. The distance found is
  /// at most p's distance from `start`, and at least p's distance from the surface.
  SurfaceWalkResult walk(Vec3 p, uint32_t start) const;
  /// Triangle t's clearance (see the top of this file).
  double clearance(uint32_t t) const { return clearance_[t]; }

  static constexpr uint32_t kNoTriangle = 0xffffffffu;

 private:
  SurfaceWalkOptions options_;
  std::vector<uint32_t> corners_;    ///< three node ids per triangle
  std::vector<Vec3> corner_points_;  ///< their positions: one load per triangle looked at
  std::vector<double> clearance_;
  std::vector<uint32_t> node_offsets_, node_triangles_;  ///< the triangles at each node (CSR)
};

}  // namespace meshsmooth
