// PLY (Stanford), ASCII and binary (little- and big-endian). Read: element `vertex` (properties x,
// y and optionally z, of any numeric type) and element `face` (list property `vertex_indices` or
// `vertex_index`, any integer count and index type); kept as well: vertex normals (nx ny nz),
// vertex and face colours (red green blue, optional alpha) and vertex texture coordinates (s t,
// u v or texture_u texture_v). Every other property and element, list or not, is skipped by its
// declared type. Written: double x y z, the kept attributes (double normals and UVs, uchar
// colours), `list uchar int vertex_indices`, and the element quality as a `double` face property
// when given.
#include <cmath>
#include <cstring>

#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"
#include "core/io/detail/text_writer.h"

namespace meshsmooth {

namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

bool ply_type(std::string_view s, PlyType& t) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::Int8},      {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},    {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16},  {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},    {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32},  {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [n, type] : names)
    if (s == n) {
      t = type;
      return true;
    }
  return false;
}

size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 8;
}

bool is_float(PlyType t) {
  return t == PlyType::Float32 || t == PlyType::Float64;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float64;  // item type for lists
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  size_t count = 0;
  long long line = 0;  // header line, for messages
  std::vector<PlyProperty> props;
};

// Reads binary values from the body, in the file's byte order, with bounds checks naming the
// element.
class BinaryReader {
 public:
  BinaryReader(std::string_view data, size_t pos, const std::string& name, bool big_endian)
      : data_(data), pos_(pos), name_(name), big_endian_(big_endian) {}

  double value(PlyType t, const char* element, size_t index) {
    const size_t n = type_size(t);
    if (data_.size() - pos_ < n)
      throw file_error(name_, 0,
                       std::string(element) + " element " + std::to_string(index) +
                           ": file ends inside it (truncated binary data)");
    uint64_t bits = 0;
    for (size_t k = 0; k < n; ++k) {
      const size_t shift = 8 * (big_endian_ ? n - 1 - k : k);
      bits |= uint64_t(static_cast<unsigned char>(data_[pos_ + k])) << shift;
    }
    pos_ += n;
    switch (t) {
      case PlyType::Int8:
        return double(int8_t(uint8_t(bits)));
      case PlyType::UInt8:
        return double(uint8_t(bits));
      case PlyType::Int16:
        return double(int16_t(uint16_t(bits)));
      case PlyType::UInt16:
        return double(uint16_t(bits));
      case PlyType::Int32:
        return double(int32_t(uint32_t(bits)));
      case PlyType::UInt32:
        return double(uint32_t(bits));
      case PlyType::Float32: {
        uint32_t b32 = uint32_t(bits);
        float f;
        std::memcpy(&f, &b32, 4);
        return double(f);
      }
      case PlyType::Float64: {
        double d;
        std::memcpy(&d, &bits, 8);
        return d;
      }
    }
    return 0;
  }
  size_t bytes_left() const { return data_.size() - pos_; }

 private:
  std::string_view data_;
  size_t pos_;
  const std::string& name_;
  bool big_endian_;
};

// One value from the body, binary or ASCII. Integers in ASCII must be integers.
struct BodyReader {
  TextScanner* text = nullptr;  // ASCII
  BinaryReader* binary = nullptr;

  double value(PlyType t, const char* element, size_t index) {
    if (binary) return binary->value(t, element, index);
    if (!is_float(t)) return double(text->integer("integer property value"));
    // NaN is a legal value of a skipped property (a normal, say); coordinates are checked apart.
    std::string_view tok = text->next_token();
    double v;
    if (tok.empty()) throw text->error("file ends inside the data");
    if (!parse_double(tok, v))
      throw text->error(is_out_of_range_number(tok)
                            ? "number " + quote_token(tok) + " is out of range (beyond a double)"
                            : "expected a number, found " + quote_token(tok));
    return v;
  }
};

MeshError element_error(const std::string& name, BodyReader& r, const char* element, size_t index,
                        const std::string& what) {
  const std::string msg = std::string(element) + " element " + std::to_string(index) + ": " + what;
  return r.text ? r.text->error(msg) : file_error(name, 0, msg);
}

struct PlyHeader {
  bool binary = false;
  bool big_endian = false;
  std::vector<PlyElement> elements;
};

