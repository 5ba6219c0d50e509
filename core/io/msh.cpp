// Gmsh MSH, ASCII, versions 2.2 (also 2.0/2.1) and 4.1. Read: $Nodes and $Elements; triangles
// (type 2) and quads (type 3) are kept, every other element type (points, lines, volumes,
// second-order elements) is skipped and counted; other sections are skipped. Node and element tags
// are kept in mesh.node_tags / mesh.elem_tags (they may be sparse) and written back, so a user's
// ids still match after export. Written: MSH 4.1 by default (WriteOptions::msh_version 22 for 2.2),
// one surface entity, element blocks in element order, and the element quality as $ElementData.
#include <algorithm>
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

struct MshReader {
  TextScanner& sc;
  const std::string& name;
  Mesh mesh;
  TagIndex index;
  bool have_nodes = false, have_elements = false;
  std::map<int64_t, size_t> skipped;  // element type -> count

  int64_t node_tag() {
    int64_t t = sc.integer("node tag");
    if (t <= 0) throw sc.error("node tag " + std::to_string(t) + " (tags are positive)");
    return t;
  }

  void read_coordinates(size_t i) {
    Vec3& p = mesh.points[i];
    p.x = sc.real("node x coordinate");
    p.y = sc.real("node y coordinate");
    p.z = sc.real("node z coordinate");
  }

  void begin_nodes() {
    if (have_nodes) throw sc.error("second $Nodes section");
    have_nodes = true;
  }

  void end_nodes() {
    index.build(mesh.node_tags, name);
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
    uint32_t face[4];
    for (int k = 0; k < n; ++k) {
      int64_t t = sc.line_integer("element node tag");
      uint32_t i = index.find(t);
      if (i == TagIndex::kNone)
        throw sc.error("element tag " + std::to_string(tag) + ": node tag " + std::to_string(t) +
                       " is not in $Nodes");
      face[k] = i;
    }
    add_checked_face(mesh, face, n, mesh.num_nodes(), name, sc.line());
    mesh.elem_tags.push_back(tag);
  }

  void count_skipped(int64_t type, size_t n) { skipped[type] += n; }

  void check_elements_after_nodes() {
    if (!have_nodes) throw sc.error("$Elements before $Nodes");
    if (have_elements) throw sc.error("second $Elements section");
    have_elements = true;
  }

  // MSH 2.x: "tag x y z" lines; "tag type ntags tag... node..." lines.
  void nodes_v2() {
    begin_nodes();
    const size_t n = sc.count("node count", 8);
    mesh.points.resize(n);
    mesh.node_tags.resize(n);
    for (size_t i = 0; i < n; ++i) {
      mesh.node_tags[i] = node_tag();
      read_coordinates(i);
    }
    end_nodes();
  }

