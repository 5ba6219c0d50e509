// The polygon generators: clipped Voronoi cells split by chords (mixed), the tangled mesh, the
// editor's default mesh.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/mesh/error.h"
#include "core/quality/quality.h"
#include "generate/delaunay.h"
#include "generate/distort.h"
#include "generate/generate.h"

namespace meshsmooth {
namespace {

Vec2 circumcentre(Vec2 a, Vec2 b, Vec2 c) {
  const Vec2 ab = b - a, ac = c - a;
  const double d = 2 * cross(ab, ac);
  const double ab2 = dot(ab, ab), ac2 = dot(ac, ac);
  return {a.x + (ac.y * ab2 - ab.y * ac2) / d, a.y + (ab.x * ac2 - ac.x * ab2) / d};
}

uint32_t find_root(std::vector<uint32_t>& parent, uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

double polygon_quality_of(const std::vector<Vec2>& p) {
  return polygon_quality(Metric::Auto, p.data(), int(p.size()));
}

// Splits a cell by the chord from corner i to corner i + k into (i .. i+k) and (i+k .. i).
void split_cell(const std::vector<uint32_t>& cell, size_t i, size_t k, std::vector<uint32_t>& a,
                std::vector<uint32_t>& b) {
  const size_t n = cell.size();
  a.clear();
  b.clear();
  for (size_t j = 0; j <= k; ++j) a.push_back(cell[(i + j) % n]);
  for (size_t j = k; j <= n; ++j) b.push_back(cell[(i + j) % n]);
}

// The generator's Voronoi diagram: seed points (a jittered lattice plus mirrors across the sides),
// their Delaunay triangles, the circumcentres (Voronoi vertices) and each original point's cell.
struct Voronoi {
  double W = 0, H = 0, hx = 0, hy = 0;
  size_t n_orig = 0;  ///< points of the lattice; the mirrored ones follow them
  std::vector<Vec2> pts;
  DelaunayTriangulation dt;
  std::vector<Vec2> cc;                               ///< circumcentre of each triangle
  std::vector<uint8_t> on_side;                       ///< cc snapped onto a side
  std::vector<std::vector<uint32_t>> cell_triangles;  ///< triangles about each original point
};

// A square lattice jittered by up to 0.45 of its spacing: irregular enough that cells of 4 to 8
// (and more) sides occur, regular enough that no cell is tiny. The points near each side (and
// corner) are mirrored across it: the bisector of a point and its mirror is the side itself, so
// the Voronoi cells of the original points end exactly there.
void seed_points(const MixedOptions& o, SeededRandom& rng, Voronoi& v) {
  v.W = o.width;
  v.H = o.height;
  // One Voronoi cell per point, and chords add about chord_fraction more cells.
  const double cells = double(o.target_elements) / (1.0 + o.chord_fraction);
  const double h = std::sqrt(v.W * v.H / cells);
  const int nx = std::max(2, int(std::lround(v.W / h))),
            ny = std::max(2, int(std::lround(v.H / h)));
  v.hx = v.W / nx;
  v.hy = v.H / ny;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 d = 0.45 * rng.in_unit_disc();
      v.pts.push_back({(i + 0.5 + d.x) * v.hx, (j + 0.5 + d.y) * v.hy});
    }
  v.n_orig = v.pts.size();
  const double W = v.W, H = v.H, band = 3 * std::max(v.hx, v.hy);
  for (size_t i = 0; i < v.n_orig; ++i) {
    const Vec2 p = v.pts[i];
    const bool l = p.x<band, r = p.x> W - band, b = p.y<band, t = p.y> H - band;
    if (l) v.pts.push_back({-p.x, p.y});
    if (r) v.pts.push_back({2 * W - p.x, p.y});
    if (b) v.pts.push_back({p.x, -p.y});
    if (t) v.pts.push_back({p.x, 2 * H - p.y});
    if (l && b) v.pts.push_back({-p.x, -p.y});
    if (l && t) v.pts.push_back({-p.x, 2 * H - p.y});
    if (r && b) v.pts.push_back({2 * W - p.x, -p.y});
    if (r && t) v.pts.push_back({2 * W - p.x, 2 * H - p.y});
  }
}

// Voronoi vertices (circumcentres, snapped onto a side when within round-off of it) and the
// cells: the triangles around each original point, counter-clockwise.
void build_cells(Voronoi& v) {
  v.dt = delaunay_triangulate(v.pts);
  const size_t nt = v.dt.triangles.size();
  const double snap = 1e-9 * std::max(v.W, v.H);
  v.cc.resize(nt);
  v.on_side.assign(nt, 0);
  for (size_t t = 0; t < nt; ++t) {
    const auto& tri = v.dt.triangles[t];
    Vec2 c = circumcentre(v.pts[tri[0]], v.pts[tri[1]], v.pts[tri[2]]);
    if (std::fabs(c.x) < snap) c.x = 0, v.on_side[t] = 1;
    if (std::fabs(c.x - v.W) < snap) c.x = v.W, v.on_side[t] = 1;
    if (std::fabs(c.y) < snap) c.y = 0, v.on_side[t] = 1;
    if (std::fabs(c.y - v.H) < snap) c.y = v.H, v.on_side[t] = 1;
    v.cc[t] = c;
  }
  std::vector<int32_t> corner_triangle(v.pts.size(), -1);
  for (size_t t = 0; t < nt; ++t)
    for (uint32_t p : v.dt.triangles[t]) corner_triangle[p] = int32_t(t);
  v.cell_triangles.assign(v.n_orig, {});
  for (uint32_t p = 0; p < v.n_orig; ++p) {
    int32_t t = corner_triangle[p];
    const int32_t start = t;
    do {
      const auto& tri = v.dt.triangles[size_t(t)];
      const int i = tri[0] == p ? 0 : tri[1] == p ? 1 : 2;
      v.cell_triangles[p].push_back(uint32_t(t));
      // The next triangle counter-clockwise about p is across the edge (tri[i+2], p).
      t = v.dt.neighbors[size_t(t)][size_t((i + 1) % 3)];
      if (t < 0) throw std::logic_error("mixed: a Voronoi cell is open");
    } while (t != start);
  }
}

// Union-find roots that merge Voronoi vertices closer than `merge` (co-circular points give
// zero-length edges, e.g. every pair of points mirrored across the same side), except those kept
// apart. The merged vertex keeps a boundary position when one of them is on a side.
std::vector<uint32_t> merged_vertices(const Voronoi& v, const std::vector<uint8_t>& keep_apart,
                                      double merge) {
  const size_t nt = v.cc.size();
  std::vector<uint32_t> parent(nt);
  std::iota(parent.begin(), parent.end(), 0u);
  for (size_t t = 0; t < nt; ++t)
    for (int i = 0; i < 3; ++i) {
      const int32_t nb = v.dt.neighbors[t][size_t(i)];
      if (nb < 0 || size_t(nb) < t || keep_apart[t] || keep_apart[size_t(nb)] ||
          norm(v.cc[t] - v.cc[size_t(nb)]) >= merge)
        continue;
      const uint32_t a = find_root(parent, uint32_t(t)), b = find_root(parent, uint32_t(nb));
      if (a == b) continue;
      if (v.on_side[b] && !v.on_side[a])
        parent[a] = b;
      else
        parent[b] = a;
    }
  return parent;
}

// Builds the mesh from the merged cells, splitting cells that are too large and a random
// fraction of the others by chords; lists in `bad_cells` the original points whose cell (or a
// part of it) came out degenerate.
class CellMesher {
 public:
  CellMesher(const MixedOptions& o, const Voronoi& v, std::vector<uint32_t> parent)
      : o_(o), v_(v), parent_(std::move(parent)), node_of_(v.cc.size(), UINT32_MAX) {}

