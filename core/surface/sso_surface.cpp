#include "core/surface/sso_surface.h"

#include <algorithm>
#include <cmath>

#include "core/detail/corner_scratch.h"
#include "core/mesh/error.h"
#include "core/passes/surface_node_search.h"

namespace meshsmooth {

namespace {

// The face samples of polygon v[0..n) with corners `points`: per fan triangle (v0, vt, vt+1), the
// surface compare measures, its centroid and the points halfway from it to each of its corners;
// f(point, corner) with corner -1 for the centroid. For a triangle, its own centroid and halfway
// points. A warped quad's own centroid lies off its fan triangles by half the warp: on a Gmsh quad
// surface every such sample was "too far" before anything moved, and the guard reset every node.
template <class F>
void for_each_face_sample(const std::vector<Vec3>& points, const uint32_t* v, int n, F&& f) {
  for (int t = 1; t + 1 < n; ++t) {
    const int corner[3] = {0, t, t + 1};
    Vec3 c{};
    for (int k = 0; k < 3; ++k) c += points[v[corner[k]]];
    c = (1.0 / 3) * c;
    f(c, -1);
    for (int k = 0; k < 3; ++k) f(0.5 * (c + points[v[corner[k]]]), corner[k]);
  }
}

}  // namespace

namespace {

// Below this many items a loop runs on one thread: starting an OpenMP team costs more than the
// work, and far more when the cores are shared (the engine measured 70x on small meshes).
constexpr long kParallelMin = 4096;

// The element's own plane: through its vertex centroid, normal the Newell normal turned to the
// side of the loaded normal, u along the first edge's projection, v = n x u.
struct PlaneFrame {
  Vec3 c, u, v;
  Vec3 lift(Vec2 x) const { return c + x.x * u + x.y * v; }
  Vec3 lift_direction(Vec2 x) const { return x.x * u + x.y * v; }
  Vec2 local(Vec3 p) const { return {dot(p - c, u), dot(p - c, v)}; }
};

bool element_frame(const Vec3* p, int n, Vec3 ref_normal, PlaneFrame* f) {
  Vec3 c{};
  for (int i = 0; i < n; ++i) c += p[i];
  c = (1.0 / n) * c;
  Vec3 w{};
  for (int i = 0; i < n; ++i) w += cross(p[i] - c, p[(i + 1) % n] - c);
  const double len = norm(w);
  if (!(len > 0)) return false;
  w = (1.0 / len) * w;
  // Seen from the loaded normal's side: a flipped element then runs clockwise in the frame and is
  // stretched as an inverted planar element is.
  if (dot(w, ref_normal) < 0) w = -w;
  Vec3 u = p[1] - p[0];
  u = u - dot(u, w) * w;
  if (!(norm(u) > 0)) {
    u = std::fabs(w.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    u = u - dot(u, w) * w;
  }
  u = normalized(u);
  f->c = c;
  f->u = u;
  f->v = cross(w, u);
  return true;
}

// Newell normal of element e with the given positions (unnormalised: its length is twice the
// area, so sums of them are area-weighted). Relative to the first corner: on absolute points the
// products grow with the distance from the origin and cancel (at 1e9 a unit element's normal is
// lost in their rounding); the first and last edge add nothing relative to it.
Vec3 newell_normal_of(const Mesh& mesh, size_t e, const std::vector<Vec3>& points) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  const Vec3 o = points[v[0]];
  Vec3 s{};
  for (int i = 1; i + 1 < n; ++i) s += cross(points[v[i]] - o, points[v[i + 1]] - o);
  return s;
}

}  // namespace

Vec3 tangential_neighbour_mean(const Mesh& mesh, uint32_t node, const std::vector<Vec3>& points,
                               Vec3 unit_normal) {
  Vec3 sum{};
  int count = 0;
  for (uint32_t j = mesh.node_elem_offsets[node]; j < mesh.node_elem_offsets[node + 1]; ++j) {
    const uint32_t* v = mesh.element(mesh.node_elems[j]);
    const int n = mesh.element_size(mesh.node_elems[j]);
    for (int i = 0; i < n; ++i)
      if (v[i] == node) {
        sum += points[v[(i + 1) % n]] + points[v[(i + n - 1) % n]];
        count += 2;
      }
  }
  const Vec3 x = points[node];
  if (count == 0) return x;
  const Vec3 d = (1.0 / count) * sum - x;
  return x + (d - dot(d, unit_normal) * unit_normal);
}

namespace {

// The guard's test of one element with one projection into its plane: invalid (as
// surface_element_is_valid) or valid with a quality (as element_quality) below `floor`.
uint8_t surface_element_rejected(const Mesh& mesh, size_t e, Metric metric, double floor) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  Vec3 p[kMaxElementSize];
  for (int i = 0; i < n; ++i) p[i] = mesh.points[v[i]];
  const Vec3 ref = e < mesh.ref_normals.size() ? mesh.ref_normals[e] : Vec3{0, 0, 1};
  if (n == 3 && (metric == Metric::Auto || metric == Metric::RadiusRatio)) {
    // Valid: facing its loaded side (a triangle is convex); then the floor.
    if (!(dot(cross(p[1] - p[0], p[2] - p[0]), ref) > 0)) return 1;
    return floor > -1 && radius_ratio_3d(p[0], p[1], p[2], ref) < floor ? 1 : 0;
  }
  CornerScratch local;
  double sign = 1;
  if (!project_to_own_plane(p, n, ref, local, &sign) || sign < 0 || !polygon_is_valid(local, n))
    return 1;
  return floor > -1 && polygon_quality(metric, local, n) < floor ? 1 : 0;
}

}  // namespace

