// VTK XML UnstructuredGrid (.vtu), ParaView's and PyVista's default. Read: one Piece, its Points
// and Cells (connectivity, offsets, types) in any of VTK's data formats: "ascii", "binary"
// (base64, inline) and "appended" (raw or base64 AppendedData), with a UInt32 or UInt64 size
// header, either byte order, and vtkZLibDataCompressor blocks when the build has zlib. Cells kept
// as the legacy reader (vtk.cpp) keeps them: triangles (5), quads (9) and polygons (7); vertices,
// lines, strips and other 2-D cells are skipped and counted; a grid with 3-D cells is refused with
// a message naming the count (VTU volumes are not read yet: the volume read takes .msh .vtk .mesh).
// Kept from PointData: normals (the Normals attribute's array, else
// one named Normals), texture coordinates (TCoords, else one named TCoords), colours (a UInt8 array
// of 3 or 4 components); from CellData: gmsh:physical and gmsh:geometrical (meshio's names for
// Gmsh's physical and entity tags: material interfaces hold, as from an MSH) and colours. Every
// other array is named in a message as not kept; the read report says how the Points array was
// stored. Written: version 1.0, UInt64 headers, in this machine's byte order, in the data format
// WriteOptions asks for ("ascii", inline "binary" base64, "appended" raw or base64), optionally
// zlib-compressed, so a file comes back as it came; the element quality as CellData Float64 (the
// active Scalars, so ParaView colours by it), the tags and attributes above.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#ifdef MESHSMOOTH_HAVE_ZLIB
#include <zlib.h>
#endif

#include "core/io/detail/base64.h"
#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"
#include "core/io/detail/text_writer.h"
#include "core/io/detail/xml_scanner.h"
#include "core/volume/detail/volume_formats.h"

namespace meshsmooth {

bool vtu_reads_compressed() {
#ifdef MESHSMOOTH_HAVE_ZLIB
  return true;
#else
  return false;
#endif
}

namespace {

// VTK's 3-D cell types (vtkCellType.h), as in vtk.cpp.
bool is_volume_cell(int64_t type) {
  return (type >= 10 && type <= 16) || (type >= 24 && type <= 27) || type == 29 || type == 32 ||
         type == 33 || type == 42 || (type >= 71 && type <= 74) || (type >= 78 && type <= 81);
}

enum class ValueType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };

struct ValueTypeInfo {
  const char* name;
  ValueType type;
  int bytes;
};

constexpr ValueTypeInfo kValueTypes[] = {
    {"Int8", ValueType::Int8, 1},       {"UInt8", ValueType::UInt8, 1},
    {"Int16", ValueType::Int16, 2},     {"UInt16", ValueType::UInt16, 2},
    {"Int32", ValueType::Int32, 4},     {"UInt32", ValueType::UInt32, 4},
    {"Int64", ValueType::Int64, 8},     {"UInt64", ValueType::UInt64, 8},
    {"Float32", ValueType::Float32, 4}, {"Float64", ValueType::Float64, 8}};

bool is_float(ValueType t) {
  return t == ValueType::Float32 || t == ValueType::Float64;
}

enum class Section { None, Points, Cells, PointData, CellData, Other };

// One DataArray as found: where its values are, not yet decoded.
struct ArrayRef {
  Section section = Section::None;
  std::string name;
  ValueType type = ValueType::Float64;
  int type_bytes = 8;
  int components = 1;
  enum Format { Ascii, Binary, Appended } format = Ascii;
  uint64_t offset = 0;    // appended: from the byte after '_'
  std::string_view text;  // ascii, binary: the text inside the element
  size_t tag_offset = 0;  // of the start tag, for messages
};

// VTKFile attributes that say how binary data is laid out.
struct Layout {
  bool big_endian = false;
  int header_bytes = 4;  // header_type UInt32 (VTK's default) or UInt64
  bool zlib = false;
};

bool host_is_big_endian() {
  const uint16_t probe = 1;
  uint8_t first;
  std::memcpy(&first, &probe, 1);
  return first == 0;
}

// An unsigned integer of `bytes` bytes at `p` in the file's byte order.
uint64_t read_uint(const uint8_t* p, int bytes, bool big_endian) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= uint64_t(p[big_endian ? bytes - 1 - i : i]) << (8 * i);
  return v;
}

class VtuReader {
 public:
  VtuReader(std::string_view data, const std::string& name)
      : data_(data), name_(name), xml_(data, name) {}

  Mesh read(ReadReport& report);

