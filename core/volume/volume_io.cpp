#include "core/volume/volume_io.h"

#include <stdexcept>

#include "core/io/atomic_file.h"
#include "core/io/detail/formats.h"
#include "core/mesh/error.h"
#include "core/volume/detail/volume_formats.h"

namespace meshsmooth {

namespace {

using VolumeParser = VolumeMesh (*)(std::string_view, const std::string&, ReadReport&);
using VolumeWriter = void (*)(const VolumeMesh&, std::ostream&, const VolumeWriteOptions&);

struct VolumeFormat {
  const char* ext;
  VolumeParser parse;
  VolumeWriter write;
};

const VolumeFormat* find_volume_format(const std::string& ext) {
  static const VolumeFormat formats[] = {{"msh", parse_msh_volume, write_msh_volume},
                                         {"vtk", parse_vtk_volume, write_vtk_volume},
                                         {"mesh", parse_medit_volume, write_medit_volume}};
  for (const VolumeFormat& f : formats)
    if (ext == f.ext) return &f;
  return nullptr;
}

std::string unknown_volume_format(const std::string& ext) {
  std::string list;
  for (const std::string& e : volume_extensions()) list += (list.empty() ? "." : ", .") + e;
  return (ext.empty() ? std::string("no file extension")
                      : "unknown volume mesh format '." + ext + "'") +
         " (volume formats: " + list + ")";
}

}  // namespace

const std::vector<std::string>& volume_extensions() {
  static const std::vector<std::string> exts = {"msh", "vtk", "mesh"};
  return exts;
}

VolumeMesh read_volume_mesh(const std::string& path, VolumeReadReport* report) {
  VolumeReadReport local;
  VolumeReadReport& r = report ? *report : local;
  r = VolumeReadReport{};
  const std::string ext = file_extension(path);
  const VolumeFormat* format = find_volume_format(ext);
  if (!format) throw file_error(path, 0, unknown_volume_format(ext));
  const std::string data = read_whole_file(path);
  ReadReport parsed;
  VolumeMesh mesh = format->parse(data, path, parsed);
  if (mesh.num_cells() == 0)
    throw file_error(path, 0, "no 3-D cells (tetrahedra, hexahedra, prisms or pyramids)");
  r.format = format->ext;
  r.msh_version = parsed.msh_version;
  r.messages = parsed.messages;
  r.validation = validate_volume_mesh(mesh, path);
  for (const std::string& m : r.validation.messages) r.messages.push_back(m);
  return mesh;
}

void write_volume_mesh(const VolumeMesh& mesh, const std::string& path,
                       const VolumeWriteOptions& options) {
  const std::string ext = file_extension(path);
  const VolumeFormat* format = find_volume_format(ext);
  if (!format) throw file_error(path, 0, unknown_volume_format(ext) + " for writing");
  if (!options.cell_quality.empty() && options.cell_quality.size() != mesh.num_cells())
    throw std::invalid_argument("cell_quality has " + std::to_string(options.cell_quality.size()) +
                                " values for " + std::to_string(mesh.num_cells()) + " cells");
  if (options.msh_version != 41 && options.msh_version != 22)
    throw std::invalid_argument("msh_version " + std::to_string(options.msh_version));
  write_file_atomically(path, [&](std::ostream& out) { format->write(mesh, out, options); });
}

void check_volume_output_path(const std::string& path) {
  check_writable_target(path);
  const std::string ext = file_extension(path);
  if (!find_volume_format(ext))
    throw file_error(path, 0, unknown_volume_format(ext) + " for writing");
}

}  // namespace meshsmooth
