// Gmsh MSH, versions 2.2 (also 2.0/2.1) and 4.1, ASCII and binary (either byte order, told by the
// integer 1 after the header). Read: $Nodes and $Elements; triangles (type 2) and quads (type 3)
// are kept, points, lines and second-order surface elements are skipped and counted, and a file
// with 3-D elements (tetrahedra, hexahedra, prisms, pyramids) is refused: smoothing its skin
// would silently drop its volume. Other sections are skipped. Node and element tags are kept in
// mesh.node_tags / mesh.elem_tags (they may be sparse) and written back, so a user's ids still
// match after export; the version and encoding read go to the ReadReport. Written: MSH 4.1 by
// default (WriteOptions::msh_version 22 for 2.2), ASCII or binary (WriteOptions::binary), one
// surface entity, element blocks in element order, and the element quality as $ElementData.
#include <algorithm>
#include <cstring>
#include <limits>
#include <map>

#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"
#include "core/io/detail/text_writer.h"

namespace ms {

namespace {
// Node tag -> node index. Dense table when tags are compact (the common case), else sorted pairs.
class TagIndex {
 public:
  void build(const std::vector<int64_t>& tags, const std::string& name) {
    int64_t max_tag = 0;
    for (int64_t t : tags) max_tag = std::max(max_tag, t);
    dense_ = uint64_t(max_tag) <= 4 * uint64_t(tags.size()) + 1024;
    if (dense_) {
      table_.assign(size_t(max_tag) + 1, kNone);
      for (size_t i = 0; i < tags.size(); ++i) {
        if (table_[size_t(tags[i])] != kNone) throw duplicate(name, tags[i]);
        table_[size_t(tags[i])] = uint32_t(i);
      }
    } else {
      sorted_.resize(tags.size());
      for (size_t i = 0; i < tags.size(); ++i) sorted_[i] = {tags[i], uint32_t(i)};
      std::sort(sorted_.begin(), sorted_.end());
      for (size_t i = 1; i < sorted_.size(); ++i)
        if (sorted_[i].first == sorted_[i - 1].first) throw duplicate(name, sorted_[i].first);
    }
  }
  /// Index of the node with this tag, or kNone.
  uint32_t find(int64_t tag) const {
    if (dense_) return tag >= 0 && uint64_t(tag) < table_.size() ? table_[size_t(tag)] : kNone;
    auto it = std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(tag, uint32_t(0)));
    return it != sorted_.end() && it->first == tag ? it->second : kNone;
  }
  static constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

 private:
  static MeshError duplicate(const std::string& name, int64_t tag) {
    return file_error(name, 0, "node tag " + std::to_string(tag) + " appears twice in $Nodes");
  }
  bool dense_ = true;
  std::vector<uint32_t> table_;
  std::vector<std::pair<int64_t, uint32_t>> sorted_;
};

// Gmsh element types (the reference manual's list): nodes per element, dimension, and for 3-D
// types the family named when a volume mesh is refused. Types not listed are unknown.
struct GmshType {
  int64_t type;
  int nodes;
  int dim;
  const char* family;
};
constexpr GmshType kGmshTypes[] = {{1, 2, 1, ""},
                                   {2, 3, 2, ""},
                                   {3, 4, 2, ""},
                                   {4, 4, 3, "tetrahedra"},
                                   {5, 8, 3, "hexahedra"},
                                   {6, 6, 3, "prisms"},
                                   {7, 5, 3, "pyramids"},
                                   {8, 3, 1, ""},
                                   {9, 6, 2, ""},
                                   {10, 9, 2, ""},
                                   {11, 10, 3, "tetrahedra"},
                                   {12, 27, 3, "hexahedra"},
                                   {13, 18, 3, "prisms"},
                                   {14, 14, 3, "pyramids"},
                                   {15, 1, 0, ""},
                                   {16, 8, 2, ""},
                                   {17, 20, 3, "hexahedra"},
                                   {18, 15, 3, "prisms"},
                                   {19, 13, 3, "pyramids"},
                                   {20, 9, 2, ""},
                                   {21, 10, 2, ""},
                                   {22, 12, 2, ""},
                                   {23, 15, 2, ""},
                                   {24, 15, 2, ""},
                                   {25, 21, 2, ""},
                                   {26, 4, 1, ""},
                                   {27, 5, 1, ""},
                                   {28, 6, 1, ""},
                                   {29, 20, 3, "tetrahedra"},
                                   {30, 35, 3, "tetrahedra"},
                                   {31, 56, 3, "tetrahedra"},
                                   {92, 64, 3, "hexahedra"},
                                   {93, 125, 3, "hexahedra"}};

const GmshType* gmsh_type(int64_t type) {
  for (const GmshType& t : kGmshTypes)
    if (t.type == type) return &t;
  return nullptr;
}

bool is_kept_type(int64_t type) {
  return type == 2 || type == 3;
}

// What both encodings fill: the mesh, the node tag index and the count of skipped element types.
struct MshMesh {
  const std::string& name;
  Mesh mesh;
  TagIndex index;
  bool have_nodes = false, have_elements = false;
  std::map<int64_t, size_t> skipped;  // element type -> count

