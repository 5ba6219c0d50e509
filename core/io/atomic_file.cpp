#include "core/io/atomic_file.h"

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

}  // namespace ms
