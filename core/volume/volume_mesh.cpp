#include "core/volume/volume_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/mesh/error.h"
#include "core/volume/volume_quality.h"

namespace meshsmooth {

const char* cell_type_name(CellType t) {
  switch (t) {
    case CellType::Tetrahedron:
      return "tetrahedron";
    case CellType::Hexahedron:
      return "hexahedron";
    case CellType::Prism:
      return "prism";
    case CellType::Pyramid:
      return "pyramid";
  }
  return "?";
}

int cell_type_nodes(CellType t) {
  static constexpr int nodes[] = {4, 8, 6, 5};
  return nodes[int(t)];
}

const CornerTable& cell_corner_table(CellType t) {
  // Gmsh's reference cells: tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1); hexahedron the unit
  // cube, bottom 0-3 counter-clockwise seen from above, top 4-7 over them; prism bottom triangle
  // 0-2, top 3-5 over it; pyramid base 0-3, apex 4 above it. Each row's edges are a right-handed
  // frame there.
  static const CornerTable tables[] = {
      {4, {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 0, 2, 1}}},
      {8,
       {{0, 1, 3, 4},
        {1, 2, 0, 5},
        {2, 3, 1, 6},
        {3, 0, 2, 7},
        {4, 7, 5, 0},
        {5, 4, 6, 1},
        {6, 5, 7, 2},
        {7, 6, 4, 3}}},
      {6, {{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5}, {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}}},
      {4, {{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}}},
  };
  return tables[int(t)];
}

const EdgeTable& cell_edge_table(CellType t) {
  static const EdgeTable tables[] = {
      {6, {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}},
      {12,
       {{0, 1},
        {1, 2},
        {2, 3},
        {3, 0},
        {4, 5},
        {5, 6},
        {6, 7},
        {7, 4},
        {0, 4},
        {1, 5},
        {2, 6},
        {3, 7}}},
      {9, {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}}},
      {8, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}}},
  };
  return tables[int(t)];
}

const FaceTable& cell_face_table(CellType t) {
  static const FaceTable tables[] = {
      {4, {3, 3, 3, 3}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}},
      {6,
       {4, 4, 4, 4, 4, 4},
       {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}},
      {5, {3, 3, 4, 4, 4}, {{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}},
      {5, {4, 3, 3, 3, 3}, {{0, 3, 2, 1}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}}},
  };
  return tables[int(t)];
}

void VolumeMesh::add_cell(CellType type, const uint32_t* nodes) {
  cell_nodes.insert(cell_nodes.end(), nodes, nodes + cell_type_nodes(type));
  cell_offsets.push_back(uint32_t(cell_nodes.size()));
  cell_types.push_back(type);
}

double cell_mean_edge_length(CellType t, const Vec3* p) {
  const EdgeTable& edges = cell_edge_table(t);
  double sum = 0;
  for (int k = 0; k < edges.count; ++k) sum += norm(p[edges.edge[k][1]] - p[edges.edge[k][0]]);
  return sum / edges.count;
}

namespace {

// One face of one cell, keyed by its sorted nodes (the fourth UINT32_MAX for a triangle).
struct FaceUse {
  std::array<uint32_t, 4> key;
  uint32_t cell;
  uint8_t face;
};

// The node-to-cell CSR: a counting sort of the corners by node, O(corners).
void build_node_cells(VolumeMesh& mesh) {
  const size_t nn = mesh.num_nodes();
  mesh.node_cell_offsets.assign(nn + 1, 0);
  for (uint32_t v : mesh.cell_nodes) mesh.node_cell_offsets[v + 1]++;
  for (size_t i = 0; i < nn; ++i) mesh.node_cell_offsets[i + 1] += mesh.node_cell_offsets[i];
  mesh.node_cells.resize(mesh.cell_nodes.size());
  std::vector<uint32_t> fill(mesh.node_cell_offsets.begin(), mesh.node_cell_offsets.end() - 1);
  for (size_t c = 0; c < mesh.num_cells(); ++c) {
    const uint32_t* v = mesh.cell(c);
    for (int i = 0; i < mesh.cell_size(c); ++i) mesh.node_cells[fill[v[i]]++] = uint32_t(c);
  }
}

}  // namespace