  // One kept element from its node tags; `line` names it in messages (0 in a binary file).
  void face(int64_t tag, const int64_t* node_tags, int n, long long line) {
    uint32_t nodes[4];
    for (int k = 0; k < n; ++k) {
      nodes[k] = index.find(node_tags[k]);
      if (nodes[k] == TagIndex::kNone)
        throw file_error(name, line,
                         "element tag " + std::to_string(tag) + ": node tag " +
                             std::to_string(node_tags[k]) + " is not in $Nodes");
    }
    add_checked_face(mesh, nodes, n, mesh.num_nodes(), name, line);
    mesh.elem_tags.push_back(tag);
  }

  void count_skipped(int64_t type, size_t n) { skipped[type] += n; }

  // Refuses 3-D elements and reports the other skipped ones: called once the file is read.
  void finish(ReadReport& report) {
    std::map<std::string, size_t> volumes;  // family -> count
    size_t volume_count = 0;
    for (const auto& [type, count] : skipped) {
      const GmshType* t = gmsh_type(type);
      if (t && t->dim == 3) {
        volumes[t->family] += count;
        volume_count += count;
      }
    }
    if (volume_count) {
      std::string families;
      for (const auto& [family, count] : volumes)
        families += (families.empty() ? "" : ", ") + std::to_string(count) + " " + family;
      throw file_error(name, 0,
                       "has " + std::to_string(volume_count) + " 3-D elements (" + families +
                           "): volume meshes are not supported yet (issue 19), and smoothing "
                           "only their surface would drop them");
    }
    std::string types;
    size_t count_all = 0;
    for (const auto& [type, count] : skipped) {
      count_all += count;
      if (types.size() < 80)
        types += (types.empty() ? "" : ", ") + std::to_string(count) + " of type " +
                 std::to_string(type);
      else if (types.back() != '.')
        types += ", ...";
    }
    if (count_all) {
      report.skipped_elements += count_all;
      report.messages.push_back(
          name + ": skipped " + std::to_string(count_all) +
          " elements that are not triangles (Gmsh type 2) or quads (3): " + types);
    }
  }

  void begin_nodes(const MeshError& second) {
    if (have_nodes) throw second;
    have_nodes = true;
  }
  void begin_elements(const MeshError& before_nodes, const MeshError& second) {
    if (!have_nodes) throw before_nodes;
    if (have_elements) throw second;
    have_elements = true;
  }
};

struct MshReader {
  TextScanner& sc;
  MshMesh& m;

  int64_t node_tag() {
    int64_t t = sc.integer("node tag");
    if (t <= 0) throw sc.error("node tag " + std::to_string(t) + " (tags are positive)");
    return t;
  }

  void read_coordinates(size_t i) {
    Vec3& p = m.mesh.points[i];
    p.x = sc.real("node x coordinate");
    p.y = sc.real("node y coordinate");
    p.z = sc.real("node z coordinate");
  }

  void begin_nodes() { m.begin_nodes(sc.error("second $Nodes section")); }

  void end_nodes() {
    m.index.build(m.mesh.node_tags, m.name);
    expect_end("$EndNodes");
  }

