// The volume parsers and writers behind read_volume_mesh / write_volume_mesh, and the cell-type
// codes of each format. Internal: the fuzz targets and tests call the parsers directly. Parsers
// take the whole file in memory, throw MeshError "NAME:LINE: what" (or "NAME: cell C: what"),
// and return a mesh that is not yet validated.
#pragma once
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "core/io/io.h"
#include "core/volume/volume_io.h"

namespace meshsmooth {

/// Gmsh element types of the linear cells: 4 tetrahedron, 5 hexahedron, 6 prism, 7 pyramid.
std::optional<CellType> gmsh_cell_type(int64_t gmsh_type);
int gmsh_element_type(CellType t);
/// VTK cell types of the linear cells: 10 tetra, 12 hexahedron, 13 wedge, 14 pyramid.
std::optional<CellType> vtk_cell_type(int64_t vtk_type);
int vtk_cell_code(CellType t);
/// Node k of a VTK cell is node vtk_node_order(t)[k] in Gmsh order, and the other way round (the
/// map is its own inverse): a VTK wedge runs its triangles the other way (Gmsh MPrism's VTK map).
const int* vtk_node_order(CellType t);

/// "NAME: has N 3-D cells: a volume mesh, ..." for VolumeMeshError from the surface reads;
/// `readable`: whether read_volume_mesh reads the format (VTU: not yet).
std::string volume_refusal(const std::string& name, size_t cells, bool readable = true);

/// The MSH and legacy VTK parsers with the volume read on: linear 3-D cells go to `volume`, and
/// the returned Mesh holds the nodes (and any 2-D elements, which the volume read drops). With
/// `volume` null, a file with 3-D cells is refused with VolumeMeshError.
Mesh parse_msh(std::string_view data, const std::string& name, ReadReport& report,
               VolumeMesh* volume);
Mesh parse_vtk(std::string_view data, const std::string& name, ReadReport& report,
               VolumeMesh* volume);
Mesh parse_medit(std::string_view data, const std::string& name, ReadReport& report,
                 VolumeMesh* volume);

VolumeMesh parse_msh_volume(std::string_view data, const std::string& name, ReadReport& report);
VolumeMesh parse_vtk_volume(std::string_view data, const std::string& name, ReadReport& report);
VolumeMesh parse_medit_volume(std::string_view data, const std::string& name, ReadReport& report);

void write_msh_volume(const VolumeMesh& mesh, std::ostream& out, const VolumeWriteOptions& options);
void write_vtk_volume(const VolumeMesh& mesh, std::ostream& out, const VolumeWriteOptions& options);
void write_medit_volume(const VolumeMesh& mesh, std::ostream& out,
                        const VolumeWriteOptions& options);

}  // namespace meshsmooth