QemShrink qem_shrink_factor(Vec3 c, const Vec3* d, const Quadric* const* quadrics, int n,
                            double k_planar, double flat_tolerance, double k_range) {
  QemShrink s;
  s.k_planar = k_planar;
  double scale = 0;
  for (int i = 0; i < n; ++i) {
    const Quadric& q = *quadrics[i];
    s.alpha += dot(d[i], q.apply_a(d[i]));
    s.beta += dot(d[i], q.half_gradient(c));
    s.gamma += q.evaluate(c);
    scale += dot(d[i], d[i]) * q.trace_a();
  }
  s.curvature = scale > 0 ? std::max(0.0, s.alpha) / scale : 0.0;
  s.flat = !(s.curvature >= flat_tolerance);
  if (s.flat) {
    s.k_qem = s.k = k_planar;
    return s;
  }
  // dE/dk = 2 alpha k + 2 beta = 0 (eq. 10 minimised in closed form).
  s.k_qem = -s.beta / s.alpha;
  s.k = std::clamp(s.k_qem, k_planar / k_range, k_planar * k_range);
  return s;
}

SsoFactors sso_surface_deform(const Vec3* p, int n, Vec3 ref_normal, const Quadric* const* quadrics,
                              const SsoCycleParams& params, double flat_tolerance, double k_range,
                              Vec3* shrunk, QemShrink* shrink) {
  PlaneFrame frame;
  if (!element_frame(p, n, ref_normal, &frame)) {
    for (int i = 0; i < n; ++i) shrunk[i] = p[i];
    if (shrink) *shrink = QemShrink{};
    return SsoFactors{};
  }
  CornerScratch local, stretched, planar;
  for (int i = 0; i < n; ++i) local[i] = frame.local(p[i]);
  // Algorithm 2 step 3: the stretch is the planar one, in the element's plane (eq. 3-4, 6); the
  // planar engine's shrink (eq. 5) comes with it and is the fallback for a flat neighbourhood.
  SsoFactors f =
      sso_deform(local, n, params.metric, params.lambda_metric, params.stretch, planar, stretched);
  if (f.lambda == 0 && f.k == 1) {  // nothing to do (regular or degenerate): no move
    for (int i = 0; i < n; ++i) shrunk[i] = frame.lift(planar[i]);
    if (shrink) *shrink = QemShrink{};
    return f;
  }
  if (!quadrics) {  // eq. 5's k asked for: the planar shrink as it is
    for (int i = 0; i < n; ++i) shrunk[i] = frame.lift(planar[i]);
    if (shrink) {
      *shrink = QemShrink{};
      shrink->k = shrink->k_planar = shrink->k_qem = f.k;
      shrink->flat = true;
    }
    return f;
  }
  const Vec2 c = vertex_centroid(local, n);
  const Vec2 c_stretched = vertex_centroid(stretched, n);
  Vec3 d[kMaxElementSize];
  for (int i = 0; i < n; ++i) d[i] = frame.lift_direction(stretched[i] - c_stretched);
  const QemShrink s =
      qem_shrink_factor(frame.lift(c), d, quadrics, n, f.k, flat_tolerance, k_range);
  if (s.flat) {
    for (int i = 0; i < n; ++i) shrunk[i] = frame.lift(planar[i]);
  } else {
    for (int i = 0; i < n; ++i) shrunk[i] = frame.lift(c + s.k * (stretched[i] - c_stretched));
    f.k = s.k;  // a similarity: q_after is unchanged
  }
  if (shrink) *shrink = s;
  return f;
}

bool surface_element_is_valid(const Mesh& mesh, size_t e) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  Vec3 p[kMaxElementSize];
  for (int i = 0; i < n; ++i) p[i] = mesh.points[v[i]];
  const Vec3 ref = e < mesh.ref_normals.size() ? mesh.ref_normals[e] : Vec3{0, 0, 1};
  // A triangle is convex: valid when it faces its loaded side.
  if (n == 3) return dot(cross(p[1] - p[0], p[2] - p[0]), ref) > 0;
  CornerScratch local;
  double sign = 1;
  if (!project_to_own_plane(p, n, ref, local, &sign) || sign < 0) return false;
  return polygon_is_valid(local, n);
}

