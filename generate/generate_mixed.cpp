// The polygon generators: clipped Voronoi cells split by chords (mixed), the tangled mesh, the
// editor's default mesh.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "generate/delaunay.h"
#include "generate/distort.h"
#include "core/mesh/error.h"
#include "generate/generate.h"
#include "core/quality/quality.h"

namespace ms {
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
  const double W = o.width, H = o.height;
  // One Voronoi cell per point, and chords add about chord_fraction more cells.
  const double cells = double(o.target_elements) / (1.0 + o.chord_fraction);
  const double h = std::sqrt(W * H / cells);
  const int nx = std::max(2, int(std::lround(W / h))), ny = std::max(2, int(std::lround(H / h)));
  const double hx = W / nx, hy = H / ny;
  // A square lattice jittered by up to 0.45 of its spacing: irregular enough that cells of 4 to 8
  // (and more) sides occur, regular enough that no cell is tiny.
  std::vector<Vec2> pts;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Vec2 d = 0.45 * rng.in_unit_disc();
      pts.push_back({(i + 0.5 + d.x) * hx, (j + 0.5 + d.y) * hy});
    }
  const size_t n_orig = pts.size();
  // Mirror the points near each side (and corner) across it: the bisector of a point and its
  // mirror is the side itself, so the Voronoi cells of the original points end exactly there.
  const double band = 3 * std::max(hx, hy);
  for (size_t i = 0; i < n_orig; ++i) {
    const Vec2 p = pts[i];
    const bool l = p.x<band, r = p.x> W - band, b = p.y<band, t = p.y> H - band;
    if (l) pts.push_back({-p.x, p.y});
    if (r) pts.push_back({2 * W - p.x, p.y});
    if (b) pts.push_back({p.x, -p.y});
    if (t) pts.push_back({p.x, 2 * H - p.y});
    if (l && b) pts.push_back({-p.x, -p.y});
    if (l && t) pts.push_back({-p.x, 2 * H - p.y});
    if (r && b) pts.push_back({2 * W - p.x, -p.y});
    if (r && t) pts.push_back({2 * W - p.x, 2 * H - p.y});
  }
  const DelaunayTriangulation dt = delaunay_triangulate(pts);
  const size_t nt = dt.triangles.size();
  // Voronoi vertices: circumcentres, snapped onto a side when within round-off of it.
  const double snap = 1e-9 * std::max(W, H);
  std::vector<Vec2> cc(nt);
  std::vector<uint8_t> on_side(nt, 0);
  for (size_t t = 0; t < nt; ++t) {
    const auto& v = dt.triangles[t];
    Vec2 c = circumcentre(pts[v[0]], pts[v[1]], pts[v[2]]);
    if (std::fabs(c.x) < snap) c.x = 0, on_side[t] = 1;
    if (std::fabs(c.x - W) < snap) c.x = W, on_side[t] = 1;
    if (std::fabs(c.y) < snap) c.y = 0, on_side[t] = 1;
    if (std::fabs(c.y - H) < snap) c.y = H, on_side[t] = 1;
    cc[t] = c;
  }
  // Cells: the triangles (circumcentres) around each original point, counter-clockwise.
  std::vector<int32_t> corner_triangle(pts.size(), -1);
  for (size_t t = 0; t < nt; ++t)
    for (uint32_t v : dt.triangles[t]) corner_triangle[v] = int32_t(t);
  std::vector<std::vector<uint32_t>> cell_triangles(n_orig);
  for (uint32_t v = 0; v < n_orig; ++v) {
    int32_t t = corner_triangle[v];
    const int32_t start = t;
    do {
      const auto& tri = dt.triangles[size_t(t)];
      const int i = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
      cell_triangles[v].push_back(uint32_t(t));
      // The next triangle counter-clockwise about v is across the edge (tri[i+2], v).
      t = dt.neighbors[size_t(t)][size_t((i + 1) % 3)];
      if (t < 0) throw std::logic_error("mixed: a Voronoi cell is open");
    } while (t != start);
  }
  // Merge Voronoi vertices closer than a tenth of the spacing (co-circular points give zero-length
  // edges, e.g. every pair of points mirrored across the same side). A merge can, rarely, bend a
  // cell into a non-convex or degenerate one: the vertices of such cells are then excluded from
  // merging and the mesh is rebuilt.
  std::vector<uint8_t> keep_apart(nt, 0);
  const double merge = 0.1 * std::min(hx, hy);
  for (int attempt = 0;; ++attempt) {
    std::vector<uint32_t> parent(nt);
    std::iota(parent.begin(), parent.end(), 0u);
    for (size_t t = 0; t < nt; ++t)
      for (int i = 0; i < 3; ++i) {
        const int32_t nb = dt.neighbors[t][size_t(i)];
        if (nb < 0 || size_t(nb) < t || keep_apart[t] || keep_apart[size_t(nb)] ||
            norm(cc[t] - cc[size_t(nb)]) >= merge)
          continue;
        const uint32_t a = find_root(parent, uint32_t(t)), b = find_root(parent, uint32_t(nb));
        if (a == b) continue;
        // The merged vertex keeps a boundary position when one of them is on a side.
        if (on_side[b] && !on_side[a])
          parent[a] = b;
        else
          parent[b] = a;
      }
    Mesh mesh;
    std::vector<uint32_t> source;  // the original point each element comes from
    std::vector<uint32_t> node_of(nt, UINT32_MAX);
    std::vector<uint32_t> cell, part_a, part_b;
    std::vector<Vec2> ring;
    auto node = [&](uint32_t t) {
      const uint32_t r = find_root(parent, t);
      if (node_of[r] == UINT32_MAX) {
        node_of[r] = uint32_t(mesh.points.size());
        mesh.points.push_back({cc[r].x, cc[r].y, 0.0});
      }
      return node_of[r];
    };
    auto quality_of = [&](const std::vector<uint32_t>& c) {
      ring.clear();
      for (uint32_t v : c) ring.push_back(xy(mesh.points[v]));
      return polygon_quality_of(ring);
    };
    SeededRandom chords(o.seed ^ 0x94d049bb133111ebull);
    std::vector<uint32_t> bad_cells;
    for (uint32_t v = 0; v < n_orig; ++v) {
      cell.clear();
      for (uint32_t t : cell_triangles[v]) {
        const uint32_t id = node(t);
        if (cell.empty() || cell.back() != id) cell.push_back(id);
      }
      while (cell.size() > 1 && cell.front() == cell.back()) cell.pop_back();
      if (cell.size() < 3 || quality_of(cell) <= 0.02) {
        bad_cells.push_back(v);
        continue;
      }
      // Split cells that are too large, and a random fraction of the others; a chord is tried at
      // a few random places and kept only if both parts have reasonable quality.
      std::vector<std::vector<uint32_t>> todo{cell};
      while (!todo.empty()) {
        std::vector<uint32_t> c = std::move(todo.back());
        todo.pop_back();
        const size_t n = c.size();
        const bool forced = int(n) > o.max_size;
        const bool split = forced || (n >= 4 && chords.uniform() < o.chord_fraction);
        double best = -1;
        std::vector<uint32_t> best_a, best_b;
        for (int attempt_k = 0; split && attempt_k < (forced ? 12 : 4); ++attempt_k) {
          const size_t i = chords.below(n);
          const size_t k = forced ? n / 2 : 2 + chords.below(n - 3);
          split_cell(c, i, k, part_a, part_b);
          const double q = std::min(quality_of(part_a), quality_of(part_b));
          if (q > best) best = q, best_a = part_a, best_b = part_b;
          if (!forced && q >= 0.25) break;
        }
        if (split && (forced || best >= 0.25)) {
          todo.push_back(best_a);
          todo.push_back(best_b);
        } else {
          mesh.add_element(c.data(), int(n));
          source.push_back(v);
        }
      }
    }
    for (size_t e = 0; e < mesh.num_elements(); ++e) {
      ring.clear();
      for (int k = 0; k < mesh.element_size(e); ++k)
        ring.push_back(xy(mesh.points[mesh.element(e)[k]]));
      if (polygon_quality_of(ring) <= 0.02) bad_cells.push_back(source[e]);
    }
    if (!bad_cells.empty()) {
      if (attempt >= 8) throw std::logic_error("mixed: could not avoid degenerate cells");
      for (uint32_t v : bad_cells)
        for (uint32_t t : cell_triangles[v]) keep_apart[t] = 1;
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

}  // namespace ms