 private:
  MeshError error_at(size_t offset, const std::string& what) const {
    return xml_.error_at(offset, what);
  }
  // "DataArray 'NAME'" (the <Points> array may have none), with where its appended data starts.
  MeshError array_error(const ArrayRef& a, const std::string& what) const {
    const std::string label = a.name.empty() && a.section == Section::Points
                                  ? std::string("<Points> DataArray")
                                  : "DataArray " + quote_token(a.name);
    const std::string at = a.format == ArrayRef::Appended
                               ? " (appended data offset " + std::to_string(a.offset) + ")"
                               : "";
    return error_at(a.tag_offset, label + at + ": " + what);
  }
  void scan();
  void start_array(const XmlEvent& ev, Section section);
  uint64_t count_attribute(const XmlEvent& ev, const char* key) const;
  std::vector<uint8_t> binary_bytes(const ArrayRef& a) const;
  std::vector<uint8_t> unpack(const ArrayRef& a, const uint8_t* p, size_t n) const;
  /// `finite`: every value must be finite (coordinates; a normal may be NaN).
  template <typename T>
  std::vector<T> values(const ArrayRef& a, uint64_t tuples, int components,
                        bool finite = false) const;
  const ArrayRef* find(Section section, std::string_view name) const;

  std::string_view data_;
  const std::string& name_;
  XmlScanner xml_;
  Layout layout_;
  uint64_t num_points_ = 0, num_cells_ = 0;
  size_t piece_offset_ = 0;  // of the Piece tag, for messages about its counts
  bool have_piece_ = false;
  std::vector<ArrayRef> arrays_;
  // PointData's Normals= and TCoords= attributes: the arrays that hold them.
  std::string normals_name_, tcoords_name_;
  bool have_appended_ = false, appended_base64_ = false;
  std::string_view appended_;  // after the '_', up to </AppendedData>
  size_t appended_offset_ = 0;
};

uint64_t VtuReader::count_attribute(const XmlEvent& ev, const char* key) const {
  const std::string* v = ev.attribute(key);
  int64_t n = 0;
  if (!v || !parse_int64(*v, n) || n < 0)
    throw error_at(ev.offset, std::string("Piece needs ") + key + " (a count), found " +
                                  (v ? quote_token(*v) : std::string("none")));
  return uint64_t(n);
}

void VtuReader::start_array(const XmlEvent& ev, Section section) {
  ArrayRef a;
  a.section = section;
  a.tag_offset = ev.offset;
  if (const std::string* n = ev.attribute("Name")) a.name = *n;
  const std::string* type = ev.attribute("type");
  if (!type) throw array_error(a, "no type");
  bool known = false;
  for (const ValueTypeInfo& t : kValueTypes)
    if (*type == t.name) a.type = t.type, a.type_bytes = t.bytes, known = true;
  if (!known) throw array_error(a, "type " + quote_token(*type) + " is not supported");
  if (const std::string* c = ev.attribute("NumberOfComponents")) {
    int64_t k;
    if (!parse_int64(*c, k) || k < 1 || k > 64)
      throw array_error(a, "NumberOfComponents " + quote_token(*c) + " (1 to 64)");
    a.components = int(k);
  }
  const std::string* format = ev.attribute("format");
  if (!format || *format == "ascii") {
    a.format = ArrayRef::Ascii;
  } else if (*format == "binary") {
    a.format = ArrayRef::Binary;
  } else if (*format == "appended") {
    a.format = ArrayRef::Appended;
    const std::string* off = ev.attribute("offset");
    int64_t o;
    if (!off || !parse_int64(*off, o) || o < 0)
      throw array_error(a, "appended data without a valid offset");
    a.offset = uint64_t(o);
  } else {
    throw array_error(a, "format " + quote_token(*format) + " (ascii, binary or appended)");
  }
  // The text inside: one run of text, possibly between VTK's <InformationKey> children.
  if (!ev.self_closing) {
    int depth = 0;
    for (;;) {
      XmlEvent in = xml_.next();
      if (in.kind == XmlEvent::Eof) throw array_error(a, "file ends inside the DataArray");
      if (in.kind == XmlEvent::Start && !in.self_closing) ++depth;
      if (in.kind == XmlEvent::End && depth-- == 0) {
        if (in.name != "DataArray")
          throw error_at(in.offset, "</" + std::string(in.name) + "> closes a DataArray");
        break;
      }
      if (in.kind != XmlEvent::Text || depth != 0) continue;
      const size_t first = in.text.find_first_not_of(" \t\r\n");
      if (first == std::string_view::npos) continue;
      if (!a.text.empty()) throw array_error(a, "values split by other elements");
      a.text = in.text;
    }
  }
  if (a.format == ArrayRef::Appended && !a.text.empty())
    throw array_error(a, "appended data array with values inside it");
  arrays_.push_back(std::move(a));
}