size_t count_invalid_surface_elements(const Mesh& mesh) {
  const long ne = long(mesh.num_elements());
  size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count) if (ne > kParallelMin)
  for (long e = 0; e < ne; ++e) count += surface_element_is_valid(mesh, size_t(e)) ? 0 : 1;
  return count;
}

// ---- the cycle ----------------------------------------------------------------------------------

SurfaceSso::SurfaceSso(const Mesh& original, const SurfaceSsoOptions& options,
                       const std::vector<uint32_t>& extra_pins)
    : original_(original), options_(options) {
  if (original_.node_elem_offsets.size() != original_.num_nodes() + 1) build_topology(original_);
  if (original_.ref_normals.size() != original_.num_elements()) {
    original_.ref_normals.resize(original_.num_elements());
    for (size_t e = 0; e < original_.num_elements(); ++e)
      original_.ref_normals[e] = normalized(newell_normal(original_, e));
  }
  quadrics_ = node_quadrics(original_);
  mean_edge_ = mean_edge_length(original_);
  for (size_t e = 0; e < original_.num_elements(); ++e) {
    const uint32_t* v = original_.element(e);
    const int n = original_.element_size(e);
    for (int i = 1; i + 1 < n; ++i) fan_element_.push_back(uint32_t(e));
    for (int i = 0; i < n; ++i) {
      const uint32_t a = v[i], b = v[(i + 1) % n];
      // Interior edges once (from the element where they run from the smaller id), boundary
      // edges always (they have one element).
      if (a < b || original_.boundary[a] || original_.boundary[b])
        original_samples_.push_back({0.5 * (original_.points[a] + original_.points[b]), a, b});
    }
    // Inside the face: the centroid and the points halfway from it to each corner, where the
    // smoothed surface, cutting across, deviates most (without them the measured Hausdorff
    // distance reached 1.8 times the limit).
    for_each_face_sample(original_.points, v, n, [&](Vec3 p, int corner) {
      if (corner < 0)
        original_samples_.push_back({p, v[0], v[1]});
      else
        original_samples_.push_back({p, v[corner], v[corner]});
    });
  }
  for (uint32_t j = 0; j < original_.num_nodes(); ++j)
    if (original_.node_elem_offsets[j + 1] > original_.node_elem_offsets[j])
      original_samples_.push_back({original_.points[j], j, j});
  sample_hint_.resize(original_samples_.size());
  for (size_t k = 0; k < original_samples_.size(); ++k)
    sample_hint_[k] = original_.node_elems[original_.node_elem_offsets[original_samples_[k].a]];
  sample_failed_.assign(original_samples_.size(), 0);
  sample_slack_.assign(original_samples_.size(), -1.0);
  element_slack_.assign(original_.num_elements(), -1.0);
  element_hint_.resize(original_.num_elements());
  for (size_t e = 0; e < element_hint_.size(); ++e) element_hint_[e] = uint32_t(e);
  element_failed_.assign(original_.num_elements(), 0);
  bvh_ = TriangleBvh::from_mesh(original_);
  current_ = bvh_;
  walk_ = SurfaceWalk(original_, bvh_);
  foot_.resize(original_.num_nodes());
  for (uint32_t i = 0; i < original_.num_nodes(); ++i) foot_[i] = walk_.node_triangle(i);
  slots_ = incidence_corner_slots(original_);
  std::vector<uint8_t> pinned = original_.pinned;
  pinned.resize(original_.num_nodes(), 0);
  for (uint32_t id : extra_pins) {
    if (id >= pinned.size())
      throw MeshError("pin: node " + std::to_string(id) + " out of range (mesh has " +
                      std::to_string(pinned.size()) + " nodes)");
    pinned[id] = 1;
  }
  refresh_constraints(pinned);
}

void SurfaceSso::refresh_constraints(const std::vector<uint8_t>& pinned) {
  features_ = FeatureLines(original_, options_.features);
  const size_t nn = original_.num_nodes();
  movable_.assign(nn, 0);
  for (size_t i = 0; i < nn; ++i) {
    const bool used = original_.node_elem_offsets[i + 1] > original_.node_elem_offsets[i];
    const bool is_pinned = i < pinned.size() && pinned[i];
    movable_[i] = used && !is_pinned && features_.kind(i) != FeatureNodeKind::Fixed ? 1 : 0;
  }
}

Vec3 SurfaceSso::constrain(size_t node, Vec3 p) const {
  if (features_.kind(node) == FeatureNodeKind::Line) return features_.project(node, p);
  if (options_.project && !bvh_.empty()) return bvh_.closest_point(p).point;
  return p;
}

