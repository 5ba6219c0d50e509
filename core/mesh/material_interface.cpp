#include "core/mesh/material_interface.h"

namespace meshsmooth {

namespace {

bool has_node(const Mesh& mesh, size_t e, uint32_t node) {
  const uint32_t* v = mesh.element(e);
  for (int k = 0; k < mesh.element_size(e); ++k)
    if (v[k] == node) return true;
  return false;
}

}  // namespace

std::vector<uint8_t> material_interface_nodes(const Mesh& mesh) {
  std::vector<uint8_t> on_interface(mesh.num_nodes(), 0);
  if (mesh.elem_physical.size() != mesh.num_elements()) return on_interface;
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int k = 0; k < n; ++k) {
      const uint32_t a = v[k], b = v[(k + 1) % n];
      // The element across edge (a, b) is among a's elements and has b too.
      for (uint32_t j = mesh.node_elem_offsets[a]; j < mesh.node_elem_offsets[a + 1]; ++j) {
        const uint32_t f = mesh.node_elems[j];
        if (f != e && mesh.elem_physical[f] != mesh.elem_physical[e] && has_node(mesh, f, b)) {
          on_interface[a] = on_interface[b] = 1;
          break;
        }
      }
    }
  }
  return on_interface;
}

}  // namespace meshsmooth
