#include "core/volume/detail/volume_formats.h"

namespace meshsmooth {

std::optional<CellType> gmsh_cell_type(int64_t gmsh_type) {
  switch (gmsh_type) {
    case 4:
      return CellType::Tetrahedron;
    case 5:
      return CellType::Hexahedron;
    case 6:
      return CellType::Prism;
    case 7:
      return CellType::Pyramid;
  }
  return std::nullopt;
}

int gmsh_element_type(CellType t) {
  static constexpr int types[] = {4, 5, 6, 7};
  return types[int(t)];
}

std::optional<CellType> vtk_cell_type(int64_t vtk_type) {
  switch (vtk_type) {
    case 10:
      return CellType::Tetrahedron;
    case 12:
      return CellType::Hexahedron;
    case 13:
      return CellType::Prism;
    case 14:
      return CellType::Pyramid;
  }
  return std::nullopt;
}

int vtk_cell_code(CellType t) {
  static constexpr int codes[] = {10, 12, 13, 14};
  return codes[int(t)];
}

const int* vtk_node_order(CellType t) {
  static constexpr int identity[8] = {0, 1, 2, 3, 4, 5, 6, 7};
  static constexpr int wedge[8] = {0, 2, 1, 3, 5, 4, 6, 7};
  return t == CellType::Prism ? wedge : identity;
}

std::string volume_refusal(const std::string& name, size_t cells, bool readable) {
  const std::string head = name + ": has " + std::to_string(cells) + " 3-D cells: a volume mesh";
  if (!readable) return head + "; VTU volumes are not read yet (save it as .msh, .vtk or .mesh)";
  return head +
         ", read as one by read_volume_mesh (meshsmooth stats, smooth, convert); smoothing only "
         "its surface would drop them";
}

}  // namespace meshsmooth
