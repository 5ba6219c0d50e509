// Cell quality metrics for volume meshes. All are signed, in [-1, 1], 1 for the regular cell
// (the regular tetrahedron; the cube; the right prism over an equilateral triangle with square
// sides; the square pyramid with all edges equal) and <= 0 for a degenerate or inverted one.
// Each is relative to the cell's first corner and rescaled by its extent, so a cell far from the
// origin or at 1e+-150 scale scores what it scores at the origin (issue 15). O(corners), no
// allocation. Derivations: docs/volume.md.
#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/volume/volume_mesh.h"

namespace meshsmooth {

enum class VolumeMetric {
  MeanRatio,       ///< every type; the GETMe family's measure and the SSO's default
  ScaledJacobian,  ///< min corner determinant over edge lengths, divided by the regular cell's
  RadiusRatio,     ///< 3 r_in / R_circ for tetrahedra; other types fall back to the mean ratio
};

const char* volume_metric_name(VolumeMetric m);  ///< "mean-ratio", "scaled-jacobian", ...
std::optional<VolumeMetric> parse_volume_metric(const std::string& name);

/// Mean ratio of a tetrahedron: 12 (3|V|)^(2/3) / sum of squared edge lengths, signed by V.
double tet_mean_ratio(const Vec3* p);

/// Mean ratio of a cell: tetrahedra by tet_mean_ratio; the others over their corner tetrahedra
/// (cell_corner_table): S_k = D_k W^-1 with W the regular cell's corner, q_k = 3 det(S_k)^(2/3) /
/// |S_k|_F^2 (signed by det S_k). The mean of q_k when every det S_k > 0, else the minimum q_k.
double cell_mean_ratio(CellType t, const Vec3* p);

/// min_k det D_k / (|d1| |d2| |d3|), divided by the regular cell's value, clamped to [-1, 1].
double cell_scaled_jacobian(CellType t, const Vec3* p);

/// Radius ratio 3 r_in / R_circ of a tetrahedron, signed by its volume (0 when degenerate).
double tet_radius_ratio(const Vec3* p);

/// Quality of a cell under `metric` (radius ratio: tetrahedra only, else the mean ratio). Never
/// NaN: a cell with a non-finite corner scores -1.
double cell_quality(VolumeMetric metric, CellType t, const Vec3* p);
double cell_quality(const VolumeMesh& mesh, size_t c, VolumeMetric metric);
/// The lowest quality over cells[0..count) with the corners at `x` (1 for no cell): the baselines'
/// test that a node's move keeps its cells' minimum.
double min_cell_quality(const VolumeMesh& mesh, const uint32_t* cells, size_t count,
                        VolumeMetric metric, const std::vector<Vec3>& x);

/// True when every corner Jacobian of the cell has a positive determinant: the engine's valid
/// cell (the validity guard keeps valid cells valid).
bool cell_is_valid(CellType t, const Vec3* p);

struct VolumeQualitySummary {
  double mean = 0, min = 0;
  size_t invalid = 0;  ///< cells that are not cell_is_valid
};

/// Mean and minimum of cell_quality and the invalid count, summed in cell order (the same bits
/// for every thread count). `points` replaces mesh.points when not null. O(corners).
VolumeQualitySummary summarize_volume_quality(const VolumeMesh& mesh, VolumeMetric metric,
                                              const std::vector<Vec3>* points = nullptr);

}  // namespace meshsmooth
