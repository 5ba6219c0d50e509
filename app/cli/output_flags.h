// The output flags shared by `smooth` and `convert`: --binary / --ascii and --msh-version. By
// default an MSH output keeps the input's MSH version and encoding (a 2.2 ASCII file comes back
// 2.2 ASCII, a binary 4.1 file binary 4.1), so a Gmsh user's tools still read it.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "core/io/io.h"

namespace ms::cli {

class OutputFlags {
 public:
  /// Adds the flags to `cmd`; the values given land here when `cmd` parses.
  explicit OutputFlags(CLI::App* cmd);
  /// Throws MeshError naming the flag when the format of `out` cannot honour it (--binary to OBJ,
  /// --msh-version to a PLY): run before the input is read.
  void check(const std::string& out) const;
  /// Sets the encoding and MSH version of `options`: the flags given, else those of the input when
  /// it was MSH (`input`), else ASCII and MSH 4.1.
  void apply(const ReadReport& input, WriteOptions& options) const;

 private:
  bool binary_ = false, ascii_ = false;
  std::string msh_version_;  ///< "2.2" or "4.1" (also "22", "41"); empty: the input's
};

}  // namespace ms::cli
