#include "core/surface/features.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/mesh/error.h"
#include "core/quality/quality.h"

namespace ms {

Vec3 closest_point_on_segment(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

namespace {

struct EdgeUse {
  uint64_t key;  // (min << 32) | max
  uint32_t element;
};

uint64_t edge_key(uint32_t a, uint32_t b) {
  return (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}

}  // namespace

namespace {

/// Drops the feature edges (pairs in `edges`) of every connected chain with fewer than
/// `min_edges` edges that touches no node of the open boundary (`on_boundary`): a short crease
/// running into the boundary is a real one on a small mesh. `keep` marks edges kept whatever
/// their chain (user-given, boundary).
void drop_short_chains(size_t num_nodes, std::vector<uint32_t>& edges,
                       const std::vector<uint8_t>& keep, const std::vector<uint8_t>& on_boundary,
                       int min_edges) {
  const size_t ne = edges.size() / 2;
  if (min_edges <= 1 || ne == 0) return;
  // Union-find over nodes: the chains are the connected components of the feature edges.
  std::vector<uint32_t> parent(num_nodes);
  for (size_t i = 0; i < num_nodes; ++i) parent[i] = uint32_t(i);
  auto root = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (size_t k = 0; k < ne; ++k) parent[root(edges[2 * k])] = root(edges[2 * k + 1]);
  std::vector<uint32_t> chain_edges(num_nodes, 0);
  std::vector<uint8_t> chain_on_boundary(num_nodes, 0);
  for (size_t k = 0; k < ne; ++k) {
    const uint32_t r = root(edges[2 * k]);
    chain_edges[r]++;
    if (on_boundary[edges[2 * k]] || on_boundary[edges[2 * k + 1]]) chain_on_boundary[r] = 1;
  }
  size_t out = 0;
  for (size_t k = 0; k < ne; ++k)
    if (keep[k] || chain_on_boundary[root(edges[2 * k])] ||
        int(chain_edges[root(edges[2 * k])]) >= min_edges) {
      edges[2 * out] = edges[2 * k];
      edges[2 * out + 1] = edges[2 * k + 1];
      out++;
    }
  edges.resize(2 * out);
}

/// Drops spurs: runs of fewer than `min_edges` feature edges from an interior node on one feature
/// edge along nodes on two to a junction (a node on three or more). A crease found in noise next
/// to a real one branches off it like that; a real line ends at corners or the boundary, not in
/// the open. Edges marked in `keep` stay.
void drop_short_spurs(size_t num_nodes, std::vector<uint32_t>& edges,
                      const std::vector<uint8_t>& keep, const std::vector<uint8_t>& on_boundary,
                      int min_edges) {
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
  size_t out = 0;
  for (size_t k = 0; k < ne; ++k)
    if (!dropped[k]) {
      edges[2 * out] = edges[2 * k];
      edges[2 * out + 1] = edges[2 * k + 1];
      out++;
    }
  edges.resize(2 * out);
}

}  // namespace

FeatureLines::FeatureLines(const Mesh& mesh, const FeatureOptions& options)
    : original_(mesh.points) {
  const size_t nn = mesh.num_nodes();
  std::vector<EdgeUse> uses;
  uses.reserve(mesh.elem_nodes.size());
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i) {
      const uint32_t a = v[i], b = v[(i + 1) % n];
      uses.push_back({edge_key(a, b), uint32_t(e)});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& s, const EdgeUse& t) {
    return s.key < t.key || (s.key == t.key && s.element < t.element);
  });
  // The element across edge (a, b) from e, or e itself when the edge is open or non-manifold.
  auto across = [&](uint32_t e, uint32_t a, uint32_t b) {
    const uint64_t key = edge_key(a, b);
    auto it = std::lower_bound(uses.begin(), uses.end(), key,
                               [](const EdgeUse& u, uint64_t k) { return u.key < k; });
    if (it + 1 >= uses.end() || (it + 1)->key != key ||
        (it + 2 < uses.end() && (it + 2)->key == key))
      return e;
    return it->element == e ? (it + 1)->element : it->element;
  };

  std::vector<Vec3> area_normals(mesh.num_elements());
  for (size_t e = 0; e < area_normals.size(); ++e) area_normals[e] = newell_normal(mesh, e);
  // An element's normal is reliable when its shape is: a sliver's plane through three nearly
  // collinear surface points is tilted by noise, so its dihedral angles say nothing.
  std::vector<uint8_t> reliable(mesh.num_elements(), 1);
  if (options.min_quality > 0)
    for (size_t e = 0; e < reliable.size(); ++e)
      reliable[e] = element_quality(mesh, e, Metric::RadiusRatio) >= options.min_quality;
  // The normal seen from edge (a, b) on element e's side: e's own when reliable, else the
  // area-weighted normal of the reliable elements across e's other edges (the surface just
  // behind the sliver); zero when there is none, and then the edge is not judged.
  auto side_normal = [&](uint32_t e, uint32_t a, uint32_t b) {
    if (reliable[e]) return normalized(area_normals[e]);
    Vec3 sum{};
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i) {
      const uint32_t p = v[i], q = v[(i + 1) % n];
      if (edge_key(p, q) == edge_key(a, b)) continue;
      const uint32_t f = across(e, p, q);
      if (f != e && reliable[f]) sum += area_normals[f];
    }
    return norm(sum) > 0 ? normalized(sum) : Vec3{};
  };
  // Every interior manifold edge's dihedral angle (degrees) between its side normals; -1 where
  // it is not judged (open, non-manifold, or a side without a trusted normal).
  struct EdgeAngle {
    uint64_t key;
    double degrees;
  };
  std::vector<EdgeAngle> angles;
  std::vector<uint8_t> fixed_boundary(nn, 0), on_boundary(nn, 0), keep;
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const uint32_t a = uint32_t(uses[i].key >> 32), b = uint32_t(uses[i].key & 0xffffffffu);
    double degrees = -1;
    if (j - i == 1) {
      on_boundary[a] = on_boundary[b] = 1;
      if (options.boundary_slides) {
        edges_.insert(edges_.end(), {a, b});
        keep.push_back(1);
      } else {
        fixed_boundary[a] = fixed_boundary[b] = 1;
      }
    } else if (j - i == 2) {
      const Vec3 left = side_normal(uses[i].element, a, b);
      const Vec3 right = side_normal(uses[i + 1].element, a, b);
      if (norm(left) > 0 && norm(right) > 0)
        degrees = std::acos(std::clamp(dot(left, right), -1.0, 1.0)) * 180.0 / kPi;
    }
    angles.push_back({uses[i].key, degrees});
    i = j;
  }
  auto angle_of = [&](uint32_t a, uint32_t b) {
    const uint64_t key = edge_key(a, b);
    return std::lower_bound(angles.begin(), angles.end(), key,
                            [](const EdgeAngle& x, uint64_t k) { return x.key < k; })
        ->degrees;
  };
  // A feature edge is sharper than the threshold and than its surroundings: no edge of its two
  // elements that is not sharp itself may reach 1 / min_contrast of its angle. On a scan or a
  // coarse curved tessellation the dihedral angles are high all around (a rough patch, not a
  // crease); beside a machined edge the faces are flat or gently curved.
  auto contrast_ok = [&](uint32_t e, uint32_t a, uint32_t b, double degrees) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i) {
      const uint32_t p = v[i], q = v[(i + 1) % n];
      if (edge_key(p, q) == edge_key(a, b)) continue;
      const double other = angle_of(p, q);
      if (other <= options.feature_angle_deg && other * options.min_contrast > degrees)
        return false;
    }
    return true;
  };
  if (options.feature_angle_deg < 180.0)
    for (size_t i = 0; i < uses.size();) {
      size_t j = i;
      while (j < uses.size() && uses[j].key == uses[i].key) ++j;
      const uint32_t a = uint32_t(uses[i].key >> 32), b = uint32_t(uses[i].key & 0xffffffffu);
      const double degrees = angle_of(a, b);
      if (j - i == 2 && degrees > options.feature_angle_deg &&
          contrast_ok(uses[i].element, a, b, degrees) &&
          contrast_ok(uses[i + 1].element, a, b, degrees)) {
        edges_.insert(edges_.end(), {a, b});
        keep.push_back(0);
      }
      i = j;
    }
  drop_short_spurs(nn, edges_, keep, on_boundary, options.min_chain_edges);
  drop_short_chains(nn, edges_, keep, on_boundary, options.min_chain_edges);
  for (size_t k = 0; k + 1 < options.user_edges.size(); k += 2) {
    const uint32_t a = options.user_edges[k], b = options.user_edges[k + 1];
    const uint64_t key = edge_key(a, b);
    if (!std::binary_search(uses.begin(), uses.end(), EdgeUse{key, 0},
                            [](const EdgeUse& s, const EdgeUse& t) { return s.key < t.key; }))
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

}  // namespace ms
