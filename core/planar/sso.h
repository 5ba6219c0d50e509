// The stretching-shrinking operation (SSO) of Sun, Zhang & Gou (2015), section 3, on one planar
// polygon: stretch every corner along the normal of the segment joining its two neighbours
// (eq. 3, 6), then shrink about the original vertex centroid so the mean edge length is kept
// (eq. 5). A pure function of the corners, so the smoother, the finish pass and the editor's
// inspector (the paper's Figures 1-2) all share it.
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"
#include "core/quality/quality.h"

namespace meshsmooth {

/// The scalars of one SSO, for reports and the inspector.
struct SsoFactors {
  double q_before = 0;  ///< quality of the input corners (the metric given)
  double lambda = 0;    ///< stretch length, eq. 4: sigma * (1 - q_drive) * mean edge length
  double k = 1;         ///< shrink factor, eq. 5: mean edge length before / after stretching
  double q_after = 0;   ///< quality of the shrunk corners (the metric given)
};

/// Stretch direction of corner i (eq. 3): the unit normal of the segment p_{i-1} -> p_{i+1} on
/// the side of p_i for a counter-clockwise polygon, unit(rot90ccw(p_{i-1} - p_{i+1})). Zero when
/// the two neighbours coincide (no direction is defined; the corner is then not stretched).
Vec2 stretch_direction(const Vec2* p, int n, int i);

/// One SSO on the counter-clockwise polygon p[0..n). Writes the shrunk corners p'' to `shrunk`
/// and, when `stretched` is not null, the stretched corners p' to it. `metric` scores q_before and
/// q_after (Auto = radius ratio for triangles, mean ratio otherwise); `lambda_metric` is the q that
/// drives the stretch length in eq. 4 (the paper uses the same metric; pass `metric`). `sigma`
/// scales lambda (the paper: 1). A degenerate polygon (mean edge length 0) is returned unchanged.
/// Cost O(n) plus two quality evaluations; no allocation.
SsoFactors sso_deform(const Vec2* p, int n, Metric metric, Metric lambda_metric, double sigma,
                      Vec2* shrunk, Vec2* stretched = nullptr);

/// Everything the inspector draws for one element: input, stretched and shrunk corners, the
/// stretch directions, the two centroids and the factors.
struct ElementDeformation {
  std::vector<Vec2> corners, directions, stretched, shrunk;
  Vec2 centroid_before, centroid_stretched;
  SsoFactors factors;
};

/// `lambda_metric` drives eq. 4 (see sso_deform); the 3-argument form uses `metric`, as the paper.
ElementDeformation deform_element(const std::vector<Vec2>& corners, Metric metric, double sigma,
                                  Metric lambda_metric);
inline ElementDeformation deform_element(const std::vector<Vec2>& corners, Metric metric,
                                         double sigma) {
  return deform_element(corners, metric, sigma, metric);
}

/// Vertex centroid and mean edge length of a polygon (the two quantities eq. 5 keeps).
Vec2 vertex_centroid(const Vec2* p, int n);
double polygon_mean_edge_length(const Vec2* p, int n);

/// True when every corner of the polygon turns left (cross product of its two edges > 0): a
/// strictly convex, counter-clockwise element. This is the engine's notion of a valid element
/// (for a triangle: positive area; for n >= 4 a reflex or inverted corner makes it invalid, as it
/// does for the mean ratio and the scaled Jacobian).
bool polygon_is_valid(const Vec2* p, int n);

// ---- The SSO cycle (Algorithm 1, eq. 7) ----------------------------------------------------

/// How each element's deformed copy of a node is weighted in eq. 7.
enum class WeightMode {
  QualityGain,  ///< the paper's eq. 7: w = q(p'') - q(p), floored at `gain_floor`
  Equal,        ///< w = 1: the plain mean of the deformed copies
  OneMinusQ,    ///< GETMe-style w = (1 - q(p))^eta, floored at `gain_floor`
};

const char* weight_mode_name(WeightMode w);  ///< "quality-gain", "equal", "one-minus-q"

struct SsoCycleParams {
  Metric metric = Metric::Auto;         ///< q in the weights and in q_before / q_after
  Metric lambda_metric = Metric::Auto;  ///< q that drives the stretch length (eq. 4)
  double stretch = 1.0;                 ///< stretch scale sigma (eq. 4); the paper: 1
  WeightMode weights = WeightMode::QualityGain;
  double eta = 1.0;  ///< exponent of OneMinusQ
  /// Smallest eq. 7 weight (1e-6): the gain is zero for a regular element and can be negative;
  /// the floor keeps eq. 7 defined and is far below any gain that matters (docs/tuning.md).
  double gain_floor = 1e-6;
};

/// Loops over fewer elements or nodes than this run on one thread: below it the cost of waking
/// the OpenMP team exceeds the work (and on a busy machine by far). Results do not depend on it.
constexpr long kParallelMinItems = 4096;

/// For every incidence j of mesh.node_elems (node i, element e = node_elems[j], in CSR order) the
/// slot elem_offsets[e] + (position of i in e): where i's deformed copy lies in a per-corner
/// buffer aligned with elem_nodes. Computed once per mesh; memory O(corners).
std::vector<uint32_t> incidence_corner_slots(const Mesh& mesh);

/// Buffers reused by sso_cycle_positions across cycles (no allocation per cycle).
struct SsoCycleBuffers {
  std::vector<Vec2> corners;  ///< deformed corners, aligned with elem_nodes
  /// Each corner's element's eq. 7 weight (empty: unit weights).
  std::vector<double> corner_weight;
};

/// The same parameters (a cycle computed under one is the cycle under the other).
bool operator==(const SsoCycleParams& a, const SsoCycleParams& b);

/// Stage 1 of a cycle (Algorithm 1, step 2): every element deformed on its own (eq. 3-6) into
/// buffers.corners, aligned with elem_nodes, with its eq. 7 weight.
void sso_deform_elements(const Mesh& mesh, const SsoCycleParams& params, SsoCycleBuffers& buffers);

/// Stage 2 (step 3, eq. 7): every node with movable[i] != 0 becomes the weighted mean of its
/// deformed copies in buffers (from stage 1 on the same positions), summed in the fixed CSR order
/// of node_elems (`slots`: incidence_corner_slots); every other node keeps its position. Writes xy
/// positions to `out`.
void sso_gather_nodes(const Mesh& mesh, const std::vector<uint32_t>& slots,
                      const SsoCycleParams& params, const std::vector<uint8_t>& movable,
                      const SsoCycleBuffers& buffers, std::vector<Vec2>& out);

/// Mean and minimum element quality (the two a cycle's report needs).
struct MeanMin {
  double mean = 0, min = 0;
};

/// The check of a planar state in one pass over the elements: valid[e] = polygon_is_valid, and
/// the mean and minimum of element_quality under `metric` with mean_and_min's bits (no quality
/// array). `positions` (one per node) replaces mesh.points when not null. Returns the number of
/// invalid elements. Triangles under the radius ratio go eight at a time through
/// check_triangle_lanes.
size_t sso_check_positions(const Mesh& mesh, Metric metric, const std::vector<Vec2>* positions,
                           std::vector<uint8_t>& valid, MeanMin& summary);

/// One SSO cycle on a planar mesh: every element is deformed independently (eq. 3-6), then every
/// node with movable[i] != 0 becomes the weighted mean of its deformed copies (eq. 7), gathered in
/// the fixed CSR order of node_elems; every other node keeps its position. No scatter-add, so the
/// result is bit-identical for any number of OpenMP threads. Writes xy positions to `out`.
/// Cost O(corners) per cycle.
void sso_cycle_positions(const Mesh& mesh, const std::vector<uint32_t>& slots,
                         const SsoCycleParams& params, const std::vector<uint8_t>& movable,
                         SsoCycleBuffers& buffers, std::vector<Vec2>& out);

}  // namespace meshsmooth