  void expect_end(const char* end) {
    std::string_view tok = sc.next_token();
    if (tok != end)
      throw sc.error(std::string("expected ") + end + ", found " +
                     (tok.empty() ? std::string("end of file") : quote_token(tok)));
  }

  // One kept element: `n` node tags on the current line; `tag` already read.
  void element(int64_t tag, int n) {
    int64_t tags[4];
    for (int k = 0; k < n; ++k) tags[k] = sc.line_integer("element node tag");
    m.face(tag, tags, n, sc.line());
  }

  void check_elements_after_nodes() {
    m.begin_elements(sc.error("$Elements before $Nodes"), sc.error("second $Elements section"));
  }

  // MSH 2.x: "tag x y z" lines; "tag type ntags tag... node..." lines.
  void nodes_v2() {
    begin_nodes();
    const size_t n = sc.count("node count", 8);
    m.mesh.points.resize(n);
    m.mesh.node_tags.resize(n);
    for (size_t i = 0; i < n; ++i) {
      m.mesh.node_tags[i] = node_tag();
      read_coordinates(i);
    }
    end_nodes();
  }

  void elements_v2() {
    check_elements_after_nodes();
    const size_t n = sc.count("element count", 8);
    m.mesh.elem_offsets.reserve(n + 1);  // at most: some elements may be skipped
    for (size_t e = 0; e < n; ++e) {
      if (!sc.skip_blank_lines()) throw sc.error("file ends inside $Elements");
      int64_t tag = sc.line_integer("element tag");
      int64_t type = sc.line_integer("element type");
      int64_t ntags = sc.line_integer("number of element tags");
      if (ntags < 0 || ntags > 1000) throw sc.error("bad number of element tags");
      for (int64_t k = 0; k < ntags; ++k) sc.line_integer("element tag");
      if (is_kept_type(type)) {
        element(tag, type == 2 ? 3 : 4);
      } else {
        m.count_skipped(type, 1);
      }
      sc.skip_line();
    }
    expect_end("$EndElements");
  }

  // MSH 4.1: entity blocks; in a node block all tags come first, then all coordinates.
  void nodes_v4() {
    begin_nodes();
    const size_t blocks = sc.count("node block count", 8);
    const size_t n = sc.count("node count", 8);
    sc.integer("minimum node tag");
    sc.integer("maximum node tag");
    m.mesh.points.resize(n);
    m.mesh.node_tags.resize(n);
    size_t done = 0;
    for (size_t b = 0; b < blocks; ++b) {
      sc.integer("entity dimension");
      sc.integer("entity tag");
      int64_t parametric = sc.integer("parametric flag");
      int64_t in_block = sc.integer("nodes in block");
      if (in_block < 0 || uint64_t(in_block) > n - done)
        throw sc.error("node block of " + std::to_string(in_block) + " nodes exceeds the " +
                       std::to_string(n) + " declared");
      for (int64_t k = 0; k < in_block; ++k) m.mesh.node_tags[done + size_t(k)] = node_tag();
      for (int64_t k = 0; k < in_block; ++k) {
        read_coordinates(done + size_t(k));
        if (parametric) sc.skip_line();  // u [v] follow on the line
      }
      done += size_t(in_block);
    }
    if (done != n)
      throw sc.error("node blocks hold " + std::to_string(done) + " nodes, header says " +
                     std::to_string(n));
    end_nodes();
  }

  void elements_v4() {
    check_elements_after_nodes();
    const size_t blocks = sc.count("element block count", 8);
    const size_t n = sc.count("element count", 4);
    m.mesh.elem_offsets.reserve(n + 1);  // at most: some elements may be skipped
    sc.integer("minimum element tag");
    sc.integer("maximum element tag");
    size_t done = 0;
    for (size_t b = 0; b < blocks; ++b) {
      sc.integer("entity dimension");
      sc.integer("entity tag");
      int64_t type = sc.integer("element type");
      int64_t in_block = sc.integer("elements in block");
      if (in_block < 0 || uint64_t(in_block) > n - done)
        throw sc.error("element block of " + std::to_string(in_block) + " elements exceeds the " +
                       std::to_string(n) + " declared");
      sc.skip_line();
      for (int64_t k = 0; k < in_block; ++k) {
        if (!sc.skip_blank_lines()) throw sc.error("file ends inside $Elements");
        int64_t tag = sc.line_integer("element tag");
        if (is_kept_type(type)) element(tag, type == 2 ? 3 : 4);
        sc.skip_line();
      }
      if (!is_kept_type(type)) m.count_skipped(type, size_t(in_block));
      done += size_t(in_block);
    }
    if (done != n)
      throw sc.error("element blocks hold " + std::to_string(done) + " elements, header says " +
                     std::to_string(n));
    expect_end("$EndElements");
  }

