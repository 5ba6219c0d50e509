#include "render/triangulate.h"

#include <algorithm>

namespace meshsmooth::render {

namespace {

double orient(Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, c - a);
}

// Strictly inside or on the edges of the counter-clockwise triangle abc.
bool in_triangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
}

void element_points(const Mesh& mesh, size_t e, Vec2* p) {
  const uint32_t* v = mesh.element(e);
  for (int k = 0; k < mesh.element_size(e); ++k) p[k] = xy(mesh.points[v[k]]);
}

}  // namespace

bool triangulate_polygon(const Vec2* p, int n, uint32_t* tris) {
  int left[kMaxElementSize];
  int m = n;
  for (int i = 0; i < n; ++i) left[i] = i;
  int out = 0;
  bool ok = true;
  while (m > 3) {
    bool clipped = false;
    for (int i = 0; i < m && !clipped; ++i) {
      int ia = left[(i + m - 1) % m], ib = left[i], ic = left[(i + 1) % m];
      Vec2 a = p[ia], b = p[ib], c = p[ic];
      if (orient(a, b, c) <= 0) continue;  // reflex or flat corner: not an ear
      bool empty = true;
      for (int j = 0; j < m && empty; ++j) {
        int iv = left[j];
        if (iv == ia || iv == ib || iv == ic) continue;
        // A coincident vertex does not block the ear; any other point in the closed triangle does.
        Vec2 q = p[iv];
        bool same =
            (q.x == a.x && q.y == a.y) || (q.x == b.x && q.y == b.y) || (q.x == c.x && q.y == c.y);
        if (!same && in_triangle(q, a, b, c)) empty = false;
      }
      if (!empty) continue;
      tris[out++] = uint32_t(ia);
      tris[out++] = uint32_t(ib);
      tris[out++] = uint32_t(ic);
      std::copy(left + i + 1, left + m, left + i);
      --m;
      clipped = true;
    }
    if (!clipped) {  // no ear: fan the rest so the element is still drawn
      ok = false;
      for (int i = 1; i + 1 < m; ++i) {
        tris[out++] = uint32_t(left[0]);
        tris[out++] = uint32_t(left[i]);
        tris[out++] = uint32_t(left[i + 1]);
      }
      return ok;
    }
  }
  tris[out++] = uint32_t(left[0]);
  tris[out++] = uint32_t(left[1]);
  tris[out++] = uint32_t(left[2]);
  return ok && orient(p[left[0]], p[left[1]], p[left[2]]) > 0;
}

bool triangulation_valid(const Vec2* p, int n, const uint32_t* tris) {
  for (int t = 0; t < n - 2; ++t)
    if (orient(p[tris[3 * t]], p[tris[3 * t + 1]], p[tris[3 * t + 2]]) <= 0) return false;
  return true;
}

std::vector<uint32_t> triangulate_mesh(const Mesh& mesh) {
  const size_t ne = mesh.num_elements();
  std::vector<uint32_t> tris(3 * (mesh.elem_nodes.size() - 2 * ne));
  Vec2 p[kMaxElementSize];
  uint32_t local[3 * kMaxElementSize];
  for (size_t e = 0; e < ne; ++e) {
    const int n = mesh.element_size(e);
    const uint32_t* v = mesh.element(e);
    uint32_t* out = tris.data() + 3 * (mesh.elem_offsets[e] - 2 * e);
    element_points(mesh, e, p);
    triangulate_polygon(p, n, local);
    for (int k = 0; k < 3 * (n - 2); ++k) out[k] = v[local[k]];
  }
  return tris;
}

std::vector<uint32_t> retriangulate_invalid(const Mesh& mesh, std::vector<uint32_t>& tris) {
  std::vector<uint32_t> changed;
  const size_t ne = mesh.num_elements();
  Vec2 p[kMaxElementSize];
  uint32_t local[3 * kMaxElementSize];
  for (size_t e = 0; e < ne; ++e) {
    const int n = mesh.element_size(e);
    uint32_t* out = tris.data() + 3 * (mesh.elem_offsets[e] - 2 * e);
    bool valid = true;
    for (int t = 0; t < n - 2 && valid; ++t)
      valid = orient(xy(mesh.points[out[3 * t]]), xy(mesh.points[out[3 * t + 1]]),
                     xy(mesh.points[out[3 * t + 2]])) > 0;
    if (valid) continue;
    element_points(mesh, e, p);
    if (!triangulate_polygon(p, n, local)) continue;  // still no valid one (inverted): keep it
    const uint32_t* v = mesh.element(e);
    for (int k = 0; k < 3 * (n - 2); ++k) out[k] = v[local[k]];
    changed.push_back(uint32_t(e));
  }
  return changed;
}

std::vector<uint32_t> unique_edges(const Mesh& mesh) {
  std::vector<uint64_t> keys;
  keys.reserve(mesh.elem_nodes.size());
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int k = 0; k < n; ++k) {
      uint32_t a = v[k], b = v[(k + 1) % n];
      if (a > b) std::swap(a, b);
      keys.push_back(uint64_t(a) << 32 | b);
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<uint32_t> edges;
  edges.reserve(2 * keys.size());
  for (uint64_t k : keys) {
    edges.push_back(uint32_t(k >> 32));
    edges.push_back(uint32_t(k & 0xffffffffu));
  }
  return edges;
}

}  // namespace meshsmooth::render
