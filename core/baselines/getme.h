// GETMe, the geometric element transformation method of Vartziotis & Wipper (paper section 2,
// references [33, 34]), as a baseline: a per-element regularising polygon transformation, a
// simultaneous smoothing loop (all elements transformed, nodes set to the mean of their
// transformed copies, invalid results reset) and a sequential pass (worst element first, small
// relaxed steps). Quality is the mean ratio throughout, as in the GETMe papers.
//
// Conventions shared with the rest of the engine: planar meshes only (mesh.dim == 2; x and y move,
// z is left untouched); elements counter-clockwise (validate_mesh orients them); a node moves only
// if it is free: not on the boundary, not pinned and used by at least one element.
#pragma once
#include <cstddef>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"

namespace meshsmooth {

/// Parameters of the generalised GETMe polygon transformation.
struct GetmeTransformParams {
  double lambda = 0.5;  ///< subdivision ratio of the construction, in [0, 1); 1/2 as in [34]
  /// Base angle of the construction in radians; 0 selects getme_default_theta(n).
  double theta = 0;
};

/// pi/4 for triangles, pi/6 for quadrilaterals, pi/n for n >= 5.
double getme_default_theta(int n);

/// The raw transformation, before scaling: for a counter-clockwise polygon z_0..z_{n-1} (indices
/// mod n), z'_k = c1 R(z_{k+1} - z_{k-1}) + c2 (z_{k-1} + z_{k+1}) + c3 z_k with R(x, y) = (y, -x)
/// (a clockwise quarter turn), c1 = (1 - lambda) tan(theta), c2 = lambda (1 - lambda) - c1^2,
/// c3 = 1 - 2 c2. Keeps the vertex centroid; a regular counter-clockwise n-gon is mapped to a
/// scaled copy of itself. `in` and `out` must not overlap; 3 <= n <= kMaxElementSize.
void getme_transform_polygon(const Vec2* in, int n, Vec2* out, const GetmeTransformParams& params);

/// The GETMe element transformation: getme_transform_polygon followed by scaling about the
/// original vertex centroid so that the perimeter is the original one. A regular n-gon is a fixed
/// point. A degenerate result (zero perimeter) returns the input unchanged. Pure; `in` and `out`
/// must not overlap.
void getme_transform_element(const Vec2* in, int n, Vec2* out,
                             const GetmeTransformParams& params = {});

/// What one simultaneous GETMe cycle did.
struct GetmeCycleReport {
  size_t nodes_moved = 0;       ///< free nodes whose position changed (after the guard)
  size_t nodes_reset = 0;       ///< nodes the validity guard put back to their previous position
  int guard_passes = 0;         ///< rounds of the reset loop (0: nothing was invalid)
  double max_move = 0;          ///< largest node displacement
  double mean_move = 0;         ///< mean displacement over all free nodes
  double mean_quality = 0;      ///< mean ratio after the cycle: mean over elements
  double min_quality = 0;       ///< and minimum
  size_t invalid_elements = 0;  ///< elements with mean ratio <= 0 after the cycle
};

struct GetmeSimultaneousOptions {
  GetmeTransformParams transform;
  /// Weight exponent: a node's new position is the mean of its transformed copies weighted by
  /// (1 - q_e)^eta, q_e the mean ratio of element e before the cycle. 0 = plain mean.
  double eta = 0;
  /// Stop when a cycle raises the mean quality by less than this.
  double tol = 1e-4;
  int max_cycles = 1000;  ///< hard cap on cycles
};

/// One simultaneous GETMe cycle ([34]): every element is transformed (getme_transform_element)
/// into a per-corner buffer; every free node becomes the weighted mean of its transformed copies,
/// gathered in node_elems order (deterministic, independent of any parallel split). Validity
/// guard: every element that was valid (mean ratio > 0) before the cycle and is not after it has
/// all its nodes reset to their previous positions; this repeats until no such element is left
/// (each pass decides from the state before its resets, so the outcome does not depend on the
/// order of elements). On a valid mesh this is exactly "reset invalid elements until none is
/// invalid"; on a tangled mesh already-invalid elements are allowed to move, so GETMe can
/// untangle. Preconditions: mesh.dim == 2, topology built (throws std::invalid_argument).
/// Cost O(corners) per cycle plus O(touched corners) per guard pass, memory O(corners).
GetmeCycleReport getme_simultaneous_cycle(Mesh& mesh, const GetmeSimultaneousOptions& options = {});

/// Outcome of a GETMe run (simultaneous, sequential or both). Qualities are mean ratio.
struct GetmeResult {
  int cycles = 0;             ///< simultaneous cycles run
  size_t steps = 0;           ///< sequential: element transformations tried
  size_t steps_accepted = 0;  ///< sequential: of those, kept (valid)
  int rounds = 0;             ///< sequential: rounds of steps_per_round steps
  size_t nodes_reset = 0;     ///< simultaneous: node resets by the guard, summed over cycles
  double mean_before = 0, min_before = 0;
  double mean_after = 0, min_after = 0;
  size_t invalid_after = 0;  ///< elements with mean ratio <= 0 in the returned state
  double seconds = 0;        ///< wall-clock time
};

/// Simultaneous GETMe: getme_simultaneous_cycle until the mean quality gains less than
/// options.tol in a cycle (or max_cycles); the mesh is left in the best state seen: fewest invalid
/// elements, then highest mean quality (the input state included).
GetmeResult getme_simultaneous(Mesh& mesh, const GetmeSimultaneousOptions& options = {});

struct GetmeSequentialOptions {
  GetmeTransformParams transform;
  /// Relaxation: the free nodes of the transformed element move to (1 - rho) x + rho x', x' the
  /// node's position in the transformed element.
  double rho = 0.01;
  int steps_per_round = 100;
  /// Stop after this many consecutive rounds without a rise of the mesh's minimum quality above
  /// the best seen.
  int rounds_without_gain = 20;
  /// A rise smaller than this does not count as a gain (in floating point the minimum can creep up
  /// by 1e-12 per round for thousands of rounds while converging to a value it cannot exceed).
  double min_gain = 1e-6;
  size_t max_steps = 2000000;  ///< hard cap on element transformations
};

/// Sequential GETMe ([33]): repeatedly takes the element of lowest mean ratio (a min-heap with
/// lazy updates), transforms it, relaxes its free nodes towards the transformed positions and
/// keeps the step only if no element around the moved nodes turns invalid (valid before, mean
/// ratio <= 0 after). An element whose step was refused is set aside until one of its nodes moves;
/// elements without free nodes are never chosen. Stops after rounds_without_gain rounds of
/// steps_per_round steps in which the minimum quality did not rise by more than min_gain over the
/// best seen, or when no element is left to try; the mesh is left in the state of the best minimum
/// quality seen at a round's end (the input included). Deterministic (heap ties broken by index).
/// Cost O(corners around the element * log elements) per step, plus O(corners) once; memory
/// O(nodes + elements) (the best state is kept as an undo log, not as per-round snapshots).
GetmeResult getme_sequential(Mesh& mesh, const GetmeSequentialOptions& options = {});

struct GetmeOptions {
  GetmeSimultaneousOptions simultaneous;
  GetmeSequentialOptions sequential;
};

struct GetmeSmoothResult {
  GetmeResult simultaneous, sequential;
  double mean_before = 0, min_before = 0;
  double mean_after = 0, min_after = 0;
  size_t invalid_after = 0;
  double seconds = 0;
};

/// The full GETMe pipeline as its authors use it: getme_simultaneous, then getme_sequential to
/// lift the worst elements.
GetmeSmoothResult getme_smooth(Mesh& mesh, const GetmeOptions& options = {});

}  // namespace meshsmooth
