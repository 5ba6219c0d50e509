// Gmsh MSH, versions 2.2 (also 2.0/2.1) and 4.1, ASCII and binary (either byte order, told by the
// integer 1 after the header). Read: $PhysicalNames, $Entities (4.1), $Nodes and $Elements;
// triangles (type 2) and quads (type 3) are smoothed, every other 0-, 1- and 2-D element (points,
// lines, second-order faces) is kept in mesh.msh with its nodes and written back unchanged, and a
// file with 3-D elements (tetrahedra, hexahedra, prisms, pyramids) is refused with VolumeMeshError:
// smoothing its skin would silently drop its volume. The volume read (parse_msh_volume) takes the
// linear 3-D elements instead (core/volume/volume_io.h). Elements of types Gmsh does not list are
// skipped and counted; other sections are skipped. Node and element tags are kept in mesh.node_tags
// / mesh.elem_tags (they may be sparse), each element's physical and entity tags in
// mesh.elem_physical / elem_entity (4.1: the entity's first physical tag), and written back, so a
// user's ids and boundary conditions still match after export; the version and encoding read go to
// the ReadReport. Written: MSH 4.1 by default (WriteOptions::msh_version 22 for 2.2), ASCII or
// binary (WriteOptions::binary): $PhysicalNames, the entities read (and any an element needs that
// the file did not list, from its nodes' bounding box), the unsmoothed elements, then the smoothed
// ones in element order, and the element quality as $ElementData. 4.1 node blocks are kept (their
// entity and nodes; parametric coordinates are not), and 2.2 tags beyond the physical and
// elementary ones (mesh partitions) in 2.2 output; 4.1 output has no place for them.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>

#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"
#include "core/io/detail/text_writer.h"
#include "core/volume/detail/volume_formats.h"

namespace meshsmooth {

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

// Triangles and quads: the elements the engine smooths.
bool is_kept_type(int64_t type) {
  return type == 2 || type == 3;
}

constexpr int kMaxGmshNodes = 125;  // the largest type listed above

// What both encodings fill: the mesh, the node tag index and the count of skipped element types.
struct MshMesh {
  MshMesh(const std::string& file_name, VolumeMesh* volume_read)
      : name(file_name), volume(volume_read) {}
  const std::string& name;
  Mesh mesh;
  TagIndex index;
  bool have_nodes = false, have_elements = false;
  std::map<int64_t, size_t> skipped;                               // element type -> count
  std::map<std::pair<int64_t, int64_t>, int64_t> entity_physical;  // (dim, tag) -> physical tag
  VolumeMesh* volume;  // the volume read: linear 3-D elements go here; null: they are refused
  // MSH 2.2: the tags after the first two of the element being read (partitions), and those of
  // the smoothed and the unsmoothed elements so far (CSR), joined by join_extra_tags().
  std::vector<int64_t> extra;
  std::vector<uint32_t> face_extra_offsets{0}, other_extra_offsets{0};
  std::vector<int64_t> face_extra, other_extra;

  // An element's node indices from its node tags; `line` names it in messages (0 in binary).
  void find_nodes(int64_t tag, const int64_t* node_tags, int n, uint32_t* nodes, long long line) {
    for (int k = 0; k < n; ++k) {
      nodes[k] = index.find(node_tags[k]);
      if (nodes[k] == TagIndex::kNone)
        throw file_error(name, line,
                         "element tag " + std::to_string(tag) + ": node tag " +
                             std::to_string(node_tags[k]) + " is not in $Nodes");
    }
  }

  // Gmsh numbers elements from 1: a zero or negative tag is a corrupt file, not an id to keep.
  void check_element_tag(int64_t tag, long long line) const {
    if (tag <= 0)
      throw file_error(name, line, "element tag " + std::to_string(tag) + " is not positive");
  }

  // One smoothed element (triangle or quad) and its groups.
  void face(int64_t tag, const int64_t* node_tags, int n, int64_t physical, int64_t entity,
            long long line) {
    check_element_tag(tag, line);
    uint32_t nodes[4];
    find_nodes(tag, node_tags, n, nodes, line);
    add_checked_face(mesh, nodes, n, mesh.num_nodes(), name, line);
    mesh.elem_tags.push_back(tag);
    mesh.elem_physical.push_back(physical);
    mesh.elem_entity.push_back(entity);
    face_extra.insert(face_extra.end(), extra.begin(), extra.end());
    face_extra_offsets.push_back(uint32_t(face_extra.size()));
  }

