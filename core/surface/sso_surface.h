// SSO-QEM smoothing of surface meshes (Sun, Zhang & Gou 2015, section 4, eq. 8-10, Algorithm 2),
// with two additions surface tools are expected to have: projection of moved nodes back onto the
// surface as loaded (closest point through core/surface/bvh.h) and feature lines
// (core/surface/features.h).
//
// Per element, in its own plane (the best-fit plane through its vertex centroid, normal the Newell
// normal, seen from the side of its loaded normal): stretch exactly as the planar SSO (eq. 3-4,
// 6), then shrink about the centroid by the factor k that minimises the element's total quadric
// error (eq. 9-10). With c the centroid, d_i = p'_i - c' the stretched corners about their own
// centroid and Q_i = [[A_i, b_i], [b_i^T, c_i]] the node quadrics (eq. 8), the shrunk corner is
// c + k d_i and
//     E(k) = sum_i Q_i(c + k d_i) = alpha k^2 + 2 beta k + gamma,
//     alpha = sum_i d_i^T A_i d_i,  beta = sum_i d_i^T (A_i (c - o_i) + b_i),
// (Q_i held relative to o_i, node i as loaded: core/surface/quadric.h), so E is a parabola in k
// with its minimum at k* = -beta / alpha (alpha >= 0, A_i being sums of n n^T). Shrinking is a
// similarity, so k changes the element's size, never its shape or quality. Where every plane of the
// neighbourhood contains the move directions (a flat neighbourhood) E is constant in k and the
// planar k (mean edge length kept, eq. 5) is used; see SurfaceSsoOptions::flat_tolerance.
// Measurements behind the defaults: docs/tuning.md, section Surface.
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/passes/guard.h"
#include "core/planar/sso.h"
#include "core/quality/quality.h"
#include "core/surface/bvh.h"
#include "core/surface/features.h"
#include "core/surface/quadric.h"
#include "core/surface/surface_walk.h"

namespace meshsmooth {

/// The shrink factor of eq. 9-10 and how it was chosen.
struct QemShrink {
  double k = 1;                           ///< the factor used
  double k_planar = 1;                    ///< eq. 5's factor (mean edge length kept)
  double k_qem = 1;                       ///< -beta / alpha (equal to k_planar when flat)
  double alpha = 0, beta = 0, gamma = 0;  ///< E(k) = alpha k^2 + 2 beta k + gamma
  /// alpha / sum_i |d_i|^2 trace(A_i): the weighted mean squared sine between the move directions
  /// and the neighbourhood's planes, in [0, 1]; 0 for a flat neighbourhood.
  double curvature = 0;
  bool flat = false;  ///< the planar k was used
};

/// The coefficients of E(k) (eq. 9-10) for shrunk corners c + k d_i, and the minimiser, with the
/// fallback rule of SurfaceSsoOptions. `quadrics[i]` belongs to corner i.
QemShrink qem_shrink_factor(Vec3 c, const Vec3* d, const Quadric* const* quadrics, int n,
                            double k_planar, double flat_tolerance, double k_range);

/// One SSO-QEM deformation of the surface polygon p[0..n) (Algorithm 2, step 3). `ref_normal` is
/// its loaded normal: the polygon is deformed as seen from that side, so an element whose normal
/// has turned against it is stretched as an inverted planar element is. Writes the shrunk corners
/// (in the element's plane) to `shrunk`. A degenerate polygon (zero normal or zero mean edge
/// length) is returned unchanged with factors.q_after = factors.q_before. Null `quadrics`: eq. 5's
/// k (SurfaceSsoOptions::Shrink::MeanEdge), as a flat neighbourhood gets.
SsoFactors sso_surface_deform(const Vec3* p, int n, Vec3 ref_normal, const Quadric* const* quadrics,
                              const SsoCycleParams& params, double flat_tolerance, double k_range,
                              Vec3* shrunk, QemShrink* shrink = nullptr);

/// The tangential neighbour mean of `node` at `points`: the mean of the node's two neighbours
/// along each of its elements (on a closed ring every neighbour counts twice), less the part of
/// the move along `unit_normal` (the node's normal). The step of the surface polish
/// (core/surface/surface_polish.h); the node itself when it has no element.
Vec3 tangential_neighbour_mean(const Mesh& mesh, uint32_t node, const std::vector<Vec3>& points,
                               Vec3 unit_normal);

/// The largest and the mean distance from `previous` to `current` over the nodes with
/// movable[i] != 0 (0 when there are none): a cycle's move summary.
void movable_moves(const std::vector<uint8_t>& movable, const std::vector<Vec3>& previous,
                   const std::vector<Vec3>& current, double* max_move, double* mean_move);

/// A surface element is valid when it is not degenerate, its normal has not turned against its
/// loaded normal (dot > 0), and it is strictly convex in its own plane seen from that side.
bool surface_element_is_valid(const Mesh& mesh, size_t e);
size_t count_invalid_surface_elements(const Mesh& mesh);

struct SurfaceSsoOptions {
  SsoCycleParams cycle;  ///< metric, stretch sigma, eq. 7 weights: as the planar engine
  /// Project every moved node onto the surface as loaded after each cycle (on): QEM alone only
  /// slows the drift off a curved surface.
  bool project = true;
  /// Keep only the tangential part of each node's eq. 7 move before the projection (on; off = the
  /// paper's move): raw moves snap nodes onto the facets' edges, which costs mean quality.
  bool tangential = true;
  FeatureOptions features;
  /// How each element's shrink factor is chosen.
  enum class Shrink {
    Qem,       ///< eq. 9-10: k minimising the element's quadric error (the paper; --variant paper)
    MeanEdge,  ///< eq. 5: the planar engine's k (mean edge length kept)
  };
  /// MeanEdge: with the geometric guard holding the shape the quadric k only costs quality; Qem
  /// alone (the paper's variant) keeps nodes nearer the surface, as the paper says.
  Shrink shrink = Shrink::MeanEdge;
  /// Geometric guard: the farthest original samples may lie from the result and result samples
  /// from the original, in original mean edge lengths (0.05, the default tolerance, which
  /// core/surface/tolerance.h then makes exact; 0 = off).
  double max_deviation = 0.05;
  /// Below this QemShrink::curvature the neighbourhood is flat and eq. 5's k is used (1e-10:
  /// above the rounding noise of a plane, below the curvature of 0.01-degree creases).
  double flat_tolerance = 1e-10;
  /// k* is clamped to [k_planar / k_range, k_planar * k_range] (2): beyond, alpha is tiny and the
  /// minimum ill-conditioned, and the copy would pull its nodes across their neighbours.
  double k_range = 2.0;
  /// Validity guard (core/passes/guard.h, as the planar cycle; on): once the mesh is valid, no
  /// cycle makes an element invalid.
  bool guard = true;
  int guard_partial_rounds = 2;  ///< halfway pull-backs before a full reset (2)
  /// Quality floor with the guard (on): no element falls below the input's minimum quality, which
  /// a user expects of the worst element, and which the finish pass could not undo.
  bool keep_min_quality = true;
};

struct SurfaceCycleReport {
  bool guarded = false;
  size_t nodes_reset = 0;
  int guard_rounds = 0;
  size_t flat_elements = 0;  ///< elements shrunk with eq. 5's k (flat neighbourhood or rule)
  size_t deviating = 0;      ///< original nodes the geometric guard found too far (first round)
  double max_move = 0, mean_move = 0;
};

/// The surface cycle's fixed data, computed once from the mesh as loaded: node quadrics (eq. 8),
/// the BVH of the original triangles, feature lines, and which nodes may move.
class SurfaceSso {
 public:
  /// `original` must be validated (topology built). Nodes pinned in original.pinned or listed in
  /// `extra_pins` never move.
  SurfaceSso(const Mesh& original, const SurfaceSsoOptions& options,
             const std::vector<uint32_t>& extra_pins = {});

