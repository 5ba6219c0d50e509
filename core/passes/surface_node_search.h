// Optimising one free node of a surface mesh on its own, the surface counterpart of
// core/passes/node_search.h: the position that maximises the minimum quality of the node's
// elements, all other nodes held and the node kept where the surface smoother lets it go (on the
// surface as loaded, or on its feature line). Used by the worst-element explanation
// (core/passes/explain.h) for the ceiling a node can reach alone on a surface.
#pragma once
#include <cstdint>
#include <functional>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"
#include "core/quality/quality.h"

namespace meshsmooth {

/// Quality of surface element e (element_quality: in its own plane, seen from its loaded normal,
/// so a flipped element scores <= 0) with node `node` placed at `at`.
double surface_element_quality_with(const Mesh& mesh, size_t e, uint32_t node, Vec3 at,
                                    Metric metric);

struct SurfaceNodeSearchOptions {
  /// The first step, as a fraction of the mean edge length of the node's elements (as the
  /// planar search: big enough to leave a poor local arrangement, within the node's ring).
  double initial_step = 0.25;
  /// Stop when the step falls below this fraction of the mean edge length.
  double final_step = 1e-6;
  int max_evaluations = 600;
};

struct SurfaceNodeSearchResult {
  Vec3 position;
  double min_quality = 0;  ///< the minimum over the node's elements at `position`
  int evaluations = 0;
};

/// Compass search in the node's tangent plane (8 directions about the area-weighted normal of its
/// elements at the start), every probe moved through `place` (where the smoother would put the
/// node; empty: the probe itself), halving the step when no direction raises the minimum quality;
/// started from the better of the current position and the placed mean of the node's edge
/// neighbours. Deterministic. Precondition: mesh.dim == 3, topology built. Cost
/// O(max_evaluations * (elements around the node + one placement)).
SurfaceNodeSearchResult best_surface_position_for_node(
    const Mesh& mesh, uint32_t node, Metric metric,
    const std::function<Vec3(uint32_t, Vec3)>& place, const SurfaceNodeSearchOptions& options = {});

}  // namespace meshsmooth
