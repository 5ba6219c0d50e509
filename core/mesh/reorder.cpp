#include "core/mesh/reorder.h"

#include <algorithm>
#include <numeric>

namespace meshsmooth {
namespace {

constexpr int kCurveBits = 20;  // 2^20 cells per axis of the bounding box

// Position of cell (x, y) along the Hilbert curve over a 2^kCurveBits grid (the classic
// rotate-and-reflect walk from the coarsest level down). Unlike a Z-curve it never jumps: cells
// consecutive on the curve are neighbours, so consecutive nodes stay close everywhere.
uint64_t hilbert_index(uint32_t x, uint32_t y) {
  uint64_t d = 0;
  for (uint32_t s = 1u << (kCurveBits - 1); s > 0; s >>= 1) {
    const uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += uint64_t(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant so the sub-curve enters and leaves where it must
      if (rx == 1) {
        x = s - 1 - x;
        y = s - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

// Curve keys of points in the bounding box of `mesh` (x and y; for a surface its x-y shadow,
// still a usable if cruder locality order).
struct CurveKey {
  double x0 = 0, y0 = 0, sx = 0, sy = 0;
  explicit CurveKey(const Mesh& mesh) {
    if (mesh.points.empty()) return;
    double x1 = mesh.points[0].x, y1 = mesh.points[0].y;
    x0 = x1, y0 = y1;
    for (const Vec3& p : mesh.points) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    const double cells = double((1u << kCurveBits) - 1);
    sx = x1 > x0 ? cells / (x1 - x0) : 0.0;
    sy = y1 > y0 ? cells / (y1 - y0) : 0.0;
  }
  uint64_t operator()(double x, double y) const {
    return hilbert_index(uint32_t((x - x0) * sx), uint32_t((y - y0) * sy));
  }
};

}  // namespace

Reordering spatial_order(const Mesh& mesh) {
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  const CurveKey curve(mesh);
  std::vector<uint64_t> key(nn);
  for (size_t i = 0; i < nn; ++i) key[i] = curve(mesh.points[i].x, mesh.points[i].y);
  Reordering r;
  r.node_user.resize(nn);
  std::iota(r.node_user.begin(), r.node_user.end(), 0u);
  std::stable_sort(r.node_user.begin(), r.node_user.end(),
                   [&](uint32_t a, uint32_t b) { return key[a] < key[b]; });
  // Elements by size first (the cycle's lane kernel takes blocks of equal-size elements), then
  // by the curve key of their vertex centroid.
  std::vector<uint64_t> elem_key(ne);
  for (size_t e = 0; e < ne; ++e) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    double cx = 0, cy = 0;
    for (int i = 0; i < n; ++i) cx += mesh.points[v[i]].x, cy += mesh.points[v[i]].y;
    elem_key[e] = curve(cx / n, cy / n);
  }
  r.elem_user.resize(ne);
  std::iota(r.elem_user.begin(), r.elem_user.end(), 0u);
  std::stable_sort(r.elem_user.begin(), r.elem_user.end(), [&](uint32_t a, uint32_t b) {
    const int na = mesh.element_size(a), nb = mesh.element_size(b);
    return na != nb ? na < nb : elem_key[a] < elem_key[b];
  });
  return r;
}

std::vector<uint32_t> renumbered_nodes(const Reordering& order) {
  std::vector<uint32_t> node_new(order.node_user.size());
  for (size_t k = 0; k < order.node_user.size(); ++k) node_new[order.node_user[k]] = uint32_t(k);
  return node_new;
}

Mesh apply_order(const Mesh& mesh, const Reordering& order) {
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  const std::vector<uint32_t> node_new = renumbered_nodes(order);
  Mesh out;
  out.dim = mesh.dim;
  out.plane = mesh.plane;
  out.points.resize(nn);
  for (size_t k = 0; k < nn; ++k) out.points[k] = mesh.points[order.node_user[k]];
  if (!mesh.node_tags.empty()) {
    out.node_tags.resize(nn);
    for (size_t k = 0; k < nn; ++k) out.node_tags[k] = mesh.node_tags[order.node_user[k]];
  }
  out.elem_offsets.reserve(ne + 1);
  out.elem_nodes.reserve(mesh.elem_nodes.size());
  uint32_t corners[kMaxElementSize];
  for (size_t k = 0; k < ne; ++k) {
    const uint32_t e = order.elem_user[k];
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i) corners[i] = node_new[mesh.element(e)[i]];
    out.add_element(corners, n);
  }
  if (!mesh.elem_tags.empty()) {
    out.elem_tags.resize(ne);
    for (size_t k = 0; k < ne; ++k) out.elem_tags[k] = mesh.elem_tags[order.elem_user[k]];
  }
  if (!mesh.elem_physical.empty()) {  // material interfaces hold their nodes (Smoother)
    out.elem_physical.resize(ne);
    for (size_t k = 0; k < ne; ++k) out.elem_physical[k] = mesh.elem_physical[order.elem_user[k]];
  }
  if (!mesh.ref_normals.empty()) {
    out.ref_normals.resize(ne);
    for (size_t k = 0; k < ne; ++k) out.ref_normals[k] = mesh.ref_normals[order.elem_user[k]];
  }
  build_topology(out);
  for (size_t k = 0; k < nn; ++k)
    out.pinned[k] = order.node_user[k] < mesh.pinned.size() ? mesh.pinned[order.node_user[k]] : 0;
  return out;
}

void restore_positions(const Mesh& renumbered, const Reordering& order, Mesh& user) {
  for (size_t k = 0; k < order.node_user.size(); ++k)
    user.points[order.node_user[k]] = renumbered.points[k];
}

}  // namespace meshsmooth
