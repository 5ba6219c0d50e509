// Material interfaces: where elements of different physical groups (Gmsh physical surfaces,
// Mesh::elem_physical) meet. A finite-element model puts its material law on each group, so the
// curve between two groups is part of the model's geometry like the outer boundary: the Smoother
// holds its nodes where they are unless told otherwise (BoundaryOptions::hold_interfaces).
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshsmooth {

/// One flag per node: 1 for both nodes of every edge shared by two elements whose physical tags
/// differ. All zero when the mesh has no physical tags. Needs the topology (build_topology());
/// cost O(corners x elements around a node).
std::vector<uint8_t> material_interface_nodes(const Mesh& mesh);

}  // namespace meshsmooth
