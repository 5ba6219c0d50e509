// The nodes of a Gmsh physical group, named as users name it (its name from $PhysicalNames, or
// its tag), so that boundary conditions set on a curve or a point in Gmsh can pin nodes here
// (`smooth --pin-group`) or let them slide along the curve (`smooth --slide-group`).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshsmooth {

/// Every node of the elements (smoothed or not) in the physical group `group`: a name from
/// mesh.msh.physical_names (its dimension then counts), else a decimal tag (any dimension). An
/// element is in the group when its physical tag is the group's, or (4.1) its entity lists the
/// group's tag. Sorted, each node once. Throws MeshError naming the group and the groups the
/// mesh has when there is no such group or it has no element. Cost O(corners + entities).
std::vector<uint32_t> physical_group_nodes(const Mesh& mesh, const std::string& group);

/// The edges of the line elements (first or higher order: each segment between consecutive nodes
/// along the line) in the physical group `group`, matched as physical_group_nodes() does, as node
/// pairs, flattened (BoundaryOptions::slide_edges). Throws MeshError naming the group when there
/// is no such group or it has no line element (a physical surface or point does not slide).
std::vector<uint32_t> physical_group_edges(const Mesh& mesh, const std::string& group);

}  // namespace meshsmooth
