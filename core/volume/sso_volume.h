// The stretching-shrinking operation (SSO) of Sun, Zhang & Gou (2015) carried to volume cells
// (the paper's "future work": mixed volume meshes), and its cycle. One cell: every corner is
// stretched by lambda = sigma (1 - q) l (eq. 4, l the cell's mean edge length) along its stretch
// direction (eq. 3 / 6 in 3-D: away from the centroid of the opposite face for a tetrahedron,
// along the normal of the plane through its three edge neighbours for the other corners, the
// base's normal for a pyramid apex), then shrunk about the original centroid so the mean edge
// length is kept (eq. 5). A cycle deforms every cell on its own, then moves every movable node
// to the quality-gain-weighted mean of its deformed copies (eq. 7), and the validity guard pulls
// back nodes of cells the move would invert. Derivation: docs/volume.md.
#pragma once
#include <cstdint>
#include <vector>

#include "core/volume/volume_mesh.h"
#include "core/volume/volume_quality.h"

namespace meshsmooth {

/// The scalars of one cell's SSO.
struct VolumeSsoFactors {
  double q_before = 0;  ///< quality of the input corners
  double lambda = 0;    ///< stretch length, eq. 4
  double k = 1;         ///< shrink factor, eq. 5: mean edge length before / after stretching
  double q_after = 0;   ///< quality of the shrunk corners
};

/// Unit stretch direction of corner i of a cell (see the file comment); zero where the plane or
/// face it is taken from is degenerate (the corner is then not stretched).
Vec3 cell_stretch_direction(CellType t, const Vec3* p, int i);

/// One SSO on a cell: writes the shrunk corners to `shrunk` and, when not null, the stretched
/// ones to `stretched`. `metric` scores q and drives lambda; `sigma` scales lambda (the paper:
/// 1). A cell with zero mean edge length is returned unchanged. O(corners), no allocation.
VolumeSsoFactors sso_deform_cell(CellType t, const Vec3* p, VolumeMetric metric, double sigma,
                                 Vec3* shrunk, Vec3* stretched = nullptr);

struct VolumeSsoParams {
  VolumeMetric metric = VolumeMetric::MeanRatio;  ///< q of eq. 4 and of the eq. 7 weights
  double stretch = 1.0;                           ///< sigma of eq. 4; the paper: 1
  /// Smallest eq. 7 weight: the gain q(p'') - q(p) is 0 for a regular cell and can be negative;
  /// the floor keeps eq. 7 defined (as the planar cycle, docs/tuning.md).
  double gain_floor = 1e-6;
  /// Guard rounds that pull a node halfway back before it is put fully back (as the planar
  /// guard's partial rounds).
  int guard_partial_rounds = 3;
  int threads = 0;  ///< OpenMP threads; 0: the default team. Results do not depend on it.
};

/// Buffers reused across cycles (no allocation per cycle once sized).
struct VolumeSsoBuffers {
  std::vector<uint32_t> slots;  ///< per node-cell incidence: its corner in `corners`
  std::vector<Vec3> corners;    ///< deformed corners, aligned with cell_nodes
  std::vector<double> weight;   ///< each cell's eq. 7 weight
  std::vector<uint8_t> valid_before, offending, pulled;
};

/// What the guard did in a cycle.
struct VolumeGuardReport {
  int rounds = 0;
  size_t nodes_reset = 0;  ///< nodes pulled back (partly or fully)
};

/// One SSO cycle from `current` (one position per node) into `next`: every cell deformed
/// (eq. 3-6), every node with movable[i] != 0 moved to the weighted mean of its copies (eq. 7,
/// summed in the fixed CSR order of node_cells, relative to its position), the others kept; then
/// the guard: a cell valid at `current` that `next` inverts or puts below the lowest quality of
/// a valid cell at `current` has its movable nodes pulled halfway back, up to
/// params.guard_partial_rounds times, then fully, until there is none: a valid mesh stays valid
/// and its minimum quality never falls.
/// Bit-identical for any number of threads. Cost O(corners) per cycle plus O(cells) per guard
/// round.
VolumeGuardReport sso_volume_cycle(const VolumeMesh& mesh, const VolumeSsoParams& params,
                                   const std::vector<uint8_t>& movable,
                                   const std::vector<Vec3>& current, VolumeSsoBuffers& buffers,
                                   std::vector<Vec3>& next);

/// The validity guard on its own, for every volume cycle (SSO, GETMe): `next` is a proposal made
/// from `current`; see sso_volume_cycle.
VolumeGuardReport guard_volume_cycle(const VolumeMesh& mesh, const std::vector<uint8_t>& movable,
                                     const std::vector<Vec3>& current, VolumeMetric metric,
                                     int partial_rounds, int threads, VolumeSsoBuffers& buffers,
                                     std::vector<Vec3>& next);

}  // namespace meshsmooth
