// Seeded volume-mesh generators for tests, benchmarks and the volume results: a jittered
// tetrahedral box, a jittered hexahedral grid and a mixed prism/tetrahedron box, all in the box
// [0, size]^3 cut into nx x ny x nz cubes. Deterministic for a seed on every platform
// (generate/random.h); boundary nodes stay exactly on the box, interior nodes are jittered with
// no cell inverted; the mesh comes back validated (validate_volume_mesh).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "core/volume/volume_mesh.h"

namespace meshsmooth {

enum class VolumeGridKind {
  Tetrahedra,  ///< each cube cut into 6 tetrahedra around its main diagonal (Kuhn)
  Hexahedra,   ///< the cubes themselves
  PrismTet,    ///< lower half of the layers: each cube two prisms; upper half: 6 tetrahedra
};

const char* volume_grid_kind_name(VolumeGridKind k);  ///< "tet-box", "hex-grid", "prism-tet"
std::optional<VolumeGridKind> parse_volume_grid_kind(const std::string& name);

struct VolumeGridOptions {
  uint64_t seed = 1;
  VolumeGridKind kind = VolumeGridKind::Tetrahedra;
  int nx = 8, ny = 8, nz = 8;  ///< cubes along each axis
  double size = 1;             ///< the box's side
  /// Largest offset of an interior node per axis, as a fraction of the cube side. A move that
  /// would leave a cell around the node below `min_quality` (mean ratio) is retried smaller.
  double jitter = 0.3;
  double min_quality = 0.05;
};

/// The grid of `options.kind`, interior nodes jittered. O(cells); about 1 s per million cells.
VolumeMesh generate_volume_grid(const VolumeGridOptions& options);

}  // namespace meshsmooth