ClosestPoint SurfaceSso::project_from_foot(Vec3 p, uint32_t foot, double within) const {
  if (foot == SurfaceWalk::kNoTriangle) return bvh_.closest_point_within(p, within);
  const SurfaceWalkResult w = walk_.walk(p, foot);
  // The walked point lies on the surface: the BVH query bounded by its distance misses nothing
  // nearer.
  if (w.exact) return w.closest;
  return bvh_.closest_point_within(p, std::min(within, w.closest.distance));
}

Vec3 SurfaceSso::constrain_from(size_t node, Vec3 p, Vec3 on_surface) const {
  if (features_.kind(node) == FeatureNodeKind::Line) return features_.project(node, p);
  // When `on_surface` lies on the original surface (every node after a projected cycle, and the
  // original's own vertices), some triangle is within |p - on_surface|; if not, the bounded
  // query falls back to the full one, so the result is exact either way.
  if (options_.project && !bvh_.empty())
    return project_from_foot(p, foot_[node], norm(p - on_surface)).point;
  return p;
}

Vec3 SurfaceSso::project_node(size_t node, Vec3 p, Vec3 on_surface) {
  if (features_.kind(node) == FeatureNodeKind::Line) return features_.project(node, p);
  if (!options_.project || bvh_.empty()) return p;
  const ClosestPoint c = project_from_foot(p, foot_[node], norm(p - on_surface));
  foot_[node] = c.triangle;
  return c.point;
}

bool SurfaceSso::near_element(const std::vector<Vec3>& points, uint32_t hint, Vec3 p,
                              uint32_t* found, double* distance) const {
  // The hint element first, then every element around its nodes.
  const double limit2 = deviation_limit_ * deviation_limit_;
  auto within = [&](uint32_t e) {
    const uint32_t* v = original_.element(e);
    for (int i = 1; i + 1 < original_.element_size(e); ++i) {
      // Most triangles around the hint lie farther than the limit (a few hundredths of an
      // edge): their bounding boxes say so without the exact test.
      if (triangle_box_distance2(p, points[v[0]], points[v[i]], points[v[i + 1]]) > limit2)
        continue;
      const Vec3 q = closest_point_on_triangle(p, points[v[0]], points[v[i]], points[v[i + 1]]);
      if (dot(q - p, q - p) <= limit2) return *distance = norm(q - p), true;
    }
    return false;
  };
  if (within(hint)) return *found = hint, true;
  const uint32_t* v = original_.element(hint);
  for (int i = 0; i < original_.element_size(hint); ++i)
    for (uint32_t j = original_.node_elem_offsets[v[i]]; j < original_.node_elem_offsets[v[i] + 1];
         ++j)
      if (original_.node_elems[j] != hint && within(original_.node_elems[j]))
        return *found = original_.node_elems[j], true;
  return false;
}

void SurfaceSso::local_deviation(const Mesh& mesh, const std::vector<uint32_t>& elements,
                                 std::vector<double>* excess) const {
  excess->clear();
  const double limit = options_.max_deviation * mean_edge_;
  if (!(limit > 0) || bvh_.empty()) return;
  const double limit2 = limit * limit;
  // Result side: the elements' centroids, edge midpoints and the points halfway from the
  // centroid to each corner, against the original surface. The original elements around the
  // element's nodes are tried first (the nodes moved a fraction of an edge, so they hold almost
  // every sample's witness), the fan triangles in the BVH's corner order and with its strict
  // test, so the answer is the BVH's; the BVH decides the rest.
  std::vector<uint32_t> near;
  size_t last = 0;
  auto result_sample = [&](Vec3 p) {
    ClosestPoint cp;
    excess->push_back(any_triangle_below(p, original_.points, near, limit2, &last) ||
                              bvh_.closest_point_below(p, limit, &cp)
                          ? 0.0
                          : bvh_.closest_point(p).distance);
  };
  for (uint32_t e : elements) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    ring_fan_triangles(original_, e, near);
    last = 0;
    for_each_face_sample(mesh.points, v, n, [&](Vec3 p, int) { result_sample(p); });
    for (int i = 0; i < n; ++i)
      result_sample(0.5 * (mesh.points[v[i]] + mesh.points[v[(i + 1) % n]]));
  }
  // Original side: the original nodes of the elements, the original midpoints of the edges at
  // them, the original elements' centroids and halfway points, against the current elements
  // around those nodes (the node's own elements first).
  std::vector<uint32_t> nodes;
  for (uint32_t e : elements) {
    const uint32_t* v = original_.element(e);
    nodes.insert(nodes.end(), v, v + original_.element_size(e));
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  std::vector<uint32_t> candidates;
  for (uint32_t j : nodes)
    candidates.insert(candidates.end(),
                      original_.node_elems.begin() + original_.node_elem_offsets[j],
                      original_.node_elems.begin() + original_.node_elem_offsets[j + 1]);
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  auto distance2 = [&](uint32_t e, Vec3 p) {
    const uint32_t* v = mesh.element(e);
    double best = 1e300;
    for (int i = 1; i + 1 < mesh.element_size(e); ++i) {
      if (triangle_box_distance2(p, mesh.points[v[0]], mesh.points[v[i]], mesh.points[v[i + 1]]) >=
          best)
        continue;  // cannot be closer than the best so far
      const Vec3 q =
          closest_point_on_triangle(p, mesh.points[v[0]], mesh.points[v[i]], mesh.points[v[i + 1]]);
      best = std::min(best, dot(q - p, q - p));
    }
    return best;
  };
  auto original_sample = [&](uint32_t j, Vec3 p) {
    double best = 1e300;
    for (uint32_t k = original_.node_elem_offsets[j]; k < original_.node_elem_offsets[j + 1]; ++k)
      if ((best = std::min(best, distance2(original_.node_elems[k], p))) <= limit2) break;
    for (size_t k = 0; k < candidates.size() && best > limit2; ++k)
      best = std::min(best, distance2(candidates[k], p));
    excess->push_back(best <= limit2 ? 0.0 : std::sqrt(best));
  };
  for (uint32_t e : elements) {
    const uint32_t* v = original_.element(e);
    const int n = original_.element_size(e);
    for_each_face_sample(original_.points, v, n, [&](Vec3 p, int corner) {
      original_sample(v[corner < 0 ? 0 : corner], p);
    });
  }
  for (uint32_t j : nodes) original_sample(j, original_.points[j]);
  for (uint32_t e : elements) {
    const uint32_t* v = original_.element(e);
    const int n = original_.element_size(e);
    for (int i = 0; i < n; ++i)
      original_sample(v[i], 0.5 * (original_.points[v[i]] + original_.points[v[(i + 1) % n]]));
  }
}

