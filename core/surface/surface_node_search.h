// Optimising one free node of a surface mesh on its own, the surface counterpart of
// core/passes/node_search.h: the position on the surface (or its feature line) that maximises the
// minimum quality of the node's elements, all other nodes held. The search moves in the node's
// tangent plane and puts every trial position back where the node may go (SurfaceSso::constrain),
// so the elements it rates are the ones the mesh would have.
#pragma once
#include <cstdint>

#include "core/mesh/mesh.h"
#include "core/quality/quality.h"
#include "core/surface/sso_surface.h"

namespace ms {

/// Minimum quality over the elements of `node` with the node at `at` (the other nodes as they
/// are), or -1 when one of them is invalid there (surface_element_is_valid). Only whether the
/// result exceeds `needed` is exact: once it cannot, some value <= needed is returned early.
/// Leaves the mesh as it was.
double surface_node_min_quality(Mesh& mesh, uint32_t node, Vec3 at, Metric metric, double needed);

struct SurfaceNodeSearchOptions {
  /// The first step, as a fraction of the mean edge length of the node's elements (the planar
  /// search's 0.25: leaves a poor arrangement without jumping over the ring).
  double initial_step = 0.25;
  /// Stop below this fraction of the mean edge length (1e-2: the finish pass comes back to the
  /// node as its neighbours move, so a rough optimum each time is enough; 1e-4 cost twice the
  /// time for the same final minimum on the results surfaces).
  double final_step = 1e-2;
  int max_evaluations = 30;  ///< trial positions at most, each a closest-point query
};

struct SurfaceNodeSearchResult {
  Vec3 position;           ///< on the node's surface or feature line
  double min_quality = 0;  ///< surface_node_min_quality there
  int evaluations = 0;
};

/// Compass search in 8 directions of the node's tangent plane (normal: the area-weighted normal
/// of its elements), halving the step when no direction raises the minimum, started from the
/// better of the current position and the tangential mean of its neighbours. Deterministic.
/// Cost O(max_evaluations * (elements around the node + one closest-point query)).
SurfaceNodeSearchResult best_surface_position(Mesh& mesh, const SurfaceSso& sso, uint32_t node,
                                              Metric metric,
                                              const SurfaceNodeSearchOptions& options = {});

/// The tangential mean of the node's neighbours: their uniform average, minus its component
/// along the node's area-weighted normal (the tangential Laplacian's target, before the
/// projection onto the surface).
Vec3 tangential_neighbour_mean(const Mesh& mesh, uint32_t node);

}  // namespace ms