// One `property` line: a scalar of a type, or a list (count type, item type).
PlyProperty parse_property_line(TextScanner& sc) {
  PlyProperty p;
  std::string_view t = sc.line_token();
  if (t == "list") {
    p.is_list = true;
    std::string_view ct = sc.line_token();
    if (!ply_type(ct, p.count_type) || is_float(p.count_type))
      throw sc.error("bad list count type " + quote_token(ct));
    t = sc.line_token();
  }
  if (!ply_type(t, p.type)) throw sc.error("unknown property type " + quote_token(t));
  p.name = std::string(sc.line_token());
  if (p.name.empty()) throw sc.error("property without a name");
  return p;
}

// The header after the magic word, up to and including the `end_header` line.
PlyHeader parse_header(TextScanner& sc) {
  PlyHeader header;
  for (;;) {
    sc.skip_line();
    std::string_view kw = sc.next_token();
    if (kw.empty()) throw sc.error("file ends inside the header");
    if (kw == "end_header") break;
    if (kw == "comment" || kw == "obj_info") continue;
    if (kw == "format") {
      std::string_view f = sc.line_token();
      if (f == "ascii")
        header.binary = false;
      else if (f == "binary_little_endian" || f == "binary_big_endian")
        header.binary = true, header.big_endian = f == "binary_big_endian";
      else
        throw sc.error("unknown PLY format " + quote_token(f));
    } else if (kw == "element") {
      PlyElement el;
      el.name = std::string(sc.line_token());
      el.line = sc.line();
      int64_t count = sc.line_integer("element count");
      if (count < 0) throw sc.error("negative element count " + std::to_string(count));
      el.count = size_t(count);
      header.elements.push_back(el);
    } else if (kw == "property") {
      if (header.elements.empty()) throw sc.error("property before any element");
      PlyElement& el = header.elements.back();
      PlyProperty p = parse_property_line(sc);
      // A second x (or any name) would silently win over the first: refuse the ambiguity.
      for (const PlyProperty& q : el.props)
        if (q.name == p.name)
          throw sc.error("property " + quote_token(p.name) + " appears twice in element " +
                         quote_token(el.name));
      el.props.push_back(std::move(p));
    } else {
      throw sc.error("unknown header keyword " + quote_token(kw));
    }
  }
  sc.skip_line();
  return header;
}

// Refuses counts no file of this size could hold (before anything is allocated for them) and
// returns the vertex element.
const PlyElement& check_element_sizes(const PlyHeader& header, size_t body_bytes,
                                      const std::string& name) {
  const PlyElement* vertex_el = nullptr;
  size_t bytes_needed = 0;
  for (const PlyElement& el : header.elements) {
    size_t min_bytes = 0;  // per instance: fixed sizes (binary) or 2 bytes per value (ASCII)
    for (const PlyProperty& p : el.props)
      min_bytes += header.binary ? type_size(p.is_list ? p.count_type : p.type) : 2;
    if (min_bytes && el.count > body_bytes / min_bytes)
      throw file_error(name, el.line,
                       "element '" + el.name + "' claims " + std::to_string(el.count) +
                           " entries, more than the " + std::to_string(body_bytes) +
                           " bytes of data can hold");
    if (el.count > 0xfffffffe)
      throw file_error(name, el.line, "element '" + el.name + "' has more than 2^32 entries");
    bytes_needed += el.count * min_bytes;
    if (el.name == "vertex") vertex_el = &el;
  }
  if (bytes_needed > body_bytes)
    throw file_error(name, 0, "header declares more data than the file holds (truncated?)");
  if (!vertex_el) throw file_error(name, 0, "no 'vertex' element in the header");
  return *vertex_el;
}

// What a scalar property of the vertex or face element is kept as.
enum class Role { Skip, X, Y, Z, NormalX, NormalY, NormalZ, Red, Green, Blue, Alpha, U, V };

Role vertex_role(const std::string& n) {
  static const std::pair<const char*, Role> names[] = {
      {"x", Role::X},         {"y", Role::Y},         {"z", Role::Z},
      {"nx", Role::NormalX},  {"ny", Role::NormalY},  {"nz", Role::NormalZ},
      {"red", Role::Red},     {"green", Role::Green}, {"blue", Role::Blue},
      {"alpha", Role::Alpha}, {"s", Role::U},         {"t", Role::V},
      {"u", Role::U},         {"v", Role::V},         {"texture_u", Role::U},
      {"texture_v", Role::V}};
  for (const auto& [name, role] : names)
    if (n == name) return role;
  return Role::Skip;
}