  void skip_section(std::string_view section) {
    const std::string end = "$End" + std::string(section.substr(1));
    for (;;) {
      std::string_view tok = sc.next_token();
      if (tok.empty()) throw sc.error("section " + std::string(section) + " is not closed");
      if (tok == end) return;
    }
  }

  void read(int major) {
    expect_end("$EndMeshFormat");
    for (std::string_view tok = sc.next_token(); !tok.empty(); tok = sc.next_token()) {
      if (tok[0] != '$') throw sc.error("expected a $Section, found " + quote_token(tok));
      if (tok == "$Nodes") {
        major == 4 ? nodes_v4() : nodes_v2();
      } else if (tok == "$Elements") {
        major == 4 ? elements_v4() : elements_v2();
      } else {
        skip_section(tok);
      }
    }
  }
};

// Binary MSH: section names (and the counts of 2.2) are text; the data are raw int (4 bytes),
// size_t (8 bytes, 4.1) and double in the writer's byte order. Messages name the byte offset.
class BinaryMshReader {
 public:
  BinaryMshReader(std::string_view data, size_t pos, bool swap, MshMesh& m)
      : data_(data), pos_(pos), swap_(swap), m_(m) {}

  void read(int major) {
    expect("$EndMeshFormat");
    for (std::string_view tok = token(); !tok.empty(); tok = token()) {
      if (tok[0] != '$') throw error("expected a $Section, found " + quote_token(tok));
      if (tok == "$Nodes") {
        m_.begin_nodes(error("second $Nodes section"));
        line_end("$Nodes");
        major == 4 ? nodes_v4() : nodes_v2();
        m_.index.build(m_.mesh.node_tags, m_.name);
        expect("$EndNodes");
      } else if (tok == "$Elements") {
        m_.begin_elements(error("$Elements before $Nodes"), error("second $Elements section"));
        line_end("$Elements");
        major == 4 ? elements_v4() : elements_v2();
        expect("$EndElements");
      } else {
        skip_section(tok);
      }
    }
  }

 private:
  MeshError error(const std::string& what) const {
    return file_error(m_.name, 0, "byte " + std::to_string(pos_) + ": " + what);
  }

  template <typename T>
  T get(const char* what) {
    if (data_.size() - pos_ < sizeof(T))
      throw error(std::string("file ends inside ") + what + " (truncated binary data)");
    char bytes[sizeof(T)];
    std::memcpy(bytes, data_.data() + pos_, sizeof(T));
    if (swap_) std::reverse(bytes, bytes + sizeof(T));
    pos_ += sizeof(T);
    T v;
    std::memcpy(&v, bytes, sizeof(T));
    return v;
  }
  int32_t i32(const char* what) { return get<int32_t>(what); }
  uint64_t u64(const char* what) { return get<uint64_t>(what); }
  double real(const char* what) { return get<double>(what); }

  // A count of items of at least `min_bytes` each: never more than the rest of the file holds.
  size_t bounded(uint64_t n, const char* what, size_t min_bytes) {
    if (n > (data_.size() - pos_) / min_bytes)
      throw error(std::string(what) + " " + std::to_string(n) + " exceeds what the file holds");
    return size_t(n);
  }

