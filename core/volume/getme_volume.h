// GETMe for volume cells, after Vartziotis & Wipper's dual element transformation (hexahedra:
// CMAME 200 (2011); tetrahedra: Vartziotis, Wipper & Schwald, CMAME 199 (2009)): each corner k
// is replaced by a point over the dual face at k, the triangle of the centroids of the three cell
// faces at k, along that triangle's normal towards k: p'_k = d_k + sigma n_k / sqrt|n_k| (d_k
// its centroid, n_k its area normal). The result is scaled about the original centroid back to
// the original mean edge length, so a regular cell is a fixed point. Prisms and pyramids have no
// published transformation and this one does not fix their regular shapes: they keep their
// corners (in a mixed mesh they damp their nodes' moves). A baseline, as the planar GETMe
// (core/baselines/getme.h): a simultaneous loop (every cell transformed, nodes to the mean of
// their copies, the validity guard), then sequential passes (worst cells first, relaxed moves
// kept only where the local minimum does not drop). Derivation: docs/volume.md.
#pragma once
#include <cstdint>
#include <vector>

#include "core/volume/sso_volume.h"

namespace meshsmooth {

/// The transformation of one cell, scaled back (see the file comment). O(corners).
void getme_transform_cell(CellType t, const Vec3* in, double sigma, Vec3* out);

struct VolumeGetmeParams {
  double sigma = 1.0;  ///< the transformation's normal scale
  double relax = 0.5;  ///< sequential: a node moves this fraction towards its transformed place
  int sequential_passes = 10;  ///< passes over the worst tenth of the cells
  VolumeMetric metric = VolumeMetric::MeanRatio;
  int guard_partial_rounds = 3;
  int threads = 0;
};

/// One simultaneous cycle from `current` into `next` (then the guard of sso_volume_cycle).
VolumeGuardReport getme_volume_cycle(const VolumeMesh& mesh, const VolumeGetmeParams& params,
                                     const std::vector<uint8_t>& movable,
                                     const std::vector<Vec3>& current, VolumeSsoBuffers& buffers,
                                     std::vector<Vec3>& next);

/// One sequential pass in place on `x`: the worst tenth of the cells (by quality, ties by
/// index), each transformed and its movable nodes moved params.relax of the way, the move kept
/// only if the minimum quality around the cell does not drop. Returns the cells improved.
size_t getme_volume_sequential_pass(const VolumeMesh& mesh, const VolumeGetmeParams& params,
                                    const std::vector<uint8_t>& movable, std::vector<Vec3>& x);

}  // namespace meshsmooth
