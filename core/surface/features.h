// Feature lines of a surface mesh: edges whose dihedral angle (the angle between the normals of
// the two elements sharing the edge, 0 on a flat surface, 90 degrees on a cube's edge) exceeds a
// threshold, judged only with trustworthy normals and kept only in chains, plus edges the user
// names. Smoothing keeps them: a node on one feature line moves only along it (on the line's
// original segments), a node where lines meet, end or turn sharply stays fixed. Open boundaries are
// either fixed or treated as feature lines themselves (sliding, as the planar engine's `slide`).
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"

namespace meshsmooth {

struct FeatureOptions {
  /// An interior edge is a feature above this dihedral angle (degrees, 45: above a smooth
  /// tessellation's and a scan's rough patches, below a machined edge's 90). 180 or more: none.
  double feature_angle_deg = 45.0;
  /// An element's normal is trusted only at this radius ratio or more (0: every element): a
  /// sliver's normal is noise. An edge of an untrusted element is judged with the normal of the
  /// trusted elements behind it (across its other edges), and not at all when there are none.
  double min_quality = 0.1;
  /// Detected feature edges count only in chains (connected runs) of at least this many edges or
  /// reaching the open boundary, and spurs off a junction shorter than this that end inside the
  /// surface are dropped (3): noise makes short sharp runs, a real crease runs from corner to
  /// corner or to the boundary. Runs that are one element's outline, or that end in the open and
  /// turn sharply at most of their nodes (a zigzag), are dropped too. 1: every detected edge
  /// counts. User edges always count.
  int min_chain_edges = 3;
  /// A detected feature edge's dihedral angle must be at least this many times that of every
  /// non-feature edge of its two elements (2): a crease stands out from its faces, a rough patch
  /// of a scan or a coarse curved tessellation does not. 0: no such test.
  double min_contrast = 2.0;
  /// Feature edges given by the user (node id pairs, flattened), kept whatever their angle.
  std::vector<uint32_t> user_edges;
  /// A node on exactly two feature edges whose line turns by more than this stays fixed (a
  /// corner of the line); the planar engine's default for boundary corners.
  double corner_angle_deg = 20.0;
  /// Open-surface boundary edges: false = their nodes are fixed (as in the paper); true = they
  /// are feature lines, so boundary nodes slide along the boundary.
  bool boundary_slides = false;
};

enum class FeatureNodeKind : uint8_t {
  Free,   ///< on no feature line: moves on the surface
  Line,   ///< on exactly one feature line: moves along it
  Fixed,  ///< a corner (lines meet, end, or turn sharply) or a fixed boundary node
};

class FeatureLines {
 public:
  FeatureLines() = default;
  /// From the mesh as loaded (topology built). Cost O(corners log corners) for the edge sort.
  FeatureLines(const Mesh& mesh, const FeatureOptions& options);

  FeatureNodeKind kind(size_t node) const {
    return node < kind_.size() ? kind_[node] : FeatureNodeKind::Free;
  }
  /// Closest point to p on node's two original feature segments [prev, node] and [node, next].
  /// Precondition: kind(node) == Line.
  Vec3 project(size_t node, Vec3 p) const;
  /// The feature edges (pairs of node ids, the smaller first), boundary edges included when they
  /// slide.
  const std::vector<uint32_t>& edges() const { return edges_; }
  size_t num_line_nodes() const { return line_nodes_; }
  size_t num_corners() const { return corners_; }  ///< fixed by the feature rule, not boundary

 private:
  std::vector<FeatureNodeKind> kind_;
  std::vector<uint32_t> prev_, next_;
  std::vector<Vec3> original_;
  std::vector<uint32_t> edges_;
  size_t line_nodes_ = 0, corners_ = 0;
};

/// Closest point to p on the segment [a, b].
Vec3 closest_point_on_segment(Vec3 p, Vec3 a, Vec3 b);

}  // namespace meshsmooth
