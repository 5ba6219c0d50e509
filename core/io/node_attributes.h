// The per-node attributes a file brings (colours, normals, UVs: Mesh::node_colors and friends)
// after the nodes have moved. Colours and UVs belong to the node, not to its position, and are
// written back unchanged; a normal describes the surface around the node, so a node that moved
// needs a new one.
#pragma once
#include <vector>

#include "core/mesh/mesh.h"

namespace meshsmooth {

/// For a mesh with node_normals (topology built) whose nodes may have moved from `loaded_points`:
/// every node whose position is bit for bit the loaded one keeps its normal from the file (it may
/// be authored: a crease, a smoothing group); every moved node gets the area-weighted mean of its
/// elements' normals (Newell), unit length, turned to agree in sign with its file normal, since
/// files differ on whether normals point along the element orientation. A moved node with no
/// element or a zero mean keeps its file normal. No-op without normals. Cost O(corners).
void refresh_moved_normals(Mesh& mesh, const std::vector<Vec3>& loaded_points);

}  // namespace meshsmooth
