#include "app/cli/output_flags.h"

#include "core/mesh/error.h"

namespace meshsmooth::cli {

OutputFlags::OutputFlags(CLI::App* cmd) {
  auto* binary = cmd->add_flag("--binary", binary_,
                               "binary output (PLY: little-endian; MSH: as Gmsh writes it; VTU: "
                               "inline base64); default: MSH and VTU as the input was, else ASCII");
  auto* ascii = cmd->add_flag("--ascii", ascii_,
                              "text output (STL: instead of binary; MSH, VTU: even when the input "
                              "was binary)");
  ascii->excludes(binary);
  cmd->add_flag("--big-endian", big_endian_,
                "PLY output: binary big-endian (the default for a big-endian PLY input)")
      ->excludes(ascii);
  cmd->add_option("--msh-version", msh_version_,
                  "MSH output version: 2.2 or 4.1 (default: the input's when it is MSH, else 4.1)")
      ->check(CLI::IsMember({"2.2", "4.1", "22", "41"}));
}

void OutputFlags::check(const std::string& out) const {
  const std::string ext = file_extension(out);
  if (binary_ && !has_binary_encoding(ext))
    throw MeshError("--binary: " + out + ": ." + ext +
                    " has no binary form (.ply, .msh, .stl and .vtu do)");
  if (big_endian_ && ext != "ply") throw MeshError("--big-endian: " + out + " is not a .ply file");
  if (!msh_version_.empty() && ext != "msh")
    throw MeshError("--msh-version: " + out + " is not an .msh file");
}

void OutputFlags::apply(const ReadReport& input, WriteOptions& options) const {
  const bool from_msh = input.msh_version != 0;
  options.binary = binary_ || (!ascii_ && from_msh && input.msh_binary);
  options.big_endian = big_endian_ || (input.big_endian && !binary_ && !ascii_);
  options.ascii = ascii_;
  if (!msh_version_.empty())
    options.msh_version = msh_version_ == "2.2" || msh_version_ == "22" ? 22 : 41;
  else if (from_msh)
    options.msh_version = input.msh_version;
  if (input.format == "vtu" && !ascii_) {
    options.vtu_data = binary_ ? VtuData::Binary : input.vtu_data;
    options.vtu_zlib = input.vtu_zlib;
  }
}

int OutputFlags::volume_msh_version() const {
  if (binary_ || big_endian_)
    throw MeshError(std::string(binary_ ? "--binary" : "--big-endian") +
                    ": volume meshes are written in ASCII");
  if (msh_version_.empty()) return 0;
  return msh_version_ == "2.2" || msh_version_ == "22" ? 22 : 41;
}

}  // namespace meshsmooth::cli