  std::string_view token() {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    const size_t begin = pos_;
    while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    return data_.substr(begin, pos_ - begin);
  }
  void expect(const char* end) {
    std::string_view tok = token();
    if (tok != end)
      throw error(std::string("expected ") + end + ", found " +
                  (tok.empty() ? std::string("end of file") : quote_token(tok)));
  }
  // The line end after a text token, where binary data begin (they may begin with blank bytes).
  void line_end(const char* after) {
    if (pos_ < data_.size() && data_[pos_] == '\r') ++pos_;
    if (pos_ >= data_.size() || data_[pos_] != '\n')
      throw error(std::string("no line end after ") + after);
    ++pos_;
  }
  // A count written as text, then one line end before the binary data (MSH 2.2).
  uint64_t text_count(const char* what) {
    std::string_view tok = token();
    int64_t v;
    if (!parse_int64(tok, v) || v < 0) throw error(std::string("bad ") + what);
    line_end(what);
    return uint64_t(v);
  }
  void skip_section(std::string_view section) {
    const std::string end = "$End" + std::string(section.substr(1));
    const size_t at = data_.find(end, pos_);
    if (at == std::string_view::npos)
      throw error("section " + std::string(section) + " is not closed");
    pos_ = at + end.size();
  }

  int64_t node_tag(uint64_t t) {
    if (t == 0 || t > uint64_t(std::numeric_limits<int64_t>::max()))
      throw error("node tag " + std::to_string(t) + " (tags are positive)");
    return int64_t(t);
  }
  void coordinates(size_t i) {
    Vec3& p = m_.mesh.points[i];
    p.x = real("node x coordinate");
    p.y = real("node y coordinate");
    p.z = real("node z coordinate");
  }

  void nodes_v2() {
    const size_t n = bounded(text_count("node count"), "node count", 28);
    m_.mesh.points.resize(n);
    m_.mesh.node_tags.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const int32_t tag = i32("node tag");
      m_.mesh.node_tags[i] = node_tag(tag < 0 ? 0 : uint64_t(tag));
      coordinates(i);
    }
  }

  void elements_v2() {
    const size_t n = bounded(text_count("element count"), "element count", 12);
    m_.mesh.elem_offsets.reserve(n + 1);
    int64_t tags[4];
    for (size_t done = 0; done < n;) {
      const int32_t type = i32("element type"), follow = i32("element count of the block"),
                    ntags = i32("number of element tags");
      const GmshType* t = gmsh_type(type);
      if (!t) throw error("unknown element type " + std::to_string(type));
      if (follow < 0 || size_t(follow) > n - done)
        throw error("element block of " + std::to_string(follow) + " exceeds the " +
                    std::to_string(n) + " declared");
      if (ntags < 0 || ntags > 1000) throw error("bad number of element tags");
      for (int32_t k = 0; k < follow; ++k) {
        const int64_t tag = i32("element tag");
        for (int32_t j = 0; j < ntags; ++j) i32("element tag");
        if (is_kept_type(type)) {
          for (int j = 0; j < t->nodes; ++j) tags[j] = i32("element node tag");
          m_.face(tag, tags, t->nodes, 0);
        } else {
          for (int j = 0; j < t->nodes; ++j) i32("element node tag");
        }
      }
      if (!is_kept_type(type)) m_.count_skipped(type, size_t(follow));
      done += size_t(follow);
    }
  }

  void nodes_v4() {
    const size_t blocks = bounded(u64("node block count"), "node block count", 20);
    const size_t n = bounded(u64("node count"), "node count", 32);
    u64("minimum node tag");
    u64("maximum node tag");
    m_.mesh.points.resize(n);
    m_.mesh.node_tags.resize(n);
    size_t done = 0;
    for (size_t b = 0; b < blocks; ++b) {
      const int32_t dim = i32("entity dimension");
      i32("entity tag");
      const int32_t parametric = i32("parametric flag");
      const uint64_t in_block = u64("nodes in block");
      if (in_block > n - done)
        throw error("node block of " + std::to_string(in_block) + " nodes exceeds the " +
                    std::to_string(n) + " declared");
      if (parametric && (dim < 0 || dim > 3)) throw error("bad entity dimension");
      for (uint64_t k = 0; k < in_block; ++k)
        m_.mesh.node_tags[done + k] = node_tag(u64("node tag"));
      for (uint64_t k = 0; k < in_block; ++k) {
        coordinates(done + k);
        for (int32_t j = 0; parametric && j < dim; ++j) real("parametric coordinate");
      }
      done += in_block;
    }
    if (done != n)
      throw error("node blocks hold " + std::to_string(done) + " nodes, header says " +
                  std::to_string(n));
  }

