// Legacy VTK, ASCII. Read: DATASET POLYDATA (POLYGONS; VERTICES, LINES and TRIANGLE_STRIPS are
// skipped and counted) and DATASET UNSTRUCTURED_GRID (cell types 5 triangle, 9 quad, 7 polygon;
// points and lines are skipped and counted; a grid with 3-D cells is refused with VolumeMeshError,
// as smoothing its skin would silently drop its volume; the volume read, parse_vtk_volume, takes
// its linear cells 10, 12, 13 and 14), in the classic cell layout ("n i0 i1 ...") and in the 5.1
// layout (OFFSETS + CONNECTIVITY). Attributes kept from POINT_DATA: NORMALS, TEXTURE_COORDINATES
// and COLOR_SCALARS (node normals, UVs, colours); from CELL_DATA: COLOR_SCALARS (element colours,
// when every cell of the file is an element of the mesh); SCALARS, VECTORS, TENSORS and FIELD
// arrays are skipped by their counts; reading stops quietly at anything else (METADATA,
// LOOKUP_TABLE data, ...). Written: version 3.0 POLYDATA with POLYGONS (readable by every VTK and
// ParaView), the element quality as CELL_DATA SCALARS <name> double with LOOKUP_TABLE default so
// ParaView can colour by it, and the kept attributes.
#include <cmath>

#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"
#include "core/io/detail/text_writer.h"
#include "core/volume/detail/volume_formats.h"