  Mesh build(std::vector<uint32_t>& bad_cells) {
    SeededRandom chords(o_.seed ^ 0x94d049bb133111ebull);
    std::vector<uint32_t> cell;
    for (uint32_t p = 0; p < v_.n_orig; ++p) {
      cell.clear();
      for (uint32_t t : v_.cell_triangles[p]) {
        const uint32_t id = node(t);
        if (cell.empty() || cell.back() != id) cell.push_back(id);
      }
      while (cell.size() > 1 && cell.front() == cell.back()) cell.pop_back();
      if (cell.size() < 3 || quality_of(cell) <= 0.02) {
        bad_cells.push_back(p);
        continue;
      }
      add_split(cell, p, chords);
    }
    for (size_t e = 0; e < mesh_.num_elements(); ++e) {
      ring_.clear();
      for (int k = 0; k < mesh_.element_size(e); ++k)
        ring_.push_back(xy(mesh_.points[mesh_.element(e)[k]]));
      if (polygon_quality_of(ring_) <= 0.02) bad_cells.push_back(source_[e]);
    }
    return std::move(mesh_);
  }

 private:
  uint32_t node(uint32_t t) {
    const uint32_t r = find_root(parent_, t);
    if (node_of_[r] == UINT32_MAX) {
      node_of_[r] = uint32_t(mesh_.points.size());
      mesh_.points.push_back({v_.cc[r].x, v_.cc[r].y, 0.0});
    }
    return node_of_[r];
  }

  double quality_of(const std::vector<uint32_t>& c) {
    ring_.clear();
    for (uint32_t n : c) ring_.push_back(xy(mesh_.points[n]));
    return polygon_quality_of(ring_);
  }

