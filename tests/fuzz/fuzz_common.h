// Shared body of the libFuzzer targets: parse arbitrary bytes with one parser; anything but a
// clean MeshError is a bug (a crash, a sanitizer report, a hang or a huge allocation, which
// scripts/fuzz limits). A mesh that parses and validates is also written back and re-parsed: the
// result must have the same connectivity and the same attributes (colours, normals, UVs), which
// checks the writer against its own reader.
#pragma once
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>

#include "core/io/detail/formats.h"
#include "core/mesh/error.h"

namespace meshsmooth::fuzz {

// Equal values, NaN equal to NaN (a normal may be NaN in a file; the text writers write "nan").
inline bool same_value(double a, double b) {
  return a == b || (a != a && b != b);
}

inline bool same_attributes(const Mesh& a, const Mesh& b) {
  if (a.node_colors != b.node_colors || a.elem_colors != b.elem_colors ||
      a.node_normals.size() != b.node_normals.size() || a.node_uvs.size() != b.node_uvs.size())
    return false;
  for (size_t i = 0; i < a.node_normals.size(); ++i)
    if (!same_value(a.node_normals[i].x, b.node_normals[i].x) ||
        !same_value(a.node_normals[i].y, b.node_normals[i].y) ||
        !same_value(a.node_normals[i].z, b.node_normals[i].z))
      return false;
  for (size_t i = 0; i < a.node_uvs.size(); ++i)
    if (!same_value(a.node_uvs[i].x, b.node_uvs[i].x) ||
        !same_value(a.node_uvs[i].y, b.node_uvs[i].y))
      return false;
  return true;
}

using Parser = Mesh (*)(std::string_view, const std::string&, ReadReport&);
using Writer = void (*)(const Mesh&, std::ostream&, const WriteOptions&);

inline int run_one(const uint8_t* data, size_t size, Parser parse, Writer write,
                   const std::string& name, const WriteOptions& options = {}) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Mesh mesh;
  try {
    ReadReport report;
    mesh = parse(text, name, report);
    validate_mesh(mesh, name);
  } catch (const MeshError&) {
    return 0;  // rejected cleanly: what bad input must do
  }
  std::ostringstream out;
  out.precision(17);
  write(mesh, out, options);
  const std::string written = out.str();
  ReadReport report;
  Mesh back = parse(written, name, report);  // must not throw: our own output
  if (back.elem_offsets != mesh.elem_offsets || back.elem_nodes != mesh.elem_nodes ||
      back.num_nodes() != mesh.num_nodes() || !same_attributes(mesh, back))
    std::abort();
  return 0;
}

}  // namespace meshsmooth::fuzz