Role face_role(const std::string& n) {
  if (n == "red") return Role::Red;
  if (n == "green") return Role::Green;
  if (n == "blue") return Role::Blue;
  if (n == "alpha") return Role::Alpha;
  return Role::Skip;
}

// A colour component as a byte: integer types as they are (clamped to 0..255), float types as a
// fraction of full intensity (0..1), the PLY conventions.
uint8_t colour_byte(double v, PlyType t) {
  const double byte = is_float(t) ? v * 255.0 : v;
  if (!(byte > 0)) return 0;  // also NaN
  return byte >= 255 ? uint8_t(255) : uint8_t(std::lround(byte));
}

// Reads the body of one element into `mesh`: the vertex element's x, y, z and attributes, the
// first face element's index list and colours, and every other property skipped by its type.
class ElementReader {
 public:
  ElementReader(BodyReader& r, const std::string& name, size_t nv, Mesh& mesh)
      : r_(r), name_(name), nv_(nv), mesh_(mesh) {}

  void read(const PlyElement& el, bool is_vertex, bool is_face) {
    find_columns(el, is_vertex, is_face);
    if (is_vertex) {
      mesh_.points.resize(el.count);
      if (has_[int(Role::NormalX)] && has_[int(Role::NormalY)] && has_[int(Role::NormalZ)])
        mesh_.node_normals.resize(el.count);
      if (has_[int(Role::U)] && has_[int(Role::V)]) mesh_.node_uvs.resize(el.count);
    }
    colours_ = has_[int(Role::Red)] && has_[int(Role::Green)] && has_[int(Role::Blue)];
    std::vector<uint8_t>* colours = is_vertex ? &mesh_.node_colors : &mesh_.elem_colors;
    if (colours_) colours->assign(4 * el.count, 255);  // alpha 255 unless the file has one
    if (is_face) {
      mesh_.elem_offsets.reserve(el.count + 1);
      mesh_.elem_nodes.reserve(3 * el.count);  // a lower bound: every face has at least 3 nodes
    }
    what_ = is_vertex ? "vertex" : is_face ? "face" : "skipped";
    // An element without properties has no data: no loop over a count nothing bounds.
    for (size_t i = 0; i < el.count && !el.props.empty(); ++i) {
      n_face_ = 0;
      for (size_t k = 0; k < el.props.size(); ++k) {
        if (el.props[k].is_list)
          read_list(el.props[k], int(k), i);
        else
          read_scalar(el.props[k], roles_[k], i, colours);
      }
      if (is_face)
        add_checked_face(mesh_, face_, n_face_, nv_, name_, r_.text ? r_.text->line() : 0);
    }
  }

 private:
  void find_columns(const PlyElement& el, bool is_vertex, bool is_face) {
    list_ = -1;
    roles_.assign(el.props.size(), Role::Skip);
    for (bool& h : has_) h = false;
    for (size_t k = 0; k < el.props.size(); ++k) {
      const PlyProperty& p = el.props[k];
      if (!p.is_list && (is_vertex || is_face)) {
        Role role = is_vertex ? vertex_role(p.name) : face_role(p.name);
        if (has_[int(role)]) role = Role::Skip;  // a repeated name: the first one counts
        roles_[k] = role;
        has_[int(role)] = true;
      }
      if (is_face && p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if (is_float(p.type)) throw file_error(name_, el.line, "face indices must be integers");
        list_ = int(k);
      }
    }
    if (is_vertex && (!has_[int(Role::X)] || !has_[int(Role::Y)]))
      throw file_error(name_, el.line, "vertex element has no x and y properties");
    if (is_face && list_ < 0)
      throw file_error(name_, el.line, "face element has no vertex_indices list");
  }

  void read_scalar(const PlyProperty& p, Role role, size_t i, std::vector<uint8_t>* colours) {
    const double v = r_.value(p.type, what_, i);
    switch (role) {
      case Role::Skip:
        return;
      case Role::X:
      case Role::Y:
      case Role::Z:
        if (!std::isfinite(v))
          throw element_error(name_, r_, what_, i, "non-finite coordinate " + p.name);
        (role == Role::X   ? mesh_.points[i].x
         : role == Role::Y ? mesh_.points[i].y
                           : mesh_.points[i].z) = v;
        return;
      case Role::NormalX:
      case Role::NormalY:
      case Role::NormalZ:
        // Kept as read, NaN included (a normal is no coordinate; writers write it back).
        if (mesh_.node_normals.empty()) return;
        (role == Role::NormalX   ? mesh_.node_normals[i].x
         : role == Role::NormalY ? mesh_.node_normals[i].y
                                 : mesh_.node_normals[i].z) = v;
        return;
      case Role::U:
      case Role::V:
        if (mesh_.node_uvs.empty()) return;
        (role == Role::U ? mesh_.node_uvs[i].x : mesh_.node_uvs[i].y) = v;
        return;
      case Role::Red:
      case Role::Green:
      case Role::Blue:
      case Role::Alpha:
        if (colours_)
          (*colours)[4 * i + size_t(int(role) - int(Role::Red))] = colour_byte(v, p.type);
        return;
    }
  }

