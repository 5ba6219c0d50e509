#include "core/mesh/node_colouring.h"

namespace meshsmooth {

NodeColouring colour_nodes(const Mesh& mesh, const std::vector<uint8_t>& active) {
  const size_t nn = mesh.num_nodes();
  constexpr uint32_t kNone = 0xffffffffu;
  std::vector<uint32_t> colour(nn, kNone);
  // taken[c] == i + 1: class c is used by a neighbour of node i.
  std::vector<uint32_t> taken;
  uint32_t classes = 0;
  for (uint32_t i = 0; i < nn; ++i) {
    if (!active[i]) continue;
    for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j) {
      const uint32_t e = mesh.node_elems[j];
      const uint32_t* v = mesh.element(e);
      for (int k = 0; k < mesh.element_size(e); ++k)
        if (colour[v[k]] != kNone) taken[colour[v[k]]] = i + 1;
    }
    uint32_t c = 0;
    while (c < classes && taken[c] == i + 1) ++c;
    if (c == classes) {
      ++classes;
      taken.push_back(0);
    }
    colour[i] = c;
  }
  NodeColouring out;
  out.offsets.assign(size_t(classes) + 1, 0);
  for (uint32_t i = 0; i < nn; ++i)
    if (colour[i] != kNone) out.offsets[colour[i] + 1]++;
  for (uint32_t c = 0; c < classes; ++c) out.offsets[c + 1] += out.offsets[c];
  out.nodes.resize(out.offsets.back());
  std::vector<uint32_t> fill(out.offsets.begin(), out.offsets.end() - 1);
  for (uint32_t i = 0; i < nn; ++i)  // ascending within each class
    if (colour[i] != kNone) out.nodes[fill[colour[i]]++] = i;
  return out;
}

}  // namespace meshsmooth