void VtuReader::scan() {
  std::vector<std::string_view> open;  // element names from the root down
  Section section = Section::None;
  bool have_root = false;
  for (XmlEvent ev = xml_.next(); ev.kind != XmlEvent::Eof; ev = xml_.next()) {
    if (ev.kind == XmlEvent::Text) {
      if (open.empty() && ev.text.find_first_not_of(" \t\r\n") != std::string_view::npos)
        throw error_at(ev.offset, "text outside the VTKFile element");
      continue;
    }
    if (ev.kind == XmlEvent::End) {
      if (open.empty() || open.back() != ev.name)
        throw error_at(ev.offset, "</" + std::string(ev.name) + "> does not close " +
                                      (open.empty() ? std::string("anything")
                                                    : "<" + std::string(open.back()) + ">"));
      open.pop_back();
      if (open.size() <= 3) section = Section::None;  // VTKFile > UnstructuredGrid > Piece
      continue;
    }
    const std::string_view tag = ev.name;
    if (open.empty()) {
      if (have_root) throw error_at(ev.offset, "a second root element <" + std::string(tag) + ">");
      if (tag != "VTKFile")
        throw error_at(ev.offset, "not a VTK XML file (the root element is <" + std::string(tag) +
                                      ">, not <VTKFile>)");
      have_root = true;
      const std::string* type = ev.attribute("type");
      if (!type || *type != "UnstructuredGrid")
        throw error_at(ev.offset, "VTKFile type " + (type ? quote_token(*type) : "none") +
                                      " is not supported (UnstructuredGrid is)");
      if (const std::string* order = ev.attribute("byte_order")) {
        if (*order != "LittleEndian" && *order != "BigEndian")
          throw error_at(ev.offset, "byte_order " + quote_token(*order));
        layout_.big_endian = *order == "BigEndian";
      }
      if (const std::string* h = ev.attribute("header_type")) {
        if (*h != "UInt32" && *h != "UInt64")
          throw error_at(ev.offset, "header_type " + quote_token(*h) + " (UInt32 or UInt64)");
        layout_.header_bytes = *h == "UInt64" ? 8 : 4;
      }
      if (const std::string* c = ev.attribute("compressor"); c && !c->empty()) {
        if (*c != "vtkZLibDataCompressor")
          throw error_at(ev.offset, "compressor " + quote_token(*c) +
                                        " is not supported (vtkZLibDataCompressor is)");
        if (!vtu_reads_compressed())
          throw error_at(ev.offset, "zlib-compressed data, and this build has no zlib");
        layout_.zlib = true;
      }
    } else if (tag == "AppendedData") {
      if (open.size() != 1 || have_appended_)
        throw error_at(ev.offset, "unexpected <AppendedData>");
      const std::string* enc = ev.attribute("encoding");
      if (!enc || (*enc != "raw" && *enc != "base64"))
        throw error_at(ev.offset, "AppendedData encoding " +
                                      (enc ? quote_token(*enc) : std::string("none")) +
                                      " (raw or base64)");
      appended_base64_ = *enc == "base64";
      size_t p = xml_.position();
      while (p < data_.size() &&
             (data_[p] == ' ' || data_[p] == '\t' || data_[p] == '\n' || data_[p] == '\r'))
        ++p;
      if (p >= data_.size() || data_[p] != '_')
        throw error_at(p, "AppendedData must start with '_'");
      // Raw data may hold any byte, '<' included: its end is the last closing tag.
      const size_t end = data_.rfind("</AppendedData>");
      if (end == std::string_view::npos || end < p)
        throw error_at(ev.offset, "AppendedData is not closed");
      appended_offset_ = p + 1;
      appended_ = data_.substr(p + 1, end - p - 1);
      have_appended_ = true;
      xml_.seek(end);
      if (ev.self_closing) throw error_at(ev.offset, "empty <AppendedData/>");
      open.push_back(tag);
      continue;
    } else if (open.size() == 1 && tag == "UnstructuredGrid") {
    } else if (open.size() == 2 && tag == "Piece" && open.back() == "UnstructuredGrid") {
      if (have_piece_)
        throw error_at(ev.offset, "a second Piece: files of several pieces are not supported");
      have_piece_ = true;
      piece_offset_ = ev.offset;
      num_points_ = count_attribute(ev, "NumberOfPoints");
      num_cells_ = count_attribute(ev, "NumberOfCells");
    } else if (open.size() == 3 && open.back() == "Piece") {
      section = tag == "Points"      ? Section::Points
                : tag == "Cells"     ? Section::Cells
                : tag == "PointData" ? Section::PointData
                : tag == "CellData"  ? Section::CellData
                                     : Section::Other;
      if (section == Section::PointData) {
        if (const std::string* n = ev.attribute("Normals")) normals_name_ = *n;
        if (const std::string* t = ev.attribute("TCoords")) tcoords_name_ = *t;
      }
    } else if (tag == "DataArray") {
      start_array(ev, open.size() == 4 ? section : Section::Other);
      continue;  // start_array() read up to its end tag
    }
    // Anything else (FieldData, InformationKey, ...) is skipped with its children.
    if (!ev.self_closing) open.push_back(tag);
    if (open.size() > 64) throw error_at(ev.offset, "elements nested more than 64 deep");
  }
  if (!have_root) throw file_error(name_, 0, "no <VTKFile> element: not a VTK XML file");
  if (!open.empty())
    throw file_error(name_, 0, "file ends inside <" + std::string(open.back()) + ">");
  if (!have_piece_) throw file_error(name_, 0, "no <Piece> in the UnstructuredGrid");
}

