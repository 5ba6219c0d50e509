#include "core/surface/bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meshsmooth {

Vec3 closest_point_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  // Barycentric tests of Ericson 5.1.5: which Voronoi region of the triangle holds p.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double den = d1 - d3;
    return den > 0 ? a + (d1 / den) * ab : a;
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double den = d2 - d6;
    return den > 0 ? a + (d2 / den) * ac : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double den = (d4 - d3) + (d5 - d6);
    return den > 0 ? b + ((d4 - d3) / den) * (c - b) : b;
  }
  const double den = va + vb + vc;
  if (!(den > 0)) {
    // Collinear corners: the triangle is a segment; take the closest of its three edges.
    auto on_segment = [&](Vec3 s, Vec3 t) {
      const Vec3 st = t - s;
      const double l2 = dot(st, st);
      const double u = l2 > 0 ? std::clamp(dot(p - s, st) / l2, 0.0, 1.0) : 0.0;
      return s + u * st;
    };
    Vec3 best = on_segment(a, b);
    for (Vec3 q : {on_segment(b, c), on_segment(c, a)})
      if (dot(q - p, q - p) < dot(best - p, best - p)) best = q;
    return best;
  }
  const double v = vb / den, w = vc / den;
  return a + v * ab + w * ac;
}

namespace {

double axis_gap(double x, double lo, double hi) {
  return x < lo ? lo - x : (x > hi ? x - hi : 0.0);
}

double box_distance2(Vec3 p, Vec3 lo, Vec3 hi) {
  const double dx = axis_gap(p.x, lo.x, hi.x), dy = axis_gap(p.y, lo.y, hi.y),
               dz = axis_gap(p.z, lo.z, hi.z);
  return dx * dx + dy * dy + dz * dz;
}

Vec3 vmin(Vec3 a, Vec3 b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
Vec3 vmax(Vec3 a, Vec3 b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}

constexpr uint32_t kLeafSize = 4;

}  // namespace

TriangleBvh::TriangleBvh(std::vector<Vec3> points, std::vector<uint32_t> triangles)
    : points_(std::move(points)), triangles_(std::move(triangles)) {
  const uint32_t nt = uint32_t(triangles_.size() / 3);
  triangles_.resize(size_t(nt) * 3);
  if (nt == 0) return;
  order_.resize(nt);
  std::vector<Vec3> centroids(nt);
  for (uint32_t t = 0; t < nt; ++t) {
    order_[t] = t;
    centroids[t] = (1.0 / 3.0) * (points_[triangles_[3 * t]] + points_[triangles_[3 * t + 1]] +
                                  points_[triangles_[3 * t + 2]]);
  }
  nodes_.reserve(2 * size_t(nt) / kLeafSize + 2);
  build(0, nt, centroids);
}

void ring_fan_triangles(const Mesh& mesh, uint32_t e, std::vector<uint32_t>& out) {
  out.clear();
  auto add = [&](uint32_t f) {
    const uint32_t* v = mesh.element(f);
    for (int i = 1; i + 1 < mesh.element_size(f); ++i)
      out.insert(out.end(), {v[0], v[i], v[i + 1]});
  };
  add(e);
  const uint32_t* v = mesh.element(e);
  for (int i = 0; i < mesh.element_size(e); ++i)
    for (uint32_t j = mesh.node_elem_offsets[v[i]]; j < mesh.node_elem_offsets[v[i] + 1]; ++j)
      if (mesh.node_elems[j] != e) add(mesh.node_elems[j]);
}

bool any_triangle_below(Vec3 p, const std::vector<Vec3>& points,
                        const std::vector<uint32_t>& corners, double limit2, size_t* first) {
  const size_t nt = corners.size() / 3;
  for (size_t k = 0; k < nt; ++k) {
    const size_t t = (*first + k) % nt;
    const Vec3 &a = points[corners[3 * t]], &b = points[corners[3 * t + 1]],
               &c = points[corners[3 * t + 2]];
    if (triangle_box_distance2(p, a, b, c) >= limit2) continue;
    const Vec3 q = closest_point_on_triangle(p, a, b, c);
    if (dot(q - p, q - p) < limit2) {
      *first = t;
      return true;
    }
  }
  return false;
}

TriangleBvh TriangleBvh::from_mesh(const Mesh& mesh) {
  std::vector<uint32_t> tris;
  tris.reserve(3 * mesh.elem_nodes.size());
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    for (int i = 1; i + 1 < mesh.element_size(e); ++i)
      tris.insert(tris.end(), {v[0], v[i], v[i + 1]});
  }
  return TriangleBvh(mesh.points, std::move(tris));
}

