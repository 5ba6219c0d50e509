#include "core/io/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/mesh/error.h"

namespace ms {

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  // Same folder as the target so that rename() is atomic (same file system).
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw file_error(path, 0, std::string("cannot write: ") + std::strerror(errno));
    out.precision(17);
    write(out);
    out.flush();
    if (!out) throw file_error(path, 0, "write failed (disk full?)");
    out.close();
    if (!out) throw file_error(path, 0, "write failed on close");
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    int err = errno;
    std::remove(tmp.c_str());
    throw file_error(path, 0, std::string("cannot replace: ") + std::strerror(err));
  }
}

void check_writable_target(const std::string& path) {
  if (path.empty()) throw MeshError("empty output file name");
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw file_error(path, 0, "is a folder, not a file name");
  const size_t slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "."
                             : slash == 0               ? "/"
                                                        : path.substr(0, slash);
  if (::stat(folder.c_str(), &st) != 0)
    throw file_error(path, 0, "cannot write: folder '" + folder + "': " + std::strerror(errno));
  if (!S_ISDIR(st.st_mode))
    throw file_error(path, 0, "cannot write: '" + folder + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw file_error(path, 0, "cannot write in folder '" + folder + "': " + std::strerror(errno));
}

}  // namespace ms
