// The mesh as plain arrays: node positions, elements in CSR form (offsets + node indices) so that
// triangles, quads, n-gons and mixed meshes share one layout, node-to-element adjacency (CSR,
// built once), boundary edges and per-node flags.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/geometry.h"
#include "core/mesh/msh_groups.h"
#include "core/mesh/plane_fit.h"

namespace meshsmooth {

constexpr int kMinElementSize = 3;
constexpr int kMaxElementSize = 64;

struct Mesh {
  /// 2 for a planar mesh (z is ignored and kept at its loaded value), 3 for a surface in space.
  int dim = 2;
  /// A planar mesh off the xy plane holds its points in this frame of its plane (x, y along it, z
  /// the distance off it, about 0); write_mesh() maps them back. Identity otherwise.
  MeshPlane plane;
  std::vector<Vec3> points;
  /// Element e has nodes elem_nodes[elem_offsets[e] .. elem_offsets[e+1]), counter-clockwise for
  /// planar meshes after validation. elem_offsets always starts with 0.
  std::vector<uint32_t> elem_offsets{0};
  std::vector<uint32_t> elem_nodes;

  /// Ids from the file where the format carries them (Gmsh tags); empty means 0..N-1 (or 1..N in
  /// 1-based formats). Writers emit these so a user's boundary-condition ids still match.
  std::vector<int64_t> node_tags;
  std::vector<int64_t> elem_tags;

  /// Per-node and per-element data from the file, carried unchanged to every writer whose format
  /// can hold it (PLY, OFF, OBJ, VTK; docs/formats.md); each is empty or has one entry per node
  /// (element). The engine never reads them: smoothing moves nodes, not their colours or UVs.
  std::vector<uint8_t> node_colors;  ///< RGBA, 4 bytes per node
  std::vector<Vec3> node_normals;    ///< as in the file (a writer after smoothing refreshes them)
  std::vector<Vec2> node_uvs;        ///< texture coordinates (u, v)
  std::vector<uint8_t> elem_colors;  ///< RGBA, 4 bytes per element

  /// Gmsh groups of each element (empty, or one entry per element): its physical tag (0: none)
  /// and its elementary entity tag. Where elements of different physical tags meet is a material
  /// interface, held by the Smoother like a boundary (material_interface.h).
  std::vector<int64_t> elem_physical;
  std::vector<int64_t> elem_entity;
  /// The rest of an MSH file (names, entities, unsmoothed elements), for the MSH writer only.
  MshGroups msh;

  /// Per-node flags, sized num_nodes() by build_topology().
  std::vector<uint8_t> pinned;

  // Derived by build_topology(); do not edit by hand.
  std::vector<uint32_t> node_elem_offsets;  ///< CSR: elements around node i
  std::vector<uint32_t> node_elems;
  std::vector<uint32_t> boundary_edges;  ///< pairs (a, b), in element orientation
  std::vector<uint8_t> boundary;         ///< 1 for nodes on a boundary edge
  /// Unit normal of each element as loaded (surfaces only): the reference for the sign of quality.
  std::vector<Vec3> ref_normals;

  size_t num_nodes() const { return points.size(); }
  size_t num_elements() const { return elem_offsets.size() - 1; }
  int element_size(size_t e) const { return int(elem_offsets[e + 1] - elem_offsets[e]); }
  const uint32_t* element(size_t e) const { return elem_nodes.data() + elem_offsets[e]; }
  void add_element(const uint32_t* nodes, int n);
  void add_element(std::initializer_list<uint32_t> nodes) {
    add_element(nodes.begin(), int(nodes.size()));
  }
  bool is_fixed(size_t node) const { return boundary[node] || pinned[node]; }
};

/// What validation found and did: warnings a user should see, none of them fatal.
struct ValidationReport {
  bool flipped = false;  ///< planar mesh, or some of its parts, was clockwise and has been reversed
  size_t unreferenced_nodes = 0;
  size_t inverted_elements = 0;  ///< planar: elements with negative signed area after orienting
  std::vector<std::string> messages;
};

/// Builds node-to-element adjacency, boundary edges and boundary flags; sizes `pinned`.
/// Cost O(E log E) for the edge sort, memory O(number of corners).
void build_topology(Mesh& mesh);

/// Checks a freshly read mesh and makes it ready for use: throws MeshError naming `source` and the
/// element or node for index out of range, fewer than 3 or more than 64 nodes, repeated nodes,
/// non-finite coordinates, non-manifold edges (used by more than two elements) and inconsistent
/// orientation between neighbours. Detects planar meshes (every node on one plane within
/// PlaneFitOptions' tolerance, whatever the plane: a plane other than z = const is moved into
/// its frame, mesh.plane, facing the elements so that they are counter-clockwise in it), orients
/// them counter-clockwise (flipping each part joined through edges whose total area is
/// clockwise), computes reference normals for surfaces, builds the topology, and reports
/// unreferenced nodes.
ValidationReport validate_mesh(Mesh& mesh, const std::string& source);

/// The points of `mesh` where they lie in space (mesh.plane undone): a copy, O(nodes).
std::vector<Vec3> world_points(const Mesh& mesh);

/// Holds the points of `mesh` in `frame` instead of mesh.plane (e.g. a result in the frame of the
/// mesh it is compared with, whose centroid differs). O(nodes).
void move_to_frame(Mesh& mesh, const MeshPlane& frame);

/// The normal of the plane a planar mesh lies in, in world coordinates ((0, 0, 1) in xy).
inline Vec3 plane_normal(const Mesh& mesh) {
  return mesh.plane.normal;
}

/// Twice the signed area of a planar element (shoelace formula, xy only, relative to the
/// element's first corner so that it does not depend on where the mesh lies).
double signed_area2(const Mesh& mesh, size_t e);

/// Newell normal of an element in space (not normalised; length is twice the area when planar).
Vec3 newell_normal(const Mesh& mesh, size_t e);

/// Mean edge length over all elements (each element's edges counted in that element).
double mean_edge_length(const Mesh& mesh);

}  // namespace meshsmooth
