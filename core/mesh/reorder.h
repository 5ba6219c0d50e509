// Space-filling-curve renumbering of a mesh for locality: nodes in Hilbert-curve order of their
// coordinates, elements grouped by size and, within a size, in the curve order of their
// centroids. A cycle then walks the node and element arrays nearly sequentially, each element's
// corners lie close in memory, and runs of triangles fill the lane kernel's blocks. Measured on the
// Table 4 size Delaunay plate (one thread, CPU time per default step): a shuffled copy took 57 ms
// against 29.5 ms for the generator's own (already local) numbering and 29.3 / 29.7 ms for the
// curve order of either; a Z-curve (Morton) order measured no better than the generator's. The
// caller keeps the Reordering to bring results back into the user's numbering (`meshsmooth
// smooth` does so for planar meshes from 10^5 elements, `--reorder`).
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshsmooth {

struct Reordering {
  std::vector<uint32_t> node_user;  ///< node_user[k]: the user's index of renumbered node k
  std::vector<uint32_t> elem_user;  ///< elem_user[k]: the user's index of renumbered element k
};

/// Hilbert order of the nodes (coordinates quantised to 2^20 cells per axis of the bounding box;
/// a surface by its x-y shadow; ties and unused nodes keep their relative order), elements stably
/// sorted by size, then by the curve position of their vertex centroid. Deterministic. Cost
/// O(N log N + E log E), memory O(N + E).
Reordering spatial_order(const Mesh& mesh);

/// The inverse of `order.node_user`: the renumbered index of each of the user's nodes.
std::vector<uint32_t> renumbered_nodes(const Reordering& order);

/// `mesh` renumbered by `order`: positions, pins, tags, reference normals permuted, every
/// element's corners in their original cyclic order, topology rebuilt. Same geometry and
/// orientation, so every element keeps its quality.
Mesh apply_order(const Mesh& mesh, const Reordering& order);

/// Writes the positions of `renumbered` (apply_order's result, possibly smoothed) back into
/// `user` (the mesh as numbered by the user). Exact copy: no arithmetic.
void restore_positions(const Mesh& renumbered, const Reordering& order, Mesh& user);

/// A per-element array of the renumbered mesh in the user's element order.
template <class T>
std::vector<T> elements_to_user(const std::vector<T>& renumbered, const Reordering& order) {
  std::vector<T> user(renumbered.size());
  for (size_t k = 0; k < renumbered.size(); ++k) user[order.elem_user[k]] = renumbered[k];
  return user;
}

}  // namespace meshsmooth