  // A chord is tried at a few random places and kept only if both parts have reasonable quality.
  void add_split(const std::vector<uint32_t>& cell, uint32_t p, SeededRandom& chords) {
    std::vector<std::vector<uint32_t>> todo{cell};
    while (!todo.empty()) {
      std::vector<uint32_t> c = std::move(todo.back());
      todo.pop_back();
      const size_t n = c.size();
      const bool forced = int(n) > o_.max_size;
      const bool split = forced || (n >= 4 && chords.uniform() < o_.chord_fraction);
      double best = -1;
      std::vector<uint32_t> best_a, best_b;
      for (int attempt_k = 0; split && attempt_k < (forced ? 12 : 4); ++attempt_k) {
        const size_t i = chords.below(n);
        const size_t k = forced ? n / 2 : 2 + chords.below(n - 3);
        split_cell(c, i, k, part_a_, part_b_);
        const double q = std::min(quality_of(part_a_), quality_of(part_b_));
        if (q > best) best = q, best_a = part_a_, best_b = part_b_;
        if (!forced && q >= 0.25) break;
      }
      if (split && (forced || best >= 0.25)) {
        todo.push_back(best_a);
        todo.push_back(best_b);
      } else {
        mesh_.add_element(c.data(), int(n));
        source_.push_back(p);
      }
    }
  }

  const MixedOptions& o_;
  const Voronoi& v_;
  std::vector<uint32_t> parent_;
  std::vector<uint32_t> node_of_;
  Mesh mesh_;
  std::vector<uint32_t> source_;  ///< the original point each element comes from
  std::vector<uint32_t> part_a_, part_b_;
  std::vector<Vec2> ring_;
};

}  // namespace

GeneratedMesh generate_mixed(const MixedOptions& o) {
  if (o.target_elements < 20 || o.target_elements > 20'000'000)
    throw MeshError("mixed: target elements must be in [20, 2e7]");
  if (!(o.width > 0 && o.height > 0)) throw MeshError("mixed: width and height must be positive");
  if (o.max_size < 4 || o.max_size > 16) throw MeshError("mixed: max size must be in [4, 16]");
  if (o.chord_fraction < 0 || o.chord_fraction > 1)
    throw MeshError("mixed: chord fraction must be in [0, 1]");
  if (o.target_mean < 0 || o.target_mean >= 1 || o.min_quality < 0 || o.min_quality >= 1)
    throw MeshError("mixed: target mean and min quality must be in [0, 1)");
  SeededRandom rng(o.seed);
  Voronoi v;
  seed_points(o, rng, v);
  build_cells(v);
  // Merge Voronoi vertices closer than a tenth of the spacing. A merge can, rarely, bend a cell
  // into a non-convex or degenerate one: the vertices of such cells are then excluded from
  // merging and the mesh is rebuilt.
  std::vector<uint8_t> keep_apart(v.cc.size(), 0);
  const double merge = 0.1 * std::min(v.hx, v.hy);
  for (int attempt = 0;; ++attempt) {
    std::vector<uint32_t> bad_cells;
    Mesh mesh = CellMesher(o, v, merged_vertices(v, keep_apart, merge)).build(bad_cells);
    if (!bad_cells.empty()) {
      if (attempt >= 8) throw std::logic_error("mixed: could not avoid degenerate cells");
      for (uint32_t p : bad_cells)
        for (uint32_t t : v.cell_triangles[p]) keep_apart[t] = 1;
      continue;
    }
    GeneratedMesh g;
    g.mesh = std::move(mesh);
    g.kind = "mixed";
    validate_mesh(g.mesh, g.kind);
    if (o.target_mean > 0) {
      DistortOptions d;
      d.target_mean = o.target_mean;
      d.min_quality = o.min_quality;
      distort_to_mean_quality(g.mesh, d, rng);
    }
    return g;
  }
}

GeneratedMesh generate_tangled(const TangledOptions& o) {
  if (!(o.inverted_fraction > 0 && o.inverted_fraction < 0.9))
    throw MeshError("tangled: inverted fraction must be in (0, 0.9)");
  MixedOptions m;
  m.seed = o.seed;
  m.target_elements = o.target_elements;
  GeneratedMesh g = generate_mixed(m);
  g.kind = "tangled";
  SeededRandom rng(o.seed ^ 0x2545f4914f6cdd1dull);
  tangle_free_nodes(g.mesh, o.inverted_fraction, rng);
  return g;
}

GeneratedMesh generate_default_mesh(uint64_t seed) {
  MixedOptions m;
  m.seed = seed;
  m.target_elements = 800;
  m.max_size = 6;
  m.chord_fraction = 0.3;
  m.target_mean = 0.45;
  m.min_quality = 0.05;
  GeneratedMesh g = generate_mixed(m);
  g.kind = "default";
  return g;
}

}  // namespace meshsmooth