  SurfaceSsoOptions& options() { return options_; }
  const SurfaceSsoOptions& options() const { return options_; }
  /// Recomputes the movable nodes from pins (mesh pins or'ed with extra_pins) and the feature
  /// options (the feature lines are rebuilt from the original mesh).
  void refresh_constraints(const std::vector<uint8_t>& pinned);

  /// One SSO-QEM cycle on `mesh` (the same connectivity as the original) in place: Algorithm 2
  /// steps 3-4, then the feature / projection constraints and the guard. Cost O(corners) plus one
  /// BVH query per moved node.
  SurfaceCycleReport cycle(Mesh& mesh);

  /// One smart tangential Laplacian cycle on `mesh` through the same guards as cycle(): every
  /// movable node tries its tangential neighbour mean at the cycle's start (put back on its
  /// feature line or the surface) and takes it when that raises the summed `metric` quality of its
  /// elements by more than `min_gain`, its neighbours held, else the point halfway to it on the
  /// same terms, else stays; then no element may be invalid or below `floor` (-2: no floor), and
  /// the geometric guard holds. Jacobi, so the same for any thread count: the polish's step
  /// (core/surface/surface_polish.h). An invalid mesh is left as it is (guarded = false).
  /// `held` (if given): 1 for each node the guard kept from its proposal, else 0.
  SurfaceCycleReport laplace_cycle(Mesh& mesh, Metric metric, double floor, double min_gain,
                                   std::vector<uint8_t>* held = nullptr);

  /// Where a moved node may go: along its feature line, else onto the original surface when
  /// projecting, else anywhere.
  Vec3 constrain(size_t node, Vec3 p) const;

  /// constrain() for a node that moved to p from `on_surface`, usually a point of the original
  /// surface (then the projection query is bounded by |p - on_surface|). Same result; the
  /// projection walks from the node's last foot (project_from_foot).
  Vec3 constrain_from(size_t node, Vec3 p, Vec3 on_surface) const;