  void elements_v4() {
    const size_t blocks = bounded(u64("element block count"), "element block count", 20);
    const size_t n = bounded(u64("element count"), "element count", 16);
    m_.mesh.elem_offsets.reserve(n + 1);
    u64("minimum element tag");
    u64("maximum element tag");
    int64_t tags[4];
    size_t done = 0;
    for (size_t b = 0; b < blocks; ++b) {
      i32("entity dimension");
      i32("entity tag");
      const int32_t type = i32("element type");
      const uint64_t in_block = u64("elements in block");
      const GmshType* t = gmsh_type(type);
      if (!t) throw error("unknown element type " + std::to_string(type));
      if (in_block > n - done)
        throw error("element block of " + std::to_string(in_block) + " elements exceeds the " +
                    std::to_string(n) + " declared");
      for (uint64_t k = 0; k < in_block; ++k) {
        const uint64_t tag = u64("element tag");
        if (tag > uint64_t(std::numeric_limits<int64_t>::max())) throw error("bad element tag");
        if (is_kept_type(type)) {
          // A tag past int64 becomes negative, which no node has: "not in $Nodes".
          for (int j = 0; j < t->nodes; ++j) tags[j] = int64_t(u64("element node tag"));
          m_.face(int64_t(tag), tags, t->nodes, 0);
        } else {
          for (int j = 0; j < t->nodes; ++j) u64("element node tag");
        }
      }
      if (!is_kept_type(type)) m_.count_skipped(type, size_t(in_block));
      done += size_t(in_block);
    }
    if (done != n)
      throw error("element blocks hold " + std::to_string(done) + " elements, header says " +
                  std::to_string(n));
  }

  std::string_view data_;
  size_t pos_;
  bool swap_;
  MshMesh& m_;
};

// The writer's fields, as text (separated by `sep`) or raw bytes in this machine's order.
class MshFields {
 public:
  MshFields(TextWriter& w, bool binary) : w_(w), binary_(binary) {}
  void size(uint64_t v, char sep) { binary_ ? raw(v) : void(w_ << v << sep); }
  void i32(int64_t v, char sep) { binary_ ? raw(int32_t(v)) : void(w_ << v << sep); }
  void real(double v, char sep) { binary_ ? raw(v) : void(w_ << v << sep); }
  /// A text line end that binary data do not have (where Gmsh puts none).
  void text_end() {
    if (!binary_) w_ << '\n';
  }
  /// Closes a section: binary data end with a line end before the $End line.
  void end(const char* section) {
    if (binary_) w_ << '\n';
    w_ << section << '\n';
  }

 private:
  template <typename T>
  void raw(T v) {
    w_ << std::string_view(reinterpret_cast<const char*>(&v), sizeof v);
  }
  TextWriter& w_;
  bool binary_;
};

}  // namespace

