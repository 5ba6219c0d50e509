#include "render/view_culling.h"

#include <algorithm>

namespace meshsmooth::render {

std::vector<Chunk> make_chunks(const uint32_t* indices, size_t primitives, int corners,
                               size_t per_chunk, const std::vector<float>& xyz) {
  std::vector<Chunk> chunks;
  per_chunk = std::max<size_t>(1, per_chunk);
  for (size_t first = 0; first < primitives; first += per_chunk) {
    Chunk c;
    c.first = uint32_t(first);
    c.count = uint32_t(std::min(per_chunk, primitives - first));
    c.lo = {3e38f, 3e38f, 3e38f};
    c.hi = {-3e38f, -3e38f, -3e38f};
    const size_t end = (first + c.count) * size_t(corners);
    for (size_t k = first * size_t(corners); k < end; ++k) {
      const size_t v = indices ? indices[k] : k;
      for (size_t a = 0; a < 3; ++a) {
        c.lo[a] = std::min(c.lo[a], xyz[3 * v + a]);
        c.hi[a] = std::max(c.hi[a], xyz[3 * v + a]);
      }
    }
    chunks.push_back(c);
  }
  return chunks;
}

namespace {
bool outside(const Chunk& c, const std::array<double, 16>& m) {
  // For each of the 6 planes (-w <= x, y, z <= w), count the corners beyond it.
  int beyond[6] = {0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 8; ++i) {
    const double p[3] = {(i & 1) ? c.hi[0] : c.lo[0], (i & 2) ? c.hi[1] : c.lo[1],
                         (i & 4) ? c.hi[2] : c.lo[2]};
    double clip[4];
    for (int r = 0; r < 4; ++r)
      clip[r] = m[size_t(r)] * p[0] + m[size_t(4 + r)] * p[1] + m[size_t(8 + r)] * p[2] +
                m[size_t(12 + r)];
    for (int a = 0; a < 3; ++a) {
      if (clip[a] > clip[3]) ++beyond[2 * a];
      if (clip[a] < -clip[3]) ++beyond[2 * a + 1];
    }
  }
  // The 2D view's projection has z = 0 everywhere (always inside in z); a perspective one
  // tests all six planes.
  for (int k = 0; k < 6; ++k)
    if (beyond[k] == 8) return true;
  return false;
}
}  // namespace

std::vector<std::array<uint32_t, 2>> visible_runs(const std::vector<Chunk>& chunks,
                                                  const std::array<double, 16>& mvp) {
  std::vector<std::array<uint32_t, 2>> runs;
  for (const Chunk& c : chunks) {
    if (outside(c, mvp)) continue;
    if (!runs.empty() && runs.back()[0] + runs.back()[1] == c.first)
      runs.back()[1] += c.count;
    else
      runs.push_back({c.first, c.count});
  }
  return runs;
}

size_t visible_count(const std::vector<std::array<uint32_t, 2>>& runs) {
  size_t n = 0;
  for (const auto& r : runs) n += r[1];
  return n;
}

}  // namespace meshsmooth::render
