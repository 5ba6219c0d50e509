// Reading and writing meshes, the format chosen by the file's extension.
#pragma once
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshsmooth {

/// How a VTU file stores its arrays: VTK's DataArray formats, "appended" with the AppendedData
/// encoding (raw bytes, VTK's default, or base64).
enum class VtuData { Ascii, Binary, AppendedRaw, AppendedBase64 };

struct ReadReport {
  std::string format;           ///< "obj", "off", "ply", "msh", "vtk", "vtu", "stl"
  size_t skipped_elements = 0;  ///< elements of types we do not smooth (lines, points, volumes)
  ValidationReport validation;  ///< what validate_mesh() found and did
  /// PLY: the file was binary big-endian (WriteOptions::big_endian writes it back so).
  bool big_endian = false;
  std::vector<std::string> messages;  ///< every warning, ready to print
  /// MSH only: the version read (22 for 2.x, 41 for 4.1; 0 for other formats) and whether the
  /// file was binary, so that a smoothed mesh can be written back the way it came.
  int msh_version = 0;
  bool msh_binary = false;
  /// VTU only: the data format of its Points array and whether it was zlib-compressed, so that a
  /// smoothed mesh can be written back the way it came (WriteOptions::vtu_data, vtu_zlib).
  VtuData vtu_data = VtuData::Ascii;
  bool vtu_zlib = false;
};

/// Reads and validates a mesh, the format chosen by the extension (.obj .off .ply .msh .vtk .vtu
/// .stl .mesh, any case). Node and element order (and Gmsh tags, in node_tags/elem_tags) are kept
/// as in the file. Throws MeshError with "FILE:LINE: what" (or "FILE: element E: what") for
/// anything malformed, an unknown extension or a missing file, and VolumeMeshError for a volume
/// mesh (read_volume_mesh reads it); never returns a partial mesh. Memory is
/// bounded by a small multiple of the file size, whatever its header claims.
Mesh read_mesh(const std::string& path, ReadReport* report = nullptr);

struct WriteOptions {
  /// Per-element quality, empty or one value per element, written where the format can carry it
  /// (VTK CELL_DATA SCALARS, VTU CellData, PLY face property, MSH $ElementData; OBJ and OFF drop
  /// it).
  std::vector<double> element_quality;
  /// Its name in the file (blanks become '_').
  std::string quality_name = "quality";
  /// Binary instead of ASCII: PLY binary little-endian, MSH binary in this machine's byte order
  /// (as Gmsh writes it; readers honour the file's endianness marker), VTU base64 "binary" data.
  bool binary = false;
  bool big_endian = false;  ///< PLY: binary big-endian (implies binary), as some tools want
  bool ascii = false;       ///< STL: ASCII instead of binary (the default, a quarter the size)
  /// Gmsh .msh version written: 41 (MSH 4.1, the default) or 22 (MSH 2.2, for older tools).
  int msh_version = 41;
  /// VTU data format; `binary` with Ascii here writes Binary (inline base64).
  VtuData vtu_data = VtuData::Ascii;
  /// VTU: vtkZLibDataCompressor blocks of 32 KiB for binary and appended data (ignored for
  /// ascii); MeshError when the build has no zlib.
  bool vtu_zlib = false;
};

/// Writes through a temporary file in the target's folder, renamed into place, so an existing file
/// is never half-overwritten. Throws MeshError when the extension is unknown, the format cannot
/// store the mesh (MSH: elements over 4 nodes; STL: anything but triangles) or writing fails;
/// std::invalid_argument when element_quality or a node or element attribute has the wrong size.
/// Cost O(nodes + corners); memory O(1) beyond a 64 KiB buffer (VTU: O(nodes + corners), as it
/// builds each array whole, and appended data waits for the end of the XML).
void write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& options = {});

/// Throws MeshError naming `path` when write_mesh() would refuse it whatever the mesh: an
/// extension no writer has, or a folder that is missing or not writable. Touches no file.
void check_output_path(const std::string& path);

/// Lower-case extension without the dot ("mesh.OBJ" -> "obj").
std::string file_extension(const std::string& path);

/// Whether write_mesh() has a binary form for this extension (WriteOptions::binary).
bool has_binary_encoding(const std::string& ext);

/// Extensions read_mesh()/write_mesh() accept.
const std::vector<std::string>& supported_extensions();

}  // namespace meshsmooth
