// Seeded distortion of a mesh's free (non-boundary) nodes, for the test and benchmark generators:
// every function here moves interior nodes only, so the domain and its boundary nodes are kept
// exactly and fixed-boundary smoothing can undo the damage. Each needs a validated mesh (topology
// built) and measures quality with Metric::Auto (radius ratio for triangles, mean ratio otherwise).
#pragma once
#include <vector>

#include "core/mesh/mesh.h"
#include "generate/random.h"

namespace meshsmooth {

/// Mean length of the element edges that meet at each node (0 for unreferenced nodes).
std::vector<double> node_local_size(const Mesh& mesh);

/// Visits the free nodes once in index order and moves each by a seeded uniform random offset
/// in a disc of radius amplitude * (its local size); a move is kept only if every element around
/// the node keeps quality >= min_quality (up to `tries` proposals, each half the last radius).
/// Cost O(corners * tries).
void jitter_free_nodes(Mesh& mesh, double amplitude, double min_quality, SeededRandom& rng,
                       int tries = 4);

struct DistortOptions {
  double target_mean = 0.5;   ///< stop once the mean quality is at or below this
  double min_quality = 0.02;  ///< no move may take an element below this
  double step = 0.35;         ///< proposal radius, as a fraction of the node's local size
  int max_sweeps = 200;       ///< give up (returning the mean reached) after this many sweeps
};

/// Worsens the mesh towards a target mean quality while keeping it valid: sweeps over the free
/// nodes in seeded random order and keeps a random move only when it lowers the summed quality of
/// the node's elements and keeps each of them >= min_quality. Returns the mean quality reached.
double distort_to_mean_quality(Mesh& mesh, const DistortOptions& options, SeededRandom& rng);

/// Makes `count` elements nearly degenerate with quality close to `target_quality` (within 10%):
/// picks free nodes at random and slides each towards the line through the other corners of one
/// of its elements (a bisection on the distance), keeping every other element around the node
/// above target_quality. Returns how many were planted.
int plant_bad_elements(Mesh& mesh, double target_quality, int count, SeededRandom& rng);

/// Displaces the free nodes by uniform random offsets in a disc whose radius grows (from 0.3 times
/// the local size, by 25% per try) until at least `inverted_fraction` of the elements have a
/// non-positive signed area. Connectivity is unchanged and the boundary is fixed, so the summed
/// signed area (the domain's area) and therefore the mesh's orientation are kept. Returns the
/// fraction reached.
double tangle_free_nodes(Mesh& mesh, double inverted_fraction, SeededRandom& rng);

}  // namespace meshsmooth
