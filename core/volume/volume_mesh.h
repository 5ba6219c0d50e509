// A volume mesh as plain arrays: node positions, cells in CSR form (offsets + node indices) with
// a type per cell (tetrahedron, hexahedron, prism, pyramid, any mix), node-to-cell adjacency
// (CSR, built once), the boundary faces (faces used by one cell, outward) and per-node flags.
// Node order within a cell is Gmsh's (docs/volume.md draws it): a cell is positively oriented
// when every corner Jacobian (cell_corner_table) has a positive determinant.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/geometry.h"

namespace meshsmooth {

enum class CellType : uint8_t { Tetrahedron, Hexahedron, Prism, Pyramid };

const char* cell_type_name(CellType t);  ///< "tetrahedron", "hexahedron", "prism", "pyramid"
int cell_type_nodes(CellType t);         ///< 4, 8, 6, 5

/// The corners whose three edges span a corner tetrahedron, as (corner, a, b, c): the corner
/// Jacobian is [p_a - p_k, p_b - p_k, p_c - p_k], of positive determinant in a valid cell. Every
/// corner of a tetrahedron, hexahedron and prism; the four base corners of a pyramid (its apex
/// has four edges, so no corner tetrahedron of its own).
struct CornerTable {
  int count;
  int corner[8][4];
};
const CornerTable& cell_corner_table(CellType t);

/// The edges of a cell type as node pairs (6, 12, 9 and 8 edges).
struct EdgeTable {
  int count;
  int edge[12][2];
};
const EdgeTable& cell_edge_table(CellType t);

/// The faces of a cell type, each counter-clockwise seen from outside (3 or 4 nodes).
struct FaceTable {
  int count;
  int size[6];
  int node[6][4];
};
const FaceTable& cell_face_table(CellType t);

struct VolumeMesh {
  std::vector<Vec3> points;
  /// Cell c has nodes cell_nodes[cell_offsets[c] .. cell_offsets[c+1]) in Gmsh order.
  std::vector<uint32_t> cell_offsets{0};
  std::vector<uint32_t> cell_nodes;
  std::vector<CellType> cell_types;

  /// Ids and groups from the file where the format carries them (Gmsh tags, Medit references);
  /// empty, or one per node (cell). Writers emit them so boundary conditions still match.
  std::vector<int64_t> node_tags;
  std::vector<int64_t> cell_tags;
  std::vector<int64_t> cell_physical;  ///< physical group (Gmsh) or reference (Medit); 0: none

  /// Per-node flags, sized num_nodes() by build_volume_topology().
  std::vector<uint8_t> pinned;

  // Derived by build_volume_topology(); do not edit by hand.
  std::vector<uint32_t> node_cell_offsets;  ///< CSR: cells around node i
  std::vector<uint32_t> node_cells;
  /// Faces used by exactly one cell, counter-clockwise seen from outside, in CSR form.
  std::vector<uint32_t> boundary_face_offsets{0};
  std::vector<uint32_t> boundary_face_nodes;
  std::vector<uint8_t> boundary;  ///< 1 for nodes on a boundary face

  size_t num_nodes() const { return points.size(); }
  size_t num_cells() const { return cell_types.size(); }
  size_t num_boundary_faces() const { return boundary_face_offsets.size() - 1; }
  const uint32_t* cell(size_t c) const { return cell_nodes.data() + cell_offsets[c]; }
  int cell_size(size_t c) const { return int(cell_offsets[c + 1] - cell_offsets[c]); }
  void add_cell(CellType type, const uint32_t* nodes);
  bool is_fixed(size_t node) const { return boundary[node] || pinned[node]; }
};

/// What validation found, none of it fatal: warnings a user should see.
struct VolumeValidationReport {
  size_t unreferenced_nodes = 0;
  size_t inverted_cells = 0;  ///< cells with a corner Jacobian of determinant <= 0
  std::vector<std::string> messages;
};

/// Builds node-to-cell adjacency, the boundary faces and boundary flags; sizes `pinned`. Throws
/// MeshError naming `source` and a cell when a face is shared by more than two cells. Cost
/// O(F log F) for the face sort (F faces of all cells), memory O(F).
void build_volume_topology(VolumeMesh& mesh, const std::string& source);

/// Checks a freshly read volume mesh and builds its topology: throws MeshError naming `source`
/// and the cell or node for a node index out of range, a node repeated in a cell, a non-finite
/// coordinate or a face shared by three cells; counts inverted cells and unreferenced nodes.
VolumeValidationReport validate_volume_mesh(VolumeMesh& mesh, const std::string& source);

/// The corners of cell c, copied (at most 8).
inline int gather_cell(const VolumeMesh& mesh, size_t c, Vec3* p) {
  const uint32_t* v = mesh.cell(c);
  const int n = mesh.cell_size(c);
  for (int i = 0; i < n; ++i) p[i] = mesh.points[v[i]];
  return n;
}

/// Mean edge length of a cell (each of its edges once).
double cell_mean_edge_length(CellType t, const Vec3* p);

}  // namespace meshsmooth
