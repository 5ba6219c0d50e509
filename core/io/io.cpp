#include "core/io/io.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "core/detail/huge_pages.h"
#include "core/io/atomic_file.h"
#include "core/io/detail/formats.h"
#include "core/mesh/error.h"

namespace meshsmooth {

std::string file_extension(const std::string& path) {
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

const std::vector<std::string>& supported_extensions() {
  static const std::vector<std::string> exts = {"obj", "off", "ply", "msh",
                                                "vtk", "vtu", "stl", "mesh"};
  return exts;
}

bool has_binary_encoding(const std::string& ext) {
  return ext == "ply" || ext == "msh" || ext == "stl" || ext == "vtu";
}

void check_face(const uint32_t* nodes, int64_t n, size_t num_nodes, const std::string& name,
                long long line, size_t element) {
  // Messages are built only on failure: this runs once per face of million-element files.
  auto fail = [&](const std::string& what) {
    return file_error(name, line, "element " + std::to_string(element) + ": " + what);
  };
  if (n < kMinElementSize || n > kMaxElementSize)
    throw fail("has " + std::to_string(n) + " nodes (a face needs 3 to 64)");
  for (int64_t i = 0; i < n; ++i) {
    if (num_nodes != SIZE_MAX && nodes[i] >= num_nodes)
      throw fail("node index " + std::to_string(nodes[i]) + " out of range (" +
                 std::to_string(num_nodes) + " nodes)");
    for (int64_t j = 0; j < i; ++j)
      if (nodes[j] == nodes[i]) throw fail("node " + std::to_string(nodes[i]) + " repeated");
  }
}

void add_checked_face(Mesh& mesh, const uint32_t* nodes, int64_t n, size_t num_nodes,
                      const std::string& name, long long line) {
  check_face(nodes, n, num_nodes, name, line, mesh.num_elements());
  if (mesh.elem_nodes.size() + size_t(n) > 0xffffffffu)
    throw file_error(name, line, "more than 2^32 element corners");
  mesh.add_element(nodes, int(n));
}

std::string header_token(const std::string& name) {
  std::string t = name.empty() ? std::string("quality") : name;
  for (char& c : t)
    if (static_cast<unsigned char>(c) <= ' ' || c == 0x7f) c = '_';
  return t;
}

void check_quality_size(const Mesh& mesh, const WriteOptions& options) {
  if (!options.element_quality.empty() && options.element_quality.size() != mesh.num_elements())
    throw std::invalid_argument("element_quality has " +
                                std::to_string(options.element_quality.size()) + " values for " +
                                std::to_string(mesh.num_elements()) + " elements");
}

// The whole file in one read: parsers then work on a buffer, with no per-line stream overhead.
std::string read_whole_file(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw file_error(path, 0, std::string("cannot open file: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw file_error(path, 0, "is a directory, not a mesh file");
  // A device or pipe has no size to cap the read by (/dev/zero would fill the memory).
  if (!S_ISREG(st.st_mode)) throw file_error(path, 0, "is not a regular file (a device or pipe?)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, 0, std::string("cannot open file: ") + std::strerror(errno));
  std::string data;
  in.seekg(0, std::ios::end);
  std::streamoff size = in.tellg();
  if (size > 0) {
    in.seekg(0, std::ios::beg);
    data.reserve(size_t(size));
    advise_huge_pages(data.data(), size_t(size));  // 70 MB files: faults cost more than reading
    data.resize(size_t(size));
    in.read(data.data(), size);
    if (in.gcount() != size) throw file_error(path, 0, "read error");
  } else {
    // Empty, or a size the system does not report (as files in /proc): read to the end.
    in.clear();
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return data;
}

namespace {

using Parser = Mesh (*)(std::string_view, const std::string&, ReadReport&);
using Writer = void (*)(const Mesh&, std::ostream&, const WriteOptions&);

struct Format {
  const char* ext;
  Parser parse;
  Writer write;
};

const Format* find_format(const std::string& ext) {
  static const Format formats[] = {
      {"obj", parse_obj, write_obj}, {"off", parse_off, write_off},
      {"ply", parse_ply, write_ply}, {"msh", parse_msh, write_msh},
      {"vtk", parse_vtk, write_vtk}, {"vtu", parse_vtu, write_vtu},
      {"stl", parse_stl, write_stl}, {"mesh", parse_medit, write_medit}};
  for (const Format& f : formats)
    if (ext == f.ext) return &f;
  return nullptr;
}

std::string unknown_format_message(const std::string& ext) {
  std::string list;
  for (const std::string& e : supported_extensions()) list += (list.empty() ? "." : ", .") + e;
  return (ext.empty() ? std::string("no file extension") : "unknown mesh format '." + ext + "'") +
         " (supported: " + list + ")";
}

// The extents (bounding box's longest side) within which the validity and quality computations
// hold in doubles: they square lengths (planar) or multiply four (a surface's projection onto
// itself), which must neither overflow nor underflow. Measured: a planar 32 x 32 grid smooths as
// at unit size with its extent from 1e-150 to 1e120 and is all "inverted" at 1e160 and 1e-200;
// surfaces agree up to 2^+-200 (1e+-60, tests/smoother/test_far_and_scaled.cpp) and not beyond
// 1e+-75. Refused, not rescaled: a scale the writers would have to undo could not be kept bit
// for bit through every path (the editor, the Python module) that holds a Mesh.
constexpr double kPlanarExtent = 1e120, kSurfaceExtent = 1e70;

double extent(const Mesh& mesh) {
  if (mesh.points.empty()) return 0;
  Vec3 lo = mesh.points[0], hi = lo;
  for (const Vec3& p : mesh.points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  // Halves first: the difference of two coordinates near the largest double would overflow.
  return 2 * std::max({hi.x / 2 - lo.x / 2, hi.y / 2 - lo.y / 2, hi.z / 2 - lo.z / 2});
}

void check_extent(double size, double limit, const std::string& path, const char* kind) {
  if (size <= limit && (size >= 1 / limit || size == 0)) return;
  char text[160];
  std::snprintf(text, sizeof text,
                "the mesh spans %.3g (its bounding box's longest side), %s %g for a %s mesh, "
                "where its areas and qualities %s a double: scale it first",
                size, size > limit ? "beyond" : "below", size > limit ? limit : 1 / limit, kind,
                size > limit ? "overflow" : "underflow");
  throw file_error(path, 0, text);
}

}  // namespace

Mesh read_mesh(const std::string& path, ReadReport* report) {
  ReadReport local;
  ReadReport& r = report ? *report : local;
  r = ReadReport{};
  const std::string ext = file_extension(path);
  const Format* format = find_format(ext);
  if (!format) throw file_error(path, 0, unknown_format_message(ext));
  const std::string data = read_whole_file(path);
  r.format = format->ext;
  Mesh mesh = format->parse(data, path, r);
  if (mesh.num_elements() == 0 && r.skipped_elements > 0) {
    // "mesh has no elements" would hide that the file has some, of kinds that are not smoothed.
    std::string detail;
    for (const std::string& m : r.messages)
      detail += (detail.empty() ? "" : "; ") +
                (m.rfind(path + ": ", 0) == 0 ? m.substr(path.size() + 2) : m);
    throw file_error(path, 0,
                     "no triangles, quads or polygons to smooth, only " +
                         std::to_string(r.skipped_elements) + " elements of other kinds (" +
                         detail + ")");
  }
  const double size = extent(mesh);
  check_extent(size, kPlanarExtent, path, "planar");
  r.validation = validate_mesh(mesh, path);
  if (mesh.dim == 3) check_extent(size, kSurfaceExtent, path, "surface");
  for (const std::string& m : r.validation.messages) r.messages.push_back(m);
  return mesh;
}

void write_mesh(const Mesh& mesh, const std::string& path, const WriteOptions& options) {
  const std::string ext = file_extension(path);
  const Format* format = find_format(ext);
  if (!format) throw file_error(path, 0, unknown_format_message(ext) + " for writing");
  check_quality_size(mesh, options);
  check_attribute_sizes(mesh);
  if (mesh.plane.rotated) {  // a planar mesh held in its plane's frame goes back where it was
    Mesh world = mesh;
    move_to_frame(world, MeshPlane{});
    write_file_atomically(path, [&](std::ostream& out) { format->write(world, out, options); });
    return;
  }
  write_file_atomically(path, [&](std::ostream& out) { format->write(mesh, out, options); });
}

void check_output_path(const std::string& path) {
  check_writable_target(path);
  const std::string ext = file_extension(path);
  if (!find_format(ext)) throw file_error(path, 0, unknown_format_message(ext) + " for writing");
}

}  // namespace meshsmooth
