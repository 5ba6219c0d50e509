// OFF: "OFF" (optionally followed by the counts on the same line), then "nv nf ne", nv lines
// "x y z", nf lines "n i0 i1 ..." (0-based; colour values after the indices are ignored).
// '#' starts a comment. Nodes and faces are line-structured: one per line, as every writer does.
#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"
#include "core/io/detail/text_writer.h"

namespace ms {

Mesh parse_off(std::string_view data, const std::string& name, ReadReport&) {
  check_text_bytes(data, name);
  TextScanner sc(data, name, '#');
  std::string_view magic = sc.next_token();
  if (magic.empty()) throw file_error(name, 0, "empty file");
  if (magic != "OFF")
    throw sc.error("expected 'OFF' header, found " + quote_token(magic) +
                   (magic.size() > 3 && magic.substr(magic.size() - 3) == "OFF"
                        ? " (colour/normal OFF variants are not supported)"
                        : ""));
  // Smallest node line "0 0\n" is 4 bytes, smallest face line "3 0 1 2\n" 8.
  const size_t nv = sc.count("node count", 4);
  const size_t nf = sc.count("face count", 8);
  sc.integer("edge count");
  sc.skip_line();

  Mesh mesh;
  mesh.points.reserve(nv);
  for (size_t i = 0; i < nv; ++i) {
    if (!sc.skip_blank_lines())
      throw sc.error("file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                     " nodes");
    Vec3 p;
    p.x = sc.line_real("node x coordinate");
    p.y = sc.line_real("node y coordinate");
    p.z = sc.line_is_empty() ? 0.0 : sc.line_real("node z coordinate");  // 2D input: planar
    mesh.points.push_back(p);
    sc.skip_line();
  }
  mesh.elem_offsets.reserve(nf + 1);
  mesh.elem_nodes.reserve(3 * nf);  // a lower bound: every face has at least 3 nodes
  uint32_t face[kMaxElementSize];
  for (size_t f = 0; f < nf; ++f) {
    if (!sc.skip_blank_lines())
      throw sc.error("file ends after " + std::to_string(f) + " of " + std::to_string(nf) +
                     " faces");
    int64_t n = sc.line_integer("face node count");
    if (n < kMinElementSize || n > kMaxElementSize)
      throw sc.error("element " + std::to_string(f) + ": has " + std::to_string(n) +
                     " nodes (a face needs 3 to 64)");
    for (int64_t k = 0; k < n; ++k) {
      int64_t idx = sc.line_integer("face node index");
      if (idx < 0 || uint64_t(idx) >= nv)
        throw sc.error("element " + std::to_string(f) + ": node index " + std::to_string(idx) +
                       " out of range (" + std::to_string(nv) + " nodes)");
      face[k] = uint32_t(idx);
    }
    add_checked_face(mesh, face, n, nv, name, sc.line());
    sc.skip_line();
  }
  return mesh;
}

void write_off(const Mesh& mesh, std::ostream& out, const WriteOptions&) {
  TextWriter w(out);
  w << "OFF\n" << uint64_t(mesh.num_nodes()) << ' ' << uint64_t(mesh.num_elements()) << " 0\n";
  for (const Vec3& p : mesh.points) w << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    w << mesh.element_size(e);
    const uint32_t* v = mesh.element(e);
    for (int i = 0; i < mesh.element_size(e); ++i) w << ' ' << v[i];
    w << '\n';
  }
}

}  // namespace ms
