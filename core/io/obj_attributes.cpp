// OBJ texture coordinates and normals as per-node attributes. OBJ indexes them per face corner
// (`f v/t/n`), a richer layout than one value per node: a UV seam gives one node two texture
// coordinates. They are kept as Mesh::node_uvs / node_normals when every corner of every face
// names one and all corners of a node agree on its value (equal values under different indices
// count as agreeing); otherwise they are dropped with a message saying why, and the mesh is read
// as before. Runs only for files with `vt` or `vn` lines: one more pass over the text, after
// check_obj() has checked its syntax. Memory O(vt + vn + nodes).
#include <cstring>

#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"

namespace meshsmooth {

namespace {

// One attribute (UVs or normals) gathered per node, or the reason it cannot be.
template <class T>
struct PerNode {
  const char* what;           // "texture coordinates", "normals"
  std::vector<T> values;      // the `vt` or `vn` lines, in file order
  std::vector<T> node_value;  // per node
  std::vector<uint8_t> seen;  // per node: a corner has set node_value
  std::string dropped;        // why it is not kept; empty while it can be
  long long bare_corner = 0;  // line of the first face corner without one

  PerNode(const char* what_, size_t nodes) : what(what_), node_value(nodes), seen(nodes) {}

  void drop(const std::string& why) {
    if (dropped.empty()) dropped = why;
  }

  // Corner of `node` naming value `index` (as written: 1-based, negative relative, 0 = none).
  void corner(uint32_t node, int64_t index, long long line) {
    if (index == 0) {
      if (!bare_corner) bare_corner = line;
      return;
    }
    const int64_t k = index > 0 ? index - 1 : int64_t(values.size()) + index;
    if (k < 0 || k >= int64_t(values.size()))
      return drop("line " + std::to_string(line) + " refers to index " + std::to_string(index) +
                  " of " + std::to_string(values.size()));
    const T& v = values[size_t(k)];
    if (!seen[node]) {
      seen[node] = 1;
      node_value[node] = v;
    } else if (std::memcmp(&node_value[node], &v, sizeof(T)) != 0) {
      drop("node " + std::to_string(node) + " has two (a seam: line " + std::to_string(line) +
           "); one value per node cannot hold it");
    }
  }

  // Moves the per-node values into `out` when kept, or adds the message saying why not.
  void finish(std::vector<T>& out, const std::string& name, ReadReport& report) {
    if (values.empty() && dropped.empty()) return;
    if (bare_corner) drop("a face corner at line " + std::to_string(bare_corner) + " has none");
    if (dropped.empty()) {
      out = std::move(node_value);
      return;
    }
    report.messages.push_back(name + ": OBJ " + what + " not kept: " + dropped);
  }
};

// Up to `n` numbers from the rest of the line into `out` (at least `required`); false, with
// nothing read past the bad token, when one is missing or not a number.
bool line_values(TextScanner& sc, double* out, int required, int n) {
  for (int k = 0; k < n; ++k) {
    const std::string_view tok = sc.line_token();
    if (tok.empty()) return k >= required;
    if (!parse_double(tok, out[k])) return false;
  }
  return true;
}

// "v", "v/t", "v//n", "v/t/n" -> the three indices (0 where absent); syntax checked by check_obj().
void corner_indices(std::string_view tok, int64_t idx[3]) {
  for (int k = 0; k < 3; ++k) {
    const size_t slash = tok.find('/');
    const std::string_view part = tok.substr(0, slash);
    idx[k] = 0;
    if (!part.empty()) parse_int64(part, idx[k]);
    if (slash == std::string_view::npos) {
      for (int r = k + 1; r < 3; ++r) idx[r] = 0;
      return;
    }
    tok.remove_prefix(slash + 1);
  }
}

}  // namespace

void read_obj_attributes(std::string_view body, const std::string& name, Mesh& mesh,
                         ReadReport& report) {
  const size_t nn = mesh.num_nodes();
  PerNode<Vec2> uv("texture coordinates", nn);
  PerNode<Vec3> normal("normals", nn);
  TextScanner sc(body, name);
  int64_t vertices = 0;
  while (sc.skip_blank_lines()) {
    const std::string_view kw = sc.line_token();
    if (kw == "v") {
      ++vertices;
    } else if (kw == "vt") {
      double t[2] = {0, 0};
      if (!line_values(sc, t, 1, 2)) uv.drop("bad 'vt' line " + std::to_string(sc.line()));
      uv.values.push_back({t[0], t[1]});
    } else if (kw == "vn") {
      double n[3] = {0, 0, 0};
      if (!line_values(sc, n, 3, 3)) normal.drop("bad 'vn' line " + std::to_string(sc.line()));
      normal.values.push_back({n[0], n[1], n[2]});
    } else if (kw == "f") {
      for (std::string_view tok = sc.line_token(); !tok.empty(); tok = sc.line_token()) {
        int64_t idx[3];
        corner_indices(tok, idx);
        const uint32_t node = uint32_t(idx[0] > 0 ? idx[0] - 1 : vertices + idx[0]);
        uv.corner(node, idx[1], sc.line());
        normal.corner(node, idx[2], sc.line());
      }
    }
    sc.skip_line();
  }
  uv.finish(mesh.node_uvs, name, report);
  normal.finish(mesh.node_normals, name, report);
}

}  // namespace meshsmooth
