// Medit .mesh (INRIA's ASCII mesh format, Mmg's and GETMe's authors'): "MeshVersionFormatted",
// "Dimension 3", then keyword sections, each a count and that many records, each record ending
// in a reference number; '#' starts a comment; "End" ends the file. Read: Vertices; Triangles and
// Quadrilaterals (the surface read, references as physical tags); Tetrahedra, Hexahedra, Prisms
// and Pyramids (the volume read, references as cell physical groups: a surface read of a file
// with any of them is refused with VolumeMeshError); Edges, Corners, Ridges and the Required*
// lists are read past; any other keyword is refused by name. Node order within a cell is Gmsh's.
// Written (surface): Vertices, Triangles, Quadrilaterals; (volume) Vertices and the cells. The
// binary .meshb is not read.
#include <cmath>

#include "core/io/detail/formats.h"
#include "core/io/detail/text_scanner.h"
#include "core/io/detail/text_writer.h"
#include "core/volume/detail/volume_formats.h"

namespace meshsmooth {

namespace {

struct MeditSection {
  const char* keyword;
  int nodes;  // node indices per record (before the reference); 0: not an element section
  int skip;   // numbers per record of a section read past
  bool cell;  // a 3-D cell section
  CellType type;
};

constexpr MeditSection kSections[] = {
    {"Triangles", 3, 0, false, CellType::Tetrahedron},
    {"Quadrilaterals", 4, 0, false, CellType::Tetrahedron},
    {"Tetrahedra", 4, 0, true, CellType::Tetrahedron},
    {"Hexahedra", 8, 0, true, CellType::Hexahedron},
    {"Prisms", 6, 0, true, CellType::Prism},
    {"Pyramids", 5, 0, true, CellType::Pyramid},
    {"Edges", 0, 3, false, CellType::Tetrahedron},
    {"Corners", 0, 1, false, CellType::Tetrahedron},
    {"Ridges", 0, 1, false, CellType::Tetrahedron},
    {"RequiredVertices", 0, 1, false, CellType::Tetrahedron},
    {"RequiredEdges", 0, 1, false, CellType::Tetrahedron},
    {"RequiredTriangles", 0, 1, false, CellType::Tetrahedron},
    {"RequiredQuadrilaterals", 0, 1, false, CellType::Tetrahedron},
};

const MeditSection* find_section(std::string_view keyword) {
  for (const MeditSection& s : kSections)
    if (keyword == s.keyword) return &s;
  return nullptr;
}

// A 1-based node index of a record, as a 0-based index checked against the vertices read.
uint32_t medit_node(TextScanner& sc, size_t num_nodes, const char* keyword, size_t record) {
  const int64_t i = sc.integer("node index");
  if (i < 1 || uint64_t(i) > num_nodes)
    throw sc.error(std::string(keyword) + " " + std::to_string(record + 1) + ": node index " +
                   std::to_string(i) + " out of range (" + std::to_string(num_nodes) +
                   " vertices, numbered from 1)");
  return uint32_t(i - 1);
}

}  // namespace

Mesh parse_medit(std::string_view data, const std::string& name, ReadReport& report) {
  return parse_medit(data, name, report, nullptr);
}

VolumeMesh parse_medit_volume(std::string_view data, const std::string& name, ReadReport& report) {
  VolumeMesh volume;
  volume.points = parse_medit(data, name, report, &volume).points;
  return volume;
}

Mesh parse_medit(std::string_view data, const std::string& name, ReadReport& report,
                 VolumeMesh* volume) {
  check_text_bytes(data, name);
  TextScanner sc(data, name, '#');
  std::string_view tok = sc.next_token();
  if (tok.empty()) throw file_error(name, 0, "empty file");
  if (tok != "MeshVersionFormatted")
    throw sc.error("expected MeshVersionFormatted, found " + quote_token(tok));
  const int64_t version = sc.integer("mesh version");
  if (version < 1 || version > 4) throw sc.error("mesh version " + std::to_string(version));
  Mesh mesh;
  bool have_vertices = false;
  size_t cells = 0;
  for (tok = sc.next_token(); !tok.empty() && tok != "End"; tok = sc.next_token()) {
    if (tok == "Dimension") {
      const int64_t dim = sc.integer("dimension");
      if (dim != 3)
        throw sc.error("Dimension " + std::to_string(dim) + " (only 3-D .mesh files are read)");
    } else if (tok == "Vertices") {
      if (have_vertices) throw sc.error("second Vertices section");
      have_vertices = true;
      const size_t n = sc.count("vertex count", 8);
      mesh.points.resize(n);
      for (size_t i = 0; i < n; ++i) {
        mesh.points[i].x = sc.real("vertex x coordinate");
        mesh.points[i].y = sc.real("vertex y coordinate");
        mesh.points[i].z = sc.real("vertex z coordinate");
        sc.integer("vertex reference");
      }
    } else if (const MeditSection* s = find_section(tok)) {
      const size_t n = sc.count("record count", size_t(2 * (s->nodes + s->skip + 1)));
      if (s->nodes == 0) {
        for (size_t r = 0; r < n; ++r)
          for (int k = 0; k < s->skip; ++k) sc.real("record value");
        continue;
      }
      if (!have_vertices) throw sc.error(std::string(s->keyword) + " before Vertices");
      uint32_t nodes[8];
      for (size_t r = 0; r < n; ++r) {
        for (int k = 0; k < s->nodes; ++k)
          nodes[k] = medit_node(sc, mesh.num_nodes(), s->keyword, r);
        const int64_t ref = sc.integer("reference");
        if (!s->cell) {
          add_checked_face(mesh, nodes, s->nodes, mesh.num_nodes(), name, sc.line());
          mesh.elem_physical.push_back(ref);
        } else if (volume) {
          volume->add_cell(s->type, nodes);
          volume->cell_physical.push_back(ref);
        }
      }
      if (s->cell) cells += n;
    } else {
      throw sc.error("unknown keyword " + quote_token(tok));
    }
  }
  if (!have_vertices) throw file_error(name, 0, "no Vertices section");
  if (cells && !volume) throw VolumeMeshError(volume_refusal(name, cells));
  if (volume && mesh.num_elements())
    report.messages.push_back(name + ": " + std::to_string(mesh.num_elements()) +
                              " faces are not kept: volume files are written with their cells "
                              "only");
  // References of 0 everywhere carry nothing: leave the groups empty, as a format without them.
  bool any_ref = false;
  for (int64_t r : mesh.elem_physical) any_ref = any_ref || r != 0;
  if (!any_ref) mesh.elem_physical.clear();
  if (!mesh.elem_physical.empty()) mesh.elem_entity.assign(mesh.num_elements(), 0);
  return mesh;
}

void write_medit(const Mesh& mesh, std::ostream& out, const WriteOptions& options) {
  check_quality_size(mesh, options);
  for (size_t e = 0; e < mesh.num_elements(); ++e)
    if (mesh.element_size(e) > 4)
      throw MeshError("element " + std::to_string(e) + " has " +
                      std::to_string(mesh.element_size(e)) +
                      " nodes: Medit .mesh holds triangles and quadrilaterals");
  TextWriter w(out);
  w << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << uint64_t(mesh.num_nodes()) << '\n';
  for (const Vec3& p : mesh.points) w << p.x << ' ' << p.y << ' ' << p.z << " 0\n";
  for (int size : {3, 4}) {
    uint64_t count = 0;
    for (size_t e = 0; e < mesh.num_elements(); ++e) count += mesh.element_size(e) == size;
    if (!count) continue;
    w << (size == 3 ? "Triangles\n" : "Quadrilaterals\n") << count << '\n';
    for (size_t e = 0; e < mesh.num_elements(); ++e) {
      if (mesh.element_size(e) != size) continue;
      const uint32_t* v = mesh.element(e);
      for (int k = 0; k < size; ++k) w << uint64_t(v[k]) + 1 << ' ';
      w << (mesh.elem_physical.empty() ? int64_t(0) : mesh.elem_physical[e]) << '\n';
    }
  }
  w << "End\n";
}

void write_medit_volume(const VolumeMesh& mesh, std::ostream& out, const VolumeWriteOptions&) {
  TextWriter w(out);
  w << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << uint64_t(mesh.num_nodes()) << '\n';
  for (const Vec3& p : mesh.points) w << p.x << ' ' << p.y << ' ' << p.z << " 0\n";
  for (const MeditSection& s : kSections) {
    if (!s.cell) continue;
    uint64_t count = 0;
    for (CellType t : mesh.cell_types) count += t == s.type;
    if (!count) continue;
    w << s.keyword << '\n' << count << '\n';
    for (size_t c = 0; c < mesh.num_cells(); ++c) {
      if (mesh.cell_types[c] != s.type) continue;
      const uint32_t* v = mesh.cell(c);
      for (int k = 0; k < mesh.cell_size(c); ++k) w << uint64_t(v[k]) + 1 << ' ';
      w << (mesh.cell_physical.empty() ? int64_t(0) : mesh.cell_physical[c]) << '\n';
    }
  }
  w << "End\n";
}

}  // namespace meshsmooth