  // One element kept unsmoothed (a 0-, 1- or 2-D type other than triangles and quads).
  void other(const GmshType& type, int64_t tag, const int64_t* node_tags, int64_t physical,
             int64_t entity, long long line) {
    check_element_tag(tag, line);
    MshGroups& g = mesh.msh;
    const size_t at = g.other_nodes.size();
    g.other_nodes.resize(at + size_t(type.nodes));
    find_nodes(tag, node_tags, type.nodes, g.other_nodes.data() + at, line);
    g.other_offsets.push_back(uint32_t(g.other_nodes.size()));
    g.other_types.push_back(int32_t(type.type));
    g.other_tags.push_back(tag);
    g.other_physical.push_back(physical);
    g.other_entity.push_back(entity);
    other_extra.insert(other_extra.end(), extra.begin(), extra.end());
    other_extra_offsets.push_back(uint32_t(other_extra.size()));
  }

  // The extra tags in the writer's element order (MshGroups::extra_tags), when there are any.
  void join_extra_tags() {
    if (face_extra.empty() && other_extra.empty()) return;
    MshGroups& g = mesh.msh;
    g.extra_tags = other_extra;
    g.extra_tags.insert(g.extra_tags.end(), face_extra.begin(), face_extra.end());
    g.extra_tag_offsets = other_extra_offsets;
    for (size_t e = 1; e < face_extra_offsets.size(); ++e)
      g.extra_tag_offsets.push_back(uint32_t(other_extra.size()) + face_extra_offsets[e]);
  }

  // One linear 3-D element (volume read); higher orders are counted, to be refused by name.
  void cell(const GmshType& type, int64_t tag, const int64_t* node_tags, int64_t physical,
            long long line) {
    const std::optional<CellType> cell_type = gmsh_cell_type(type.type);
    if (!cell_type) return count_skipped(type.type, 1);
    check_element_tag(tag, line);
    uint32_t nodes[8];
    find_nodes(tag, node_tags, type.nodes, nodes, line);
    volume->add_cell(*cell_type, nodes);
    volume->cell_tags.push_back(tag);
    volume->cell_physical.push_back(physical);
  }

  // A 4.1 element's physical tag: its entity's first one (0 when none or not listed).
  int64_t physical_of(int64_t dim, int64_t entity) const {
    auto it = entity_physical.find({dim, entity});
    return it == entity_physical.end() ? 0 : it->second;
  }

  void add_entity(MshEntity e) {
    if (!e.physical.empty()) entity_physical[{e.dim, e.tag}] = e.physical[0];
    mesh.msh.entities.push_back(std::move(e));
  }

  void count_skipped(int64_t type, size_t n) { skipped[type] += n; }

  // Refuses an element tag used twice: the writer would give two elements one id, and a boundary
  // condition on that id would name both. O(E log E).
  void check_unique_element_tags() const {
    std::vector<int64_t> tags = mesh.elem_tags;
    tags.insert(tags.end(), mesh.msh.other_tags.begin(), mesh.msh.other_tags.end());
    if (volume) tags.insert(tags.end(), volume->cell_tags.begin(), volume->cell_tags.end());
    std::sort(tags.begin(), tags.end());
    const auto twice = std::adjacent_find(tags.begin(), tags.end());
    if (twice != tags.end())
      throw file_error(name, 0,
                       "element tag " + std::to_string(*twice) + " appears twice in $Elements");
  }

