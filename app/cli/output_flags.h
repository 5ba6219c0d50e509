// The output flags shared by `smooth` and `convert`: --binary / --ascii, --big-endian and
// --msh-version. By default an output keeps the input's encoding where the format has a choice:
// an MSH its version and encoding (a 2.2 ASCII file comes back 2.2 ASCII, a binary 4.1 file binary
// 4.1), a big-endian PLY big-endian, a VTU its data format (ascii, binary, appended) and zlib
// compression, so the user's tools still read it. STL is binary unless --ascii.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

#include "core/io/io.h"

namespace meshsmooth::cli {

class OutputFlags {
 public:
  /// Adds the flags to `cmd`; the values given land here when `cmd` parses.
  explicit OutputFlags(CLI::App* cmd);
  /// Throws MeshError naming the flag when the format of `out` cannot honour it (--binary to OBJ,
  /// --msh-version to a PLY): run before the input is read.
  void check(const std::string& out) const;
  /// Sets the encoding and MSH version of `options`: the flags given, else those of the input
  /// (`input`: an MSH's version and encoding, a PLY's big-endian order, a VTU's data format and
  /// compression), else ASCII (binary for STL) and MSH 4.1.
  void apply(const ReadReport& input, WriteOptions& options) const;
  /// For a volume output (written in ASCII): the --msh-version given (22 or 41), 0 if none.
  /// Throws MeshError naming --binary or --big-endian when given.
  int volume_msh_version() const;

 private:
  bool binary_ = false, ascii_ = false, big_endian_ = false;
  std::string msh_version_;  ///< "2.2" or "4.1" (also "22", "41"); empty: the input's
};

}  // namespace meshsmooth::cli