  void elements_v2() {
    check_elements_after_nodes();
    const size_t n = sc.count("element count", 8);
    mesh.elem_offsets.reserve(n + 1);  // at most: some elements may be skipped
    for (size_t e = 0; e < n; ++e) {
      if (!sc.skip_blank_lines()) throw sc.error("file ends inside $Elements");
      int64_t tag = sc.line_integer("element tag");
      int64_t type = sc.line_integer("element type");
      int64_t ntags = sc.line_integer("number of element tags");
      if (ntags < 0 || ntags > 1000) throw sc.error("bad number of element tags");
      for (int64_t k = 0; k < ntags; ++k) sc.line_integer("element tag");
      if (type == 2 || type == 3) {
        element(tag, type == 2 ? 3 : 4);
      } else {
        count_skipped(type, 1);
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
    mesh.points.resize(n);
    mesh.node_tags.resize(n);
    size_t done = 0;
    for (size_t b = 0; b < blocks; ++b) {
      sc.integer("entity dimension");
      sc.integer("entity tag");
      int64_t parametric = sc.integer("parametric flag");
      int64_t in_block = sc.integer("nodes in block");
      if (in_block < 0 || uint64_t(in_block) > n - done)
        throw sc.error("node block of " + std::to_string(in_block) + " nodes exceeds the " +
                       std::to_string(n) + " declared");
      for (int64_t k = 0; k < in_block; ++k) mesh.node_tags[done + size_t(k)] = node_tag();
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
    mesh.elem_offsets.reserve(n + 1);  // at most: some elements may be skipped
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
        if (type == 2 || type == 3) element(tag, type == 2 ? 3 : 4);
        sc.skip_line();
      }
      if (type != 2 && type != 3) count_skipped(type, size_t(in_block));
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
};

}  // namespace

Mesh parse_msh(std::string_view data, const std::string& name, ReadReport& report) {
  TextScanner sc(data, name);
  std::string_view tok = sc.next_token();
  if (tok.empty()) throw file_error(name, 0, "empty file");
  if (tok != "$MeshFormat") throw sc.error("expected $MeshFormat, found " + quote_token(tok));
  std::string_view version = sc.next_token();
  const int64_t file_type = sc.integer("file type");
  sc.integer("data size");
  int major;
  if (version == "4.1") {
    major = 4;
  } else if (version == "2.2" || version == "2.1" || version == "2" || version == "2.0") {
    major = 2;
  } else {
    throw sc.error("MSH version " + quote_token(version) +
                   " is not supported (2.2 and 4.1 are; re-save from Gmsh)");
  }
  if (file_type != 0) throw sc.error("binary MSH is not supported (save as ASCII)");
  check_text_bytes(data, name);  // after the header, so a binary file gets the message above
  MshReader r{sc, name, {}, {}, false, false, {}};
  r.expect_end("$EndMeshFormat");
  for (tok = sc.next_token(); !tok.empty(); tok = sc.next_token()) {
    if (tok[0] != '$') throw sc.error("expected a $Section, found " + quote_token(tok));
    if (tok == "$Nodes") {
      major == 4 ? r.nodes_v4() : r.nodes_v2();
    } else if (tok == "$Elements") {
      major == 4 ? r.elements_v4() : r.elements_v2();
    } else {
      r.skip_section(tok);
    }
  }
  if (!r.have_nodes) throw file_error(name, 0, "no $Nodes section");
  if (!r.have_elements) throw file_error(name, 0, "no $Elements section");
  std::string types;
  size_t skipped = 0;
  for (const auto& [type, count] : r.skipped) {
    skipped += count;
    if (types.size() < 80)
      types +=
          (types.empty() ? "" : ", ") + std::to_string(count) + " of type " + std::to_string(type);
    else if (types.back() != '.')
      types += ", ...";
  }
  if (skipped) {
    report.skipped_elements += skipped;
    report.messages.push_back(
        name + ": skipped " + std::to_string(skipped) +
        " elements that are not triangles (Gmsh type 2) or quads (3): " + types);
  }
  return std::move(r.mesh);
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

  TextWriter w(out);
  if (options.msh_version == 22) {
    w << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << uint64_t(nn) << '\n';
    for (size_t i = 0; i < nn; ++i) {
      const Vec3& p = mesh.points[i];
      w << node_tag(i) << ' ' << p.x << ' ' << p.y << ' ' << p.z << '\n';
    }
    w << "$EndNodes\n$Elements\n" << uint64_t(ne) << '\n';
    for (size_t e = 0; e < ne; ++e) {
      w << elem_tag(e) << ' ' << gmsh_type(e) << " 2 0 1";  // tags: physical 0, elementary 1
      const uint32_t* v = mesh.element(e);
      for (int k = 0; k < mesh.element_size(e); ++k) w << ' ' << node_tag(v[k]);
      w << '\n';
    }
    w << "$EndElements\n";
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
    w << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 1 0\n1 " << lo.x << ' ' << lo.y
      << ' ' << lo.z << ' ' << hi.x << ' ' << hi.y << ' ' << hi.z << " 0 0\n$EndEntities\n";
    w << "$Nodes\n1 " << uint64_t(nn) << ' ' << min_node << ' ' << max_node << "\n2 1 0 "
      << uint64_t(nn) << '\n';
    for (size_t i = 0; i < nn; ++i) w << node_tag(i) << '\n';
    for (const Vec3& p : mesh.points) w << p.x << ' ' << p.y << ' ' << p.z << '\n';
    // A block per run of equal element type keeps the element order of the mesh.
    size_t blocks = 0;
    for (size_t e = 0; e < ne; ++e) blocks += (e == 0 || gmsh_type(e) != gmsh_type(e - 1));
    w << "$EndNodes\n$Elements\n"
      << uint64_t(blocks) << ' ' << uint64_t(ne) << ' ' << min_elem << ' ' << max_elem << '\n';
    for (size_t e = 0; e < ne;) {
      size_t end = e;
      while (end < ne && gmsh_type(end) == gmsh_type(e)) ++end;
      w << "2 1 " << gmsh_type(e) << ' ' << uint64_t(end - e) << '\n';
      for (; e < end; ++e) {
        w << elem_tag(e);
        const uint32_t* v = mesh.element(e);
        for (int k = 0; k < mesh.element_size(e); ++k) w << ' ' << node_tag(v[k]);
        w << '\n';
      }
    }
    w << "$EndElements\n";
  }
  if (!options.element_quality.empty()) {
    // One string tag (the view name), one real tag (time), three integer tags (time step,
    // components, number of entries): what Gmsh shows as a post-processing view.
    w << "$ElementData\n1\n\"" << header_token(options.quality_name) << "\"\n1\n0\n3\n0\n1\n"
      << uint64_t(ne) << '\n';
    for (size_t e = 0; e < ne; ++e) w << elem_tag(e) << ' ' << options.element_quality[e] << '\n';
    w << "$EndElementData\n";
  }
}

}  // namespace ms