  void read_list(const PlyProperty& p, int k, size_t i) {
    double count = r_.value(p.count_type, what_, i);
    if (count < 0) throw element_error(name_, r_, what_, i, "negative list length");
    if (k != list_) {
      // Skipped list: a huge length runs into the end of the data and fails there.
      if (r_.binary && count * double(type_size(p.type)) > double(r_.binary->bytes_left()))
        throw element_error(name_, r_, what_, i, "list longer than the rest of the file");
      for (double c = 0; c < count; ++c) r_.value(p.type, what_, i);
      return;
    }
    if (count < kMinElementSize || count > kMaxElementSize)
      throw element_error(
          name_, r_, what_, i,
          "has " + std::to_string(int64_t(count)) + " nodes (a face needs 3 to 64)");
    n_face_ = int64_t(count);
    for (int64_t c = 0; c < n_face_; ++c) {
      double idx = r_.value(p.type, what_, i);
      if (idx < 0 || idx >= double(nv_))
        throw element_error(name_, r_, what_, i,
                            "node index " + std::to_string(int64_t(idx)) + " out of range (" +
                                std::to_string(nv_) + " nodes)");
      face_[c] = uint32_t(idx);
    }
  }

  static constexpr int kRoles = int(Role::V) + 1;

  BodyReader& r_;
  const std::string& name_;
  size_t nv_;
  Mesh& mesh_;
  const char* what_ = "";
  std::vector<Role> roles_;  // per property of the element being read
  bool has_[kRoles] = {};
  bool colours_ = false;  // the element has red, green and blue
  int list_ = -1;
  int64_t n_face_ = 0;
  uint32_t face_[kMaxElementSize];
};

}  // namespace

Mesh parse_ply(std::string_view data, const std::string& name, ReadReport& report) {
  TextScanner sc(data, name);
  std::string_view magic = sc.next_token();
  if (magic.empty()) throw file_error(name, 0, "empty file");
  if (magic != "ply") throw sc.error("expected 'ply' header, found " + quote_token(magic));
  size_t header_end = data.find("end_header");
  if (header_end == std::string_view::npos)
    throw file_error(name, 0, "no 'end_header' line (truncated or not a PLY file)");
  check_text_bytes(data.substr(0, header_end), name);

  const PlyHeader header = parse_header(sc);
  const size_t body = sc.position();
  // A binary body starts after the LF that ends `end_header`: a lone CR there leaves its start
  // ambiguous (the next byte may be a LF of the data).
  if (header.binary && (body == 0 || data[body - 1] != '\n'))
    throw sc.error("the end_header line of a binary PLY must end in LF or CRLF, not a lone CR");
  if (!header.binary) check_text_bytes(data, name);  // whole file: line numbers from its start
  const PlyElement& vertex_el = check_element_sizes(header, data.size() - body, name);

  TextScanner text(sc);  // ASCII: continues after the header, with its line numbers
  BinaryReader bin(data, body, name, header.big_endian);
  report.big_endian = header.big_endian;
  BodyReader r;
  if (header.binary) {
    r.binary = &bin;
  } else {
    r.text = &text;
  }

  Mesh mesh;
  ElementReader reader(r, name, vertex_el.count, mesh);
  bool have_faces = false;
  for (const PlyElement& el : header.elements) {
    const bool is_vertex = &el == &vertex_el;
    const bool is_face = el.name == "face" && !have_faces;
    have_faces = have_faces || is_face;
    reader.read(el, is_vertex, is_face);
    if (!is_vertex && !is_face && el.count) {
      if (el.name == "face" || el.name == "edge") report.skipped_elements += el.count;
      report.messages.push_back(name + ": skipped PLY element '" + el.name + "' (" +
                                std::to_string(el.count) + " entries)");
    }
  }
  return mesh;
}

namespace {

// Appends binary values in the chosen byte order.
struct BinaryOut {
  std::string buf;
  bool big_endian;

