// A coarse stand-in for a big mesh's display triangles, drawn while the camera moves (the editor's
// level of detail). Vertex clustering (Rossignac & Borrel 1993): the nodes are binned in a uniform
// grid, every cell is represented by one of its nodes, and a triangle survives, with its corners
// replaced by their cells' representatives, only when its corners lie in three different cells.
// The result indexes the same node positions, so it needs no position upload of its own. GL-free.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace meshsmooth::render {

struct ClusteredTriangles {
  std::vector<uint32_t> corners;  ///< 3 node indices per surviving triangle
  std::vector<uint32_t> source;   ///< per surviving triangle: the display triangle it came from
};

/// Clusters the triangles `tris` (3 node indices each) over the node positions `xyz` (3 floats a
/// node) in cubic cells of edge `cell` (> 0). Each cell is represented by the first node met in
/// triangle order; duplicate triangles (the same three representatives) are kept once. Cost
/// O(triangles) time with a hash map of the occupied cells; memory O(nodes + triangles).
ClusteredTriangles cluster_triangles(const std::vector<float>& xyz,
                                     const std::vector<uint32_t>& tris, double cell);

/// The cell edge for which about `target_cells` cells of a square grid tile the triangles' total
/// area: sqrt(area / target_cells) (0 when the area is 0).
double cell_for_target(const std::vector<float>& xyz, const std::vector<uint32_t>& tris,
                       size_t target_cells);

}  // namespace meshsmooth::render
