// VTU (VTK XML UnstructuredGrid): round trips in both encodings with every attribute and the
// Gmsh tags, the data layouts VTK and ParaView write (inline base64 with either header padding,
// appended raw and base64, big-endian, zlib blocks), cells that are skipped or refused, and
// located errors for broken files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/io/detail/base64.h"
#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"
#include "core/io/detail/xml_scanner.h"
#include "core/mesh/material_interface.h"
#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

Mesh parse(const std::string& text, ReadReport* report = nullptr) {
  ReadReport local;
  return parse_vtu(text, "t.vtu", report ? *report : local);
}

std::string written(const Mesh& m, const WriteOptions& o) {
  std::ostringstream out;
  write_vtu(m, out, o);
  return out.str();
}

std::string vtu_error(const std::string& text) {
  try {
    parse(text);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_identical(const Mesh& a, const Mesh& b, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  EXPECT_EQ(a.elem_offsets, b.elem_offsets);
  EXPECT_EQ(a.elem_nodes, b.elem_nodes);
  size_t off = 0;
  for (size_t i = 0; i < a.num_nodes(); ++i)
    off += !same_bits(a.points[i].x, b.points[i].x) + !same_bits(a.points[i].y, b.points[i].y) +
           !same_bits(a.points[i].z, b.points[i].z);
  EXPECT_EQ(off, 0u);
  ASSERT_EQ(a.node_normals.size(), b.node_normals.size());
  for (size_t i = 0; i < a.node_normals.size(); ++i)
    off += !same_bits(a.node_normals[i].x, b.node_normals[i].x) +
           !same_bits(a.node_normals[i].z, b.node_normals[i].z);
  ASSERT_EQ(a.node_uvs.size(), b.node_uvs.size());
  for (size_t i = 0; i < a.node_uvs.size(); ++i)
    off +=
        !same_bits(a.node_uvs[i].x, b.node_uvs[i].x) + !same_bits(a.node_uvs[i].y, b.node_uvs[i].y);
  EXPECT_EQ(off, 0u);
  EXPECT_EQ(a.node_colors, b.node_colors);
  EXPECT_EQ(a.elem_colors, b.elem_colors);
  EXPECT_EQ(a.elem_physical, b.elem_physical);
  EXPECT_EQ(a.elem_entity, b.elem_entity);
}

// The bent surface with every attribute VTU keeps, and Gmsh tags on its elements.
Mesh attributed_surface() {
  Mesh m = bent_surface();
  for (size_t i = 0; i < m.num_nodes(); ++i) {
    m.node_normals.push_back({awkward(0.1, int(i)), -awkward(0.2, int(i)), 1.0 / (double(i) + 3)});
    m.node_uvs.push_back({awkward(double(i), 1) / 7, awkward(-double(i), 2) / 11});
    for (int c = 0; c < 4; ++c) m.node_colors.push_back(uint8_t((37 * i + 61 * size_t(c)) % 256));
  }
  for (size_t e = 0; e < m.num_elements(); ++e) {
    for (int c = 0; c < 4; ++c) m.elem_colors.push_back(uint8_t((91 * e + 17 * size_t(c)) % 256));
    m.elem_physical.push_back(e % 3 == 0 ? 7 : 1000000000007);
    m.elem_entity.push_back(-int64_t(e));
  }
  return m;
}

// Values as the bytes of a VTU binary array: little- or big-endian.
template <typename T>
std::vector<uint8_t> bytes_of(const std::vector<T>& v, bool big_endian) {
  std::vector<uint8_t> b(v.size() * sizeof(T));
  if (!b.empty()) std::memcpy(b.data(), v.data(), b.size());
  if (big_endian)
    for (size_t i = 0; i < b.size(); i += sizeof(T))
      std::reverse(b.begin() + i, b.begin() + i + sizeof(T));
  return b;
}

std::vector<uint8_t> uint_bytes(uint64_t v, int n, bool big_endian) {
  std::vector<uint8_t> b(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) b[size_t(big_endian ? n - 1 - i : i)] = uint8_t(v >> (8 * i));
  return b;
}

std::string b64(const std::vector<uint8_t>& b) {
  std::string s;
  encode_base64(b.data(), b.size(), s);
  return s;
}

// A zlib stream of `data` in one stored (uncompressed) deflate block: RFC 1950/1951 by hand, so
// the test needs no zlib of its own.
std::vector<uint8_t> zlib_stored(const std::vector<uint8_t>& data) {
  const size_t n = data.size();  // one stored block holds at most 65535 bytes
  std::vector<uint8_t> z(7 + n + 4);
  const uint8_t head[7] = {
      0x78, 0x01, 0x01, uint8_t(n), uint8_t(n >> 8), uint8_t(~n), uint8_t(~n >> 8)};
  std::memcpy(z.data(), head, 7);
  uint32_t a = 1, b = 0;
  for (size_t i = 0; i < n; ++i) {
    z[7 + i] = data[i];
    a = (a + data[i]) % 65521, b = (b + a) % 65521;
  }
  const uint32_t adler = b << 16 | a;
  for (int k = 0; k < 4; ++k) z[7 + n + size_t(k)] = uint8_t(adler >> (24 - 8 * k));
  return z;
}

// Two unit quads side by side (6 points), as every layout below encodes them.
const std::vector<double> kXyz = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2.5, 1, 0};
const std::vector<int64_t> kConn = {0, 1, 4, 3, 1, 2, 5, 4};
const std::vector<int64_t> kOffsets = {4, 8};
const std::vector<uint8_t> kTypes = {9, 9};

enum class Layout { InlineOneStream, InlineHeaderApart, AppendedRaw, AppendedBase64, Zlib };

// The two quads in `layout`, points as Float32 (exact here), indices as Int32, `header` bytes of
// size header, in either byte order.
std::string two_quads(Layout layout, int header, bool big_endian) {
  const std::vector<float> xyz(kXyz.begin(), kXyz.end());
  const std::vector<int32_t> conn(kConn.begin(), kConn.end()),
      offsets(kOffsets.begin(), kOffsets.end());
  const std::vector<std::vector<uint8_t>> data = {
      bytes_of(xyz, big_endian), bytes_of(conn, big_endian), bytes_of(offsets, big_endian), kTypes};
  const char* names[] = {"Points", "connectivity", "offsets", "types"};
  const char* types[] = {"Float32", "Int32", "Int32", "UInt8"};
  std::string arrays[4], appended;
  for (int k = 0; k < 4; ++k) {
    std::vector<uint8_t> head, body = data[size_t(k)];
    if (layout == Layout::Zlib) {
      body = zlib_stored(data[size_t(k)]);
      for (uint64_t v : {uint64_t(1), uint64_t(data[size_t(k)].size()),
                         uint64_t(data[size_t(k)].size()), uint64_t(body.size())}) {
        const std::vector<uint8_t> b = uint_bytes(v, header, big_endian);
        head.insert(head.end(), b.begin(), b.end());
      }
    } else {
      head = uint_bytes(body.size(), header, big_endian);
    }
    std::vector<uint8_t> both = head;
    both.insert(both.end(), body.begin(), body.end());
    std::string attrs = std::string("type=\"") + types[k] + "\" Name=\"" + names[k] + "\"" +
                        (k == 0 ? " NumberOfComponents=\"3\"" : "");
    if (layout == Layout::AppendedRaw || layout == Layout::AppendedBase64) {
      attrs += " format=\"appended\" offset=\"" + std::to_string(appended.size()) + "\"";
      appended += layout == Layout::AppendedRaw ? std::string(both.begin(), both.end())
                                                : b64(head) + b64(body);
      arrays[k] = "<DataArray " + attrs + "/>\n";
    } else {
      const std::string text =
          layout == Layout::InlineOneStream ? b64(both) : b64(head) + b64(body);
      // ParaView puts an <InformationKey> child before the values of some arrays.
      arrays[k] = "<DataArray " + attrs + " format=\"binary\">" +
                  (k == 0 ? "<InformationKey name=\"L2_NORM_RANGE\"><Value "
                            "index=\"0\">1</Value></InformationKey>\n"
                          : "") +
                  "\n   " + text + "\n</DataArray>\n";
    }
  }
  std::string t =
      "<?xml version=\"1.0\"?>\n<!-- written by hand -->\n<VTKFile type=\"UnstructuredGrid\" "
      "version=\"1.0\" byte_order=\"" +
      std::string(big_endian ? "BigEndian" : "LittleEndian") + "\" header_type=\"" +
      (header == 8 ? "UInt64" : "UInt32") + "\"" +
      (layout == Layout::Zlib ? " compressor=\"vtkZLibDataCompressor\"" : "") +
      ">\n<UnstructuredGrid>\n<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" "
      "NumberOfTuples=\"1\" format=\"ascii\">0.5</DataArray></FieldData>\n"
      "<Piece NumberOfPoints=\"6\" NumberOfCells=\"2\">\n<Points>\n" +
      arrays[0] + "</Points>\n<Cells>\n" + arrays[1] + arrays[2] + arrays[3] +
      "</Cells>\n</Piece>\n</UnstructuredGrid>\n";
  if (!appended.empty())
    t += std::string("<AppendedData encoding=\"") +
         (layout == Layout::AppendedRaw ? "raw" : "base64") + "\">\n   _" + appended +
         "\n</AppendedData>\n";
  return t + "</VTKFile>\n";
}

Mesh expected_two_quads() {
  Mesh m;
  for (size_t i = 0; i < 6; ++i)
    m.points.push_back({kXyz[3 * i], kXyz[3 * i + 1], kXyz[3 * i + 2]});
  m.add_element({0, 1, 4, 3});
  m.add_element({1, 2, 5, 4});
  return m;
}

// A minimal ASCII file around `cells` (connectivity, offsets, types and cell data given as text).
std::string ascii_file(const std::string& points, size_t np, size_t nc, const std::string& cells,
                       const std::string& cell_data = "") {
  return "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"" +
         std::to_string(np) + "\" NumberOfCells=\"" + std::to_string(nc) + "\">\n" + cell_data +
         "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n" +
         points + "\n</DataArray>\n</Points>\n<Cells>\n" + cells +
         "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

std::string ascii_cells(const std::string& conn, const std::string& offsets,
                        const std::string& types) {
  return "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" + conn +
         "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offsets +
         "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + types +
         "</DataArray>\n";
}

const std::string kSquarePoints = "0 0 0  1 0 0  1 1 0  0 1 0";

}  // namespace

TEST(IoVtu, RoundTripsInBothEncodingsKeepCoordinatesAttributesAndTags) {
  for (bool binary : {false, true}) {
    WriteOptions o;
    o.binary = binary;
    const std::string enc = binary ? " binary" : " ascii";
    expect_identical(parse(written(quad_grid(3, 2), o)), quad_grid(3, 2), "quads" + enc);
    expect_identical(parse(written(mixed_polygons(), o)), mixed_polygons(), "polygons" + enc);
    expect_identical(parse(written(attributed_surface(), o)), attributed_surface(),
                     "attributes" + enc);
  }
}

TEST(IoVtu, ThroughFilesAndExtensionAsEveryOtherFormat) {
  TempDir dir;
  const Mesh m = attributed_surface();
  for (bool binary : {false, true}) {
    WriteOptions o;
    o.binary = binary;
    write_mesh(m, dir.file("s.vtu"), o);
    ReadReport report;
    Mesh back = read_mesh(dir.file("s.vtu"), &report);
    EXPECT_EQ(report.format, "vtu");
    expect_identical(back, m, binary ? "binary file" : "ascii file");
  }
  EXPECT_TRUE(has_binary_encoding("vtu"));
  EXPECT_NE(std::find(supported_extensions().begin(), supported_extensions().end(), "vtu"),
            supported_extensions().end());
}

TEST(IoVtu, EveryDataFormatAndCompressionRoundTripsAndIsReportedAsRead) {
  // A 50 x 50 grid's arrays run over several 32 KiB zlib blocks (points: 62 KB, connectivity 80
  // KB).
  const Mesh grid = quad_grid(50, 50), surface = attributed_surface();
  for (VtuData data :
       {VtuData::Ascii, VtuData::Binary, VtuData::AppendedRaw, VtuData::AppendedBase64})
    for (bool zlib : {false, true}) {
      if (zlib && (data == VtuData::Ascii || !vtu_reads_compressed())) continue;
      const std::string what = "data format " + std::to_string(int(data)) + (zlib ? " zlib" : "");
      WriteOptions o;
      o.vtu_data = data;
      o.vtu_zlib = zlib;
      for (const Mesh* m : {&grid, &surface}) {
        ReadReport report;
        expect_identical(parse(written(*m, o), &report), *m, what);
        EXPECT_EQ(report.vtu_data, data) << what;
        EXPECT_EQ(report.vtu_zlib, zlib) << what;
      }
      if (zlib) {  // the connectivity of a regular grid deflates well: compression took place
        WriteOptions plain = o;
        plain.vtu_zlib = false;
        EXPECT_LT(written(grid, o).size(), written(grid, plain).size() * 3 / 4) << what;
      }
    }
}

TEST(IoVtu, QualityIsTheActiveCellScalarWithEveryValue) {
  const Mesh m = quad_grid(3, 2);
  for (bool binary : {false, true}) {
    WriteOptions o;
    o.binary = binary;
    o.quality_name = "min angle<&>";
    for (size_t e = 0; e < m.num_elements(); ++e)
      o.element_quality.push_back(awkward(-0.5, int(e)));
    const std::string text = written(m, o);
    // Read the file as XML: the CellData names the array as its Scalars, and the array holds the
    // qualities bit for bit.
    const std::string name = "t.vtu";
    XmlScanner xml(text, name);
    std::string scalars;
    std::vector<double> values;
    for (XmlEvent ev = xml.next(); ev.kind != XmlEvent::Eof; ev = xml.next()) {
      if (ev.kind == XmlEvent::Start && ev.name == "CellData" && ev.attribute("Scalars"))
        scalars = *ev.attribute("Scalars");
      if (ev.kind != XmlEvent::Start || ev.name != "DataArray" || !ev.attribute("Name") ||
          *ev.attribute("Name") != scalars || scalars.empty())
        continue;
      EXPECT_EQ(*ev.attribute("type"), "Float64");
      const std::string_view body = xml.next().text;
      if (binary) {
        std::vector<uint8_t> bytes;
        EXPECT_EQ(decode_base64(body, bytes), std::string_view::npos);
        ASSERT_EQ(bytes.size(), 8 + 8 * m.num_elements());
        values.resize(m.num_elements());
        std::memcpy(values.data(), bytes.data() + 8, 8 * values.size());
      } else {
        TextScanner sc(body, name);
        for (size_t e = 0; e < m.num_elements(); ++e) values.push_back(sc.real("quality"));
      }
    }
    EXPECT_EQ(scalars, "min_angle<&>");  // blanks become '_', the markup characters escaped
    EXPECT_EQ(values, o.element_quality);
  }
}

TEST(IoVtu, ReadsEveryDataLayoutVtkWrites) {
  const Mesh want = expected_two_quads();
  for (Layout layout : {Layout::InlineOneStream, Layout::InlineHeaderApart, Layout::AppendedRaw,
                        Layout::AppendedBase64, Layout::Zlib})
    for (int header : {4, 8})
      for (bool big : {false, true}) {
        if (layout == Layout::Zlib && !vtu_reads_compressed()) continue;
        const std::string what = "layout " + std::to_string(int(layout)) + " header " +
                                 std::to_string(header) + (big ? " big-endian" : " little-endian");
        expect_identical(parse(two_quads(layout, header, big)), want, what);
      }
}

TEST(IoVtu, CompressedFilesNeedZlibAndSaySoWithout) {
  const std::string text = two_quads(Layout::Zlib, 8, false);
  if (vtu_reads_compressed()) {
    // A block that does not inflate to its stated size is named, with the array's line.
    std::string broken = text;
    const size_t at = broken.find("connectivity");
    const size_t body = broken.find('\n', broken.find('>', at)) + 4;
    // Past the 44 characters of the header: inside the deflate data, so its checksum fails.
    broken[body + 54] = broken[body + 54] == 'A' ? 'B' : 'A';
    const std::string msg = vtu_error(broken);
    EXPECT_NE(msg.find("t.vtu:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("connectivity"), std::string::npos) << msg;
  } else {
    EXPECT_NE(vtu_error(text).find("this build has no zlib"), std::string::npos);
  }
}

TEST(IoVtu, SkippedCellsAreCountedAndCellDataFollowsTheKeptOnes) {
  // A line (type 3) between two triangles: the physical tags of the triangles survive, in order.
  const std::string text = ascii_file(
      kSquarePoints, 4, 3, ascii_cells("0 1 2  0 1  0 2 3", "3 5 8", "5 3 5"),
      "<CellData>\n<DataArray type=\"Int32\" Name=\"gmsh:physical\">11 12 13</DataArray>\n"
      "<DataArray type=\"Float64\" Name=\"temperature\">1 2 3</DataArray>\n</CellData>\n");
  ReadReport report;
  const Mesh m = parse(text, &report);
  EXPECT_EQ(m.num_elements(), 2u);
  EXPECT_EQ(report.skipped_elements, 1u);
  EXPECT_EQ(m.elem_physical, (std::vector<int64_t>{11, 13}));
  // The array it does not keep is named, not dropped silently.
  bool named = false;
  for (const std::string& msg : report.messages)
    named |= msg.find("'temperature'") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST(IoVtu, ManyArraysNotKeptAreNamedUpToTenThenCounted) {
  std::string arrays;
  for (int k = 0; k < 12; ++k)
    arrays +=
        "<DataArray type=\"Float64\" Name=\"field" + std::to_string(k) + "\">1 2</DataArray>\n";
  ReadReport report;
  parse(ascii_file(kSquarePoints, 4, 2, ascii_cells("0 1 2 0 2 3", "3 6", "5 5"),
                   "<CellData>\n" + arrays + "</CellData>\n"),
        &report);
  ASSERT_EQ(report.messages.size(), 1u);
  const std::string& msg = report.messages[0];
  EXPECT_NE(msg.find("cell data 'field9' and 2 more"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("field10"), std::string::npos) << msg;
}

TEST(IoVtu, VolumeCellsAreRefusedAsTheLegacyReaderRefusesThem) {
  const std::string tet =
      ascii_file(kSquarePoints + " 0 0 1", 5, 2, ascii_cells("0 1 2  0 1 2 4", "3 7", "5 10"));
  const std::string msg = vtu_error(tet);
  EXPECT_NE(msg.find("has 1 3-D cells: a volume mesh"), std::string::npos) << msg;
}

TEST(IoVtu, MaterialInterfacesSurviveTheTripFromMsh) {
  const std::string root = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/good/";
  TempDir dir;
  Mesh msh = read_mesh(root + "two-material-gmsh41.msh");
  ASSERT_FALSE(msh.elem_physical.empty());
  write_mesh(msh, dir.file("t.vtu"));
  Mesh vtu = read_mesh(dir.file("t.vtu"));
  EXPECT_EQ(vtu.elem_physical, msh.elem_physical);
  EXPECT_EQ(vtu.elem_entity, msh.elem_entity);
  const std::vector<uint8_t> interface = material_interface_nodes(vtu);
  EXPECT_EQ(interface, material_interface_nodes(msh));
  EXPECT_GT(std::count(interface.begin(), interface.end(), 1), 3);
}

TEST(IoVtu, MalformedFilesGiveOneLocatedError) {
  const std::string good =
      ascii_file(kSquarePoints, 4, 2, ascii_cells("0 1 2 0 2 3", "3 6", "5 5"));
  ASSERT_EQ(vtu_error(good), "");
  struct Case {
    std::string text, message;
    long long line;  // 0: the message needs no line
  };
  auto edit = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::string two_quads_raw = two_quads(Layout::AppendedRaw, 8, false);
  const std::vector<Case> cases = {
      {"", "empty file", 0},
      {"<?xml version=\"1.0\"?>\n<svg/>", "not a VTK XML file", 2},
      {edit("UnstructuredGrid\">", "PolyData\">"), "VTKFile type 'PolyData' is not supported", 1},
      {edit("<VTKFile ", "<VTKFile compressor=\"vtkLZ4DataCompressor\" "), "vtkLZ4DataCompressor",
       1},
      {edit("NumberOfPoints=\"4\"", "NumberOfPoints=\"five\""), "NumberOfPoints", 3},
      {edit("NumberOfCells=\"2\"", "NumberOfCells=\"10000000000000\""), "more than the", 3},
      {edit("0 1 2 0 2 3", "0 1 2 0 2 7"), "point index 7 out of range", 10},
      {edit("0 1 2 0 2 3", "0 1 2 0 2 x"), "expected an integer, found 'x'", 10},
      {edit("0 0 0  1 0 0", "0 0 0  1e999 0 0"), "out of the range of a double", 6},
      {edit("0 0 0  1 0 0", "0 0 0  nan 0 0"), "non-finite value 'nan'", 6},
      {edit("3 6", "3 16"), "", 10},
      {edit("5 5", "5 9"), "of type 9 has 3 nodes", 12},
      {edit("</Cells>", "</Points>"), "does not close <Cells>", 13},
      {edit("format=\"ascii\">\n0 0", "format=\"binary\">\n0.0 0"), "not base64", 6},
      {edit("</Piece>", "</Piece><Piece NumberOfPoints=\"0\" NumberOfCells=\"0\"/>"),
       "second Piece", 14},
      {edit("</VTKFile>", ""), "file ends inside <VTKFile>", 0},
      {two_quads_raw.substr(0, two_quads_raw.find("\n   _") + 30) +
           "\n</AppendedData>\n</VTKFile>\n",
       "bytes", 0},
      {edit("format=\"ascii\">\n0 0", "format=\"appended\" offset=\"0\">\n0 0"), "appended", 5},
  };
  for (const Case& c : cases) {
    const std::string msg = vtu_error(c.text);
    SCOPED_TRACE(c.text.substr(0, 200));
    EXPECT_FALSE(msg.empty());
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind("t.vtu:", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.message), std::string::npos) << msg;
    if (c.line > 0) {
      EXPECT_EQ(msg.rfind("t.vtu:" + std::to_string(c.line) + ": ", 0), 0u) << msg;
    }
  }
}

TEST(IoVtu, Base64DecodesConcatenatedPaddedStreams) {
  for (size_t n = 0; n < 8; ++n)
    for (size_t m = 0; m < 8; ++m) {
      // Two streams of n and m bytes, written one after the other.
      std::vector<uint8_t> both(n + m);
      for (size_t i = 0; i < n + m; ++i) both[i] = uint8_t(i < n ? 31 * i + 200 : 17 * i + 3);
      std::string text;
      encode_base64(both.data(), n, text);
      text += "\n  ";
      encode_base64(both.data() + n, m, text);
      std::vector<uint8_t> out;
      EXPECT_EQ(decode_base64(text, out), std::string_view::npos);
      EXPECT_EQ(out, both) << n << " " << m;
    }
  std::vector<uint8_t> out;
  EXPECT_EQ(decode_base64("AAAA*AAA", out), 4u);
  EXPECT_EQ(decode_base64("A=AA", out), 0u);
  EXPECT_EQ(decode_base64("AB=C", out), 0u);
}
