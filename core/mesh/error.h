// Typed errors. A MeshError is bad input (exit code 2): its message names the file and the line or
// element so that a user can act on it.
#pragma once
#include <stdexcept>
#include <string>

namespace meshsmooth {

class MeshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A planar or surface read of a file that holds a volume mesh (3-D cells): read it with
/// read_volume_mesh (core/volume/volume_io.h), as the CLI does on catching this.
class VolumeMeshError : public MeshError {
 public:
  using MeshError::MeshError;
};

/// "FILE:LINE: what" (line > 0) or "FILE: what".
inline MeshError file_error(const std::string& file, long long line, const std::string& what) {
  if (line > 0) return MeshError(file + ":" + std::to_string(line) + ": " + what);
  return MeshError(file + ": " + what);
}

}  // namespace meshsmooth
