// Boundary `slide` mode: boundary nodes may move, but only along straight runs of the boundary
// polyline of the ORIGINAL mesh, so the domain's shape (and area) is kept exactly: every node
// where the boundary bends stays fixed, as a corner. Given curves (a Gmsh physical curve,
// `--slide-group`) slide along their original polyline also where it bends by at most the corner
// angle (a sampled circle, whose nodes then stay on the polyline); their ends, corners and
// junctions stay.
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"

namespace meshsmooth {

/// Which boundary nodes slide, and along which two original segments. Built once from the mesh as
/// loaded; the projection always uses those original positions, so after any number of cycles a
/// sliding node lies on one of its two original boundary segments.
class BoundarySlide {
 public:
  BoundarySlide() = default;
  /// A boundary node slides (when `boundary_slides`) when it has exactly two boundary neighbours
  /// (one incoming and one outgoing boundary edge) and the boundary is straight there
  /// (is_straight(), and turns by at most `corner_angle_deg`); every other boundary node (a bend,
  /// a corner, or a node where two boundary loops touch) stays fixed. A node of `curve_edges`
  /// (node pairs, flattened, in any order and orientation; repeats count once) slides along the
  /// curve instead when the curve turns there by at most `corner_angle_deg`, whether it is on
  /// the boundary, on a material interface or inside.
  /// Throws MeshError for a curve node out of range. Cost O(nodes + edges log edges).
  BoundarySlide(const Mesh& mesh, double corner_angle_deg, bool boundary_slides = true,
                const std::vector<uint32_t>& curve_edges = {});

  bool slides(size_t node) const { return node < prev_.size() && prev_[node] != kNone; }
  /// On one of the curves: then slides() alone says whether it moves (the ends, corners and
  /// junctions of a curve stay where they are, wherever they lie).
  bool on_curve(size_t node) const { return node < on_curve_.size() && on_curve_[node]; }
  /// Closest point to `p` on the original segments [prev, node] and [node, next].
  Vec2 project(size_t node, Vec2 p) const;
  size_t num_sliding() const { return sliding_; }
  size_t num_corners() const { return corners_; }

 private:
  static constexpr uint32_t kNone = 0xffffffffu;
  std::vector<uint32_t> prev_, next_;
  std::vector<uint8_t> on_curve_;  // empty without curves
  std::vector<Vec2> original_;
  size_t sliding_ = 0, corners_ = 0;
};

/// Whether `o` lies on the segment from `a` to `b` (strictly between them), to within 1e-9 of its
/// length or the rounding of the coordinates: a node there may slide without changing the shape.
bool is_straight(Vec2 a, Vec2 o, Vec2 b);

/// Distance from `p` to the segment [a, b].
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b);

}  // namespace meshsmooth