size_t SurfaceSso::mark_deviations(const Mesh& mesh, std::vector<uint8_t>& bad,
                                   std::vector<uint8_t>& deviant) {
  // Original samples (nodes, edge midpoints) too far from the smoothed surface: the nearest
  // smoothed element and the sample's own nodes offend. Smoothed samples (element centroids, edge
  // midpoints) too far from the original surface: their element offends. Each sample remembers
  // the element it was last found near (nodes move a fraction of an edge per cycle), so the BVHs
  // answer only the samples that moved out of that element's neighbourhood. Samples with slack
  // left (below) are not checked at all.
  // Each sample's check reads the positions and writes only that sample's state, so the samples
  // are checked in parallel; the marks are set afterwards in sample order: the same for any
  // thread count.
  std::fill(deviant.begin(), deviant.end(), 0);
  // Slack: how far inside the limit a sample was found from its hint element. A point's distance
  // to a triangle changes by at most the largest move of the triangle's corners (and a moving
  // sample's by its own move), so a sample whose slack exceeds the moves around it since it was
  // last checked is still within the limit and need not be searched. The moves are counted from
  // the positions of the last check, whatever moved the nodes since: this cycle, the last round's
  // pulls (so samples near a pulled node with room left are not searched again), or positions set
  // between cycles (the finish pass, the editor's undo). Before the first check every slack is -1,
  // so the base does not matter.
  const long nn = long(mesh.num_nodes());
  move_.resize(size_t(nn));
  const std::vector<Vec3>& checked_at =
      checked_points_.size() == mesh.num_nodes() ? checked_points_ : previous_;
#pragma omp parallel for schedule(static) if (nn > kParallelMin)
  for (long i = 0; i < nn; ++i)
    move_[size_t(i)] = norm(mesh.points[size_t(i)] - checked_at[size_t(i)]);
  checked_points_ = mesh.points;
  auto element_move = [&](uint32_t e) {
    const uint32_t* v = original_.element(e);
    double m = 0;
    for (int i = 0; i < original_.element_size(e); ++i) m = std::max(m, move_[v[i]]);
    return m;
  };
  // sample_failed_: 0 within the limit, 1 too far, 2 not near its hint: the BVH of the smoothed
  // surface decides (refitted once, when some sample needs it).
  const long ns = long(original_samples_.size());
  long unresolved = 0;
#pragma omp parallel for schedule(static) reduction(+ : unresolved) if (ns > kParallelMin)
  for (long k = 0; k < ns; ++k) {
    const DeviationSample& s = original_samples_[size_t(k)];
    if (!sample_failed_[size_t(k)]) {
      sample_slack_[size_t(k)] -= element_move(sample_hint_[size_t(k)]);
      if (sample_slack_[size_t(k)] >= 0) continue;
    }
    sample_failed_[size_t(k)] = 0;
    sample_slack_[size_t(k)] = -1;
    double d = 0;
    if (near_element(mesh.points, sample_hint_[size_t(k)], s.point, &sample_hint_[size_t(k)], &d)) {
      sample_slack_[size_t(k)] = deviation_limit_ - d;
      continue;
    }
    sample_failed_[size_t(k)] = 2;
    unresolved++;
  }
  size_t deviating = 0;
  if (unresolved > 0) {
    current_.refit(mesh.points);
#pragma omp parallel for schedule(static) if (ns > kParallelMin)
    for (long k = 0; k < ns; ++k) {
      if (sample_failed_[size_t(k)] != 2) continue;
      ClosestPoint cp;
      if (current_.closest_point_below(original_samples_[size_t(k)].point, deviation_limit_, &cp)) {
        sample_hint_[size_t(k)] = fan_element_[cp.triangle];
        sample_slack_[size_t(k)] = deviation_limit_ - cp.distance;
        sample_failed_[size_t(k)] = 0;
      } else {
        sample_failed_[size_t(k)] = 1;
      }
    }
    for (long k = 0; k < ns; ++k) {
      if (sample_failed_[size_t(k)] != 1) continue;
      // Too far from every smoothed element: the one it was last found near offends.
      const DeviationSample& s = original_samples_[size_t(k)];
      bad[sample_hint_[size_t(k)]] = 1;
      deviant[s.a] = deviant[s.b] = 1;
      deviating++;
    }
  }
  const long ne = long(mesh.num_elements());
  size_t far_elements = 0;
#pragma omp parallel for schedule(static) reduction(+ : far_elements) if (ne > kParallelMin)
  for (long e = 0; e < ne; ++e) {
    if (!element_failed_[size_t(e)]) {
      // The element's samples move by at most its nodes' largest move.
      element_slack_[size_t(e)] -= element_move(uint32_t(e));
      if (element_slack_[size_t(e)] >= 0) continue;
    }
    const uint32_t* v = mesh.element(size_t(e));
    const int n = mesh.element_size(size_t(e));
    uint32_t& hint = element_hint_[size_t(e)];
    double slack = deviation_limit_;
    auto far = [&](Vec3 p) {
      double d = 0;
      if (near_element(original_.points, hint, p, &hint, &d)) {
        slack = std::min(slack, deviation_limit_ - d);
        return false;
      }
      ClosestPoint cp;
      if (!bvh_.closest_point_below(p, deviation_limit_, &cp)) return true;
      hint = fan_element_[cp.triangle];
      // The hint element is at most this far; the slack is measured from it.
      slack = std::min(slack, deviation_limit_ - cp.distance);
      return false;
    };
    bool is_far = false;
    for_each_face_sample(mesh.points, v, n, [&](Vec3 p, int) { is_far = is_far || far(p); });
    for (int i = 0; i < n && !is_far; ++i) {
      // Each interior edge is checked from the element where it runs from the smaller node id.
      const uint32_t a = v[i], b = v[(i + 1) % n];
      if (a > b && !mesh.boundary[a]) continue;
      is_far = far(0.5 * (mesh.points[a] + mesh.points[b]));
    }
    element_failed_[size_t(e)] = is_far ? 1 : 0;
    element_slack_[size_t(e)] = is_far ? -1 : slack;
    if (is_far) {
      bad[size_t(e)] = 1;
      far_elements++;
    }
  }
  return deviating + far_elements;
}