// The bytes of a binary array before its header is read: decoded base64, or the raw appended
// bytes from its offset to the end of the appended data.
std::vector<uint8_t> VtuReader::binary_bytes(const ArrayRef& a) const {
  std::string_view text = a.text;
  size_t text_offset = size_t(a.text.data() - data_.data());
  if (a.format == ArrayRef::Appended) {
    if (!have_appended_) throw array_error(a, "appended, but the file has no AppendedData");
    if (a.offset > appended_.size())
      throw array_error(a, "offset " + std::to_string(a.offset) + " is past the " +
                               std::to_string(appended_.size()) + " bytes of AppendedData");
    // An array's data ends where the next one's starts (or with the appended data).
    uint64_t end = appended_.size();
    for (const ArrayRef& other : arrays_)
      if (other.format == ArrayRef::Appended && other.offset > a.offset)
        end = std::min(end, other.offset);
    text = appended_.substr(size_t(a.offset), size_t(end - a.offset));
    text_offset = appended_offset_ + size_t(a.offset);
    if (!appended_base64_)
      return unpack(a, reinterpret_cast<const uint8_t*>(text.data()), text.size());
  }
  std::vector<uint8_t> bytes;
  const size_t bad = decode_base64(text, bytes);
  if (bad != std::string_view::npos)
    throw error_at(text_offset + bad, "DataArray " + quote_token(a.name) +
                                          ": not base64 data (byte offset " +
                                          std::to_string(text_offset + bad) + ")");
  return unpack(a, bytes.data(), bytes.size());
}

// The array's values as bytes in the file's order, after its size header (and decompressed).
std::vector<uint8_t> VtuReader::unpack(const ArrayRef& a, const uint8_t* p, size_t n) const {
  const int hb = layout_.header_bytes;
  auto header = [&](size_t i) {
    if ((i + 1) * size_t(hb) > n) throw array_error(a, "data ends inside its size header");
    return read_uint(p + i * size_t(hb), hb, layout_.big_endian);
  };
  if (!layout_.zlib) {
    const uint64_t size = header(0);
    if (size > n - size_t(hb))
      throw array_error(a, "header says " + std::to_string(size) + " bytes, only " +
                               std::to_string(n - size_t(hb)) + " follow");
    return std::vector<uint8_t>(p + hb, p + hb + size);
  }
#ifdef MESHSMOOTH_HAVE_ZLIB
  // vtkZLibDataCompressor: [blocks, block size, last block size, compressed size of each block].
  const uint64_t blocks = header(0), block_size = header(1), last_size = header(2);
  if (blocks > n / size_t(hb)) throw array_error(a, "compressed header claims too many blocks");
  size_t at = (3 + size_t(blocks)) * size_t(hb);
  if (at > n) throw array_error(a, "data ends inside its compression header");
  const uint64_t total =
      blocks == 0 ? 0 : (blocks - 1) * block_size + (last_size ? last_size : block_size);
  if (blocks > 0 && (block_size == 0 || last_size > block_size))
    throw array_error(a, "bad block sizes in its compression header");
  // zlib cannot expand more than about 1032 times: a header claiming more is corrupt, and is not
  // allowed to size an allocation.
  if (total / 1100 > n)
    throw array_error(a, "compression header claims " + std::to_string(total) + " bytes from " +
                             std::to_string(n));
  std::vector<uint8_t> out(static_cast<size_t>(total));
  size_t written = 0;
  for (uint64_t b = 0; b < blocks; ++b) {
    const uint64_t csize = header(3 + size_t(b));
    if (csize > n - at)
      throw array_error(a, "compressed block " + std::to_string(b) + " runs past the data");
    const uint64_t want = b + 1 == blocks && last_size ? last_size : block_size;
    uLongf got = uLongf(want);
    if (uncompress(out.data() + written, &got, p + at, uLong(csize)) != Z_OK || got != want)
      throw array_error(a, "compressed block " + std::to_string(b) + " does not inflate to " +
                               std::to_string(want) + " bytes");
    written += size_t(want);
    at += size_t(csize);
  }
  return out;
#else
  throw array_error(a, "zlib-compressed, and this build has no zlib");
#endif
}

