// Wavefront OBJ. Values and faces are read by tinyobjloader (header-only, double precision, its
// callback API, which hands over each face's raw indices: no triangulation, so polygons stay
// polygons). tinyobjloader is lenient by design (atoi indices, silent defaults for unparsable
// numbers, no line numbers for most problems), so a strict check pass runs first and rejects, with
// the line, everything it would silently misread: non-numeric, NaN or Inf coordinates, zero,
// out-of-range or non-integer indices, faces with fewer than 3 or more than 64 nodes, repeated
// nodes. Texture coordinates and normals (`vt`, `vn`) are kept per node when the faces give each
// node one of each (core/io/obj_attributes.cpp). Written: `v x y z`, one `vt u v` and one
// `vn x y z` per node when the mesh has them, and `f i j k ...` (1-based, `i/i/i` with them).
//
// Large files are read in chunks of whole lines, one thread each (OpenMP): first every chunk's
// control bytes and node lines are counted, so each chunk knows how many nodes come before it
// (which positive and negative face indices refer to); then each chunk gets its strict pass; then
// tinyobjloader reads each chunk straight into its place in the Mesh arrays. The result is the
// same Mesh as one pass over the file, for any number of chunks. When any chunk finds a problem,
// the file is read again as one chunk, which raises the error with the file's own line number.
#define TINYOBJLOADER_IMPLEMENTATION
#define TINYOBJLOADER_USE_DOUBLE
#include <tiny_obj_loader.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <istream>
#include <streambuf>
#include <vector>

#include "core/detail/huge_pages.h"
#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"
#include "core/io/detail/text_writer.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace meshsmooth {

namespace {

struct ObjCounts {
  size_t vertices = 0;
  size_t faces = 0;
  size_t corners = 0;
  size_t skipped = 0;          // 'l' (polyline) and 'p' (point) elements
  size_t attribute_lines = 0;  // 'vt' and 'vn'
};

// Index token "v", "v/t", "v//n" or "v/t/n": checks every part is an integer and returns v.
int64_t obj_vertex_index(TextScanner& sc, std::string_view tok) {
  size_t slash = tok.find('/');
  std::string_view rest = slash == std::string_view::npos ? std::string_view() : tok.substr(slash);
  int64_t v;
  if (!parse_int64(tok.substr(0, slash), v))
    throw sc.error("expected a node index, found " + quote_token(tok));
  if (std::count(tok.begin(), tok.end(), '/') > 2)
    throw sc.error("face corner " + quote_token(tok) +
                   " has more than three indices (v, v/t, v//n or v/t/n)");
  while (!rest.empty()) {  // "/t", "//n", "/t/n"
    rest.remove_prefix(1);
    size_t next = rest.find('/');
    std::string_view part = rest.substr(0, next);
    int64_t other;  // texture or normal index: unused, but tinyobjloader atoi()s it
    if (!part.empty() && (!parse_int64(part, other) || other > INT32_MAX || other < -INT32_MAX))
      throw sc.error("bad index " + quote_token(tok));
    rest = next == std::string_view::npos ? std::string_view() : rest.substr(next);
  }
  return v;
}

// True for [+|-]digits[.digits] with at most 300 digits: tokens parse_double() accepts as finite
// doubles whatever the digits (|x| < 1e300, and x = 0 or |x| >= 1e-299), so the common coordinate
// is checked without being converted; anything else goes to parse_double().
bool is_plain_finite_decimal(std::string_view tok) {
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  size_t i = 0;
  const size_t n = tok.size();
  if (n > 1 && tok[0] == '+' && tok[1] != '-') i = 1;  // as parse_double() does
  if (i < n && tok[i] == '-') ++i;
  const size_t int_start = i;
  while (i < n && digit(tok[i])) ++i;
  size_t digits = i - int_start;
  if (digits == 0) return false;
  if (i < n && tok[i] == '.') {
    const size_t frac_start = ++i;
    while (i < n && digit(tok[i])) ++i;
    if (i == frac_start) return false;
    digits += i - frac_start;
  }
  return i == n && digits <= 300;
}

// The strict pass over `data`, counting on from `start` (the nodes and faces before `data` when it
// is one chunk of a file): everything tinyobjloader would accept silently but wrongly is an error
// here. Line numbers in messages count from the start of `data`.
ObjCounts check_obj(std::string_view data, const std::string& name, ObjCounts c = {}) {
  TextScanner sc(data, name);
  uint32_t face[kMaxElementSize];
  while (sc.skip_blank_lines()) {
    std::string_view kw = sc.line_token();
    if (kw == "v") {
      // x y, optionally z (absent: planar input, z = 0); w or colours after are ignored.
      for (int k = 0; k < 3; ++k) {
        std::string_view tok = sc.line_token();
        if (tok.empty()) {
          if (k < 2) throw sc.error("node needs at least x and y coordinates");
          break;
        }
        if (is_plain_finite_decimal(tok)) continue;
        double x;
        if (!parse_double(tok, x))
          throw sc.error(is_out_of_range_number(tok)
                             ? "node coordinate " + quote_token(tok) +
                                   " is out of range (beyond the largest or smallest double)"
                             : "expected a node coordinate, found " + quote_token(tok));
        if (!std::isfinite(x)) throw sc.error("non-finite node coordinate " + quote_token(tok));
      }
      // tinyobjloader keeps indices in an int.
      if (++c.vertices > size_t(INT32_MAX)) throw sc.error("more than 2^31 - 1 nodes");
    } else if (kw == "f") {
      int64_t n = 0;
      for (std::string_view tok = sc.line_token(); !tok.empty(); tok = sc.line_token()) {
        if (tok[0] == '#') throw sc.error("comment after a face is not supported");
        if (n == kMaxElementSize) throw sc.error("face has more than 64 nodes");
        int64_t v = obj_vertex_index(sc, tok);
        // 1-based; negative counts back from the last node defined so far.
        int64_t zero_based = v > 0 ? v - 1 : int64_t(c.vertices) + v;
        if (v == 0 || zero_based < 0 || zero_based >= int64_t(c.vertices))
          throw sc.error("element " + std::to_string(c.faces) + ": node index " +
                         std::to_string(v) + " out of range (" + std::to_string(c.vertices) +
                         " nodes defined so far)");
        face[n++] = uint32_t(zero_based);
      }
      check_face(face, n, c.vertices, name, sc.line(), c.faces);
      ++c.faces;
      c.corners += size_t(n);
    } else if (kw == "l" || kw == "p") {
      ++c.skipped;
    } else if (kw == "vt" || kw == "vn") {
      ++c.attribute_lines;
    }
    sc.skip_line();
  }
  return c;
}

// Lines whose first word is "v", as check_obj() reads them (blanks are space, tab, \f, \v; lines
// end at LF, CR or CRLF): the node count of a chunk, found before its strict pass needs it.
size_t count_vertex_lines(std::string_view data) {
  const char* p = data.data();
  const char* const end = p + data.size();
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; };
  size_t count = 0;
  while (p < end) {
    while (p < end && blank(*p)) ++p;
    if (p < end && *p == 'v' && (p + 1 == end || blank(p[1]) || p[1] == '\n' || p[1] == '\r'))
      ++count;
    while (p < end && *p != '\n' && *p != '\r') ++p;
    if (p < end) ++p;  // a CRLF's LF is then an empty line
  }
  return count;
}

