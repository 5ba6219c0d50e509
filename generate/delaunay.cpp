#include "generate/delaunay.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace meshsmooth {
namespace {

double orient(Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, c - a);
}

// > 0 when d lies inside the circumcircle of the counter-clockwise triangle (a, b, c): the lifted
// 3x3 determinant, with coordinates taken relative to d to keep the terms small.
double incircle(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  return (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
         (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
         (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
}

// Position along a Hilbert curve on a 2^16 x 2^16 grid: consecutive insertions are close in
// space, so the walk from the previous triangle is short.
uint64_t hilbert_index(uint32_t x, uint32_t y) {
  const uint32_t n = 1u << 16;
  uint64_t d = 0;
  for (uint32_t s = n / 2; s > 0; s /= 2) {
    const uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += uint64_t(s) * uint64_t(s) * ((3 * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant so the curve stays continuous
      if (rx == 1) {
        x = n - 1 - x;
        y = n - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

struct CavityEdge {
  uint32_t a, b;    // counter-clockwise as seen from inside the cavity
  int32_t outside;  // triangle across the edge, -1 on the hull
};

class Builder {
 public:
  explicit Builder(const std::vector<Vec2>& input) : pts_(input) {}

  DelaunayTriangulation run() {
    const size_t n = pts_.size();
    DelaunayTriangulation out;
    if (n < 3) return out;
    add_super_triangle();
    for (uint32_t i : hilbert_order(n)) insert(i);
    return collect(uint32_t(n));
  }

 private:
  std::vector<Vec2> pts_;
  std::vector<std::array<uint32_t, 3>> tv_;
  std::vector<std::array<int32_t, 3>> tn_;
  std::vector<uint32_t> stamp_;  // insertion id that last put the triangle into a cavity
  std::vector<int32_t> free_;
  std::vector<int32_t> cavity_;
  std::vector<CavityEdge> edges_;
  std::vector<int32_t> created_;
  int32_t last_ = 0;
  uint32_t id_ = 0;
  unsigned walk_rotation_ = 0;

  void add_super_triangle() {
    Vec2 lo = pts_[0], hi = pts_[0];
    for (Vec2 p : pts_) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    const Vec2 c = 0.5 * (lo + hi);
    const double d = std::max({hi.x - lo.x, hi.y - lo.y, 1e-30});
    const uint32_t s = uint32_t(pts_.size());
    pts_.push_back({c.x - 40 * d, c.y - 20 * d});
    pts_.push_back({c.x + 40 * d, c.y - 20 * d});
    pts_.push_back({c.x, c.y + 40 * d});
    tv_.push_back({s, s + 1, s + 2});
    tn_.push_back({-1, -1, -1});
    stamp_.push_back(0);
  }

  std::vector<uint32_t> hilbert_order(size_t n) const {
    Vec2 lo = pts_[0], hi = pts_[0];
    for (size_t i = 0; i < n; ++i) {
      lo = {std::min(lo.x, pts_[i].x), std::min(lo.y, pts_[i].y)};
      hi = {std::max(hi.x, pts_[i].x), std::max(hi.y, pts_[i].y)};
    }
    const double scale = 65535.0 / std::max({hi.x - lo.x, hi.y - lo.y, 1e-300});
    std::vector<std::pair<uint64_t, uint32_t>> keys(n);
    for (size_t i = 0; i < n; ++i) {
      uint32_t x = uint32_t((pts_[i].x - lo.x) * scale), y = uint32_t((pts_[i].y - lo.y) * scale);
      keys[i] = {hilbert_index(x, y), uint32_t(i)};
    }
    std::sort(keys.begin(), keys.end());
    std::vector<uint32_t> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = keys[i].second;
    return order;
  }

  // Visibility walk: step across any edge that has p strictly on its outer side. The starting edge
  // rotates so the walk cannot cycle on a degenerate configuration.
  int32_t locate(Vec2 p) {
    int32_t t = last_;
    const size_t limit = 4 * tv_.size() + 64;
    for (size_t steps = 0; steps < limit; ++steps) {
      bool moved = false;
      const unsigned r = walk_rotation_++;
      for (unsigned k = 0; k < 3 && !moved; ++k) {
        const unsigned i = (k + r) % 3;
        const auto& v = tv_[size_t(t)];
        if (orient(pts_[v[(i + 1) % 3]], pts_[v[(i + 2) % 3]], p) < 0 && tn_[size_t(t)][i] >= 0) {
          t = tn_[size_t(t)][i];
          moved = true;
        }
      }
      if (!moved) return t;
    }
    // Fallback, never expected: a linear scan for a live triangle containing p.
    for (size_t u = 0; u < tv_.size(); ++u) {
      if (tv_[u][0] == UINT32_MAX) continue;
      const auto& v = tv_[u];
      if (orient(pts_[v[0]], pts_[v[1]], p) >= 0 && orient(pts_[v[1]], pts_[v[2]], p) >= 0 &&
          orient(pts_[v[2]], pts_[v[0]], p) >= 0)
        return int32_t(u);
    }
    return t;
  }

  void collect_cavity_edges() {
    edges_.clear();
    for (int32_t t : cavity_)
      for (int i = 0; i < 3; ++i) {
        const int32_t nb = tn_[size_t(t)][size_t(i)];
        if (nb >= 0 && stamp_[size_t(nb)] == id_) continue;
        const auto& v = tv_[size_t(t)];
        edges_.push_back({v[size_t((i + 1) % 3)], v[size_t((i + 2) % 3)], nb});
      }
  }

  void insert(uint32_t pi) {
    const Vec2 p = pts_[pi];
    const int32_t t0 = locate(p);
    for (uint32_t v : tv_[size_t(t0)])
      if (pts_[v].x == p.x && pts_[v].y == p.y) return;  // duplicate point: left unreferenced
    ++id_;
    cavity_.assign(1, t0);
    stamp_[size_t(t0)] = id_;
    // Grow the cavity: every connected triangle whose circumcircle contains p.
    for (size_t k = 0; k < cavity_.size(); ++k) {
      const int32_t t = cavity_[k];
      for (int i = 0; i < 3; ++i) {
        const int32_t nb = tn_[size_t(t)][size_t(i)];
        if (nb < 0 || stamp_[size_t(nb)] == id_) continue;
        const auto& v = tv_[size_t(nb)];
        if (incircle(pts_[v[0]], pts_[v[1]], pts_[v[2]], p) > 0) {
          stamp_[size_t(nb)] = id_;
          cavity_.push_back(nb);
        }
      }
    }
    // Round-off can leave a cavity that is not star-shaped from p (an edge seen from behind):
    // take in the triangle beyond such an edge until every new triangle is positively oriented.
    for (;;) {
      collect_cavity_edges();
      bool grown = false;
      for (const CavityEdge& e : edges_)
        if (e.outside >= 0 && stamp_[size_t(e.outside)] != id_ &&
            orient(pts_[e.a], pts_[e.b], p) <= 0) {
          stamp_[size_t(e.outside)] = id_;
          cavity_.push_back(e.outside);
          grown = true;
        }
      if (!grown) break;
    }
    for (int32_t t : cavity_) {
      tv_[size_t(t)][0] = UINT32_MAX;
      free_.push_back(t);
    }
    // Fan the cavity boundary to p: triangle (a, b, p), neighbour across (a, b) is the outside one.
    created_.clear();
    for (const CavityEdge& e : edges_) {
      int32_t t;
      if (!free_.empty()) {
        t = free_.back();
        free_.pop_back();
      } else {
        t = int32_t(tv_.size());
        tv_.emplace_back();
        tn_.emplace_back();
        stamp_.push_back(0);
      }
      tv_[size_t(t)] = {e.a, e.b, pi};
      tn_[size_t(t)] = {-1, -1, e.outside};
      if (e.outside >= 0) {
        auto& ov = tv_[size_t(e.outside)];
        for (int j = 0; j < 3; ++j)
          if (ov[size_t(j)] != e.a && ov[size_t(j)] != e.b) tn_[size_t(e.outside)][size_t(j)] = t;
      }
      created_.push_back(t);
    }
    // Link the fan: (a, b, p) meets (b, c, p) across b-p and (z, a, p) across p-a.
    for (int32_t t : created_) {
      const uint32_t a = tv_[size_t(t)][0], b = tv_[size_t(t)][1];
      for (int32_t u : created_) {
        if (tv_[size_t(u)][0] == b) tn_[size_t(t)][0] = u;
        if (tv_[size_t(u)][1] == a) tn_[size_t(t)][1] = u;
      }
    }
    last_ = created_.empty() ? last_ : created_.front();
  }

  DelaunayTriangulation collect(uint32_t n) const {
    DelaunayTriangulation out;
    std::vector<int32_t> index(tv_.size(), -1);
    for (size_t t = 0; t < tv_.size(); ++t) {
      const auto& v = tv_[t];
      if (v[0] == UINT32_MAX || v[0] >= n || v[1] >= n || v[2] >= n) continue;
      index[t] = int32_t(out.triangles.size());
      out.triangles.push_back(v);
    }
    out.neighbors.resize(out.triangles.size());
    for (size_t t = 0; t < tv_.size(); ++t) {
      if (index[t] < 0) continue;
      for (int i = 0; i < 3; ++i) {
        const int32_t nb = tn_[t][size_t(i)];
        out.neighbors[size_t(index[t])][size_t(i)] = nb >= 0 ? index[size_t(nb)] : -1;
      }
    }
    return out;
  }
};

}  // namespace

DelaunayTriangulation delaunay_triangulate(const std::vector<Vec2>& points) {
  return Builder(points).run();
}

}  // namespace meshsmooth