// `tuples` x `components` values of the array as T (double, or int64_t for indices and tags).
template <typename T>
std::vector<T> VtuReader::values(const ArrayRef& a, uint64_t tuples, int components,
                                 bool finite) const {
  if (a.components != components)
    throw array_error(
        a, std::to_string(a.components) + " components, expected " + std::to_string(components));
  constexpr bool want_int = std::is_same_v<T, int64_t>;
  if (want_int && is_float(a.type))
    throw array_error(a, "floating-point values where integers are needed");
  const uint64_t count = tuples * uint64_t(components);  // both bounded: no overflow
  std::vector<T> out;
  if (a.format == ArrayRef::Ascii) {
    // Each value takes at least two bytes (a digit and a blank).
    if (count > a.text.size() / 2 + 1)
      throw array_error(a, std::to_string(count) + " values expected, more than its text holds");
    out.reserve(size_t(count));
    const size_t base = size_t(a.text.data() - data_.data());
    size_t i = 0;
    const std::string_view t = a.text;
    for (;;) {
      while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r')) ++i;
      if (i >= t.size()) break;
      size_t j = i;
      while (j < t.size() && !(t[j] == ' ' || t[j] == '\t' || t[j] == '\n' || t[j] == '\r')) ++j;
      const std::string_view tok = t.substr(i, j - i);
      if (out.size() == count)
        throw error_at(base + i, "DataArray " + quote_token(a.name) + ": more than the " +
                                     std::to_string(count) + " values expected");
      if constexpr (want_int) {
        int64_t v;
        if (!parse_int64(tok, v))
          throw error_at(base + i, "DataArray " + quote_token(a.name) +
                                       ": expected an integer, found " + quote_token(tok));
        out.push_back(v);
      } else {
        double v;
        if (!parse_double(tok, v))
          throw error_at(
              base + i, "DataArray " + quote_token(a.name) + ": expected a number, found " +
                            quote_token(tok) +
                            (is_out_of_range_number(tok) ? " (out of the range of a double)" : ""));
        if (finite && !std::isfinite(v))
          throw error_at(base + i, "DataArray " + quote_token(a.name) + ": non-finite value " +
                                       quote_token(tok));
        out.push_back(v);
      }
      i = j;
    }
    if (out.size() != count)
      throw array_error(a,
                        std::to_string(out.size()) + " values, expected " + std::to_string(count));
    return out;
  }
  // The byte count claimed is checked against the data before anything is allocated for it.
  const std::vector<uint8_t> bytes = binary_bytes(a);
  if (bytes.size() != count * uint64_t(a.type_bytes))
    throw array_error(a, std::to_string(bytes.size()) + " bytes of data, expected " +
                             std::to_string(count) + " values of " + std::to_string(a.type_bytes) +
                             " bytes");
  out.resize(size_t(count));
  const int w = a.type_bytes;
  for (size_t k = 0; k < out.size(); ++k) {
    const uint64_t raw = read_uint(bytes.data() + k * size_t(w), w, layout_.big_endian);
    const uint64_t sign_bit = w == 8 ? 0 : uint64_t(1) << (8 * w - 1);
    const bool is_signed = a.type == ValueType::Int8 || a.type == ValueType::Int16 ||
                           a.type == ValueType::Int32 || a.type == ValueType::Int64;
    // Two's complement widened to 64 bits.
    const int64_t as_int = is_signed && w < 8 && (raw & sign_bit)
                               ? int64_t(raw | ~((uint64_t(1) << (8 * w)) - 1))
                               : int64_t(raw);
    if (a.type == ValueType::Float32) {
      uint32_t bits = uint32_t(raw);
      float f;
      std::memcpy(&f, &bits, 4);
      out[k] = T(f);
    } else if (a.type == ValueType::Float64) {
      double d;
      std::memcpy(&d, &raw, 8);
      out[k] = T(d);
    } else if (a.type == ValueType::UInt64 && raw > uint64_t(std::numeric_limits<int64_t>::max())) {
      if constexpr (want_int)
        throw array_error(a, "value " + std::to_string(raw) + " too large");
      else
        out[k] = T(raw);
    } else {
      out[k] = T(as_int);
    }
    if constexpr (!want_int)
      if (finite && !std::isfinite(out[k]))
        throw array_error(a, "value " + std::to_string(k) + " is not finite");
  }
  return out;
}

const ArrayRef* VtuReader::find(Section section, std::string_view name) const {
  for (const ArrayRef& a : arrays_)
    if (a.section == section && a.name == name) return &a;
  return nullptr;
}

