// One parser and one writer per format. Parsers work on the whole file held in memory (`data`;
// `name` is the file name used in messages), fill a Mesh that is not yet validated, and throw
// MeshError "NAME:LINE: what" for anything malformed; read_mesh() validates afterwards. Parsers
// never allocate more than the size of `data` justifies, so a corrupt header fails fast.
// The fuzz targets in tests/fuzz/ call these directly.
#pragma once
#include <ostream>
#include <string>
#include <string_view>

#include "core/io/io.h"

namespace meshsmooth {

Mesh parse_obj(std::string_view data, const std::string& name, ReadReport& report);

struct ObjParseOptions {
  /// Pieces of whole lines read in parallel; 0: four per OpenMP thread, each at least
  /// min_chunk_bytes (one piece with one thread). The Mesh and every error are the same for any
  /// value; 1 reads the file in one pass.
  size_t chunks = 0;
  /// Smallest piece when `chunks` is 0 (1 MiB: below that, threads cost more than they save).
  size_t min_chunk_bytes = size_t(1) << 20;
};
/// parse_obj() with the chunking chosen (tests compare chunk counts).
Mesh parse_obj(std::string_view data, const std::string& name, ReadReport& report,
               const ObjParseOptions& options);
/// OBJ `vt` / `vn` as Mesh::node_uvs / node_normals where each node has one value (else a
/// message in `report` says why they are dropped); `body` is the text parse_obj() read.
void read_obj_attributes(std::string_view body, const std::string& name, Mesh& mesh,
                         ReadReport& report);
Mesh parse_off(std::string_view data, const std::string& name, ReadReport& report);
Mesh parse_ply(std::string_view data, const std::string& name, ReadReport& report);
Mesh parse_msh(std::string_view data, const std::string& name, ReadReport& report);
Mesh parse_vtk(std::string_view data, const std::string& name, ReadReport& report);
Mesh parse_stl(std::string_view data, const std::string& name, ReadReport& report);
Mesh parse_vtu(std::string_view data, const std::string& name, ReadReport& report);
Mesh parse_medit(std::string_view data, const std::string& name, ReadReport& report);
/// Whether parse_vtu() reads vtkZLibDataCompressor data (the build found zlib).
bool vtu_reads_compressed();

struct StlReadOptions {
  /// Corners closer than this fraction of the bounding box's longest side (in every coordinate)
  /// weld into one node; 0 (or anything below 1e-12) welds only equal corners. 1e-7 is about one
  /// float32 step of a coordinate as large as the box, so corners of one vertex rounded apart by an
  /// exporter still weld, and far below any edge of a mesh worth smoothing.
  double weld_tolerance = 1e-7;
};
/// parse_stl() with the weld tolerance chosen (tests weld exactly and with a tolerance).
Mesh parse_stl(std::string_view data, const std::string& name, ReadReport& report,
               const StlReadOptions& options);

void write_obj(const Mesh& mesh, std::ostream& out, const WriteOptions& options);
void write_off(const Mesh& mesh, std::ostream& out, const WriteOptions& options);
void write_ply(const Mesh& mesh, std::ostream& out, const WriteOptions& options);
void write_msh(const Mesh& mesh, std::ostream& out, const WriteOptions& options);
void write_vtk(const Mesh& mesh, std::ostream& out, const WriteOptions& options);
void write_stl(const Mesh& mesh, std::ostream& out, const WriteOptions& options);
void write_vtu(const Mesh& mesh, std::ostream& out, const WriteOptions& options);
void write_medit(const Mesh& mesh, std::ostream& out, const WriteOptions& options);

/// The whole file at `path` in memory (regular files only: a device or pipe has no size to cap
/// the read by). Throws MeshError naming the path.
std::string read_whole_file(const std::string& path);

/// Checks one parsed face, number `element` (3..64 nodes, each index in [0, num_nodes) unless
/// num_nodes is SIZE_MAX, no node repeated); throws "NAME:LINE: element E: what" otherwise.
void check_face(const uint32_t* nodes, int64_t n, size_t num_nodes, const std::string& name,
                long long line, size_t element);

/// Appends one parsed face after checking it (3..64 nodes, each index in [0, num_nodes) unless
/// num_nodes is unknown (SIZE_MAX), no node repeated); throws "NAME:LINE: what" otherwise.
void add_checked_face(Mesh& mesh, const uint32_t* nodes, int64_t n, size_t num_nodes,
                      const std::string& name, long long line);

/// `name` as a single token for a file header (blanks and control characters become '_').
std::string header_token(const std::string& name);

/// Throws when `options.element_quality` is neither empty nor one value per element.
void check_quality_size(const Mesh& mesh, const WriteOptions& options);

/// Throws std::invalid_argument when a node or element attribute (colours, normals, UVs) is
/// neither empty nor one entry per node or element.
void check_attribute_sizes(const Mesh& mesh);

}  // namespace meshsmooth