// A read-only stream over the buffer, so tinyobjloader reads it without a copy.
class MemoryBuffer : public std::streambuf {
 public:
  explicit MemoryBuffer(std::string_view data) {
    char* p = const_cast<char*>(data.data());
    setg(p, p, p + data.size());
  }
};

// One piece of the file, whole lines, read by one thread. `first` holds the nodes, faces and
// corners of the chunks before it, so its nodes and faces go straight to their place in the Mesh.
struct ObjChunk {
  std::string_view text;
  ObjCounts first;   // counts before this chunk
  ObjCounts counts;  // counts up to the end of this chunk (from the strict pass)
  size_t vertex_lines = 0;
};

// Where tinyobjloader's callbacks write one chunk: into the Mesh arrays sized from the strict
// pass, never past its counts (a disagreement is counted, then reported or retried as one chunk).
struct ObjChunkWriter {
  Mesh* mesh;
  const ObjChunk* chunk;
  size_t vertices = 0, faces = 0, corners = 0;  // read so far, this chunk only
};

void on_vertex(void* user, tinyobj::real_t x, tinyobj::real_t y, tinyobj::real_t z,
               tinyobj::real_t) {
  ObjChunkWriter& w = *static_cast<ObjChunkWriter*>(user);
  const size_t i = w.chunk->first.vertices + w.vertices++;
  if (i < w.chunk->counts.vertices) w.mesh->points[i] = {x, y, z};
}

void on_face(void* user, tinyobj::index_t* indices, int n) {
  ObjChunkWriter& w = *static_cast<ObjChunkWriter*>(user);
  // Negative indices count back from the nodes read so far, in the whole file.
  const int64_t nv = int64_t(w.chunk->first.vertices + w.vertices);
  if (n > kMaxElementSize)
    n = kMaxElementSize;  // excluded by check_obj(); the count check flags it
  const size_t f = w.chunk->first.faces + w.faces++;
  const size_t c = w.chunk->first.corners + w.corners;
  w.corners += size_t(n);
  if (f >= w.chunk->counts.faces || c + size_t(n) > w.chunk->counts.corners) return;
  uint32_t* out = w.mesh->elem_nodes.data() + c;
  for (int i = 0; i < n; ++i) {
    int64_t v = indices[i].vertex_index;
    out[i] = uint32_t(v > 0 ? v - 1 : nv + v);
  }
  w.mesh->elem_offsets[f + 1] = uint32_t(c + size_t(n));
}

