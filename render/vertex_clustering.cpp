#include "render/vertex_clustering.h"

#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace meshsmooth::render {

namespace {
// 21 bits per axis: a cell key is unique within 2^21 cells along each axis of the bounding box.
constexpr int kBits = 21;
constexpr uint64_t kMask = (uint64_t(1) << kBits) - 1;
}  // namespace

ClusteredTriangles cluster_triangles(const std::vector<float>& xyz,
                                     const std::vector<uint32_t>& tris, double cell) {
  ClusteredTriangles out;
  const size_t nodes = xyz.size() / 3;
  if (nodes == 0 || tris.empty() || !(cell > 0)) return out;
  double lo[3] = {1e300, 1e300, 1e300};
  for (size_t i = 0; i < nodes; ++i)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], double(xyz[3 * i + size_t(a)]));
  // The representative of every node's cell, found lazily: only nodes used by triangles count.
  constexpr uint32_t kUnset = ~uint32_t(0);
  std::vector<uint32_t> rep(nodes, kUnset);
  std::unordered_map<uint64_t, uint32_t> cell_rep;
  cell_rep.reserve(1 << 16);
  auto representative = [&](uint32_t v) {
    if (rep[v] != kUnset) return rep[v];
    uint64_t key = 0;
    for (int a = 0; a < 3; ++a) {
      const double c = std::floor((double(xyz[3 * size_t(v) + size_t(a)]) - lo[a]) / cell);
      key = (key << kBits) | (uint64_t(std::max(0.0, c)) & kMask);
    }
    auto it = cell_rep.try_emplace(key, v).first;  // allocates only for a new cell
    return rep[v] = it->second;
  };
  std::unordered_set<uint64_t> seen;
  seen.reserve(1 << 16);
  for (size_t t = 0; t + 2 < tris.size(); t += 3) {
    const uint32_t a = representative(tris[t]), b = representative(tris[t + 1]),
                   c = representative(tris[t + 2]);
    if (a == b || b == c || a == c) continue;
    // Duplicates regardless of orientation: key on the sorted triple (hashed, 64 bits; a rare
    // collision only drops one coarse triangle from a preview).
    uint64_t s[3] = {a, b, c};
    if (s[0] > s[1]) std::swap(s[0], s[1]);
    if (s[1] > s[2]) std::swap(s[1], s[2]);
    if (s[0] > s[1]) std::swap(s[0], s[1]);
    const uint64_t key = (s[0] * 0x9E3779B97F4A7C15ull) ^ (s[1] * 0xC2B2AE3D27D4EB4Full) ^
                         (s[2] * 0x165667B19E3779F9ull);
    if (!seen.insert(key).second) continue;
    out.corners.insert(out.corners.end(), {a, b, c});
    out.source.push_back(uint32_t(t / 3));
  }
  return out;
}

double cell_for_target(const std::vector<float>& xyz, const std::vector<uint32_t>& tris,
                       size_t target_cells) {
  double area = 0;
  for (size_t t = 0; t + 2 < tris.size(); t += 3) {
    const float* p = &xyz[3 * size_t(tris[t])];
    const float* q = &xyz[3 * size_t(tris[t + 1])];
    const float* r = &xyz[3 * size_t(tris[t + 2])];
    const double u[3] = {double(q[0]) - p[0], double(q[1]) - p[1], double(q[2]) - p[2]};
    const double w[3] = {double(r[0]) - p[0], double(r[1]) - p[1], double(r[2]) - p[2]};
    const double c[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                         u[0] * w[1] - u[1] * w[0]};
    area += 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  }
  return target_cells > 0 && area > 0 ? std::sqrt(area / double(target_cells)) : 0.0;
}

}  // namespace meshsmooth::render