  void put(uint64_t bits, int bytes) {
    for (int k = 0; k < bytes; ++k)
      buf.push_back(char((bits >> (8 * (big_endian ? bytes - 1 - k : k))) & 0xff));
  }
  void put_double(double v) {
    uint64_t bits;
    std::memcpy(&bits, &v, 8);
    put(bits, 8);
  }
};

// What a writer sends for each node and face beyond the geometry: the attributes the mesh has.
struct PlyAttributes {
  bool normals, uvs, node_colours, elem_colours, quality;
};

}  // namespace

void write_ply(const Mesh& mesh, std::ostream& out, const WriteOptions& options) {
  check_quality_size(mesh, options);
  const PlyAttributes a{!mesh.node_normals.empty(), !mesh.node_uvs.empty(),
                        !mesh.node_colors.empty(), !mesh.elem_colors.empty(),
                        !options.element_quality.empty()};
  const bool binary = options.binary || options.big_endian;
  {
    TextWriter w(out);
    w << "ply\nformat "
      << (!binary              ? "ascii"
          : options.big_endian ? "binary_big_endian"
                               : "binary_little_endian")
      << " 1.0\ncomment meshsmooth\nelement vertex " << uint64_t(mesh.num_nodes())
      << "\nproperty double x\nproperty double y\nproperty double z\n";
    if (a.normals) w << "property double nx\nproperty double ny\nproperty double nz\n";
    if (a.node_colours)
      w << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
    if (a.uvs) w << "property double s\nproperty double t\n";
    w << "element face " << uint64_t(mesh.num_elements())
      << "\nproperty list uchar int vertex_indices\n";
    if (a.elem_colours)
      w << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
    if (a.quality) w << "property double " << header_token(options.quality_name) << '\n';
    w << "end_header\n";
    if (!binary) {
      for (size_t i = 0; i < mesh.num_nodes(); ++i) {
        const Vec3& p = mesh.points[i];
        w << p.x << ' ' << p.y << ' ' << p.z;
        if (a.normals) {
          const Vec3& n = mesh.node_normals[i];
          w << ' ' << n.x << ' ' << n.y << ' ' << n.z;
        }
        if (a.node_colours)
          for (int c = 0; c < 4; ++c) w << ' ' << int(mesh.node_colors[4 * i + size_t(c)]);
        if (a.uvs) w << ' ' << mesh.node_uvs[i].x << ' ' << mesh.node_uvs[i].y;
        w << '\n';
      }
      for (size_t e = 0; e < mesh.num_elements(); ++e) {
        w << mesh.element_size(e);
        const uint32_t* v = mesh.element(e);
        for (int i = 0; i < mesh.element_size(e); ++i) w << ' ' << v[i];
        if (a.elem_colours)
          for (int c = 0; c < 4; ++c) w << ' ' << int(mesh.elem_colors[4 * e + size_t(c)]);
        if (a.quality) w << ' ' << options.element_quality[e];
        w << '\n';
      }
      return;
    }
  }
  BinaryOut b{{}, options.big_endian};
  auto flush = [&](bool force) {
    if (force || b.buf.size() > (1 << 16)) {
      out.write(b.buf.data(), std::streamsize(b.buf.size()));
      b.buf.clear();
    }
  };
  for (size_t i = 0; i < mesh.num_nodes(); ++i) {
    const Vec3& p = mesh.points[i];
    b.put_double(p.x);
    b.put_double(p.y);
    b.put_double(p.z);
    if (a.normals) {
      const Vec3& n = mesh.node_normals[i];
      b.put_double(n.x);
      b.put_double(n.y);
      b.put_double(n.z);
    }
    if (a.node_colours)
      for (int c = 0; c < 4; ++c) b.put(mesh.node_colors[4 * i + size_t(c)], 1);
    if (a.uvs) {
      b.put_double(mesh.node_uvs[i].x);
      b.put_double(mesh.node_uvs[i].y);
    }
    flush(false);
  }
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    b.put(uint64_t(mesh.element_size(e)), 1);
    const uint32_t* v = mesh.element(e);
    for (int i = 0; i < mesh.element_size(e); ++i) b.put(v[i], 4);
    if (a.elem_colours)
      for (int c = 0; c < 4; ++c) b.put(mesh.elem_colors[4 * e + size_t(c)], 1);
    if (a.quality) b.put_double(options.element_quality[e]);
    flush(false);
  }
  flush(true);
}

}  // namespace meshsmooth
