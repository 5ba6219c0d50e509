#include "core/surface/features.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/mesh/error.h"
#include "core/quality/quality.h"

namespace meshsmooth {

Vec3 closest_point_on_segment(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

namespace {

uint64_t edge_key(uint32_t a, uint32_t b) {
  return (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}

// The mesh's edges: the elements using each, and each interior manifold edge's dihedral angle
// between trusted side normals.
class EdgeTable {
 public:
  EdgeTable(const Mesh& mesh, double min_quality) : mesh_(mesh) {
    for (size_t e = 0; e < mesh.num_elements(); ++e) {
      const uint32_t* v = mesh.element(e);
      const int n = mesh.element_size(e);
      for (int i = 0; i < n; ++i) uses_.push_back({edge_key(v[i], v[(i + 1) % n]), uint32_t(e)});
    }
    std::sort(uses_.begin(), uses_.end(), [](const Use& s, const Use& t) {
      return s.key < t.key || (s.key == t.key && s.element < t.element);
    });
    for (size_t i = 0; i < uses_.size();) {
      size_t j = i;
      while (j < uses_.size() && uses_[j].key == uses_[i].key) ++j;
      edges_.push_back({uses_[i].key, uint32_t(i), uint32_t(j - i), -1.0});
      i = j;
    }
    area_normals_.resize(mesh.num_elements());
    for (size_t e = 0; e < area_normals_.size(); ++e) area_normals_[e] = newell_normal(mesh, e);
    // An element's normal is reliable when its shape is: a sliver's plane through three nearly
    // collinear surface points is tilted by noise, so its dihedral angles say nothing.
    reliable_.assign(mesh.num_elements(), 1);
    if (min_quality > 0)
      for (size_t e = 0; e < reliable_.size(); ++e)
        reliable_[e] = element_quality(mesh, e, Metric::RadiusRatio) >= min_quality;
    for (Edge& edge : edges_) {
      if (edge.count != 2) continue;
      const Vec3 left = side_normal(uses_[edge.first].element, edge.key);
      const Vec3 right = side_normal(uses_[edge.first + 1].element, edge.key);
      if (norm(left) > 0 && norm(right) > 0)
        edge.degrees = std::acos(std::clamp(dot(left, right), -1.0, 1.0)) * 180.0 / kPi;
    }
  }

  struct Edge {
    uint64_t key;
    uint32_t first, count;  ///< its uses: uses_[first, first + count)
    double degrees;         ///< dihedral angle; -1: open, non-manifold or a side untrusted
  };
  const std::vector<Edge>& edges() const { return edges_; }
  uint32_t element(const Edge& edge, int k) const { return uses_[edge.first + k].element; }
  /// The edge (a, b), or null when no element has it.
  const Edge* find(uint32_t a, uint32_t b) const {
    const uint64_t key = edge_key(a, b);
    auto it = std::lower_bound(edges_.begin(), edges_.end(), key,
                               [](const Edge& x, uint64_t k) { return x.key < k; });
    return it != edges_.end() && it->key == key ? &*it : nullptr;
  }

 private:
  struct Use {
    uint64_t key;
    uint32_t element;
  };
  // The normal seen from edge `key` on element e's side: e's own when reliable, else the
  // area-weighted normal of the reliable elements across e's other edges (the surface just
  // behind the sliver); zero when there is none, and then the edge is not judged.
  Vec3 side_normal(uint32_t e, uint64_t key) const {
    if (reliable_[e]) return normalized(area_normals_[e]);
    Vec3 sum{};
    const uint32_t* v = mesh_.element(e);
    const int n = mesh_.element_size(e);
    for (int i = 0; i < n; ++i) {
      const Edge* other = find(v[i], v[(i + 1) % n]);
      if (other->key == key || other->count != 2) continue;
      const uint32_t f = element(*other, 0) == e ? element(*other, 1) : element(*other, 0);
      if (reliable_[f]) sum += area_normals_[f];
    }
    return norm(sum) > 0 ? normalized(sum) : Vec3{};
  }

  const Mesh& mesh_;
  std::vector<Use> uses_;
  std::vector<Edge> edges_;
  std::vector<Vec3> area_normals_;
  std::vector<uint8_t> reliable_;
};

// A feature edge is sharper than the threshold and than its surroundings: no edge of its two
// elements that is not sharp itself may reach 1 / min_contrast of its angle. On a scan or a
// coarse curved tessellation the dihedral angles are high all around (a rough patch, not a
// crease); beside a machined edge the faces are flat or gently curved.
bool is_crease(const Mesh& mesh, const EdgeTable& table, const EdgeTable::Edge& edge,
               const FeatureOptions& options) {
  if (edge.count != 2 || !(edge.degrees > options.feature_angle_deg)) return false;
  for (int side = 0; side < 2; ++side) {
    const uint32_t e = table.element(edge, side);
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i) {
      const EdgeTable::Edge* other = table.find(v[i], v[(i + 1) % n]);
      if (other->key == edge.key) continue;
      if (other->degrees <= options.feature_angle_deg &&
          other->degrees * options.min_contrast > edge.degrees)
        return false;
    }
  }
  return true;
}

}  // namespace

namespace {

/// The runs (connected components) of feature edges: union-find over the nodes, joining the
/// edges (pairs in `edges`) not marked in `skip` (null: every edge).
class EdgeRuns {
 public:
  EdgeRuns(size_t num_nodes, const std::vector<uint32_t>& edges,
           const std::vector<uint8_t>* skip = nullptr)
      : parent_(num_nodes) {
    for (size_t i = 0; i < num_nodes; ++i) parent_[i] = uint32_t(i);
    for (size_t k = 0; k < edges.size() / 2; ++k)
      if (!skip || !(*skip)[k]) parent_[root(edges[2 * k])] = root(edges[2 * k + 1]);
  }
  /// The run's representative node.
  uint32_t root(uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }

 private:
  std::vector<uint32_t> parent_;
};

/// Keeps, in order, the edges k of `edges` (pairs) and their marks in `keep` for which
/// stays(k) is true.
template <class Stays>
void keep_edges_if(std::vector<uint32_t>& edges, std::vector<uint8_t>& keep, Stays stays) {
  size_t out = 0;
  for (size_t k = 0; k < edges.size() / 2; ++k) {
    if (!stays(k)) continue;
    edges[2 * out] = edges[2 * k];
    edges[2 * out + 1] = edges[2 * k + 1];
    keep[out] = keep[k];
    out++;
  }
  edges.resize(2 * out);
  keep.resize(out);
}

/// Drops the feature edges (pairs in `edges`) of every connected chain with fewer than
/// `min_edges` edges that touches no node of the open boundary (`on_boundary`): a short crease
/// running into the boundary is a real one on a small mesh. `keep` marks edges kept whatever
/// their chain (user-given, boundary).
void drop_short_chains(size_t num_nodes, std::vector<uint32_t>& edges, std::vector<uint8_t>& keep,
                       const std::vector<uint8_t>& on_boundary, int min_edges) {
  const size_t ne = edges.size() / 2;
  if (min_edges <= 1 || ne == 0) return;
  EdgeRuns runs(num_nodes, edges);
  std::vector<uint32_t> chain_edges(num_nodes, 0);
  std::vector<uint8_t> chain_on_boundary(num_nodes, 0);
  for (size_t k = 0; k < ne; ++k) {
    const uint32_t r = runs.root(edges[2 * k]);
    chain_edges[r]++;
    if (on_boundary[edges[2 * k]] || on_boundary[edges[2 * k + 1]]) chain_on_boundary[r] = 1;
  }
  keep_edges_if(edges, keep, [&](size_t k) {
    const uint32_t r = runs.root(edges[2 * k]);
    return keep[k] || chain_on_boundary[r] || int(chain_edges[r]) >= min_edges;
  });
}

/// Drops spurs: runs of fewer than `min_edges` feature edges from an interior node on one feature
/// edge along nodes on two to a junction (a node on three or more). A crease found in noise next
/// to a real one branches off it like that; a real line ends at corners or the boundary, not in
/// the open. Edges marked in `keep` stay.
void drop_short_spurs(size_t num_nodes, std::vector<uint32_t>& edges, std::vector<uint8_t>& keep,
                      const std::vector<uint8_t>& on_boundary, int min_edges) {
  const size_t ne = edges.size() / 2;
  if (min_edges <= 1 || ne == 0) return;
  std::vector<std::vector<uint32_t>> at(num_nodes);  // edge indices at each node
  for (size_t k = 0; k < ne; ++k) {
    at[edges[2 * k]].push_back(uint32_t(k));
    at[edges[2 * k + 1]].push_back(uint32_t(k));
  }
  std::vector<uint8_t> dropped(ne, 0);
  std::vector<uint32_t> run;
  for (size_t start = 0; start < num_nodes; ++start) {
    if (at[start].size() != 1 || on_boundary[start]) continue;
    run.clear();
    uint32_t node = uint32_t(start), edge = at[start][0];
    bool kept = false;
    for (;;) {
      run.push_back(edge);
      kept = kept || keep[edge];
      node = edges[2 * edge] == node ? edges[2 * edge + 1] : edges[2 * edge];
      if (at[node].size() != 2 || int(run.size()) >= min_edges) break;
      edge = at[node][0] == edge ? at[node][1] : at[node][0];
    }
    if (!kept && int(run.size()) < min_edges && at[node].size() >= 3)
      for (uint32_t k : run) dropped[k] = 1;
  }
  keep_edges_if(edges, keep, [&](size_t k) { return !dropped[k]; });
}

/// Drops every connected run of detected feature edges (those not marked in `keep`) that ends in
/// the open (a node on one of its edges, off the open boundary) and along which the line turns by
/// more than `corner_angle_deg` at more than half of its nodes on two of its edges. A crease runs
/// from corner to corner, to the boundary or round a closed loop (a hole's rim, however coarse
/// its polygon); the sharp edges of a scan's coarse tessellation or of its noise zigzag and stop
/// in the middle of the surface. On the bundled bunny (3,674 triangles) 57 edges passed the angle
/// and chain tests, with 53 corners among their 67 nodes; fixed, those nodes held its worst
/// elements.
void drop_crooked_chains(const std::vector<Vec3>& points, std::vector<uint32_t>& edges,
                         std::vector<uint8_t>& keep, const std::vector<uint8_t>& on_boundary,
                         double corner_angle_deg) {
  const size_t ne = edges.size() / 2, nn = points.size();
  if (ne == 0) return;
  EdgeRuns runs(nn, edges, &keep);
  std::vector<std::vector<uint32_t>> at(nn);  // detected edges' other ends at each node
  for (size_t k = 0; k < ne; ++k) {
    if (keep[k]) continue;
    at[edges[2 * k]].push_back(edges[2 * k + 1]);
    at[edges[2 * k + 1]].push_back(edges[2 * k]);
  }
  const double cos_corner = std::cos(corner_angle_deg * kPi / 180.0);
  // Per run (at its root): nodes on two of its edges, those turning sharply, and open ends.
  std::vector<uint32_t> through(nn, 0), turning(nn, 0), open_ends(nn, 0);
  for (size_t i = 0; i < nn; ++i) {
    if (at[i].size() == 1 && !on_boundary[i]) open_ends[runs.root(uint32_t(i))]++;
    if (at[i].size() != 2) continue;
    const Vec3 in = normalized(points[i] - points[at[i][0]]);
    const Vec3 out = normalized(points[at[i][1]] - points[i]);
    const uint32_t r = runs.root(uint32_t(i));
    through[r]++;
    if (dot(in, out) < cos_corner) turning[r]++;
  }
  keep_edges_if(edges, keep, [&](size_t k) {
    const uint32_t r = runs.root(edges[2 * k]);
    return keep[k] || open_ends[r] == 0 || 2 * turning[r] <= through[r];
  });
}

/// Drops every run of detected feature edges (not marked in `keep`) that is the outline of one
/// element: an element tilted against all its neighbours (a fold, a spike of noise, a sliver judged
/// through the elements behind it) has every edge sharp, and its edges close a loop that no
/// chain-length rule removes. On the jittered bunny of docs/results-surface.md three such loops
/// were left, one of them round the worst element, whose nodes it froze.
void drop_element_outlines(const Mesh& mesh, const EdgeTable& table, std::vector<uint32_t>& edges,
                           std::vector<uint8_t>& keep) {
  const size_t ne = edges.size() / 2, nn = mesh.num_nodes();
  EdgeRuns runs(nn, edges, &keep);
  // Per run: its edge count, and for each of the two elements of its first edge how many of its
  // edges that element has.
  std::vector<uint32_t> count(nn, 0), shared[2], candidate[2];
  for (int side = 0; side < 2; ++side) {
    shared[side].assign(nn, 0);
    candidate[side].assign(nn, UINT32_MAX);
  }
  for (size_t k = 0; k < ne; ++k) {
    if (keep[k]) continue;
    const uint32_t r = runs.root(edges[2 * k]);
    const EdgeTable::Edge* edge = table.find(edges[2 * k], edges[2 * k + 1]);
    count[r]++;
    if (candidate[0][r] == UINT32_MAX)
      for (int side = 0; side < 2 && side < int(edge->count); ++side)
        candidate[side][r] = table.element(*edge, side);
    for (int side = 0; side < 2; ++side)
      for (uint32_t u = 0; u < edge->count; ++u)
        if (table.element(*edge, int(u)) == candidate[side][r]) shared[side][r]++;
  }
  keep_edges_if(edges, keep, [&](size_t k) {
    const uint32_t r = runs.root(edges[2 * k]);
    return keep[k] || (shared[0][r] != count[r] && shared[1][r] != count[r]);
  });
}

}  // namespace

FeatureLines::FeatureLines(const Mesh& mesh, const FeatureOptions& options)
    : original_(mesh.points) {
  const size_t nn = mesh.num_nodes();
  const EdgeTable table(mesh, options.min_quality);
  // Open edges: fixed, or feature lines of their own when the boundary slides; then creases.
  std::vector<uint8_t> fixed_boundary(nn, 0), on_boundary(nn, 0), keep;
  for (const EdgeTable::Edge& edge : table.edges()) {
    const uint32_t a = uint32_t(edge.key >> 32), b = uint32_t(edge.key & 0xffffffffu);
    if (edge.count == 1) {
      on_boundary[a] = on_boundary[b] = 1;
      if (options.boundary_slides) {
        edges_.insert(edges_.end(), {a, b});
        keep.push_back(1);
      } else {
        fixed_boundary[a] = fixed_boundary[b] = 1;
      }
    }
  }
  if (options.feature_angle_deg < 180.0)
    for (const EdgeTable::Edge& edge : table.edges())
      if (is_crease(mesh, table, edge, options)) {
        edges_.insert(edges_.end(), {uint32_t(edge.key >> 32), uint32_t(edge.key & 0xffffffffu)});
        keep.push_back(0);
      }
  if (options.min_chain_edges > 1) {
    drop_element_outlines(mesh, table, edges_, keep);
    drop_crooked_chains(mesh.points, edges_, keep, on_boundary, options.corner_angle_deg);
  }
  drop_short_spurs(nn, edges_, keep, on_boundary, options.min_chain_edges);
  drop_short_chains(nn, edges_, keep, on_boundary, options.min_chain_edges);
  for (size_t k = 0; k + 1 < options.user_edges.size(); k += 2) {
    const uint32_t a = options.user_edges[k], b = options.user_edges[k + 1];
    if (!table.find(a, b))
      throw MeshError("feature edge " + std::to_string(k / 2 + 1) + " (" + std::to_string(a) +
                      ", " + std::to_string(b) + ") is not an edge of the mesh");
    edges_.insert(edges_.end(), {std::min(a, b), std::max(a, b)});
  }
  // User edges may repeat detected ones: one copy of each edge.
  {
    std::vector<uint64_t> keys;
    for (size_t k = 0; k < edges_.size(); k += 2)
      keys.push_back(edge_key(edges_[k], edges_[k + 1]));
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    edges_.clear();
    for (uint64_t key : keys) edges_.insert(edges_.end(), {uint32_t(key >> 32), uint32_t(key)});
  }
  std::vector<std::vector<uint32_t>> line_neighbours(nn);
  for (size_t k = 0; k < edges_.size(); k += 2) {
    line_neighbours[edges_[k]].push_back(edges_[k + 1]);
    line_neighbours[edges_[k + 1]].push_back(edges_[k]);
  }

  kind_.assign(nn, FeatureNodeKind::Free);
  prev_.assign(nn, 0);
  next_.assign(nn, 0);
  const double cos_corner = std::cos(options.corner_angle_deg * kPi / 180.0);
  for (size_t i = 0; i < nn; ++i) {
    const std::vector<uint32_t>& nb = line_neighbours[i];
    if (fixed_boundary[i]) {
      kind_[i] = FeatureNodeKind::Fixed;
      continue;
    }
    if (nb.empty()) continue;
    bool corner = nb.size() != 2;
    if (!corner) {
      // Turning angle of the line at i: the angle between the incoming and outgoing directions.
      const Vec3 in = normalized(mesh.points[i] - mesh.points[nb[0]]);
      const Vec3 out = normalized(mesh.points[nb[1]] - mesh.points[i]);
      corner = dot(in, out) < cos_corner;
    }
    if (corner) {
      kind_[i] = FeatureNodeKind::Fixed;
      corners_++;
    } else {
      kind_[i] = FeatureNodeKind::Line;
      prev_[i] = nb[0];
      next_[i] = nb[1];
      line_nodes_++;
    }
  }
}

Vec3 FeatureLines::project(size_t node, Vec3 p) const {
  const Vec3 x = original_[node];
  const Vec3 a = closest_point_on_segment(p, original_[prev_[node]], x);
  const Vec3 b = closest_point_on_segment(p, x, original_[next_[node]]);
  return dot(a - p, a - p) <= dot(b - p, b - p) ? a : b;
}

}  // namespace meshsmooth