void build_volume_topology(VolumeMesh& mesh, const std::string& source) {
  build_node_cells(mesh);
  std::vector<FaceUse> faces;
  faces.reserve(mesh.num_cells() * 6);
  for (size_t c = 0; c < mesh.num_cells(); ++c) {
    const FaceTable& table = cell_face_table(mesh.cell_types[c]);
    const uint32_t* v = mesh.cell(c);
    for (int f = 0; f < table.count; ++f) {
      FaceUse use{{UINT32_MAX, UINT32_MAX, UINT32_MAX, UINT32_MAX}, uint32_t(c), uint8_t(f)};
      for (int k = 0; k < table.size[f]; ++k) use.key[k] = v[table.node[f][k]];
      std::sort(use.key.begin(), use.key.end());
      faces.push_back(use);
    }
  }
  // Sorted by key, then cell: equal faces are neighbours and the order does not depend on sort
  // stability, so the boundary faces come out in the same order on every run.
  std::sort(faces.begin(), faces.end(), [](const FaceUse& a, const FaceUse& b) {
    return a.key != b.key ? a.key < b.key : a.cell < b.cell;
  });
  mesh.boundary.assign(mesh.num_nodes(), 0);
  mesh.boundary_face_offsets.assign(1, 0);
  mesh.boundary_face_nodes.clear();
  for (size_t i = 0; i < faces.size();) {
    size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i > 2)
      throw file_error(source, 0,
                       "cell " + std::to_string(faces[i].cell) + ": a face shared by " +
                           std::to_string(j - i) + " cells (cells " +
                           std::to_string(faces[i + 1].cell) + " and " +
                           std::to_string(faces[i + 2].cell) + " too)");
    if (j - i == 1) {
      const FaceTable& table = cell_face_table(mesh.cell_types[faces[i].cell]);
      const uint32_t* v = mesh.cell(faces[i].cell);
      for (int k = 0; k < table.size[faces[i].face]; ++k) {
        const uint32_t node = v[table.node[faces[i].face][k]];
        mesh.boundary_face_nodes.push_back(node);
        mesh.boundary[node] = 1;
      }
      mesh.boundary_face_offsets.push_back(uint32_t(mesh.boundary_face_nodes.size()));
    }
    i = j;
  }
  mesh.pinned.resize(mesh.num_nodes(), 0);
}

VolumeValidationReport validate_volume_mesh(VolumeMesh& mesh, const std::string& source) {
  VolumeValidationReport report;
  if (mesh.num_cells() == 0) throw file_error(source, 0, "volume mesh has no cells");
  for (size_t i = 0; i < mesh.num_nodes(); ++i) {
    const Vec3 p = mesh.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw file_error(source, 0, "node " + std::to_string(i) + ": non-finite coordinate");
  }
  for (size_t c = 0; c < mesh.num_cells(); ++c) {
    const uint32_t* v = mesh.cell(c);
    const int n = mesh.cell_size(c);
    for (int i = 0; i < n; ++i) {
      if (v[i] >= mesh.num_nodes())
        throw file_error(source, 0,
                         "cell " + std::to_string(c) + ": node index " + std::to_string(v[i]) +
                             " out of range (" + std::to_string(mesh.num_nodes()) + " nodes)");
      for (int j = 0; j < i; ++j)
        if (v[j] == v[i])
          throw file_error(
              source, 0,
              "cell " + std::to_string(c) + ": node " + std::to_string(v[i]) + " repeated");
    }
  }
  build_volume_topology(mesh, source);
  for (size_t c = 0; c < mesh.num_cells(); ++c) {
    Vec3 p[8];
    gather_cell(mesh, c, p);
    report.inverted_cells += !cell_is_valid(mesh.cell_types[c], p);
  }
  if (report.inverted_cells)
    report.messages.push_back(source + ": " + std::to_string(report.inverted_cells) +
                              " inverted or degenerate cells (a corner Jacobian <= 0)");
  for (size_t i = 0; i < mesh.num_nodes(); ++i)
    report.unreferenced_nodes += mesh.node_cell_offsets[i + 1] == mesh.node_cell_offsets[i];
  if (report.unreferenced_nodes)
    report.messages.push_back(source + ": " + std::to_string(report.unreferenced_nodes) +
                              " nodes are used by no cell");
  return report;
}

}  // namespace meshsmooth