Mesh parse_msh(std::string_view data, const std::string& name, ReadReport& report) {
  TextScanner sc(data, name);
  std::string_view tok = sc.next_token();
  if (tok.empty()) throw file_error(name, 0, "empty file");
  if (tok != "$MeshFormat") throw sc.error("expected $MeshFormat, found " + quote_token(tok));
  std::string_view version = sc.next_token();
  const int64_t file_type = sc.integer("file type");
  const int64_t data_size = sc.integer("data size");
  int major;
  if (version == "4.1") {
    major = 4;
  } else if (version == "2.2" || version == "2.1" || version == "2" || version == "2.0") {
    major = 2;
  } else {
    throw sc.error("MSH version " + quote_token(version) +
                   " is not supported (2.2 and 4.1 are; re-save from Gmsh)");
  }
  if (file_type != 0 && file_type != 1)
    throw sc.error("file type " + std::to_string(file_type) + " (0 ASCII or 1 binary)");
  MshMesh m{name, {}, {}, false, false, {}};
  if (file_type == 0) {
    check_text_bytes(data, name);
    MshReader r{sc, m};
    r.read(major);
  } else {
    if (major == 4 && data_size != 8)
      throw sc.error("binary MSH 4.1 with data size " + std::to_string(data_size) +
                     " (8-byte size_t is read)");
    // The header line ends, then the integer 1 in the writer's byte order.
    size_t pos = sc.position();
    while (pos < data.size() && data[pos] != '\n') ++pos;
    int32_t one = 0;
    if (data.size() - pos < 1 + sizeof one)
      throw sc.error("file ends before the binary endianness marker");
    std::memcpy(&one, data.data() + pos + 1, sizeof one);
    const bool swap = one != 1;
    if (swap && one != 0x01000000)
      throw sc.error("binary endianness marker is " + std::to_string(one) + ", not 1");
    BinaryMshReader r(data, pos + 1 + sizeof one, swap, m);
    r.read(major);
  }
  if (!m.have_nodes) throw file_error(name, 0, "no $Nodes section");
  if (!m.have_elements) throw file_error(name, 0, "no $Elements section");
  m.finish(report);
  report.msh_version = major == 4 ? 41 : 22;
  report.msh_binary = file_type == 1;
  return std::move(m.mesh);
}