uint32_t TriangleBvh::build(uint32_t begin, uint32_t end, std::vector<Vec3>& centroids) {
  const uint32_t index = uint32_t(nodes_.size());
  nodes_.emplace_back();
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi = -lo, clo = lo, chi = hi;
  for (uint32_t k = begin; k < end; ++k) {
    const uint32_t t = order_[k];
    for (int j = 0; j < 3; ++j) {
      lo = vmin(lo, points_[triangles_[3 * t + j]]);
      hi = vmax(hi, points_[triangles_[3 * t + j]]);
    }
    clo = vmin(clo, centroids[t]);
    chi = vmax(chi, centroids[t]);
  }
  nodes_[index].lo = lo;
  nodes_[index].hi = hi;
  if (end - begin <= kLeafSize) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  const Vec3 ext = chi - clo;
  const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
  auto key = [&](uint32_t t) {
    const Vec3 c = centroids[t];
    return axis == 0 ? c.x : (axis == 1 ? c.y : c.z);
  };
  const uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](uint32_t s, uint32_t t) { return key(s) < key(t); });
  const uint32_t left = build(begin, mid, centroids);
  const uint32_t right = build(mid, end, centroids);
  // nodes_ may have grown (reallocated) during the recursion: index, not a reference.
  nodes_[index].first = left;
  nodes_[index].count = 0;
  nodes_[index].right = right;
  return index;
}

void TriangleBvh::refit(const std::vector<Vec3>& points) {
  points_ = points;
  // Children follow their parent in nodes_ (depth-first build), so a reverse sweep sees both
  // children of a node before the node.
  for (size_t k = nodes_.size(); k-- > 0;) {
    Node& node = nodes_[k];
    if (node.count > 0) {
      Vec3 lo = points_[triangles_[3 * order_[node.first]]], hi = lo;
      for (uint32_t t = node.first; t < node.first + node.count; ++t)
        for (int j = 0; j < 3; ++j) {
          lo = vmin(lo, points_[triangles_[3 * order_[t] + j]]);
          hi = vmax(hi, points_[triangles_[3 * order_[t] + j]]);
        }
      node.lo = lo;
      node.hi = hi;
    } else {
      node.lo = vmin(nodes_[node.first].lo, nodes_[node.right].lo);
      node.hi = vmax(nodes_[node.first].hi, nodes_[node.right].hi);
    }
  }
}

void TriangleBvh::triangle(uint32_t t, Vec3* a, Vec3* b, Vec3* c) const {
  *a = points_[triangles_[3 * t]];
  *b = points_[triangles_[3 * t + 1]];
  *c = points_[triangles_[3 * t + 2]];
}

ClosestPoint TriangleBvh::closest_point(Vec3 p) const {
  ClosestPoint best;
  search(p, std::numeric_limits<double>::infinity(), &best);
  return best;
}

ClosestPoint TriangleBvh::closest_point_within(Vec3 p, double bound) const {
  ClosestPoint best;
  // A relative margin so that rounding in the caller's bound cannot exclude the triangle it
  // stands for.
  const double b = bound * (1 + 1e-9) + 1e-300;
  if (!(bound >= 0 && std::isfinite(bound)) || !search(p, b * b, &best)) return closest_point(p);
  return best;
}

bool TriangleBvh::search(Vec3 p, double best_d2, ClosestPoint* out) const {
  ClosestPoint best;
  bool found = false;
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (box_distance2(p, node.lo, node.hi) >= best_d2) continue;
    if (node.count > 0) {
      for (uint32_t k = node.first; k < node.first + node.count; ++k) {
        const uint32_t t = order_[k];
        Vec3 a, b, c;
        triangle(t, &a, &b, &c);
        if (triangle_box_distance2(p, a, b, c) >= best_d2) continue;  // cannot be closer
        const Vec3 q = closest_point_on_triangle(p, a, b, c);
        const double d2 = dot(q - p, q - p);
        if (d2 < best_d2) {
          best_d2 = d2;
          best.point = q;
          best.triangle = t;
          found = true;
        }
      }
      continue;
    }
    const uint32_t left = node.first, right = node.right;
    const double dl = box_distance2(p, nodes_[left].lo, nodes_[left].hi);
    const double dr = box_distance2(p, nodes_[right].lo, nodes_[right].hi);
    // Push the farther child first so the nearer one is searched first and tightens best_d2.
    if (dl <= dr) {
      if (dr < best_d2) stack[top++] = right;
      if (dl < best_d2) stack[top++] = left;
    } else {
      if (dl < best_d2) stack[top++] = left;
      if (dr < best_d2) stack[top++] = right;
    }
  }
  if (!found) return false;
  best.distance = std::sqrt(best_d2);
  *out = best;
  return true;
}

}  // namespace meshsmooth