Mesh VtuReader::read(ReadReport& report) {
  if (data_.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw file_error(name_, 0, "empty file");
  if (data_.substr(0, 3) == "\xEF\xBB\xBF") xml_.seek(3);  // a UTF-8 byte-order mark
  scan();
  Mesh mesh;
  // Points: the section's one array (VTK names it Points, or not at all).
  const ArrayRef* points = nullptr;
  for (const ArrayRef& a : arrays_)
    if (a.section == Section::Points) {
      if (points) throw array_error(a, "a second array in <Points>");
      points = &a;
    }
  if (!points && num_points_ > 0) throw error_at(piece_offset_, "no <Points> data array");
  // A point takes at least 3 bytes of data (three Int8), a cell 2 (an offset and a type), unless
  // compressed, where zlib's 1032:1 is the most one byte can stand for.
  const uint64_t bytes = data_.size(), expand = layout_.zlib ? 1100 : 1;
  auto check_count = [&](uint64_t n, uint64_t per, const char* what) {
    if (n / per > bytes * expand)
      throw error_at(piece_offset_, std::string(what) + " " + std::to_string(n) +
                                        " is more than the " + std::to_string(bytes) +
                                        " bytes of the file can hold");
  };
  check_count(num_points_, 3, "NumberOfPoints");
  check_count(num_cells_, 2, "NumberOfCells");
  if (points) {
    report.vtu_data = points->format == ArrayRef::Ascii    ? VtuData::Ascii
                      : points->format == ArrayRef::Binary ? VtuData::Binary
                      : appended_base64_                   ? VtuData::AppendedBase64
                                                           : VtuData::AppendedRaw;
    report.vtu_zlib = layout_.zlib;
    const std::vector<double> xyz = values<double>(*points, num_points_, 3, true);
    mesh.points.resize(size_t(num_points_));
    for (size_t i = 0; i < mesh.points.size(); ++i)
      mesh.points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  }
  const ArrayRef* conn = find(Section::Cells, "connectivity");
  const ArrayRef* offs = find(Section::Cells, "offsets");
  const ArrayRef* types = find(Section::Cells, "types");
  if (num_cells_ > 0 && (!conn || !offs || !types))
    throw error_at(piece_offset_, "<Cells> needs the connectivity, offsets and types arrays");
  std::vector<uint32_t> kept_cells;  // cell index of each element, for cell data
  size_t skipped = 0, volumes = 0;
  if (num_cells_ > 0) {
    const std::vector<int64_t> offsets = values<int64_t>(*offs, num_cells_, 1);
    const std::vector<int64_t> cell_types = values<int64_t>(*types, num_cells_, 1);
    const int64_t corners = offsets.back();
    if (corners < 0 || uint64_t(corners) > data_.size() * 1100)
      throw array_error(*offs, "last offset " + std::to_string(corners) + " out of range");
    const std::vector<int64_t> nodes = values<int64_t>(*conn, uint64_t(corners), 1);
    const long long conn_line = xml_.line_at(conn->tag_offset);
    int64_t start = 0;
    std::vector<uint32_t> face;
    for (size_t c = 0; c < size_t(num_cells_); ++c) {
      const int64_t end = offsets[c];
      if (end < start || end > corners)
        throw array_error(*offs, "offset " + std::to_string(end) + " of cell " + std::to_string(c) +
                                     " out of order or range");
      const int64_t type = cell_types[c];
      const int64_t k = end - start;
      if (type == 5 || type == 9 || type == 7) {
        if ((type == 5 && k != 3) || (type == 9 && k != 4))
          throw array_error(*types, "cell " + std::to_string(c) + " of type " +
                                        std::to_string(type) + " has " + std::to_string(k) +
                                        " nodes");
        face.clear();
        for (int64_t j = start; j < end; ++j) {
          const int64_t node = nodes[size_t(j)];
          if (node < 0 || uint64_t(node) >= num_points_)
            throw array_error(*conn, "cell " + std::to_string(c) + ": point index " +
                                         std::to_string(node) + " out of range (" +
                                         std::to_string(num_points_) + " points)");
          face.push_back(uint32_t(node));
        }
        add_checked_face(mesh, face.data(), k, mesh.num_nodes(), name_, conn_line);
        kept_cells.push_back(uint32_t(c));
      } else {
        ++(is_volume_cell(type) ? volumes : skipped);
      }
      start = end;
    }
    if (start != corners) throw array_error(*offs, "offsets do not end at the connectivity size");
  }
  if (volumes) throw MeshError(volume_refusal(name_, volumes, false));
  if (skipped) {
    report.skipped_elements += skipped;
    report.messages.push_back(name_ + ": skipped " + std::to_string(skipped) +
                              " cells that are not triangles, quads or polygons");
  }
  // Attributes: kept ones into the mesh, the rest named.
  std::string dropped;  // the first ten arrays not kept, by name; then only counted
  size_t num_dropped = 0;
  auto drop = [&](const char* kind, const ArrayRef& a) {
    if (++num_dropped <= 10)
      dropped += (dropped.empty() ? "" : ", ") + std::string(kind) + " " + quote_token(a.name);
  };
  auto colours = [&](const ArrayRef& a, uint64_t items, std::vector<uint8_t>& out) {
    const std::vector<int64_t> v = values<int64_t>(a, items, a.components);
    for (int64_t c : v)
      if (c < 0 || c > 255)
        throw array_error(a, "colour value " + std::to_string(c) + " out of 0..255");
    out.assign(size_t(items) * 4, 255);
    for (size_t i = 0; i < size_t(items); ++i)
      for (int c = 0; c < a.components; ++c)
        out[4 * i + size_t(c)] = uint8_t(v[i * size_t(a.components) + size_t(c)]);
  };
  auto per_element = [&](const std::vector<int64_t>& cell_values) {
    std::vector<int64_t> out(kept_cells.size());
    for (size_t e = 0; e < out.size(); ++e) out[e] = cell_values[kept_cells[e]];
    return out;
  };
  for (const ArrayRef& a : arrays_) {
    const bool colour = a.type == ValueType::UInt8 && (a.components == 3 || a.components == 4);
    if (a.section == Section::PointData) {
      const bool normals = normals_name_.empty() ? a.name == "Normals" : a.name == normals_name_;
      const bool uvs = tcoords_name_.empty() ? a.name == "TCoords" : a.name == tcoords_name_;
      if (normals && a.components == 3 && mesh.node_normals.empty()) {
        const std::vector<double> v = values<double>(a, num_points_, 3);
        mesh.node_normals.resize(size_t(num_points_));
        for (size_t i = 0; i < mesh.node_normals.size(); ++i)
          mesh.node_normals[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
      } else if (uvs && (a.components == 2 || a.components == 3) && mesh.node_uvs.empty()) {
        const std::vector<double> v = values<double>(a, num_points_, a.components);
        mesh.node_uvs.resize(size_t(num_points_));
        for (size_t i = 0; i < mesh.node_uvs.size(); ++i)
          mesh.node_uvs[i] = {v[size_t(a.components) * i], v[size_t(a.components) * i + 1]};
      } else if (colour && mesh.node_colors.empty()) {
        colours(a, num_points_, mesh.node_colors);
      } else {
        drop("point data", a);
      }
    } else if (a.section == Section::CellData) {
      if (a.name == "gmsh:physical" && a.components == 1 && mesh.elem_physical.empty()) {
        mesh.elem_physical = per_element(values<int64_t>(a, num_cells_, 1));
      } else if (a.name == "gmsh:geometrical" && a.components == 1 && mesh.elem_entity.empty()) {
        mesh.elem_entity = per_element(values<int64_t>(a, num_cells_, 1));
      } else if (colour && mesh.elem_colors.empty()) {
        std::vector<uint8_t> cells;
        colours(a, num_cells_, cells);
        mesh.elem_colors.resize(kept_cells.size() * 4);
        for (size_t e = 0; e < kept_cells.size(); ++e)
          std::memcpy(&mesh.elem_colors[4 * e], &cells[4 * size_t(kept_cells[e])], 4);
      } else {
        drop("cell data", a);
      }
    }
  }
  if (!dropped.empty())
    report.messages.push_back(
        name_ + ": not kept: " + dropped +
        (num_dropped > 10 ? " and " + std::to_string(num_dropped - 10) + " more" : "") +
        " (kept: normals, texture coordinates, colours, gmsh:physical, gmsh:geometrical)");
  return mesh;
}

// The DataArrays of one file in WriteOptions' data format. Binary data is a UInt64 byte count
// and the values in this machine's order, or with zlib vtkZLibDataCompressor's layout: a header
// [blocks, block size, last block size, compressed size of each block] and the deflated blocks.
// Base64 encodes the header and the data apart, as VTK does; appended data is held until the
// XML is written, each array's tag naming its offset into it.
class VtuArrayWriter {
 public:
  VtuArrayWriter(TextWriter& w, VtuData data, bool zlib) : w_(w), data_(data), zlib_(zlib) {
#ifndef MESHSMOOTH_HAVE_ZLIB
    if (zlib) throw MeshError("VTU zlib compression asked for, and this build has no zlib");
#endif
  }

  template <typename T>
  void array(const char* type, const std::string& name, int components, const std::vector<T>& v) {
    w_ << "        <DataArray type=\"" << type << "\" Name=\"" << name << '"';
    if (components > 1) w_ << " NumberOfComponents=\"" << components << '"';
    if (data_ == VtuData::Ascii) {
      w_ << " format=\"ascii\">\n";
      for (size_t i = 0; i < v.size(); ++i) {
        if constexpr (std::is_same_v<T, uint8_t>)
          w_ << int(v[i]);
        else
          w_ << v[i];
        w_ << ((i + 1) % size_t(components) == 0 ? '\n' : ' ');
      }
      w_ << "        </DataArray>\n";
      return;
    }
    std::vector<uint8_t> header, body;
    block(reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(T), header, body);
    if (data_ == VtuData::Binary) {
      std::string text;
      encode(header, body, text);
      w_ << " format=\"binary\">\n          " << std::string_view(text)
         << "\n        </DataArray>\n";
      return;
    }
    w_ << " format=\"appended\" offset=\"" << uint64_t(appended_.size()) << "\"/>\n";
    if (data_ == VtuData::AppendedBase64) {
      encode(header, body, appended_);
    } else {
      appended_.append(header.begin(), header.end());
      appended_.append(body.begin(), body.end());
    }
  }

  /// The AppendedData element (after </UnstructuredGrid>), when there is one.
  void finish() {
    if (data_ != VtuData::AppendedRaw && data_ != VtuData::AppendedBase64) return;
    w_ << "  <AppendedData encoding=\"" << (data_ == VtuData::AppendedRaw ? "raw" : "base64")
       << "\">\n   _" << std::string_view(appended_) << "\n  </AppendedData>\n";
  }

 private:
  static void put_uint64(std::vector<uint8_t>& out, uint64_t v) {
    uint8_t b[8];
    std::memcpy(b, &v, 8);
    out.insert(out.end(), b, b + 8);
  }
  // The size header and data of `n` bytes at `p`.
  void block(const uint8_t* p, size_t n, std::vector<uint8_t>& header,
             std::vector<uint8_t>& body) const {
    if (!zlib_) {
      put_uint64(header, n);
      body.assign(p, p + n);
      return;
    }
#ifdef MESHSMOOTH_HAVE_ZLIB
    const size_t blocks = (n + kBlockBytes - 1) / kBlockBytes;
    put_uint64(header, blocks);
    put_uint64(header, kBlockBytes);
    put_uint64(header, blocks == 0 ? 0 : n - (blocks - 1) * kBlockBytes);
    for (size_t b = 0; b < blocks; ++b) {
      const size_t size = std::min(kBlockBytes, n - b * kBlockBytes);
      uLongf packed = compressBound(uLong(size));
      const size_t at = body.size();
      body.resize(at + packed);
      if (compress(body.data() + at, &packed, p + b * kBlockBytes, uLong(size)) != Z_OK)
        throw MeshError("VTU: zlib failed to compress a block");
      body.resize(at + packed);
      put_uint64(header, packed);
    }
#endif
  }
  void encode(const std::vector<uint8_t>& header, const std::vector<uint8_t>& body,
              std::string& out) const {
    if (zlib_) {
      encode_base64(header.data(), header.size(), out);
      encode_base64(body.data(), body.size(), out);
    } else {  // one stream, as VTK writes uncompressed data
      std::vector<uint8_t> both = header;
      both.insert(both.end(), body.begin(), body.end());
      encode_base64(both.data(), both.size(), out);
    }
  }

  static constexpr size_t kBlockBytes = 32768;  // vtkZLibDataCompressor's default block size
  TextWriter& w_;
  const VtuData data_;
  const bool zlib_;
  std::string appended_;
};

// `text` as an XML attribute value.
std::string xml_attribute(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

}  // namespace

Mesh parse_vtu(std::string_view data, const std::string& name, ReadReport& report) {
  return VtuReader(data, name).read(report);
}

void write_vtu(const Mesh& mesh, std::ostream& out, const WriteOptions& options) {
  check_quality_size(mesh, options);
  const VtuData data =
      options.vtu_data == VtuData::Ascii && options.binary ? VtuData::Binary : options.vtu_data;
  const bool zlib = options.vtu_zlib && data != VtuData::Ascii;
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  TextWriter w(out);
  VtuArrayWriter arrays(w, data, zlib);
  w << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\""
    << (host_is_big_endian() ? "BigEndian" : "LittleEndian") << "\" header_type=\"UInt64\""
    << (zlib ? " compressor=\"vtkZLibDataCompressor\"" : "")
    << ">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << uint64_t(nn)
    << "\" NumberOfCells=\"" << uint64_t(ne) << "\">\n";
  if (!mesh.node_normals.empty() || !mesh.node_uvs.empty() || !mesh.node_colors.empty()) {
    w << "      <PointData";
    if (!mesh.node_normals.empty()) w << " Normals=\"Normals\"";
    if (!mesh.node_uvs.empty()) w << " TCoords=\"TCoords\"";
    w << ">\n";
    if (!mesh.node_normals.empty()) {
      std::vector<double> v;
      v.reserve(3 * nn);
      for (const Vec3& n : mesh.node_normals) v.insert(v.end(), {n.x, n.y, n.z});
      arrays.array("Float64", "Normals", 3, v);
    }
    if (!mesh.node_uvs.empty()) {
      std::vector<double> v;
      v.reserve(2 * nn);
      for (const Vec2& t : mesh.node_uvs) v.insert(v.end(), {t.x, t.y});
      arrays.array("Float64", "TCoords", 2, v);
    }
    if (!mesh.node_colors.empty()) arrays.array("UInt8", "colors", 4, mesh.node_colors);
    w << "      </PointData>\n";
  }
  const bool quality = !options.element_quality.empty();
  if (quality || !mesh.elem_physical.empty() || !mesh.elem_entity.empty() ||
      !mesh.elem_colors.empty()) {
    const std::string qname = xml_attribute(header_token(options.quality_name));
    w << "      <CellData";
    if (quality) w << " Scalars=\"" << std::string_view(qname) << '"';
    w << ">\n";
    if (quality) arrays.array("Float64", qname, 1, options.element_quality);
    if (!mesh.elem_physical.empty()) arrays.array("Int64", "gmsh:physical", 1, mesh.elem_physical);
    if (!mesh.elem_entity.empty()) arrays.array("Int64", "gmsh:geometrical", 1, mesh.elem_entity);
    if (!mesh.elem_colors.empty()) arrays.array("UInt8", "face_colors", 4, mesh.elem_colors);
    w << "      </CellData>\n";
  }
  {
    std::vector<double> xyz;
    xyz.reserve(3 * nn);
    for (const Vec3& p : mesh.points) xyz.insert(xyz.end(), {p.x, p.y, p.z});
    w << "      <Points>\n";
    arrays.array("Float64", "Points", 3, xyz);
    w << "      </Points>\n";
  }
  std::vector<int64_t> connectivity(mesh.elem_nodes.begin(), mesh.elem_nodes.end());
  std::vector<int64_t> offsets(mesh.elem_offsets.begin() + 1, mesh.elem_offsets.end());
  std::vector<uint8_t> types(ne);
  for (size_t e = 0; e < ne; ++e) {
    const int n = mesh.element_size(e);
    types[e] = n == 3 ? 5 : n == 4 ? 9 : 7;  // VTK_TRIANGLE, VTK_QUAD, VTK_POLYGON
  }
  w << "      <Cells>\n";
  arrays.array("Int64", "connectivity", 1, connectivity);
  arrays.array("Int64", "offsets", 1, offsets);
  arrays.array("UInt8", "types", 1, types);
  w << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  arrays.finish();
  w << "</VTKFile>\n";
}

}  // namespace meshsmooth
