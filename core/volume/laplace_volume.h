// Laplacian baselines for volume meshes: plain Laplacian (every movable node to the mean of its
// edge neighbours, all at once, no guard: it can invert cells) and smart Laplacian (nodes in
// index order, each move kept only if the minimum quality of the node's cells does not drop:
// Freitag's form, so a valid mesh stays valid). The volume forms of core/baselines/laplace.h.
#pragma once
#include <cstdint>
#include <vector>

#include "core/volume/volume_mesh.h"
#include "core/volume/volume_quality.h"

namespace meshsmooth {

/// Node-to-node adjacency over cell edges (cell_edge_table), CSR, each neighbour once, sorted.
struct VolumeNeighbours {
  std::vector<uint32_t> offsets{0};
  std::vector<uint32_t> nodes;
};

/// Built once per connectivity. Cost O(corners log valence), memory O(edges).
VolumeNeighbours build_volume_neighbours(const VolumeMesh& mesh);

/// One plain Laplacian cycle (Jacobi) from `current` into `next`: movable nodes to the mean of
/// their neighbours, the others kept. Bit-identical for any thread count. O(edges).
void laplace_volume_cycle(const VolumeMesh& mesh, const VolumeNeighbours& neighbours,
                          const std::vector<uint8_t>& movable, const std::vector<Vec3>& current,
                          std::vector<Vec3>& next, int threads);

/// One smart Laplacian cycle (Gauss-Seidel, in place on `x`): returns the moves refused.
/// Sequential by design (each move sees the ones before). O(corners x mean cell size).
size_t smart_laplace_volume_cycle(const VolumeMesh& mesh, const VolumeNeighbours& neighbours,
                                  const std::vector<uint8_t>& movable, VolumeMetric metric,
                                  std::vector<Vec3>& x);

}  // namespace meshsmooth
