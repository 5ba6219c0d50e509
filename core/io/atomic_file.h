// Writing a file without ever leaving a half-written target behind.
#pragma once
#include <functional>
#include <ostream>
#include <string>

namespace meshsmooth {

/// Calls `write` on a stream to a temporary file next to `path`, flushes and closes it, then
/// renames it over `path`. On any failure (exception from `write`, I/O error) the temporary file is
/// removed, `path` is untouched, and MeshError is thrown naming the path. A symbolic link is
/// written through (its target replaced, the link kept); an existing file keeps its permissions;
/// a device, pipe or socket (/dev/null, /dev/stdout, a fifo) is written into in place, never
/// replaced.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

/// Removes the temporary file of a write in progress, if any. Async-signal-safe: for a SIGINT or
/// SIGTERM handler, so that an interrupted write leaves nothing behind (the target is untouched).
void remove_pending_temporary();

/// Throws MeshError naming `path` when write_file_atomically() could not write it: its folder
/// missing, not a folder or not writable (the temporary file goes there), or `path` itself a
/// folder. Run before any long work, so a typo in an output name fails at once, not after it.
void check_writable_target(const std::string& path);

}  // namespace meshsmooth
