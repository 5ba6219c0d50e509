// Reading and writing volume meshes, the format chosen by the file's extension: Gmsh MSH 2.2 and
// 4.1 (ASCII and binary read, ASCII written), legacy VTK unstructured grids (ASCII) and Medit
// .mesh (Mmg's and GETMe's format). Linear tetrahedra, hexahedra, prisms and pyramids in any
// mix; elements of lower dimension (boundary faces, lines, points) are read past and not
// written. read_mesh() refuses a volume file with VolumeMeshError, the cue to read it here.
#pragma once
#include <string>
#include <vector>

#include "core/volume/volume_mesh.h"

namespace meshsmooth {

struct VolumeReadReport {
  std::string format;  ///< "msh", "vtk", "mesh"
  VolumeValidationReport validation;
  std::vector<std::string> messages;  ///< every warning, ready to print
  int msh_version = 0;                ///< MSH: 22 or 41 as read (0 for other formats)
};

/// Reads and validates a volume mesh (.msh .vtk .mesh, any case). Node and cell order, Gmsh tags
/// and physical groups (Medit references) are kept. Throws MeshError "FILE:LINE: what" (or
/// "FILE: cell C: what") for anything malformed, a file with no 3-D cells, higher-order cells,
/// an unknown extension or a missing file; never returns a partial mesh.
VolumeMesh read_volume_mesh(const std::string& path, VolumeReadReport* report = nullptr);

struct VolumeWriteOptions {
  /// Per-cell quality, empty or one value per cell, written where the format carries it (MSH
  /// $ElementData, VTK CELL_DATA SCALARS; Medit drops it).
  std::vector<double> cell_quality;
  std::string quality_name = "quality";
  int msh_version = 41;  ///< 41 or 22
};

/// Writes through a temporary file renamed into place (an existing file is never half
/// overwritten). Throws MeshError for an unknown extension or a failed write,
/// std::invalid_argument when cell_quality has the wrong size. Cost O(nodes + corners).
void write_volume_mesh(const VolumeMesh& mesh, const std::string& path,
                       const VolumeWriteOptions& options = {});

/// Throws MeshError naming `path` when write_volume_mesh() would refuse it whatever the mesh: an
/// extension no volume writer has, or a folder that is missing or not writable.
void check_volume_output_path(const std::string& path);

/// Extensions read_volume_mesh() and write_volume_mesh() accept: msh, vtk, mesh.
const std::vector<std::string>& volume_extensions();

}  // namespace meshsmooth
