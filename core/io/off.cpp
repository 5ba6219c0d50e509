// OFF and its Geomview variants: a header "[ST][C][N]OFF" (optionally followed by the counts on
// the same line), then "nv nf ne", nv vertex lines and nf face lines (0-based). A vertex line is
// "x y z", then "nx ny nz" when the header has N, a colour "r g b [a]" when it has C, and "u v"
// when it has ST; plain OFF also takes "x y" (a planar mesh). A face line is "n i0 i1 ...",
// optionally followed by a colour "r g b [a]" (a single colour-map index is ignored). A colour
// whose values are all integers is 0..255, otherwise each value is a fraction 0..1; either way it
// is kept as RGBA bytes. '#' starts a comment. Nodes and faces are line-structured: one per line,
// as every writer does. Written: the header the mesh's attributes call for ("OFF", "COFF",
// "NOFF", "STCNOFF", ...), colours as integers 0..255, so a write-read round trip is exact.
#include <cmath>

#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"
#include "core/io/detail/text_writer.h"

namespace meshsmooth {

namespace {

// What the header's prefix letters say each vertex line carries besides x y z.
struct OffLayout {
  bool uvs = false;      // ST
  bool colours = false;  // C
  bool normals = false;  // N
  bool plain() const { return !uvs && !colours && !normals; }
};

// "[ST][C][N]OFF" -> the layout; false for anything else (4OFF, nOFF, junk).
bool off_layout(std::string_view magic, OffLayout& layout) {
  auto take = [&](std::string_view prefix) {
    if (magic.substr(0, prefix.size()) != prefix) return false;
    magic.remove_prefix(prefix.size());
    return true;
  };
  layout.uvs = take("ST");
  layout.colours = take("C");
  layout.normals = take("N");
  return magic == "OFF";
}

// Geomview's default face colour, for the faces of a file that colours only some of them.
constexpr uint8_t kDefaultFaceColour[4] = {170, 170, 170, 255};

bool is_integer_token(std::string_view tok) {
  return tok.find_first_of(".eEnNiI") == std::string_view::npos;
}

// `n` (3 or 4) colour values into RGBA bytes (alpha 255 when n is 3); throws at the scanner's line.
void parse_colour(const TextScanner& sc, const std::string_view* tok, int n, uint8_t* rgba,
                  const std::string& what) {
  bool integers = true;
  for (int c = 0; c < n; ++c) integers = integers && is_integer_token(tok[c]);
  double value[4];
  for (int c = 0; c < n; ++c)
    if (!parse_double(tok[c], value[c]) || !std::isfinite(value[c]))
      throw sc.error(what + ": expected a colour value, found " + quote_token(tok[c]));
  rgba[3] = 255;
  for (int c = 0; c < n; ++c) {
    const double v = value[c];
    const double top = integers ? 255.0 : 1.0;
    if (v < 0 || v > top)
      throw sc.error(what + ": colour value " + quote_token(tok[c]) +
                     (integers ? " out of range 0..255" : " out of range 0..1"));
    rgba[c] = uint8_t(std::lround(integers ? v : v * 255.0));
  }
}

// The values a vertex line of `layout` holds after x y z, with or without alpha.
int attribute_values(const OffLayout& layout, bool alpha) {
  return 3 * layout.normals + (layout.colours ? (alpha ? 4 : 3) : 0) + 2 * layout.uvs;
}

double attribute_real(const TextScanner& sc, std::string_view tok, const std::string& what) {
  double v;
  if (!parse_double(tok, v))
    throw sc.error(what + (is_out_of_range_number(tok)
                               ? ": " + quote_token(tok) + " is out of range (beyond a double)"
                               : ": expected a number, found " + quote_token(tok)));
  return v;  // NaN is kept: a normal or a UV is no coordinate
}

// The rest of a vertex line of a prefixed layout: normal, colour, UV, into node `i` of `mesh`.
void read_vertex_attributes(TextScanner& sc, const OffLayout& layout, size_t i, Mesh& mesh) {
  constexpr int kMaxValues = 9;  // normal 3 + colour 4 + uv 2
  std::string_view tok[kMaxValues + 1];
  int n = 0;
  for (std::string_view t = sc.line_token(); !t.empty(); t = sc.line_token()) {
    if (n == kMaxValues + 1) break;
    tok[n++] = t;
  }
  const std::string what = "node " + std::to_string(i);
  const bool alpha = layout.colours && n == attribute_values(layout, true);
  if (n != attribute_values(layout, alpha)) {
    const int low = attribute_values(layout, false), high = attribute_values(layout, true);
    throw sc.error(what + ": " + std::to_string(n + 3) + " values, this OFF variant has " +
                   std::to_string(low + 3) +
                   (low != high ? " or " + std::to_string(high + 3) : "") + " per vertex line");
  }
  int k = 0;
  if (layout.normals) {
    Vec3& nrm = mesh.node_normals[i];
    nrm.x = attribute_real(sc, tok[k++], what);
    nrm.y = attribute_real(sc, tok[k++], what);
    nrm.z = attribute_real(sc, tok[k++], what);
  }
  if (layout.colours) {
    const int c = alpha ? 4 : 3;
    parse_colour(sc, tok + k, c, &mesh.node_colors[4 * i], what);
    k += c;
  }
  if (layout.uvs) {
    mesh.node_uvs[i].x = attribute_real(sc, tok[k++], what);
    mesh.node_uvs[i].y = attribute_real(sc, tok[k++], what);
  }
}

// The optional colour after face f's indices; sizes mesh.elem_colors on the first one.
void read_face_colour(TextScanner& sc, size_t f, size_t nf, Mesh& mesh) {
  std::string_view tok[5];
  int n = 0;
  for (std::string_view t = sc.line_token(); !t.empty() && n < 5; t = sc.line_token()) tok[n++] = t;
  if (n == 0 || n == 1) return;  // no colour, or a colour-map index: nothing to keep
  const std::string what = "element " + std::to_string(f);
  if (n != 3 && n != 4)
    throw sc.error(what + ": " + (n == 5 ? std::string("more than 4") : std::to_string(n)) +
                   " values after the node indices (a colour has 3 or 4)");
  if (mesh.elem_colors.empty()) {
    mesh.elem_colors.resize(4 * nf);
    for (size_t e = 0; e < nf; ++e)
      for (int c = 0; c < 4; ++c) mesh.elem_colors[4 * e + size_t(c)] = kDefaultFaceColour[c];
  }
  parse_colour(sc, tok, n, &mesh.elem_colors[4 * f], what);
}

}  // namespace

Mesh parse_off(std::string_view data, const std::string& name, ReadReport&) {
  check_text_bytes(data, name);
  TextScanner sc(data, name, '#');
  std::string_view magic = sc.next_token();
  if (magic.empty()) throw file_error(name, 0, "empty file");
  OffLayout layout;
  if (!off_layout(magic, layout))
    throw sc.error(
        "expected an 'OFF' header ('OFF', 'COFF', 'NOFF', 'STOFF' or a combination "
        "such as 'STCNOFF'), found " +
        quote_token(magic));
  // Smallest node line "0 0\n" is 4 bytes, smallest face line "3 0 1 2\n" 8.
  const size_t nv = sc.count("node count", 4);
  const size_t nf = sc.count("face count", 8);
  // Without this check the first coordinate would be taken for the edge count, and the message
  // would be about a truncated face list.
  if (sc.line_is_empty())
    throw sc.error(
        "the counts line has the node and face counts but no edge count (OFF's counts "
        "are 'nodes faces edges'; the edge count may be 0)");
  sc.line_integer("edge count");
  sc.skip_line();

  Mesh mesh;
  mesh.points.reserve(nv);
  if (layout.normals) mesh.node_normals.resize(nv);
  if (layout.colours) mesh.node_colors.resize(4 * nv);
  if (layout.uvs) mesh.node_uvs.resize(nv);
  for (size_t i = 0; i < nv; ++i) {
    if (!sc.skip_blank_lines())
      throw sc.error("file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                     " nodes");
    Vec3 p;
    p.x = sc.line_real("node x coordinate");
    p.y = sc.line_real("node y coordinate");
    if (layout.plain()) {
      p.z = sc.line_is_empty() ? 0.0 : sc.line_real("node z coordinate");  // 2D input: planar
    } else {
      p.z = sc.line_real("node z coordinate");
      read_vertex_attributes(sc, layout, i, mesh);
    }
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
    read_face_colour(sc, f, nf, mesh);
    sc.skip_line();
  }
  return mesh;
}

void write_off(const Mesh& mesh, std::ostream& out, const WriteOptions&) {
  const bool normals = !mesh.node_normals.empty(), uvs = !mesh.node_uvs.empty();
  const bool colours = !mesh.node_colors.empty(), face_colours = !mesh.elem_colors.empty();
  TextWriter w(out);
  if (uvs) w << "ST";
  if (colours) w << 'C';
  if (normals) w << 'N';
  w << "OFF\n" << uint64_t(mesh.num_nodes()) << ' ' << uint64_t(mesh.num_elements()) << " 0\n";
  for (size_t i = 0; i < mesh.num_nodes(); ++i) {
    const Vec3& p = mesh.points[i];
    w << p.x << ' ' << p.y << ' ' << p.z;
    if (normals) {
      const Vec3& n = mesh.node_normals[i];
      w << ' ' << n.x << ' ' << n.y << ' ' << n.z;
    }
    if (colours)
      for (int c = 0; c < 4; ++c) w << ' ' << int(mesh.node_colors[4 * i + size_t(c)]);
    if (uvs) w << ' ' << mesh.node_uvs[i].x << ' ' << mesh.node_uvs[i].y;
    w << '\n';
  }
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    w << mesh.element_size(e);
    const uint32_t* v = mesh.element(e);
    for (int i = 0; i < mesh.element_size(e); ++i) w << ' ' << v[i];
    if (face_colours)
      for (int c = 0; c < 4; ++c) w << ' ' << int(mesh.elem_colors[4 * e + size_t(c)]);
    w << '\n';
  }
}

}  // namespace meshsmooth