// The surface cycle's part of the shared guard (core/passes/guard.h): validity in each element's
// plane and the quality floor (when guarded), projection of pulled nodes, and the geometric
// guard's deviations as extra offenders, found afresh before each round.
class SurfaceSso::CycleGuard final : public GuardedCycle<Vec3> {
 public:
  CycleGuard(SurfaceSso& sso, Mesh& mesh, bool validity, Metric metric, double floor)
      : sso_(sso), mesh_(mesh), validity_(validity), metric_(metric), floor_(floor) {}

  bool accepts(size_t e) const override {
    return !validity_ || !surface_element_rejected(mesh_, e, metric_, floor_);
  }
  Vec3 constrain(size_t node, Vec3 x, Vec3 previous) const override {
    return sso_.project_node(node, x, previous);
  }
  void place(size_t node, Vec3 x) override { mesh_.points[node] = x; }
  GuardExtraOffenders extra_offenders() override {
    if (!(sso_.deviation_limit_ > 0)) return {};
    sso_.far_elements_.assign(mesh_.num_elements(), 0);
    const size_t count = sso_.mark_deviations(mesh_, sso_.far_elements_, sso_.deviant_);
    if (first_) deviating_first = count;
    first_ = false;
    return {sso_.far_elements_.data(), sso_.deviant_.data(), count};
  }
  void restored_all() override {
    // The slacks were measured at positions now undone.
    std::fill(sso_.sample_slack_.begin(), sso_.sample_slack_.end(), -1.0);
    std::fill(sso_.element_slack_.begin(), sso_.element_slack_.end(), -1.0);
  }

