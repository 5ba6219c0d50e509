// STL, binary and ASCII: a soup of triangles, each with its own three corners, welded into a mesh
// on reading. Binary: an 80-byte header, a little-endian uint32 facet count n, then n records of
// 50 bytes (float32 normal, three float32 corners, uint16 attribute). A file is binary exactly
// when its size is 84 + 50 n (many binary files start with "solid" too, so the first word decides
// nothing); otherwise it must be ASCII, "solid NAME", facets "facet normal nx ny nz / outer loop /
// vertex x y z (three times) / endloop / endfacet", "endsolid NAME", keywords in any case, several
// solids in a row allowed. The facet normals are ignored (recomputed on writing).
//
// Welding: corners closer than StlReadOptions::weld_tolerance times the bounding box's longest
// side in every coordinate become one node (the first corner's position; nodes numbered in the
// order of first use). Facets whose corners weld into fewer than three nodes are skipped and
// counted. Written: binary by default (WriteOptions::ascii for ASCII), triangles only, the facet
// normal from the corners. Binary stores float32, about 7 significant digits; ASCII writes the
// shortest decimal of each double, so an ASCII round trip is exact.
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <vector>

#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"
#include "core/io/detail/text_writer.h"

namespace meshsmooth {

namespace {

constexpr size_t kBinaryHeader = 84;  // 80 bytes of text, then the uint32 facet count
constexpr size_t kBinaryFacet = 50;

uint32_t read_le32(const char* p) {
  uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= uint32_t(static_cast<unsigned char>(p[k])) << (8 * k);
  return v;
}

float read_le_float(const char* p) {
  const uint32_t bits = read_le32(p);
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

bool starts_with_solid(std::string_view data) {
  if (data.substr(0, 3) == "\xEF\xBB\xBF") data.remove_prefix(3);
  size_t i = data.find_first_not_of(" \t\r\n");
  if (i == std::string_view::npos || data.size() - i < 5) return false;
  for (int k = 0; k < 5; ++k)
    if (std::tolower(static_cast<unsigned char>(data[i + size_t(k)])) != "solid"[k]) return false;
  return data.size() - i == 5 || static_cast<unsigned char>(data[i + 5]) <= ' ';
}

bool keyword_is(std::string_view tok, const char* keyword) {
  const size_t n = std::strlen(keyword);
  if (tok.size() != n) return false;
  for (size_t k = 0; k < n; ++k)
    if (std::tolower(static_cast<unsigned char>(tok[k])) != keyword[k]) return false;
  return true;
}

// The corners of every facet, three per facet, as read.
std::vector<Vec3> read_binary(std::string_view data, const std::string& name) {
  const size_t n = read_le32(data.data() + 80);
  std::vector<Vec3> corners(3 * n);
  for (size_t f = 0; f < n; ++f) {
    const char* rec = data.data() + kBinaryHeader + kBinaryFacet * f + 12;  // past the normal
    for (int c = 0; c < 3; ++c) {
      const float x = read_le_float(rec + 12 * c), y = read_le_float(rec + 12 * c + 4),
                  z = read_le_float(rec + 12 * c + 8);
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw file_error(name, 0,
                         "facet " + std::to_string(f) + ": non-finite coordinate of corner " +
                             std::to_string(c));
      corners[3 * f + size_t(c)] = {double(x), double(y), double(z)};
    }
  }
  return corners;
}

void expect_keyword(TextScanner& sc, const char* keyword, size_t facet) {
  const std::string_view tok = sc.next_token();
  if (!keyword_is(tok, keyword))
    throw sc.error("facet " + std::to_string(facet) + ": expected '" + keyword + "', found " +
                   (tok.empty() ? std::string("the end of the file") : quote_token(tok)));
}

// The facets of an ASCII file, with their corners (three per facet) and the line of each facet.
std::vector<Vec3> read_ascii(std::string_view data, const std::string& name) {
  if (const size_t bad = find_control_byte(data); bad != std::string_view::npos)
    throw file_error(name, 0,
                     "starts with 'solid' but holds binary data at byte " + std::to_string(bad) +
                         ", and its size is not that of a binary STL (84 + 50 bytes per facet "
                         "of the header's count): truncated binary STL?");
  TextScanner sc(data, name);
  std::vector<Vec3> corners;
  size_t facet = 0;
  std::string_view tok = sc.next_token();
  while (!tok.empty()) {
    if (!keyword_is(tok, "solid")) throw sc.error("expected 'solid', found " + quote_token(tok));
    sc.skip_line();  // the solid's name
    for (tok = sc.next_token(); !keyword_is(tok, "endsolid"); tok = sc.next_token()) {
      if (tok.empty()) throw sc.error("file ends before 'endsolid' (truncated?)");
      if (!keyword_is(tok, "facet"))
        throw sc.error("facet " + std::to_string(facet) +
                       ": expected 'facet' or 'endsolid', found " + quote_token(tok));
      expect_keyword(sc, "normal", facet);
      for (int k = 0; k < 3; ++k) {
        double ignored;  // recomputed on writing; only its syntax is checked
        const std::string_view t = sc.next_token();
        if (!parse_double(t, ignored))
          throw sc.error("facet " + std::to_string(facet) +
                         ": expected a normal component, found " + quote_token(t));
      }
      expect_keyword(sc, "outer", facet);
      expect_keyword(sc, "loop", facet);
      int n = 0;
      for (tok = sc.next_token(); keyword_is(tok, "vertex"); tok = sc.next_token(), ++n) {
        if (n == 3)
          throw sc.error("facet " + std::to_string(facet) +
                         ": has more than 3 vertices (STL facets are triangles)");
        Vec3 p;
        p.x = sc.real("vertex x coordinate");
        p.y = sc.real("vertex y coordinate");
        p.z = sc.real("vertex z coordinate");
        corners.push_back(p);
      }
      if (!keyword_is(tok, "endloop"))
        throw sc.error("facet " + std::to_string(facet) + ": expected 'endloop', found " +
                       (tok.empty() ? std::string("the end of the file") : quote_token(tok)));
      if (n != 3)
        throw sc.error("facet " + std::to_string(facet) + ": has " + std::to_string(n) +
                       " vertices (STL facets are triangles)");
      expect_keyword(sc, "endfacet", facet);
      ++facet;
    }
    sc.skip_line();  // the name after endsolid
    tok = sc.next_token();
  }
  return corners;
}

// One corner position as a hash key: its cell of the weld grid (or its exact value).
struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    uint64_t h = uint64_t(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= uint64_t(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= uint64_t(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return size_t(h);
  }
};

int64_t exact_bits(double v) {
  v = v == 0 ? 0.0 : v;  // -0 and +0 are the same position
  int64_t bits;
  std::memcpy(&bits, &v, 8);
  return bits;
}

// Welds `corners` into nodes: node_of[c] for every corner, positions in `points` (first corner's).
// With tolerance 0 (or below 1e-12), corners weld only when equal; otherwise a grid of cells of the
// tolerance's size is searched in the 27 cells around each corner, so every node within the
// tolerance (in each coordinate) is found; the lowest such node wins, which keeps the result
// independent of hash order. Cost O(corners) expected; memory O(corners).
std::vector<uint32_t> weld(const std::vector<Vec3>& corners, double tolerance,
                           std::vector<Vec3>& points) {
  std::vector<uint32_t> node_of(corners.size());
  Vec3 lo = corners.empty() ? Vec3{} : corners[0], hi = lo;
  for (const Vec3& p : corners) {
    lo = {std::fmin(lo.x, p.x), std::fmin(lo.y, p.y), std::fmin(lo.z, p.z)};
    hi = {std::fmax(hi.x, p.x), std::fmax(hi.y, p.y), std::fmax(hi.z, p.z)};
  }
  // Everything at half scale, so no difference overflows even for a box spanning the doubles.
  const double half_side = std::fmax(0.5 * hi.x - 0.5 * lo.x,
                                     std::fmax(0.5 * hi.y - 0.5 * lo.y, 0.5 * hi.z - 0.5 * lo.z));
  const double half_cell = tolerance * half_side;
  // Cells counted from the box corner: at most 1/tolerance <= 10^12 per axis, far from int64
  // overflow; a smaller tolerance is taken as 0.
  const bool exact = !(tolerance >= 1e-12) || !(half_cell > 0);
  auto key_of = [&](const Vec3& p) {
    if (exact) return CellKey{exact_bits(p.x), exact_bits(p.y), exact_bits(p.z)};
    return CellKey{int64_t(std::floor((0.5 * p.x - 0.5 * lo.x) / half_cell)),
                   int64_t(std::floor((0.5 * p.y - 0.5 * lo.y) / half_cell)),
                   int64_t(std::floor((0.5 * p.z - 0.5 * lo.z) / half_cell))};
  };
  std::unordered_map<CellKey, uint32_t, CellHash> first_in_cell;  // newest node of the cell
  std::vector<uint32_t> next_in_cell;                             // chain of older ones
  first_in_cell.reserve(corners.size());
  constexpr uint32_t kNone = UINT32_MAX;
  for (size_t c = 0; c < corners.size(); ++c) {
    const Vec3& p = corners[c];
    const CellKey k = key_of(p);
    uint32_t found = kNone;
    const int reach = exact ? 0 : 1;
    for (int dx = -reach; dx <= reach; ++dx)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dz = -reach; dz <= reach; ++dz) {
          auto it = first_in_cell.find({k.x + dx, k.y + dy, k.z + dz});
          if (it == first_in_cell.end()) continue;
          for (uint32_t n = it->second; n != kNone; n = next_in_cell[n]) {
            const Vec3& q = points[n];
            const bool close = exact || (std::fabs(0.5 * q.x - 0.5 * p.x) <= half_cell &&
                                         std::fabs(0.5 * q.y - 0.5 * p.y) <= half_cell &&
                                         std::fabs(0.5 * q.z - 0.5 * p.z) <= half_cell);
            if (close && n < found) found = n;
          }
        }
    if (found == kNone) {
      found = uint32_t(points.size());
      points.push_back(p);
      auto [it, fresh] = first_in_cell.try_emplace(k, found);
      next_in_cell.push_back(fresh ? kNone : it->second);
      it->second = found;
    }
    node_of[c] = found;
  }
  return node_of;
}

}  // namespace

Mesh parse_stl(std::string_view data, const std::string& name, ReadReport& report) {
  return parse_stl(data, name, report, StlReadOptions{});
}

Mesh parse_stl(std::string_view data, const std::string& name, ReadReport& report,
               const StlReadOptions& options) {
  if (data.empty()) throw file_error(name, 0, "empty file");
  const bool solid = starts_with_solid(data);
  bool binary = false;
  if (data.size() >= kBinaryHeader) {
    const uint64_t n = read_le32(data.data() + 80);
    binary = kBinaryHeader + kBinaryFacet * n == data.size();
    if (!binary && !solid)
      throw file_error(name, 0,
                       "binary STL header counts " + std::to_string(n) + " facets (" +
                           std::to_string(kBinaryHeader + kBinaryFacet * n) +
                           " bytes) but the file has " + std::to_string(data.size()) +
                           " bytes (truncated, or not an STL file)");
  } else if (!solid) {
    throw file_error(name, 0,
                     "neither ASCII STL (no 'solid' at the start) nor binary STL (" +
                         std::to_string(data.size()) + " bytes, shorter than the 84-byte header)");
  }
  const std::vector<Vec3> corners = binary ? read_binary(data, name) : read_ascii(data, name);

  std::vector<Vec3> welded;
  const std::vector<uint32_t> node_of = weld(corners, options.weld_tolerance, welded);
  // Nodes numbered by first use in a kept facet, so a degenerate facet leaves no stray node.
  Mesh mesh;
  std::vector<uint32_t> renumber(welded.size(), UINT32_MAX);
  const size_t facets = corners.size() / 3;
  mesh.elem_offsets.reserve(facets + 1);
  mesh.elem_nodes.reserve(3 * facets);
  size_t degenerate = 0, first_degenerate = 0;
  for (size_t f = 0; f < facets; ++f) {
    const uint32_t* w = &node_of[3 * f];
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) {
      if (degenerate++ == 0) first_degenerate = f;
      continue;
    }
    uint32_t tri[3];
    for (int c = 0; c < 3; ++c) {
      if (renumber[w[c]] == UINT32_MAX) {
        renumber[w[c]] = uint32_t(mesh.points.size());
        mesh.points.push_back(welded[w[c]]);
      }
      tri[c] = renumber[w[c]];
    }
    mesh.add_element(tri, 3);
  }
  if (degenerate) {
    report.skipped_elements += degenerate;
    report.messages.push_back(name + ": skipped " + std::to_string(degenerate) +
                              " degenerate STL facets whose corners weld into fewer than 3 nodes "
                              "(the first: facet " +
                              std::to_string(first_degenerate) + ")");
  }
  return mesh;
}

namespace {

// The unit normal of triangle (a, b, c) by its corners' order; zero when degenerate.
Vec3 facet_normal(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const double len = norm(n);
  return len > 0 ? (1.0 / len) * n : Vec3{};
}

void put_le32(std::string& buf, uint32_t v) {
  for (int k = 0; k < 4; ++k) buf.push_back(char((v >> (8 * k)) & 0xff));
}

void put_float(std::string& buf, double v) {
  if (!(std::fabs(v) <= double(FLT_MAX)))
    throw MeshError("binary STL stores float32: coordinate " + std::to_string(v) +
                    " is out of its range (write ASCII STL or another format)");
  const float f = float(v);
  uint32_t bits;
  std::memcpy(&bits, &f, 4);
  put_le32(buf, bits);
}

}  // namespace

void write_stl(const Mesh& mesh, std::ostream& out, const WriteOptions& options) {
  for (size_t e = 0; e < mesh.num_elements(); ++e)
    if (mesh.element_size(e) != 3)
      throw MeshError("STL stores only triangles: element " + std::to_string(e) + " has " +
                      std::to_string(mesh.element_size(e)) +
                      " nodes (write OBJ, PLY, OFF or VTK to keep polygons)");
  if (mesh.num_elements() > UINT32_MAX) throw MeshError("binary STL holds at most 2^32 - 1 facets");
  if (options.ascii) {
    TextWriter w(out);
    w << "solid meshsmooth\n";
    for (size_t e = 0; e < mesh.num_elements(); ++e) {
      const uint32_t* v = mesh.element(e);
      const Vec3 n = facet_normal(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]]);
      w << "facet normal " << n.x << ' ' << n.y << ' ' << n.z << "\nouter loop\n";
      for (int c = 0; c < 3; ++c) {
        const Vec3& p = mesh.points[v[c]];
        w << "vertex " << p.x << ' ' << p.y << ' ' << p.z << '\n';
      }
      w << "endloop\nendfacet\n";
    }
    w << "endsolid meshsmooth\n";
    return;
  }
  // The header must not start with "solid": some readers take such a file for ASCII.
  std::string buf = "binary STL written by meshsmooth";
  buf.resize(80, ' ');
  put_le32(buf, uint32_t(mesh.num_elements()));
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    const Vec3 n = facet_normal(mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]]);
    for (const Vec3& p : {n, mesh.points[v[0]], mesh.points[v[1]], mesh.points[v[2]]}) {
      put_float(buf, p.x);
      put_float(buf, p.y);
      put_float(buf, p.z);
    }
    buf.append(2, '\0');  // attribute byte count
    if (buf.size() > (1 << 16)) {
      out.write(buf.data(), std::streamsize(buf.size()));
      buf.clear();
    }
  }
  out.write(buf.data(), std::streamsize(buf.size()));
}

}  // namespace meshsmooth
