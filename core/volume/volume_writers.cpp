// The MSH (4.1 or 2.2, ASCII) and legacy VTK (UNSTRUCTURED_GRID, ASCII) writers of volume
// meshes. MSH: one volume entity per physical group (in order of first use), the cells in their
// order (4.1: in blocks of consecutive cells of one entity and type), Gmsh tags kept where read,
// the cell quality as $ElementData. VTK: the cells in order (wedges in VTK's node order), the
// quality as CELL_DATA SCALARS.
#include <algorithm>
#include <map>

#include "core/io/detail/formats.h"
#include "core/io/detail/text_writer.h"
#include "core/volume/detail/volume_formats.h"

namespace meshsmooth {

namespace {

int64_t node_tag(const VolumeMesh& mesh, size_t i) {
  return mesh.node_tags.empty() ? int64_t(i + 1) : mesh.node_tags[i];
}
int64_t cell_tag(const VolumeMesh& mesh, size_t c) {
  return mesh.cell_tags.empty() ? int64_t(c + 1) : mesh.cell_tags[c];
}
int64_t physical_of(const VolumeMesh& mesh, size_t c) {
  return mesh.cell_physical.empty() ? 0 : mesh.cell_physical[c];
}

// Entity tag (1-based) of each cell: one entity per physical group, numbered by first use.
std::vector<int64_t> cell_entities(const VolumeMesh& mesh, std::vector<int64_t>& physicals) {
  std::map<int64_t, int64_t> entity_of;
  std::vector<int64_t> entity(mesh.num_cells());
  for (size_t c = 0; c < mesh.num_cells(); ++c) {
    auto [it, added] = entity_of.try_emplace(physical_of(mesh, c), int64_t(physicals.size() + 1));
    if (added) physicals.push_back(it->first);
    entity[c] = it->second;
  }
  return entity;
}

}  // namespace

void write_msh_volume(const VolumeMesh& mesh, std::ostream& out,
                      const VolumeWriteOptions& options) {
  TextWriter w(out);
  const bool v41 = options.msh_version == 41;
  std::vector<int64_t> physicals;
  const std::vector<int64_t> entity = cell_entities(mesh, physicals);
  const uint64_t nn = mesh.num_nodes(), nc = mesh.num_cells();
  w << "$MeshFormat\n" << (v41 ? "4.1" : "2.2") << " 0 8\n$EndMeshFormat\n";
  if (v41) {
    // Every entity spans the whole mesh's box: Gmsh reads the box but does not check it.
    Vec3 lo = mesh.points.empty() ? Vec3{} : mesh.points[0], hi = lo;
    for (const Vec3& p : mesh.points) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    w << "$Entities\n0 0 0 " << uint64_t(physicals.size()) << '\n';
    for (size_t k = 0; k < physicals.size(); ++k) {
      w << uint64_t(k + 1) << ' ' << lo.x << ' ' << lo.y << ' ' << lo.z << ' ' << hi.x << ' '
        << hi.y << ' ' << hi.z << ' ';
      w << (physicals[k] ? "1 " : "0 ");
      if (physicals[k]) w << physicals[k] << ' ';
      w << "0\n";
    }
    w << "$EndEntities\n";
    int64_t min_tag = nn ? node_tag(mesh, 0) : 0, max_tag = min_tag;
    for (size_t i = 0; i < nn; ++i) {
      min_tag = std::min(min_tag, node_tag(mesh, i));
      max_tag = std::max(max_tag, node_tag(mesh, i));
    }
    w << "$Nodes\n1 " << nn << ' ' << min_tag << ' ' << max_tag << "\n3 1 0 " << nn << '\n';
    for (size_t i = 0; i < nn; ++i) w << node_tag(mesh, i) << '\n';
    for (const Vec3& p : mesh.points) w << p.x << ' ' << p.y << ' ' << p.z << '\n';
    w << "$EndNodes\n";
    // Blocks are runs of cells of one entity and one type, in cell order, so that a read gives
    // the cells back in their order (a mixed mesh may need many blocks; Gmsh reads them all).
    auto same_block = [&](size_t a, size_t b) {
      return entity[a] == entity[b] && mesh.cell_types[a] == mesh.cell_types[b];
    };
    uint64_t blocks = 0;
    int64_t min_cell = nc ? cell_tag(mesh, 0) : 0, max_cell = min_cell;
    for (size_t c = 0; c < nc; ++c) {
      blocks += c == 0 || !same_block(c, c - 1);
      min_cell = std::min(min_cell, cell_tag(mesh, c));
      max_cell = std::max(max_cell, cell_tag(mesh, c));
    }
    w << "$Elements\n" << blocks << ' ' << nc << ' ' << min_cell << ' ' << max_cell << '\n';
    for (size_t begin = 0; begin < nc;) {
      size_t end = begin + 1;
      while (end < nc && same_block(end, begin)) ++end;
      w << "3 " << entity[begin] << ' ' << gmsh_element_type(mesh.cell_types[begin]) << ' '
        << uint64_t(end - begin) << '\n';
      for (size_t c = begin; c < end; ++c) {
        w << cell_tag(mesh, c);
        const uint32_t* v = mesh.cell(c);
        for (int j = 0; j < mesh.cell_size(c); ++j) w << ' ' << node_tag(mesh, v[j]);
        w << '\n';
      }
      begin = end;
    }
    w << "$EndElements\n";
  } else {
    w << "$Nodes\n" << nn << '\n';
    for (size_t i = 0; i < nn; ++i) {
      const Vec3& p = mesh.points[i];
      w << node_tag(mesh, i) << ' ' << p.x << ' ' << p.y << ' ' << p.z << '\n';
    }
    w << "$EndNodes\n$Elements\n" << nc << '\n';
    for (size_t c = 0; c < nc; ++c) {
      w << cell_tag(mesh, c) << ' ' << gmsh_element_type(mesh.cell_types[c]) << " 2 "
        << physical_of(mesh, c) << ' ' << entity[c];
      const uint32_t* v = mesh.cell(c);
      for (int j = 0; j < mesh.cell_size(c); ++j) w << ' ' << node_tag(mesh, v[j]);
      w << '\n';
    }
    w << "$EndElements\n";
  }
  if (!options.cell_quality.empty()) {
    w << "$ElementData\n1\n\"" << header_token(options.quality_name) << "\"\n1\n0\n3\n0\n1\n"
      << nc << '\n';
    for (size_t c = 0; c < nc; ++c)
      w << cell_tag(mesh, c) << ' ' << options.cell_quality[c] << '\n';
    w << "$EndElementData\n";
  }
}

void write_vtk_volume(const VolumeMesh& mesh, std::ostream& out,
                      const VolumeWriteOptions& options) {
  TextWriter w(out);
  const uint64_t nc = mesh.num_cells();
  w << "# vtk DataFile Version 3.0\nmeshsmooth\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS "
    << uint64_t(mesh.num_nodes()) << " double\n";
  for (const Vec3& p : mesh.points) w << p.x << ' ' << p.y << ' ' << p.z << '\n';
  w << "CELLS " << nc << ' ' << uint64_t(mesh.cell_nodes.size() + nc) << '\n';
  for (size_t c = 0; c < nc; ++c) {
    const int* order = vtk_node_order(mesh.cell_types[c]);
    const uint32_t* v = mesh.cell(c);
    w << mesh.cell_size(c);
    for (int j = 0; j < mesh.cell_size(c); ++j) w << ' ' << v[order[j]];
    w << '\n';
  }
  w << "CELL_TYPES " << nc << '\n';
  for (CellType t : mesh.cell_types) w << vtk_cell_code(t) << '\n';
  if (!options.cell_quality.empty()) {
    w << "CELL_DATA " << nc << "\nSCALARS " << header_token(options.quality_name)
      << " double 1\nLOOKUP_TABLE default\n";
    for (double q : options.cell_quality) w << q << '\n';
  }
}

}  // namespace meshsmooth