  // Refuses 3-D elements and reports the other skipped ones: called once the file is read.
  void finish(ReadReport& report) {
    check_unique_element_tags();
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
      if (volume)
        throw file_error(name, 0,
                         "has " + std::to_string(volume_count) + " higher-order 3-D elements (" +
                             families +
                             "): only linear tetrahedra, hexahedra, prisms and pyramids are read");
      throw VolumeMeshError(name + ": has " + std::to_string(volume_count) + " 3-D elements (" +
                            families + "): a volume mesh, read as one by read_volume_mesh " +
                            "(meshsmooth stats, smooth, convert); smoothing only its surface " +
                            "would drop them");
    }
    if (volume) {
      const size_t lower = mesh.num_elements() + mesh.msh.num_other();
      if (lower)
        report.messages.push_back(name + ": " + std::to_string(lower) +
                                  " elements of lower dimension (faces, lines, points) are not "
                                  "kept: volume files are written with their cells only");
      return;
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
      report.messages.push_back(name + ": skipped " + std::to_string(count_all) +
                                " elements of types Gmsh does not list: " + types);
    }
    // Kept, not smoothed: counted with the skipped ones (ReadReport::skipped_elements), and said,
    // since only an MSH output carries them.
    const size_t kept = mesh.msh.num_other();
    if (kept) {
      std::map<int32_t, size_t> by_type;
      for (int32_t t : mesh.msh.other_types) ++by_type[t];
      std::string kinds;
      for (const auto& [type, count] : by_type)
        kinds += (kinds.empty() ? "" : ", ") + std::to_string(count) + " of type " +
                 std::to_string(type);
      report.skipped_elements += kept;
      report.messages.push_back(name + ": " + std::to_string(kept) +
                                " elements are not smoothed (" + kinds +
                                "): kept unchanged for an MSH output, dropped by other formats");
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

// A physical or entity tag from a text file: Gmsh holds them as int (and binary files as 4 bytes),
// so a larger one could not be written back.
int64_t int_tag(TextScanner& sc, int64_t t, const char* what) {
  if (t < std::numeric_limits<int32_t>::min() || t > std::numeric_limits<int32_t>::max())
    throw sc.error(std::string(what) + " " + std::to_string(t) +
                   " is out of range (Gmsh tags are int)");
  return t;
}

// $PhysicalNames, text in every encoding: a count, then "dim tag "name"" lines.
void read_physical_names(TextScanner& sc, MshGroups& g) {
  const size_t n = sc.count("physical name count", 6);
  for (size_t k = 0; k < n; ++k) {
    MshPhysicalName p;
    const int64_t dim = sc.integer("physical group dimension");
    if (dim < 0 || dim > 3) throw sc.error("physical group dimension " + std::to_string(dim));
    p.dim = int(dim);
    p.tag = int_tag(sc, sc.integer("physical tag"), "physical tag");
    std::string_view rest = sc.rest_of_line();
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t')) rest.remove_suffix(1);
    if (rest.size() < 2 || rest.front() != '"' || rest.back() != '"')
      throw sc.error("physical name of tag " + std::to_string(p.tag) + " is not in quotes");
    p.name = std::string(rest.substr(1, rest.size() - 2));
    g.physical_names.push_back(std::move(p));
  }
  std::string_view tok = sc.next_token();
  if (tok != "$EndPhysicalNames")
    throw sc.error("expected $EndPhysicalNames, found " +
                   (tok.empty() ? std::string("end of file") : quote_token(tok)));
}

struct MshReader {
  TextScanner& sc;
  MshMesh& m;

  // MSH 4.1 $Entities: counts of points, curves, surfaces, volumes, then one line each.
  void entities_v4() {
    size_t counts[4];
    for (size_t& c : counts) c = sc.count("entity count", 8);
    for (int dim = 0; dim < 4; ++dim) {
      for (size_t k = 0; k < counts[dim]; ++k) {
        MshEntity e;
        e.dim = dim;
        e.tag = int_tag(sc, sc.integer("entity tag"), "entity tag");
        for (int j = 0; j < (dim == 0 ? 3 : 6); ++j) e.box[j] = sc.real("entity bounding box");
        read_tags(e.physical, "physical tag");
        if (dim > 0) read_tags(e.bounding, "bounding entity tag");
        m.add_entity(std::move(e));
      }
    }
    expect_end("$EndEntities");
  }

  void read_tags(std::vector<int64_t>& tags, const char* what) {
    const size_t n = sc.count(what, 2);
    tags.resize(n);
    for (int64_t& t : tags) t = int_tag(sc, sc.integer(what), what);
  }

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

  // One element of `type` whose node tags follow on the current line; `tag` already read. 3-D
  // and unlisted types are counted (the first refused, the second skipped).
  void element(int64_t type, int64_t tag, int64_t physical, int64_t entity) {
    const GmshType* t = gmsh_type(type);
    if (!t || (t->dim == 3 && !m.volume)) return m.count_skipped(type, 1);
    int64_t tags[kMaxGmshNodes];
    for (int k = 0; k < t->nodes; ++k) tags[k] = sc.line_integer("element node tag");
    if (!sc.line_is_empty())
      throw sc.error("element tag " + std::to_string(tag) + ": more node tags than the " +
                     std::to_string(t->nodes) + " of type " + std::to_string(type) + ", such as " +
                     quote_token(sc.line_token()));
    if (t->dim == 3)
      m.cell(*t, tag, tags, physical, sc.line());
    else if (is_kept_type(type))
      m.face(tag, tags, t->nodes, physical, entity, sc.line());
    else
      m.other(*t, tag, tags, physical, entity, sc.line());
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
      int64_t physical = 0, entity = 0;  // the first two tags; partitions follow
      m.extra.clear();
      for (int64_t k = 0; k < ntags; ++k) {
        const int64_t t = sc.line_integer("element tag");
        if (k == 0) physical = int_tag(sc, t, "physical tag");
        if (k == 1) entity = int_tag(sc, t, "elementary tag");
        if (k >= 2) m.extra.push_back(int_tag(sc, t, "partition tag"));
      }
      element(type, tag, physical, entity);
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
      MshNodeBlock block;
      block.dim = int(int_tag(sc, sc.integer("entity dimension"), "entity dimension"));
      block.entity = int_tag(sc, sc.integer("entity tag"), "entity tag");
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
      block.count = uint64_t(in_block);
      m.mesh.msh.node_blocks.push_back(block);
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
      const int64_t dim = sc.integer("entity dimension");
      const int64_t entity = int_tag(sc, sc.integer("entity tag"), "entity tag");
      const int64_t physical = m.physical_of(dim, entity);
      int64_t type = sc.integer("element type");
      int64_t in_block = sc.integer("elements in block");
      if (in_block < 0 || uint64_t(in_block) > n - done)
        throw sc.error("element block of " + std::to_string(in_block) + " elements exceeds the " +
                       std::to_string(n) + " declared");
      sc.skip_line();
      for (int64_t k = 0; k < in_block; ++k) {
        if (!sc.skip_blank_lines()) throw sc.error("file ends inside $Elements");
        int64_t tag = sc.line_integer("element tag");
        element(type, tag, physical, entity);
        sc.skip_line();
      }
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
      } else if (tok == "$PhysicalNames") {
        read_physical_names(sc, m.mesh.msh);
      } else if (tok == "$Entities" && major == 4) {
        entities_v4();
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
      } else if (tok == "$PhysicalNames") {
        physical_names();
      } else if (tok == "$Entities" && major == 4) {
        line_end("$Entities");
        entities_v4();
        expect("$EndEntities");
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

  // Text even in a binary file: read by the text scanner over the section.
  void physical_names() {
    const std::string_view end = "$EndPhysicalNames";
    const size_t at = data_.find(end, pos_);
    if (at == std::string_view::npos) throw error("section $PhysicalNames is not closed");
    const std::string_view text = data_.substr(pos_, at + end.size() - pos_);
    check_text_bytes(text, m_.name);
    TextScanner sc(text, m_.name);
    read_physical_names(sc, m_.mesh.msh);
    pos_ = at + end.size();
  }

  void entities_v4() {
    size_t counts[4];
    for (size_t& c : counts) c = bounded(u64("entity count"), "entity count", 36);
    for (int dim = 0; dim < 4; ++dim) {
      for (size_t k = 0; k < counts[dim]; ++k) {
        MshEntity e;
        e.dim = dim;
        e.tag = i32("entity tag");
        for (int j = 0; j < (dim == 0 ? 3 : 6); ++j) {
          e.box[j] = real("entity bounding box");
          if (!std::isfinite(e.box[j])) throw error("entity bounding box is not finite");
        }
        tags(e.physical, "physical tag");
        if (dim > 0) tags(e.bounding, "bounding entity tag");
        m_.add_entity(std::move(e));
      }
    }
  }
  void tags(std::vector<int64_t>& out, const char* what) {
    out.resize(bounded(u64(what), what, 4));
    for (int64_t& t : out) t = i32(what);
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
    int64_t tags[kMaxGmshNodes];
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
        int64_t physical = 0, entity = 0;  // the first two tags; partitions follow
        m_.extra.clear();
        for (int32_t j = 0; j < ntags; ++j) {
          const int32_t v = i32("element tag");
          if (j == 0) physical = v;
          if (j == 1) entity = v;
          if (j >= 2) m_.extra.push_back(v);
        }
        for (int j = 0; j < t->nodes; ++j) tags[j] = i32("element node tag");
        element(*t, tag, tags, physical, entity);
      }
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
      const int32_t entity = i32("entity tag");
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
      m_.mesh.msh.node_blocks.push_back({dim, entity, in_block});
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
    int64_t tags[kMaxGmshNodes];
    size_t done = 0;
    for (size_t b = 0; b < blocks; ++b) {
      const int32_t dim = i32("entity dimension");
      const int32_t entity = i32("entity tag");
      const int64_t physical = m_.physical_of(dim, entity);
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
        // A tag past int64 becomes negative, which no node has: "not in $Nodes".
        for (int j = 0; j < t->nodes; ++j) tags[j] = int64_t(u64("element node tag"));
        element(*t, int64_t(tag), tags, physical, entity);
      }
      done += size_t(in_block);
    }
    if (done != n)
      throw error("element blocks hold " + std::to_string(done) + " elements, header says " +
                  std::to_string(n));
  }

  // One element read whole: smoothed, kept, or (3-D) counted for refusal.
  void element(const GmshType& t, int64_t tag, const int64_t* node_tags, int64_t physical,
               int64_t entity) {
    if (is_kept_type(t.type))
      m_.face(tag, node_tags, t.nodes, physical, entity, 0);
    else if (t.dim == 3 && m_.volume)
      m_.cell(t, tag, node_tags, physical, 0);
    else if (t.dim == 3)
      m_.count_skipped(t.type, 1);
    else
      m_.other(t, tag, node_tags, physical, entity, 0);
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
  return parse_msh(data, name, report, nullptr);
}

VolumeMesh parse_msh_volume(std::string_view data, const std::string& name, ReadReport& report) {
  VolumeMesh volume;
  Mesh nodes = parse_msh(data, name, report, &volume);
  volume.points = std::move(nodes.points);
  volume.node_tags = std::move(nodes.node_tags);
  return volume;
}

Mesh parse_msh(std::string_view data, const std::string& name, ReadReport& report,
               VolumeMesh* volume) {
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
  MshMesh m(name, volume);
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
  m.join_extra_tags();
  report.msh_version = major == 4 ? 41 : 22;
  report.msh_binary = file_type == 1;
  return std::move(m.mesh);
}

namespace {

// The elements as written: the unsmoothed ones first (Gmsh writes lower dimensions first), in
// file order, then the smoothed ones in element order; each with its Gmsh type, tags and nodes.
class MshElements {
 public:
  explicit MshElements(const Mesh& mesh)
      : mesh_(mesh), g_(mesh.msh), others_(mesh.msh.num_other()) {}
  size_t size() const { return others_ + mesh_.num_elements(); }
  bool is_face(size_t i) const { return i >= others_; }
  int type(size_t i) const {
    return is_face(i) ? (mesh_.element_size(i - others_) == 3 ? 2 : 3) : g_.other_types[i];
  }
  int dim(size_t i) const { return is_face(i) ? 2 : gmsh_type(type(i))->dim; }
  int64_t tag(size_t i) const {
    if (!is_face(i)) return g_.other_tags[i];
    const size_t e = i - others_;
    return mesh_.elem_tags.size() == mesh_.num_elements() ? mesh_.elem_tags[e] : int64_t(e) + 1;
  }
  int64_t physical(size_t i) const {
    if (!is_face(i)) return g_.other_physical[i];
    return mesh_.elem_physical.empty() ? 0 : mesh_.elem_physical[i - others_];
  }
  /// Entity 0 (a 2.2 file without elementary tags) is written as entity 1.
  int64_t entity(size_t i) const {
    const int64_t v = is_face(i) ? (mesh_.elem_entity.empty() ? 1 : mesh_.elem_entity[i - others_])
                                 : g_.other_entity[i];
    return v ? v : 1;
  }
  int num_nodes(size_t i) const {
    return is_face(i) ? mesh_.element_size(i - others_)
                      : int(g_.other_offsets[i + 1] - g_.other_offsets[i]);
  }
  const uint32_t* nodes(size_t i) const {
    return is_face(i) ? mesh_.element(i - others_) : g_.other_nodes.data() + g_.other_offsets[i];
  }
  /// The 2.2 tags after the physical and elementary ones (partitions), none when the mesh has none.
  int num_extra(size_t i) const {
    return g_.extra_tags.empty() ? 0 : int(g_.extra_tag_offsets[i + 1] - g_.extra_tag_offsets[i]);
  }
  const int64_t* extra(size_t i) const { return g_.extra_tags.data() + g_.extra_tag_offsets[i]; }

 private:
  const Mesh& mesh_;
  const MshGroups& g_;
  size_t others_;
};

// The unsmoothed elements must be what the reader makes: listed Gmsh types of dimension 0 to 2
// with their node count, nodes in range, one entry per element in every array.
void check_other_elements(const Mesh& mesh) {
  const MshGroups& g = mesh.msh;
  const size_t n = g.num_other();
  if (g.other_tags.size() != n || g.other_physical.size() != n || g.other_entity.size() != n ||
      g.other_offsets.size() != n + 1 || g.other_offsets[0] != 0 ||
      g.other_offsets[n] != g.other_nodes.size())
    throw std::invalid_argument("msh: the arrays of unsmoothed elements differ in size");
  for (size_t k = 0; k < n; ++k) {
    const GmshType* t = gmsh_type(g.other_types[k]);
    if (!t || t->dim == 3 || int64_t(g.other_offsets[k + 1]) - g.other_offsets[k] != t->nodes)
      throw std::invalid_argument("msh: unsmoothed element " + std::to_string(k) +
                                  " has a bad type or node count");
  }
  for (uint32_t v : g.other_nodes)
    if (v >= mesh.num_nodes())
      throw std::invalid_argument("msh: unsmoothed element node " + std::to_string(v) +
                                  " out of range");
  const std::vector<uint32_t>& x = g.extra_tag_offsets;
  if (!g.extra_tags.empty() &&
      (x.size() != n + mesh.num_elements() + 1 || x[0] != 0 || x.back() != g.extra_tags.size() ||
       !std::is_sorted(x.begin(), x.end())))
    throw std::invalid_argument("msh: the extra element tags are not one list per element");
}

// The entities written: the ones read, then one for each (dimension, tag) an element uses that
// the file did not list, its box from its elements' nodes and its physical tags theirs. By
// dimension, each in its first order.
std::vector<MshEntity> entities_to_write(const Mesh& mesh, const MshElements& el) {
  std::vector<MshEntity> entities = mesh.msh.entities;
  std::map<std::pair<int, int64_t>, size_t> index;  // (dim, tag) -> position in `entities`
  for (size_t k = 0; k < entities.size(); ++k) index[{entities[k].dim, entities[k].tag}] = k;
  std::vector<uint8_t> derived(entities.size(), 0);
  for (size_t i = 0; i < el.size(); ++i) {
    auto [it, added] = index.try_emplace({el.dim(i), el.entity(i)}, entities.size());
    if (added) {
      MshEntity e;
      e.dim = el.dim(i);
      e.tag = el.entity(i);
      const Vec3& p = mesh.points[el.nodes(i)[0]];
      e.box[0] = e.box[3] = p.x;
      e.box[1] = e.box[4] = p.y;
      e.box[2] = e.box[5] = p.z;
      entities.push_back(std::move(e));
      derived.push_back(1);
    }
    if (!derived[it->second]) continue;
    MshEntity& e = entities[it->second];
    for (int k = 0; k < el.num_nodes(i); ++k) {
      const Vec3& p = mesh.points[el.nodes(i)[k]];
      e.box[0] = std::min(e.box[0], p.x), e.box[3] = std::max(e.box[3], p.x);
      e.box[1] = std::min(e.box[1], p.y), e.box[4] = std::max(e.box[4], p.y);
      e.box[2] = std::min(e.box[2], p.z), e.box[5] = std::max(e.box[5], p.z);
    }
    const int64_t phys = el.physical(i);
    if (phys && std::find(e.physical.begin(), e.physical.end(), phys) == e.physical.end())
      e.physical.push_back(phys);
  }
  std::stable_sort(entities.begin(), entities.end(),
                   [](const MshEntity& a, const MshEntity& b) { return a.dim < b.dim; });
  return entities;
}

}  // namespace

void write_msh(const Mesh& mesh, std::ostream& out, const WriteOptions& options) {
  check_quality_size(mesh, options);
  check_other_elements(mesh);
  if (options.msh_version != 41 && options.msh_version != 22)
    throw std::invalid_argument("msh_version must be 41 or 22");
  for (size_t e = 0; e < mesh.num_elements(); ++e)
    if (mesh.element_size(e) > 4)
      throw MeshError("element " + std::to_string(e) + " has " +
                      std::to_string(mesh.element_size(e)) +
                      " nodes: Gmsh MSH stores only triangles and quads (use .vtk, .obj, .ply "
                      "or .off for polygons)");
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  const MshElements el(mesh);
  const size_t na = el.size();
  const bool own_node_tags = mesh.node_tags.size() == nn;
  auto node_tag = [&](size_t i) { return own_node_tags ? mesh.node_tags[i] : int64_t(i) + 1; };
  if (options.binary) {
    // Binary MSH stores physical and entity tags (and in 2.2 every tag) as 4-byte int.
    auto fits = [](int64_t v, const char* what) {
      if (v < std::numeric_limits<int32_t>::min() || v > std::numeric_limits<int32_t>::max())
        throw MeshError(std::string(what) + " " + std::to_string(v) +
                        " does not fit binary MSH (write ASCII)");
    };
    for (const MshNodeBlock& b : mesh.msh.node_blocks) fits(b.entity, "node block entity tag");
    for (size_t i = 0; i < na; ++i) {
      fits(el.physical(i), "physical tag");
      fits(el.entity(i), "entity tag");
      for (int k = 0; options.msh_version == 22 && k < el.num_extra(i); ++k)
        fits(el.extra(i)[k], "partition tag");
    }
    if (options.msh_version == 22) {
      for (size_t i = 0; i < nn; ++i)
        if (node_tag(i) > std::numeric_limits<int32_t>::max())
          throw MeshError("node tag " + std::to_string(node_tag(i)) +
                          " does not fit binary MSH 2.2 (write 4.1 or ASCII)");
      for (size_t i = 0; i < na; ++i)
        if (el.tag(i) > std::numeric_limits<int32_t>::max())
          throw MeshError("element tag " + std::to_string(el.tag(i)) +
                          " does not fit binary MSH 2.2 (write 4.1 or ASCII)");
    }
  }
  // Runs of equal element type (and in 4.1 entity), in written order: MSH 4.1 blocks and binary
  // 2.2 headers.
  auto same_run = [&](size_t a, size_t b) {
    return el.type(a) == el.type(b) &&
           (options.msh_version == 22 ? el.num_extra(a) == el.num_extra(b)
                                      : el.dim(a) == el.dim(b) && el.entity(a) == el.entity(b));
  };
  std::vector<std::pair<size_t, size_t>> runs;
  for (size_t i = 0; i < na;) {
    size_t end = i;
    while (end < na && same_run(end, i)) ++end;
    runs.emplace_back(i, end);
    i = end;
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
  if (!mesh.msh.physical_names.empty()) {
    // Text in both encodings, as Gmsh writes it.
    w << "$PhysicalNames\n" << uint64_t(mesh.msh.physical_names.size()) << '\n';
    for (const MshPhysicalName& p : mesh.msh.physical_names)
      w << p.dim << ' ' << p.tag << " \"" << p.name << "\"\n";
    w << "$EndPhysicalNames\n";
  }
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
    w << "$Elements\n" << uint64_t(na) << '\n';
    for (const auto& [begin, end] : runs) {
      if (options.binary) {
        f.i32(el.type(begin), ' ');
        f.i32(int64_t(end - begin), ' ');
        f.i32(2 + el.num_extra(begin), ' ');
      }
      for (size_t i = begin; i < end; ++i) {
        f.i32(el.tag(i), ' ');
        if (!options.binary) w << el.type(i) << ' ' << 2 + el.num_extra(i) << ' ';
        f.i32(el.physical(i), ' ');
        f.i32(el.entity(i), ' ');
        for (int k = 0; k < el.num_extra(i); ++k) f.i32(el.extra(i)[k], ' ');
        const uint32_t* v = el.nodes(i);
        for (int k = 0; k < el.num_nodes(i); ++k)
          f.i32(node_tag(v[k]), k + 1 < el.num_nodes(i) ? ' ' : '\n');
      }
    }
    f.end("$EndElements");
  } else {
    int64_t min_node = 0, max_node = 0, min_elem = 0, max_elem = 0;
    for (size_t i = 0; i < nn; ++i) {
      min_node = i ? std::min(min_node, node_tag(i)) : node_tag(i);
      max_node = i ? std::max(max_node, node_tag(i)) : node_tag(i);
    }
    for (size_t i = 0; i < na; ++i) {
      min_elem = i ? std::min(min_elem, el.tag(i)) : el.tag(i);
      max_elem = i ? std::max(max_elem, el.tag(i)) : el.tag(i);
    }
    const std::vector<MshEntity> entities = entities_to_write(mesh, el);
    w << "$Entities\n";
    for (int dim = 0; dim < 4; ++dim)
      f.size(uint64_t(std::count_if(entities.begin(), entities.end(),
                                    [dim](const MshEntity& e) { return e.dim == dim; })),
             dim < 3 ? ' ' : '\n');
    for (const MshEntity& e : entities) {
      f.i32(e.tag, ' ');
      for (int j = 0; j < (e.dim == 0 ? 3 : 6); ++j) f.real(e.box[j], ' ');
      f.size(e.physical.size(), ' ');
      for (int64_t t : e.physical) f.i32(t, ' ');
      if (e.dim > 0) {
        f.size(e.bounding.size(), ' ');
        for (int64_t t : e.bounding) f.i32(t, ' ');
      }
      f.text_end();
    }
    f.end("$EndEntities");
    // The file's node blocks while they hold every node (without parametric coordinates, which
    // moved nodes would contradict), else every node in one block on the surface entity of the
    // first smoothed element.
    std::vector<MshNodeBlock> blocks = mesh.msh.node_blocks;
    uint64_t in_blocks = 0;
    for (const MshNodeBlock& b : blocks) in_blocks += b.count;
    if (blocks.empty() || in_blocks != nn) blocks = {{2, ne ? el.entity(na - ne) : 1, nn}};
    w << "$Nodes\n";
    f.size(blocks.size(), ' ');
    f.size(nn, ' ');
    f.size(uint64_t(min_node), ' ');
    f.size(uint64_t(max_node), '\n');
    size_t first = 0;
    for (const MshNodeBlock& b : blocks) {
      f.i32(b.dim, ' ');
      f.i32(b.entity, ' ');
      f.i32(0, ' ');
      f.size(b.count, '\n');
      for (size_t i = first; i < first + b.count; ++i) f.size(uint64_t(node_tag(i)), '\n');
      for (size_t i = first; i < first + b.count; ++i) {
        const Vec3& p = mesh.points[i];
        f.real(p.x, ' ');
        f.real(p.y, ' ');
        f.real(p.z, '\n');
      }
      first += size_t(b.count);
    }
    f.end("$EndNodes");
    w << "$Elements\n";
    f.size(runs.size(), ' ');
    f.size(na, ' ');
    f.size(uint64_t(min_elem), ' ');
    f.size(uint64_t(max_elem), '\n');
    for (const auto& [begin, end] : runs) {
      f.i32(el.dim(begin), ' ');
      f.i32(el.entity(begin), ' ');
      f.i32(el.type(begin), ' ');
      f.size(end - begin, '\n');
      for (size_t i = begin; i < end; ++i) {
        f.size(uint64_t(el.tag(i)), ' ');
        const uint32_t* v = el.nodes(i);
        for (int k = 0; k < el.num_nodes(i); ++k)
          f.size(uint64_t(node_tag(v[k])), k + 1 < el.num_nodes(i) ? ' ' : '\n');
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
      f.i32(el.tag(na - ne + e), ' ');
      f.real(options.element_quality[e], '\n');
    }
    f.end("$EndElementData");
  }
}

}  // namespace meshsmooth