// tinyobjloader over one chunk; true when it read exactly what the strict pass counted. Throws
// only when tinyobjloader itself reports an error.
bool read_chunk(const ObjChunk& chunk, Mesh& mesh, const std::string& name, ObjCounts& read) {
  ObjChunkWriter writer{&mesh, &chunk, 0, 0, 0};
  tinyobj::callback_t cb;
  cb.vertex_cb = on_vertex;
  cb.index_cb = on_face;
  MemoryBuffer buffer(chunk.text);
  std::istream in(&buffer);
  std::string err;
  if (!tinyobj::LoadObjWithCallback(in, cb, &writer, nullptr, nullptr, &err)) {
    std::string first = err.substr(0, err.find('\n'));
    throw file_error(name, 0, "tinyobjloader: " + first);
  }
  read.vertices = writer.vertices;
  read.faces = writer.faces;
  read.corners = writer.corners;
  return chunk.first.vertices + writer.vertices == chunk.counts.vertices &&
         chunk.first.faces + writer.faces == chunk.counts.faces &&
         chunk.first.corners + writer.corners == chunk.counts.corners;
}

// Sizes the Mesh arrays for `counts`, on huge pages (see core/detail/huge_pages.h).
void allocate_obj_mesh(Mesh& mesh, const ObjCounts& counts) {
  reserve_on_huge_pages(mesh.points, counts.vertices);
  reserve_on_huge_pages(mesh.elem_offsets, counts.faces + 1);
  reserve_on_huge_pages(mesh.elem_nodes, counts.corners);
  mesh.points.resize(counts.vertices);
  mesh.elem_offsets.assign(counts.faces + 1, 0);
  mesh.elem_nodes.resize(counts.corners);
}

// The whole file as one chunk, in one thread: the reference behaviour, and the one that produces
// every error message (file line numbers and element numbers count from the start).
ObjCounts parse_whole(std::string_view data, std::string_view body, const std::string& name,
                      Mesh& mesh) {
  check_text_bytes(data, name);
  ObjChunk chunk;
  chunk.text = body;
  chunk.counts = check_obj(data, name);
  allocate_obj_mesh(mesh, chunk.counts);
  ObjCounts read;
  if (!read_chunk(chunk, mesh, name, read))
    throw file_error(name, 0,
                     "tinyobjloader read " + std::to_string(read.vertices) + " nodes and " +
                         std::to_string(read.faces) +
                         " faces where the strict check "
                         "counted " +
                         std::to_string(chunk.counts.vertices) + " and " +
                         std::to_string(chunk.counts.faces) + " (unusual syntax?)");
  return chunk.counts;
}

// `body` cut into about `n` chunks of whole lines (each ends just after a LF, so CRLF is never
// split and every chunk starts a line).
std::vector<ObjChunk> split_lines(std::string_view body, size_t n) {
  std::vector<ObjChunk> chunks;
  size_t begin = 0;
  for (size_t k = 1; k <= n && begin < body.size(); ++k) {
    size_t end = k == n ? body.size() : std::max(begin, body.size() / n * k);
    if (end < body.size()) {
      end = body.find('\n', end);
      end = end == std::string_view::npos ? body.size() : end + 1;
    }
    ObjChunk c;
    c.text = body.substr(begin, end - begin);
    chunks.push_back(c);
    begin = end;
  }
  return chunks;
}