namespace meshsmooth {

namespace {

// VTK's 3-D cell types (vtkCellType.h): linear, quadratic, Lagrange and Bezier volumes.
bool is_volume_cell(int64_t type) {
  return (type >= 10 && type <= 16) || (type >= 24 && type <= 27) || type == 29 || type == 32 ||
         type == 33 || type == 42 || (type >= 71 && type <= 74) || (type >= 78 && type <= 81);
}

// Cells as CSR (offsets + connectivity), however the file lays them out.
struct VtkCells {
  std::vector<uint64_t> offsets{0};
  std::vector<uint32_t> nodes;
  std::vector<long long> lines;  // classic layout: line of each cell, for messages
};

uint32_t node_index(TextScanner& sc, size_t num_nodes, const char* what) {
  int64_t i = sc.integer(what);
  if (i < 0 || uint64_t(i) >= num_nodes)
    throw sc.error(std::string(what) + " " + std::to_string(i) + " out of range (" +
                   std::to_string(num_nodes) + " points)");
  return uint32_t(i);
}

// One linear 3-D cell of the volume read, in Gmsh order; other 3-D types are refused by name.
void add_volume_cell(VolumeMesh& volume, const VtkCells& cells, size_t i, int64_t type,
                     const TextScanner& sc) {
  const std::optional<CellType> t = vtk_cell_type(type);
  if (!t)
    throw sc.error("cell " + std::to_string(i) + ": VTK type " + std::to_string(type) +
                   " is not a linear tetrahedron, hexahedron, wedge or pyramid");
  const uint64_t k = cells.offsets[i + 1] - cells.offsets[i];
  if (k != uint64_t(cell_type_nodes(*t)))
    throw sc.error("cell " + std::to_string(i) + " of type " + std::to_string(type) + " has " +
                   std::to_string(k) + " nodes");
  const int* order = vtk_node_order(*t);
  uint32_t nodes[8];
  for (uint64_t j = 0; j < k; ++j) nodes[j] = cells.nodes[cells.offsets[i] + uint64_t(order[j])];
  volume.add_cell(*t, nodes);
}

// "KEYWORD n size" already read up to n; reads the cells in either layout.
VtkCells read_cells(TextScanner& sc, size_t num_nodes, const char* keyword) {
  VtkCells c;
  const int64_t n = sc.integer("cell count");
  const int64_t size = sc.integer("cell list size");
  if (n < 0 || size < 0) throw sc.error(std::string(keyword) + ": negative count");
  if (uint64_t(size) > sc.bytes_left() / 2 || uint64_t(n) > sc.bytes_left() / 2)
    throw sc.error(std::string(keyword) + " claims " + std::to_string(n) + " cells of " +
                   std::to_string(size) + " values, more than the " +
                   std::to_string(sc.bytes_left()) + " bytes left can hold");
  sc.skip_line();
  if (n == 0 && size == 0) return c;  // classic layout, no cells
  if (!sc.skip_blank_lines()) throw sc.error(std::string("file ends inside ") + keyword);
  std::string_view peek = sc.line_token();
  if (peek == "OFFSETS") {
    // VTK 5.1: n is the number of offsets (cells + 1), size the connectivity length.
    sc.skip_line();
    if (n == 0) throw sc.error("OFFSETS needs at least one entry");
    c.offsets.resize(size_t(n));
    for (int64_t i = 0; i < n; ++i) {
      int64_t o = sc.integer("cell offset");
      if (o < 0 || o > size || (i > 0 && uint64_t(o) < c.offsets[size_t(i) - 1]) ||
          (i == 0 && o != 0))
        throw sc.error("cell offset " + std::to_string(o) + " out of order or range");
      c.offsets[size_t(i)] = uint64_t(o);
    }
    if (c.offsets.back() != uint64_t(size))
      throw sc.error("last offset " + std::to_string(c.offsets.back()) +
                     " differs from the connectivity size " + std::to_string(size));
    std::string_view kw = sc.next_token();
    if (kw != "CONNECTIVITY") throw sc.error("expected CONNECTIVITY, found " + quote_token(kw));
    sc.skip_line();
    c.nodes.resize(size_t(size));
    for (int64_t i = 0; i < size; ++i)
      c.nodes[size_t(i)] = node_index(sc, num_nodes, "point index");
    return c;
  }
  // Classic: n lines "k i0 ... ik-1", size = total number of values including the k's.
  c.offsets.reserve(size_t(n) + 1);
  c.nodes.reserve(size_t(size));
  for (int64_t i = 0; i < n; ++i) {
    int64_t k;
    if (i == 0) {
      if (!parse_int64(peek, k))
        throw sc.error("expected the node count of a cell, found " + quote_token(peek));
    } else {
      k = sc.integer("node count of a cell");
    }
    const int64_t used = int64_t(c.nodes.size() + c.offsets.size() - 1);  // values read so far
    if (k < 0 || used + 1 + k > size)
      throw sc.error("cell " + std::to_string(i) + " has " + std::to_string(k) +
                     " nodes, more than the declared list size allows");
    c.lines.push_back(sc.line());
    for (int64_t j = 0; j < k; ++j) c.nodes.push_back(node_index(sc, num_nodes, "point index"));
    c.offsets.push_back(c.nodes.size());
  }
  if (c.nodes.size() + size_t(n) != uint64_t(size))
    throw sc.error(std::string(keyword) + ": list size " + std::to_string(size) +
                   " does not match the cells read (" + std::to_string(c.nodes.size() + size_t(n)) +
                   ")");
  return c;
}

void add_cell(Mesh& mesh, const VtkCells& c, size_t i, const std::string& name) {
  const uint64_t n = c.offsets[i + 1] - c.offsets[i];
  add_checked_face(mesh, c.nodes.data() + c.offsets[i], int64_t(n), mesh.num_nodes(), name,
                   i < c.lines.size() ? c.lines[i] : 0);
}

// A value of an attribute array: any number, NaN included (a normal is no coordinate).
double attribute_value(TextScanner& sc, const char* what) {
  const std::string_view tok = sc.next_token();
  double v;
  if (tok.empty()) throw sc.error(std::string("file ends inside ") + what);
  if (!parse_double(tok, v))
    throw sc.error(std::string("expected a number in ") + what + ", found " + quote_token(tok));
  return v;
}

// Skips `count` values of an attribute array, after checking the file could hold them.
void skip_values(TextScanner& sc, uint64_t count, const char* what) {
  if (count > sc.bytes_left() / 2)
    throw sc.error(std::string(what) + " claims " + std::to_string(count) +
                   " values, more than the " + std::to_string(sc.bytes_left()) +
                   " bytes left can hold");
  for (uint64_t k = 0; k < count; ++k) attribute_value(sc, what);
}

// RGBA bytes from `n` (3 or 4) COLOR_SCALARS values in 0..1 per item.
void read_colours(TextScanner& sc, size_t items, int64_t n, std::vector<uint8_t>& out) {
  if (n != 3 && n != 4)
    throw sc.error("COLOR_SCALARS with " + std::to_string(n) +
                   " values per item (3 or 4 are kept)");
  if (uint64_t(items) * uint64_t(n) > sc.bytes_left() / 2)
    throw sc.error("COLOR_SCALARS claims more values than the file holds");
  out.assign(4 * items, 255);
  for (size_t i = 0; i < items; ++i)
    for (int64_t c = 0; c < n; ++c) {
      const std::string_view tok = sc.next_token();
      double v;
      if (!parse_double(tok, v) || !(v >= 0 && v <= 1))
        throw sc.error("COLOR_SCALARS value " + quote_token(tok) + " is not a number in 0..1");
      out[4 * i + size_t(c)] = uint8_t(std::lround(v * 255));
    }
}

// The POINT_DATA / CELL_DATA sections from the one just named by `kw` to the end: the kept
// attributes into `mesh`, the others skipped. Cell attributes are kept only when
// `cells_are_elements` (no skipped cells, so cell i is element i).
void read_attributes(TextScanner& sc, std::string_view kw, bool cells_are_elements, Mesh& mesh) {
  bool point_data = true;
  uint64_t items = 0;
  for (; !kw.empty(); kw = sc.next_token()) {
    if (kw == "POINT_DATA" || kw == "CELL_DATA") {
      point_data = kw == "POINT_DATA";
      items = sc.count("attribute count", 2);  // bounded: no product below can overflow
      continue;
    }
    const bool for_nodes = point_data && items == mesh.num_nodes();
    const bool for_elements = !point_data && cells_are_elements && items == mesh.num_elements();
    if (kw == "NORMALS" || kw == "VECTORS") {
      sc.next_token(), sc.next_token();  // name, type
      if (kw == "NORMALS" && for_nodes) {
        mesh.node_normals.resize(items);
        if (3 * items > sc.bytes_left() / 2)
          throw sc.error("NORMALS claims more than the file holds");
        for (Vec3& n : mesh.node_normals) {
          n.x = attribute_value(sc, "NORMALS");
          n.y = attribute_value(sc, "NORMALS");
          n.z = attribute_value(sc, "NORMALS");
        }
      } else {
        skip_values(sc, 3 * items, "VECTORS");
      }
    } else if (kw == "TEXTURE_COORDINATES") {
      sc.next_token();  // name
      const int64_t dim = sc.integer("texture coordinate dimension");
      sc.next_token();  // type
      if (dim < 1 || dim > 3)
        throw sc.error("TEXTURE_COORDINATES of dimension " + std::to_string(dim));
      if (!for_nodes) {
        skip_values(sc, uint64_t(dim) * items, "TEXTURE_COORDINATES");
        continue;
      }
      if (uint64_t(dim) * items > sc.bytes_left() / 2)
        throw sc.error("TEXTURE_COORDINATES claims more than the file holds");
      mesh.node_uvs.resize(items);
      for (Vec2& t : mesh.node_uvs) {
        t.x = attribute_value(sc, "TEXTURE_COORDINATES");
        t.y = dim > 1 ? attribute_value(sc, "TEXTURE_COORDINATES") : 0.0;
        if (dim > 2) attribute_value(sc, "TEXTURE_COORDINATES");
      }
    } else if (kw == "COLOR_SCALARS") {
      sc.next_token();  // name
      const int64_t n = sc.integer("colour component count");
      if (for_nodes || for_elements)
        read_colours(sc, size_t(items), n, for_nodes ? mesh.node_colors : mesh.elem_colors);
      else if (n < 1 || n > 16)
        throw sc.error("COLOR_SCALARS with " + std::to_string(n) + " values per item");
      else
        skip_values(sc, uint64_t(n) * items, "COLOR_SCALARS");
    } else if (kw == "SCALARS") {
      sc.next_token(), sc.next_token();  // name, type
      // An optional component count, then LOOKUP_TABLE <name>.
      std::string_view next = sc.next_token();
      int64_t components = 1;
      if (next != "LOOKUP_TABLE") {
        if (!parse_int64(next, components) || components < 1 || components > 16)
          throw sc.error("SCALARS: bad component count " + quote_token(next));
        next = sc.next_token();
      }
      if (next != "LOOKUP_TABLE") throw sc.error("SCALARS without LOOKUP_TABLE");
      sc.next_token();  // table name
      skip_values(sc, uint64_t(components) * items, "SCALARS");
    } else if (kw == "TENSORS") {
      sc.next_token(), sc.next_token();
      skip_values(sc, 9 * items, "TENSORS");
    } else if (kw == "FIELD") {
      sc.next_token();  // name
      const int64_t arrays = sc.integer("field array count");
      for (int64_t a = 0; a < arrays; ++a) {
        sc.next_token();  // array name
        const int64_t components = sc.integer("field components");
        const size_t tuples = sc.count("field tuples", 2);
        sc.next_token();  // type
        if (components < 0 || components > 1024) throw sc.error("FIELD array with a bad size");
        skip_values(sc, uint64_t(components) * uint64_t(tuples), "FIELD");
      }
    } else {
      return;  // METADATA, a LOOKUP_TABLE's own data, ...: nothing more is read
    }
  }
}

}  // namespace

Mesh parse_vtk(std::string_view data, const std::string& name, ReadReport& report) {
  return parse_vtk(data, name, report, nullptr);
}

VolumeMesh parse_vtk_volume(std::string_view data, const std::string& name, ReadReport& report) {
  VolumeMesh volume;
  volume.points = parse_vtk(data, name, report, &volume).points;
  return volume;
}

Mesh parse_vtk(std::string_view data, const std::string& name, ReadReport& report,
               VolumeMesh* volume) {
  TextScanner sc(data, name);
  if (!sc.skip_blank_lines()) throw file_error(name, 0, "empty file");
  std::string_view head = sc.rest_of_line();
  if (head.substr(0, 22) != "# vtk DataFile Version")
    throw sc.error("expected '# vtk DataFile Version x.x' (legacy VTK)");
  sc.rest_of_line();  // title
  std::string_view encoding = sc.next_token();
  if (encoding == "BINARY") throw sc.error("binary legacy VTK is not supported (save as ASCII)");
  if (encoding != "ASCII") throw sc.error("expected ASCII, found " + quote_token(encoding));
  check_text_bytes(data, name);  // after the header, so a binary file gets the message above
  if (sc.next_token() != "DATASET") throw sc.error("expected DATASET");
  std::string_view dataset = sc.next_token();
  const bool polydata = dataset == "POLYDATA";
  if (!polydata && dataset != "UNSTRUCTURED_GRID")
    throw sc.error("DATASET " + quote_token(dataset) +
                   " is not supported (POLYDATA and UNSTRUCTURED_GRID are)");

  Mesh mesh;
  bool have_points = false, have_cells = false;
  VtkCells grid_cells;  // UNSTRUCTURED_GRID cells wait for CELL_TYPES
  size_t skipped = 0, volumes = 0;
  for (std::string_view kw = sc.next_token(); !kw.empty(); kw = sc.next_token()) {
    if (kw == "POINTS") {
      if (have_points) throw sc.error("second POINTS section");
      have_points = true;
      const size_t n = sc.count("point count", 6);
      sc.next_token();  // data type: every numeric type is read as double
      mesh.points.resize(n);
      for (size_t i = 0; i < n; ++i) {
        mesh.points[i].x = sc.real("point x coordinate");
        mesh.points[i].y = sc.real("point y coordinate");
        mesh.points[i].z = sc.real("point z coordinate");
      }
    } else if (kw == "POLYGONS" || kw == "VERTICES" || kw == "LINES" || kw == "TRIANGLE_STRIPS" ||
               kw == "CELLS") {
      if (!have_points) throw sc.error(std::string(kw) + " before POINTS");
      const bool kept = kw == "POLYGONS" || kw == "CELLS";
      if (kept && (have_cells || polydata != (kw == "POLYGONS")))
        throw sc.error("unexpected " + std::string(kw) + " section");
      VtkCells c = read_cells(sc, mesh.num_nodes(), std::string(kw).c_str());
      if (kw == "POLYGONS") {
        have_cells = true;
        mesh.elem_offsets.reserve(c.offsets.size());
        mesh.elem_nodes.reserve(c.nodes.size());
        for (size_t i = 0; i + 1 < c.offsets.size(); ++i) add_cell(mesh, c, i, name);
      } else if (kw == "CELLS") {
        have_cells = true;
        grid_cells = std::move(c);
      } else {
        skipped += c.offsets.size() - 1;
      }
    } else if (kw == "CELL_TYPES") {
      if (polydata || !have_cells) throw sc.error("CELL_TYPES without CELLS");
      const size_t n = grid_cells.offsets.size() - 1;
      if (sc.integer("cell type count") != int64_t(n))
        throw sc.error("CELL_TYPES count differs from CELLS count " + std::to_string(n));
      mesh.elem_offsets.reserve(n + 1);
      mesh.elem_nodes.reserve(grid_cells.nodes.size());
      for (size_t i = 0; i < n; ++i) {
        int64_t type = sc.integer("cell type");
        if (type == 5 || type == 9 || type == 7) {
          const uint64_t k = grid_cells.offsets[i + 1] - grid_cells.offsets[i];
          if ((type == 5 && k != 3) || (type == 9 && k != 4))
            throw sc.error("cell " + std::to_string(i) + " of type " + std::to_string(type) +
                           " has " + std::to_string(k) + " nodes");
          add_cell(mesh, grid_cells, i, name);
        } else if (volume && is_volume_cell(type)) {
          add_volume_cell(*volume, grid_cells, i, type, sc);
        } else {
          ++(is_volume_cell(type) ? volumes : skipped);
        }
      }
      grid_cells = VtkCells();
    } else if (kw == "POINT_DATA" || kw == "CELL_DATA") {
      if (!have_points) throw sc.error(std::string(kw) + " before POINTS");
      read_attributes(sc, kw, skipped == 0 && grid_cells.offsets.size() == 1, mesh);
      break;
    } else if (kw == "FIELD" || kw == "METADATA") {
      break;  // dataset-level data: not part of the mesh
    } else {
      throw sc.error("unknown keyword " + quote_token(kw));
    }
  }
  if (!have_points) throw file_error(name, 0, "no POINTS section");
  if (!polydata && grid_cells.offsets.size() > 1)
    throw file_error(name, 0, "CELLS without CELL_TYPES");
  if (volumes) throw VolumeMeshError(volume_refusal(name, volumes));
  if (volume) {
    skipped += mesh.num_elements();
    if (skipped)
      report.messages.push_back(name + ": " + std::to_string(skipped) +
                                " cells of lower dimension are not kept: volume files are "
                                "written with their 3-D cells only");
    return mesh;
  }
  if (skipped) {
    report.skipped_elements += skipped;
    report.messages.push_back(name + ": skipped " + std::to_string(skipped) +
                              " cells that are not triangles, quads or polygons");
  }
  return mesh;
}

void write_vtk(const Mesh& mesh, std::ostream& out, const WriteOptions& options) {
  check_quality_size(mesh, options);
  TextWriter w(out);
  const uint64_t ne = mesh.num_elements();
  w << "# vtk DataFile Version 3.0\nmeshsmooth\nASCII\nDATASET POLYDATA\nPOINTS "
    << uint64_t(mesh.num_nodes()) << " double\n";
  for (const Vec3& p : mesh.points) w << p.x << ' ' << p.y << ' ' << p.z << '\n';
  w << "POLYGONS " << ne << ' ' << uint64_t(mesh.elem_nodes.size() + ne) << '\n';
  for (size_t e = 0; e < ne; ++e) {
    w << mesh.element_size(e);
    const uint32_t* v = mesh.element(e);
    for (int k = 0; k < mesh.element_size(e); ++k) w << ' ' << v[k];
    w << '\n';
  }
  const bool quality = !options.element_quality.empty(), elem_colours = !mesh.elem_colors.empty();
  if (quality || elem_colours) w << "CELL_DATA " << ne << '\n';
  if (quality) {
    w << "SCALARS " << header_token(options.quality_name) << " double 1\nLOOKUP_TABLE default\n";
    for (double q : options.element_quality) w << q << '\n';
  }
  // Colours as fractions of 255: c / 255 read back times 255 rounds to c.
  auto colours = [&](const char* name, const std::vector<uint8_t>& rgba) {
    w << "COLOR_SCALARS " << name << " 4\n";
    for (size_t i = 0; i < rgba.size(); i += 4)
      w << rgba[i] / 255.0 << ' ' << rgba[i + 1] / 255.0 << ' ' << rgba[i + 2] / 255.0 << ' '
        << rgba[i + 3] / 255.0 << '\n';
  };
  if (elem_colours) colours("face_colors", mesh.elem_colors);
  if (mesh.node_normals.empty() && mesh.node_uvs.empty() && mesh.node_colors.empty()) return;
  w << "POINT_DATA " << uint64_t(mesh.num_nodes()) << '\n';
  if (!mesh.node_normals.empty()) {
    w << "NORMALS normals double\n";
    for (const Vec3& n : mesh.node_normals) w << n.x << ' ' << n.y << ' ' << n.z << '\n';
  }
  if (!mesh.node_uvs.empty()) {
    w << "TEXTURE_COORDINATES uv 2 double\n";
    for (const Vec2& t : mesh.node_uvs) w << t.x << ' ' << t.y << '\n';
  }
  if (!mesh.node_colors.empty()) colours("colors", mesh.node_colors);
}

}  // namespace meshsmooth