  size_t deviating_first = 0;  ///< samples the geometric guard found too far in the first round

 private:
  SurfaceSso& sso_;
  Mesh& mesh_;
  const bool validity_;
  const Metric metric_;
  const double floor_;
  bool first_ = true;
};

SurfaceCycleReport SurfaceSso::cycle(Mesh& mesh) {
  SurfaceCycleReport r;
  r.guarded = options_.guard && count_invalid_surface_elements(mesh) == 0;
  deviation_limit_ = options_.max_deviation * mean_edge_;
  r.flat_elements = deform_elements(mesh);
  previous_ = mesh.points;
  gather_nodes(mesh);
  const SsoCycleParams& params = options_.cycle;
  const bool floor = r.guarded && options_.keep_min_quality;
  if (floor && (!floor_known_ || floor_metric_ != params.metric)) {
    quality_floor_ = 2;
    for (size_t e = 0; e < original_.num_elements(); ++e)
      quality_floor_ = std::min(quality_floor_, element_quality(original_, e, params.metric));
    floor_metric_ = params.metric;
    floor_known_ = true;
  }
  if (r.guarded || deviation_limit_ > 0)
    guard(mesh, r, params.metric, floor ? quality_floor_ : -2.0);
  movable_moves(movable_, previous_, mesh.points, &r.max_move, &r.mean_move);
  return r;
}

SurfaceCycleReport SurfaceSso::laplace_cycle(Mesh& mesh, Metric metric, double floor,
                                             double min_gain, std::vector<uint8_t>* held) {
  SurfaceCycleReport r;
  if (held) held->assign(mesh.num_nodes(), 0);
  r.guarded = count_invalid_surface_elements(mesh) == 0;
  if (!r.guarded) return r;
  deviation_limit_ = options_.max_deviation * mean_edge_;
  previous_ = mesh.points;
  const long ne = long(mesh.num_elements()), nn = long(mesh.num_nodes());
  element_normals_.resize(size_t(ne));
#pragma omp parallel for schedule(static) if (ne > kParallelMin)
  for (long e = 0; e < ne; ++e) element_normals_[size_t(e)] = newell_normal(mesh, size_t(e));
  // Proposals first, all against the positions at the cycle's start (mesh.points is not written
  // until every node has chosen), then placed.
  proposal_.resize(size_t(nn));
#pragma omp parallel for schedule(static) if (nn > kParallelMin)
  for (long i = 0; i < nn; ++i) {
    const uint32_t node = uint32_t(i);
    const uint32_t begin = mesh.node_elem_offsets[node], end = mesh.node_elem_offsets[node + 1];
    const Vec3 x = previous_[node];
    proposal_[node] = x;
    if (!movable_[node] || begin == end) continue;
    Vec3 normal{};
    double old_sum = 0;
    for (uint32_t j = begin; j < end; ++j) {
      normal += element_normals_[mesh.node_elems[j]];
      old_sum += element_quality(mesh, mesh.node_elems[j], metric);
    }
    const Vec3 d = tangential_neighbour_mean(mesh, node, previous_, normalized(normal)) - x;
    // The full step if it raises the summed quality of the node's elements (its neighbours where
    // they were) by more than min_gain, else half of it if that does: a uniform mean alone lowers
    // the quality of graded meshes.
    for (double step : {1.0, 0.5}) {
      const Vec3 trial = project_node(node, x + step * d, x);
      double trial_sum = 0;
      for (uint32_t j = begin; j < end; ++j)
        trial_sum += surface_element_quality_with(mesh, mesh.node_elems[j], node, trial, metric);
      if (trial_sum > old_sum + min_gain) {
        proposal_[node] = trial;
        break;
      }
    }
  }
#pragma omp parallel for schedule(static) if (nn > kParallelMin)
  for (long i = 0; i < nn; ++i) mesh.points[size_t(i)] = proposal_[size_t(i)];
  guard(mesh, r, metric, floor);
  movable_moves(movable_, previous_, mesh.points, &r.max_move, &r.mean_move);
  if (held) {
#pragma omp parallel for schedule(static) if (nn > kParallelMin)
    for (long i = 0; i < nn; ++i) {
      const Vec3 a = mesh.points[size_t(i)], b = proposal_[size_t(i)];
      (*held)[size_t(i)] = a.x != b.x || a.y != b.y || a.z != b.z;
    }
  }
  return r;
}