// The chunks in parallel: control bytes and node counts, then the strict pass of each chunk (its
// node numbering continues the chunks before), then tinyobjloader on each. False, with `mesh` to
// be discarded, when any chunk found a problem: parse_whole() then reports it with its line.
bool parse_chunks(std::vector<ObjChunk>& chunks, const std::string& name, Mesh& mesh) {
  const long long nc = (long long)chunks.size();
  bool failed = false;
#pragma omp parallel for schedule(dynamic, 1) reduction(|| : failed)
  for (long long k = 0; k < nc; ++k) {
    ObjChunk& c = chunks[size_t(k)];
    failed = failed || find_control_byte(c.text) != std::string_view::npos;
    c.vertex_lines = count_vertex_lines(c.text);
  }
  if (failed) return false;
  size_t vertices = 0;
  for (ObjChunk& c : chunks) {
    c.first.vertices = vertices;
    vertices += c.vertex_lines;
  }

#pragma omp parallel for schedule(dynamic, 1) reduction(|| : failed)
  for (long long k = 0; k < nc; ++k) {
    ObjChunk& c = chunks[size_t(k)];
    try {
      ObjCounts start;
      start.vertices = c.first.vertices;
      c.counts = check_obj(c.text, name, start);
      failed = failed || c.counts.vertices != c.first.vertices + c.vertex_lines;
    } catch (...) {   // nothing may leave an OpenMP loop; the one-pass read raises it again
      failed = true;  // the whole-file pass gives the message, with the right line and element
    }
  }
  if (failed) return false;
  ObjCounts total;
  for (ObjChunk& c : chunks) {
    c.first.faces = total.faces;
    c.first.corners = total.corners;
    c.first.skipped = total.skipped;
    c.first.attribute_lines = total.attribute_lines;
    total.faces += c.counts.faces;
    total.corners += c.counts.corners;
    total.skipped += c.counts.skipped;
    total.attribute_lines += c.counts.attribute_lines;
    c.counts.faces += c.first.faces;  // check_obj() counted this chunk's faces from 0
    c.counts.corners += c.first.corners;
    c.counts.skipped += c.first.skipped;
    c.counts.attribute_lines += c.first.attribute_lines;
  }
  total.vertices = vertices;
  if (total.corners > 0xffffffffu) return false;  // parse_whole() keeps its behaviour
  allocate_obj_mesh(mesh, total);

#pragma omp parallel for schedule(dynamic, 1) reduction(|| : failed)
  for (long long k = 0; k < nc; ++k) {
    try {
      ObjCounts read;
      failed = !read_chunk(chunks[size_t(k)], mesh, name, read) || failed;
    } catch (...) {
      failed = true;
    }
  }
  return !failed;
}

}  // namespace

Mesh parse_obj(std::string_view data, const std::string& name, ReadReport& report) {
  return parse_obj(data, name, report, ObjParseOptions{});
}

Mesh parse_obj(std::string_view data, const std::string& name, ReadReport& report,
               const ObjParseOptions& options) {
  std::string_view body = data;
  if (body.substr(0, 3) == "\xEF\xBB\xBF")
    body.remove_prefix(3);  // tinyobjloader would skip line 1

  size_t chunks = options.chunks;
  if (chunks == 0) {
#ifdef _OPENMP
    const size_t threads = size_t(std::max(1, omp_get_max_threads()));
#else
    const size_t threads = 1;
#endif
    // A few chunks per thread even out uneven lines; small files are not worth splitting.
    chunks = threads == 1 ? 1 : std::min(4 * threads, body.size() / options.min_chunk_bytes);
  }
  Mesh mesh;
  ObjCounts counts;
  std::vector<ObjChunk> pieces;
  if (chunks > 1) pieces = split_lines(body, chunks);
  if (pieces.size() > 1) {
    if (parse_chunks(pieces, name, mesh)) {
      counts = pieces.back().counts;
    } else {
      mesh = Mesh{};
      counts = parse_whole(data, body, name, mesh);
    }
  } else {
    counts = parse_whole(data, body, name, mesh);
  }
  if (counts.attribute_lines) read_obj_attributes(body, name, mesh, report);
  if (counts.skipped) {
    report.skipped_elements += counts.skipped;
    report.messages.push_back(name + ": skipped " + std::to_string(counts.skipped) +
                              " line and point elements ('l', 'p')");
  }
  return mesh;
}

void write_obj(const Mesh& mesh, std::ostream& out, const WriteOptions&) {
  TextWriter w(out);
  w << "# meshsmooth: " << uint64_t(mesh.num_nodes()) << " nodes, " << uint64_t(mesh.num_elements())
    << " elements\n";
  for (const Vec3& p : mesh.points) w << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
  // Per-node UVs and normals: one `vt` / `vn` per node, so every corner uses its node's index.
  const bool uvs = !mesh.node_uvs.empty(), normals = !mesh.node_normals.empty();
  for (const Vec2& t : mesh.node_uvs) w << "vt " << t.x << ' ' << t.y << '\n';
  for (const Vec3& n : mesh.node_normals) w << "vn " << n.x << ' ' << n.y << ' ' << n.z << '\n';
  const std::string_view sep = uvs ? "/" : "//";
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    w << 'f';
    const uint32_t* v = mesh.element(e);
    for (int i = 0; i < mesh.element_size(e); ++i) {
      const uint64_t id = uint64_t(v[i]) + 1;
      w << ' ' << id;
      if (uvs) w << '/' << id;
      if (normals) w << sep << id;
    }
    w << '\n';
  }
}

}  // namespace meshsmooth