void write_msh(const Mesh& mesh, std::ostream& out, const WriteOptions& options) {
  check_quality_size(mesh, options);
  if (options.msh_version != 41 && options.msh_version != 22)
    throw std::invalid_argument("msh_version must be 41 or 22");
  for (size_t e = 0; e < mesh.num_elements(); ++e)
    if (mesh.element_size(e) > 4)
      throw MeshError("element " + std::to_string(e) + " has " +
                      std::to_string(mesh.element_size(e)) +
                      " nodes: Gmsh MSH stores only triangles and quads (use .vtk, .obj, .ply "
                      "or .off for polygons)");
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  const bool own_node_tags = mesh.node_tags.size() == nn;
  const bool own_elem_tags = mesh.elem_tags.size() == ne;
  auto node_tag = [&](size_t i) { return own_node_tags ? mesh.node_tags[i] : int64_t(i) + 1; };
  auto elem_tag = [&](size_t e) { return own_elem_tags ? mesh.elem_tags[e] : int64_t(e) + 1; };
  auto gmsh_type = [&](size_t e) { return mesh.element_size(e) == 3 ? 2 : 3; };
  if (options.binary && options.msh_version == 22) {
    // MSH 2.2 binary stores tags as 4-byte int.
    for (size_t i = 0; i < nn; ++i)
      if (node_tag(i) > std::numeric_limits<int32_t>::max())
        throw MeshError("node tag " + std::to_string(node_tag(i)) +
                        " does not fit binary MSH 2.2 (write 4.1 or ASCII)");
    for (size_t e = 0; e < ne; ++e)
      if (elem_tag(e) > std::numeric_limits<int32_t>::max())
        throw MeshError("element tag " + std::to_string(elem_tag(e)) +
                        " does not fit binary MSH 2.2 (write 4.1 or ASCII)");
  }
  // Runs of equal element type, in element order: MSH 4.1 blocks and binary 2.2 headers.
  std::vector<std::pair<size_t, size_t>> runs;
  for (size_t e = 0; e < ne;) {
    size_t end = e;
    while (end < ne && gmsh_type(end) == gmsh_type(e)) ++end;
    runs.emplace_back(e, end);
    e = end;
  }

  TextWriter w(out);
  MshFields f(w, options.binary);
  w << "$MeshFormat\n"
    << (options.msh_version == 22 ? "2.2 " : "4.1 ") << (options.binary ? '1' : '0') << " 8\n";
  if (options.binary) {
    f.i32(1, ' ');  // the endianness marker
    w << '\n';
  }
  w << "$EndMeshFormat\n";
  if (options.msh_version == 22) {
    w << "$Nodes\n" << uint64_t(nn) << '\n';
    for (size_t i = 0; i < nn; ++i) {
      const Vec3& p = mesh.points[i];
      f.i32(node_tag(i), ' ');
      f.real(p.x, ' ');
      f.real(p.y, ' ');
      f.real(p.z, '\n');
    }
    f.end("$EndNodes");
    w << "$Elements\n" << uint64_t(ne) << '\n';
    for (const auto& [begin, end] : runs) {
      if (options.binary) {
        f.i32(gmsh_type(begin), ' ');
        f.i32(int64_t(end - begin), ' ');
        f.i32(2, ' ');
      }
      for (size_t e = begin; e < end; ++e) {
        f.i32(elem_tag(e), ' ');
        if (!options.binary) w << gmsh_type(e) << " 2 ";
        f.i32(0, ' ');  // physical tag 0, elementary tag 1
        f.i32(1, ' ');
        const uint32_t* v = mesh.element(e);
        for (int k = 0; k < mesh.element_size(e); ++k)
          f.i32(node_tag(v[k]), k + 1 < mesh.element_size(e) ? ' ' : '\n');
      }
    }
    f.end("$EndElements");
  } else {
    Vec3 lo{0, 0, 0}, hi{0, 0, 0};
    for (size_t i = 0; i < nn; ++i) {
      const Vec3& p = mesh.points[i];
      if (i == 0) lo = hi = p;
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    int64_t min_node = 0, max_node = 0, min_elem = 0, max_elem = 0;
    for (size_t i = 0; i < nn; ++i) {
      min_node = i ? std::min(min_node, node_tag(i)) : node_tag(i);
      max_node = i ? std::max(max_node, node_tag(i)) : node_tag(i);
    }
    for (size_t e = 0; e < ne; ++e) {
      min_elem = e ? std::min(min_elem, elem_tag(e)) : elem_tag(e);
      max_elem = e ? std::max(max_elem, elem_tag(e)) : elem_tag(e);
    }
    // One surface entity (tag 1) holding every node and element.
    w << "$Entities\n";
    f.size(0, ' ');
    f.size(0, ' ');
    f.size(1, ' ');
    f.size(0, '\n');
    f.i32(1, ' ');
    for (double v : {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z}) f.real(v, ' ');
    f.size(0, ' ');  // no physical tags, no bounding curves
    f.size(0, '\n');
    f.end("$EndEntities");
    w << "$Nodes\n";
    f.size(1, ' ');
    f.size(nn, ' ');
    f.size(uint64_t(min_node), ' ');
    f.size(uint64_t(max_node), '\n');
    f.i32(2, ' ');
    f.i32(1, ' ');
    f.i32(0, ' ');
    f.size(nn, '\n');
    for (size_t i = 0; i < nn; ++i) f.size(uint64_t(node_tag(i)), '\n');
    for (const Vec3& p : mesh.points) {
      f.real(p.x, ' ');
      f.real(p.y, ' ');
      f.real(p.z, '\n');
    }
    f.end("$EndNodes");
    w << "$Elements\n";
    f.size(runs.size(), ' ');
    f.size(ne, ' ');
    f.size(uint64_t(min_elem), ' ');
    f.size(uint64_t(max_elem), '\n');
    for (const auto& [begin, end] : runs) {
      f.i32(2, ' ');
      f.i32(1, ' ');
      f.i32(gmsh_type(begin), ' ');
      f.size(end - begin, '\n');
      for (size_t e = begin; e < end; ++e) {
        f.size(uint64_t(elem_tag(e)), ' ');
        const uint32_t* v = mesh.element(e);
        for (int k = 0; k < mesh.element_size(e); ++k)
          f.size(uint64_t(node_tag(v[k])), k + 1 < mesh.element_size(e) ? ' ' : '\n');
      }
    }
    f.end("$EndElements");
  }
  if (!options.element_quality.empty()) {
    // One string tag (the view name), one real tag (time), three integer tags (time step,
    // components, number of entries): what Gmsh shows as a post-processing view. Binary entries
    // are an int tag and a double, as Gmsh writes them.
    w << "$ElementData\n1\n\"" << header_token(options.quality_name) << "\"\n1\n0\n3\n0\n1\n"
      << uint64_t(ne) << '\n';
    for (size_t e = 0; e < ne; ++e) {
      f.i32(elem_tag(e), ' ');
      f.real(options.element_quality[e], '\n');
    }
    f.end("$EndElementData");
  }
}

}  // namespace ms