size_t SurfaceSso::deform_elements(const Mesh& mesh) {
  // Algorithm 2 step 3: every element deformed on its own into its own corner slots.
  const long ne = long(mesh.num_elements());
  corners_.resize(mesh.elem_nodes.size());
  weights_.resize(size_t(ne));
  flat_.resize(size_t(ne));
  element_normals_.resize(options_.tangential ? size_t(ne) : 0);
  const SsoCycleParams& params = options_.cycle;
  const bool use_qem = options_.shrink == SurfaceSsoOptions::Shrink::Qem;
#pragma omp parallel for schedule(static) if (ne > kParallelMin)
  for (long e = 0; e < ne; ++e) {
    const uint32_t* v = mesh.element(size_t(e));
    const int n = mesh.element_size(size_t(e));
    Vec3 p[kMaxElementSize];
    const Quadric* q[kMaxElementSize];
    for (int i = 0; i < n; ++i) {
      p[i] = mesh.points[v[i]];
      q[i] = &quadrics_[v[i]];
    }
    QemShrink s;
    // Without quadrics every element takes eq. 5's k.
    const SsoFactors f =
        sso_surface_deform(p, n, original_.ref_normals[size_t(e)], use_qem ? q : nullptr, params,
                           options_.flat_tolerance, options_.k_range,
                           corners_.data() + mesh.elem_offsets[size_t(e)], &s);
    flat_[size_t(e)] = s.flat ? 1 : 0;
    if (options_.tangential)
      element_normals_[size_t(e)] = newell_normal_of(mesh, size_t(e), mesh.points);
    double w = 1.0;
    switch (params.weights) {
      case WeightMode::QualityGain:
        w = f.q_after - f.q_before;
        break;
      case WeightMode::Equal:
        w = 1.0;
        break;
      case WeightMode::OneMinusQ:
        w = std::pow(std::max(0.0, 1.0 - f.q_before), params.eta);
        break;
    }
    weights_[size_t(e)] = std::max(w, params.gain_floor);
  }
  size_t flat_elements = 0;
  for (uint8_t f : flat_) flat_elements += f;
  return flat_elements;
}

void SurfaceSso::gather_nodes(Mesh& mesh) {
  // Step 4 (eq. 7): each node gathers its copies in CSR order (deterministic for any thread
  // count), then is put back on its feature line or on the original surface.
  const long nn = long(mesh.num_nodes());
#pragma omp parallel for schedule(static) if (nn > kParallelMin)
  for (long i = 0; i < nn; ++i) {
    const uint32_t begin = mesh.node_elem_offsets[size_t(i)];
    const uint32_t end = mesh.node_elem_offsets[size_t(i) + 1];
    if (!movable_[size_t(i)] || begin == end) continue;
    Vec3 sum{};
    double wsum = 0;
    for (uint32_t j = begin; j < end; ++j) {
      const double w = weights_[mesh.node_elems[j]];
      sum += w * corners_[slots_[j]];
      wsum += w;
    }
    Vec3 x = (1.0 / wsum) * sum;
    if (options_.tangential) {
      // Only the move within the node's tangent plane (normal: sum of its elements' Newell
      // normals, area-weighted): see SurfaceSsoOptions::tangential.
      Vec3 normal{};
      for (uint32_t j = begin; j < end; ++j) normal += element_normals_[mesh.node_elems[j]];
      normal = normalized(normal);
      const Vec3 move = x - previous_[size_t(i)];
      x = previous_[size_t(i)] + move - dot(move, normal) * normal;
    }
    mesh.points[size_t(i)] = project_node(size_t(i), x, previous_[size_t(i)]);
  }
}

void SurfaceSso::guard(Mesh& mesh, SurfaceCycleReport& r, Metric metric, double floor) {
  // The proposal's verdicts (all accepted when only the geometric guard runs).
  CycleGuard part(*this, mesh, r.guarded, metric, floor);
  const long ne = long(mesh.num_elements());
  accepted_.resize(size_t(ne));
  size_t rejected = 0;
#pragma omp parallel for schedule(static) reduction(+ : rejected) if (ne > kParallelMin)
  for (long e = 0; e < ne; ++e) {
    accepted_[size_t(e)] = part.accepts(size_t(e)) ? 1 : 0;
    rejected += accepted_[size_t(e)] ? 0 : 1;
  }
  deviant_.assign(mesh.num_nodes(), 0);
  const GuardReport g =
      pull_back_rejected(mesh, movable_, previous_, mesh.points, accepted_, rejected,
                         options_.guard_partial_rounds, part, guard_buffers_);
  r.guard_rounds = g.rounds;
  r.nodes_reset = g.nodes_reset;
  r.deviating = part.deviating_first;
}

void movable_moves(const std::vector<uint8_t>& movable, const std::vector<Vec3>& previous,
                   const std::vector<Vec3>& current, double* max_move, double* mean_move) {
  double move_sum = 0, max = 0;
  size_t moved = 0;
  for (size_t i = 0; i < current.size(); ++i) {
    if (!movable[i]) continue;
    const double d = norm(current[i] - previous[i]);
    move_sum += d;
    max = std::max(max, d);
    moved++;
  }
  *max_move = max;
  *mean_move = moved ? move_sum / double(moved) : 0.0;
}

}  // namespace meshsmooth