  /// p's closest point on the original surface, found by walking from original triangle `foot`
  /// (core/surface/surface_walk.h), then confirmed by a BVH query bounded by the walked distance
  /// (which opens almost nothing when p lies near the surface): exact, the distance of
  /// surface().closest_point(p) (the point itself may differ where two triangles tie).
  /// `within`: a distance at which some original triangle is known to lie (or infinity).
  ClosestPoint project_from_foot(Vec3 p, uint32_t foot, double within) const;

  /// The geometric guard around a local move (the finish pass, core/surface/surface_finish.h), with
  /// the current positions of `mesh`. Writes to `excess`, one entry per sample in an order that
  /// depends only on `elements` and the connectivity, the sample's distance when it lies farther
  /// than max_deviation, else 0. Samples: (a) the centroids, edge midpoints and centroid-to-corner
  /// halfway points of `elements`, against the original surface; (b) the original nodes, edge
  /// midpoints, centroids and halfway points of `elements`, against the current elements around
  /// their nodes. Denser than the cycle's samples, since a local move can take one node right
  /// to the limit; (b) looks only locally, so it may overstate a distance. Empty when
  /// max_deviation is 0.
  void local_deviation(const Mesh& mesh, const std::vector<uint32_t>& elements,
                       std::vector<double>* excess) const;

  const std::vector<uint8_t>& movable() const { return movable_; }
  const Mesh& original() const { return original_; }
  const FeatureLines& features() const { return features_; }
  const TriangleBvh& surface() const { return bvh_; }
  const SurfaceWalk& walker() const { return walk_; }
  const std::vector<Quadric>& quadrics() const { return quadrics_; }

 private:
  Mesh original_;
  SurfaceSsoOptions options_;
  std::vector<Quadric> quadrics_;
  TriangleBvh bvh_;
  TriangleBvh current_;  ///< the smoothed surface's BVH: the original's tree, refitted
  SurfaceWalk walk_;     ///< the original's triangles, numbered as bvh_'s, for projections
  /// Each node's foot: the original triangle its last projection landed on, where the next one
  /// starts walking. Only a starting point: a stale foot costs steps, not exactness.
  std::vector<uint32_t> foot_;
  /// constrain_from() that also records the node's new foot (nodes distinct when concurrent).
  Vec3 project_node(size_t node, Vec3 p, Vec3 on_surface);
  FeatureLines features_;
  std::vector<uint8_t> movable_;
  std::vector<uint32_t> slots_;
  std::vector<Vec3> corners_, previous_, proposal_;
  std::vector<double> weights_;
  std::vector<uint8_t> flat_;
  /// Each element's Newell normal at the cycle's start, for the nodes' tangent planes (computed
  /// once per element rather than once per corner).
  std::vector<Vec3> element_normals_;
  // The cycle's steps: Algorithm 2 step 3 (returns the elements shrunk with eq. 5's k), step 4
  // with the constraints, and the guards (core/passes/guard.h; CycleGuard is the surface's part).
  size_t deform_elements(const Mesh& mesh);
  void gather_nodes(Mesh& mesh);
  void guard(Mesh& mesh, SurfaceCycleReport& r, Metric metric, double floor);
  class CycleGuard;
  std::vector<uint8_t> accepted_;      ///< the validity guard's verdict per element
  std::vector<uint8_t> far_elements_;  ///< elements the geometric guard found too far
  std::vector<uint8_t> deviant_;       ///< original nodes whose samples were too far
  GuardBuffers guard_buffers_;
  /// Marks elements (bad) and nodes (deviant) that break max_deviation; returns how many samples
  /// did.
  size_t mark_deviations(const Mesh& mesh, std::vector<uint8_t>& bad,
                         std::vector<uint8_t>& deviant);
  /// True when p lies within the deviation limit of element `hint` or an element around its
  /// nodes (positions `points`, the original's connectivity); sets *found to that element and
  /// *distance to p's distance from it.
  bool near_element(const std::vector<Vec3>& points, uint32_t hint, Vec3 p, uint32_t* found,
                    double* distance) const;

  struct DeviationSample {
    Vec3 point;
    uint32_t a, b;  ///< the original nodes it belongs to (a == b for a node)
  };
  std::vector<DeviationSample> original_samples_;        ///< original nodes and edge midpoints
  std::vector<uint32_t> sample_hint_, element_hint_;     ///< element last found near each sample
  std::vector<uint8_t> sample_failed_, element_failed_;  ///< failed the last check
  /// Limit minus the distance last found from the hint element, less the moves since (< 0:
  /// search again); see mark_deviations.
  std::vector<double> sample_slack_, element_slack_;
  std::vector<double> move_;           ///< each node's move since the last deviation check
  std::vector<Vec3> checked_points_;   ///< the positions at the last deviation check
  std::vector<uint32_t> fan_element_;  ///< element of each fan triangle of the current mesh
  double deviation_limit_ = 0;         ///< max_deviation * original mean edge length
  double mean_edge_ = 0;               ///< the original's mean edge length
  double quality_floor_ = 0;           ///< the original's minimum quality under floor_metric_
  Metric floor_metric_ = Metric::Auto;
  bool floor_known_ = false;
};

}  // namespace meshsmooth
