#include "core/io/atomic_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "core/mesh/error.h"

namespace meshsmooth {

namespace {

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

// Where a write to `path` lands: a symbolic link's target (so the link stays a link; a dangling
// link's target is created), else the path itself.
std::string write_target(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return path;
  if (char* resolved = ::realpath(path.c_str(), nullptr)) {
    std::string target = resolved;
    std::free(resolved);
    return target;
  }
  std::string link(size_t(st.st_size) + 1, '\0');
  const ssize_t n = ::readlink(path.c_str(), link.data(), link.size());
  if (n <= 0) return path;
  link.resize(size_t(n));
  return link[0] == '/' ? link : folder_of(path) + "/" + link;
}

void write_stream(std::ofstream& out, const std::string& path,
                  const std::function<void(std::ostream&)>& write) {
  if (!out) throw file_error(path, 0, std::string("cannot write: ") + std::strerror(errno));
  out.precision(17);
  write(out);
  out.flush();
  if (!out) throw file_error(path, 0, "write failed (disk full?)");
  out.close();
  if (!out) throw file_error(path, 0, "write failed on close");
}

// The temporary file being written, for remove_pending_temporary() from a signal handler
// (a fixed buffer: a handler may not touch std::string). Empty when none.
char pending_temporary[4096] = {0};

void set_pending(const std::string& tmp) {
  const size_t n = std::min(tmp.size(), sizeof pending_temporary - 1);
  std::memcpy(pending_temporary, tmp.data(), n);
  pending_temporary[n] = '\0';
}

}  // namespace

void remove_pending_temporary() {
  if (pending_temporary[0] != '\0') ::unlink(pending_temporary);
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  const std::string target = write_target(path);
  struct stat st;
  const bool exists = ::stat(target.c_str(), &st) == 0;
  // A device, pipe or socket (/dev/null, /dev/stdout, a fifo) is written into as it is: renaming
  // a file over it would replace the device node itself.
  if (exists && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
    std::ofstream out(target, std::ios::binary);
    write_stream(out, path, write);
    return;
  }
  // A short name in the target's folder, so that rename() is atomic (same file system) and a long
  // output name still leaves room for it.
  static int counter = 0;
  const std::string tmp = folder_of(target) + "/.meshsmooth-" + std::to_string(::getpid()) + "-" +
                          std::to_string(counter++) + ".tmp";
  set_pending(tmp);
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    write_stream(out, path, write);
    // An existing file keeps its permissions.
    if (exists) ::chmod(tmp.c_str(), st.st_mode & 07777);
  } catch (...) {
    std::remove(tmp.c_str());
    pending_temporary[0] = '\0';
    throw;
  }
  const bool renamed = std::rename(tmp.c_str(), target.c_str()) == 0;
  const int err = errno;
  if (!renamed) std::remove(tmp.c_str());
  pending_temporary[0] = '\0';
  if (!renamed) throw file_error(path, 0, std::string("cannot replace: ") + std::strerror(err));
}

void check_writable_target(const std::string& path) {
  if (path.empty()) throw MeshError("empty output file name");
  const std::string target = write_target(path);
  struct stat st;
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw file_error(path, 0, "is a folder, not a file name");
    if (!S_ISREG(st.st_mode)) {  // written into in place (write_file_atomically)
      if (::access(target.c_str(), W_OK) != 0)
        throw file_error(path, 0, std::string("cannot write: ") + std::strerror(errno));
      return;
    }
  }
  const std::string folder = folder_of(target);
  if (::stat(folder.c_str(), &st) != 0)
    throw file_error(path, 0, "cannot write: folder '" + folder + "': " + std::strerror(errno));
  if (!S_ISDIR(st.st_mode))
    throw file_error(path, 0, "cannot write: '" + folder + "' is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw file_error(path, 0, "cannot write in folder '" + folder + "': " + std::strerror(errno));
}

}  // namespace meshsmooth
