// Small meshes built in the tests themselves (no file needed): one structured grid builder for
// quads, triangles and mixed grids, a jittered honeycomb of hexagons, two L-shaped fans with a
// re-entrant corner, mixed and shuffled copies of a mesh, small instances of every generator, and
// the stacked squares of the editor's surface tests. Planar meshes go through validate_mesh, as a
// read mesh would.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/reorder.h"
#include "core/surface/bvh.h"
#include "generate/generate.h"

namespace meshsmooth::testing {

/// validate_mesh(), keeping a flat mesh off the xy plane a surface in space (points where they
/// are, reference normals from the elements): the surface engine's tests on flat meshes, which
/// validation alone would make planar.
inline ValidationReport validate_as_surface(Mesh& m, const std::string& source) {
  const std::vector<Vec3> loaded = m.points;
  const ValidationReport report = validate_mesh(m, source);
  if (m.dim == 2) {
    m.points = loaded;  // bit for bit: the frame's round trip rounds
    m.plane = MeshPlane{};
    m.dim = 3;
    m.ref_normals.resize(m.num_elements());
    for (size_t e = 0; e < m.num_elements(); ++e)
      m.ref_normals[e] = normalized(newell_normal(m, e));
  }
  return report;
}

/// Which cells of a grid are cut into two triangles. The values are the `kind` indices the
/// baseline tests loop over (GridCells(kind)).
enum class GridCells {
  Quads = 0,            ///< none
  Triangles = 1,        ///< every cell
  MixedEveryThird = 2,  ///< the cells with (i + j) % 3 == 0
  MixedRandom = 3,      ///< each cell with probability split_fraction (a coin after the jitter)
};

/// Where a grid's nodes lie and how they are moved. Both random layouts move each interior node
/// uniformly by up to `jitter` cell sizes in x and in y; they draw it in two roundings and cut
/// the cells along opposite diagonals because the tests' expected values were found on exactly
/// these meshes.
enum class GridLayout {
  /// Node (i, j) at (i, j), moved by U(-jitter, jitter); cells with even i + j cut along a-c.
  UnitCells,
  /// Node (i, j) at (i h_x, j h_y) with h = 1/n (the unit square), moved by jitter h U(-1, 1);
  /// cells with odd i + j cut along a-c.
  UnitSquare,
  /// Node (i, j) at (i, j), moved by a fixed pattern, jitter (((7i + 3j) mod 5) - 2) / 2 in x
  /// and jitter (((2i + 5j) mod 5) - 2) / 2 in y: no random draw (the editor's tests).
  UnitCellsPattern,
};

/// A structured grid of nx * ny cells. Nodes are numbered row by row (node (i, j) is
/// j (nx + 1) + i), cells likewise; cell (i, j) has the corners a = (i, j), b = (i + 1, j),
/// c = (i + 1, j + 1), d = (i, j + 1), counter-clockwise. A cut cell becomes (a, b, c), (a, c, d)
/// along a-c or (a, b, d), (b, c, d) along b-d.
struct GridOptions {
  int nx = 1, ny = 1;
  GridCells cells = GridCells::Quads;
  double jitter = 0;  ///< in cell sizes; below 0.5 every quad stays valid
  uint32_t seed = 1;  ///< std::mt19937: the jitter node by node (x, then y), then the coins
  GridLayout layout = GridLayout::UnitSquare;
  double split_fraction = 0.5;  ///< MixedRandom: the probability that a cell is cut
};

/// Distance from p to the nearest triangle of the triangle mesh m, by brute force (the reference
/// the BVH and projection tests compare against).
inline double distance_to_triangles(const Mesh& m, Vec3 p) {
  double best = 1e300;
  for (size_t e = 0; e < m.num_elements(); ++e) {
    const uint32_t* v = m.element(e);
    best = std::min(
        best,
        norm(closest_point_on_triangle(p, m.points[v[0]], m.points[v[1]], m.points[v[2]]) - p));
  }
  return best;
}

inline Mesh grid_mesh(const GridOptions& o) {
  Mesh m;
  std::mt19937 rng(o.seed);
  const bool unit_square = o.layout == GridLayout::UnitSquare;
  const double hx = unit_square ? 1.0 / o.nx : 1.0, hy = unit_square ? 1.0 / o.ny : 1.0;
  std::uniform_real_distribution<double> within_jitter(-o.jitter, o.jitter), unit(-1.0, 1.0);
  for (int j = 0; j <= o.ny; ++j)
    for (int i = 0; i <= o.nx; ++i) {
      double x = i * hx, y = j * hy;
      if (i > 0 && i < o.nx && j > 0 && j < o.ny) {
        switch (o.layout) {
          case GridLayout::UnitCells:
            x += within_jitter(rng);
            y += within_jitter(rng);
            break;
          case GridLayout::UnitSquare:
            x += o.jitter * hx * unit(rng);
            y += o.jitter * hy * unit(rng);
            break;
          case GridLayout::UnitCellsPattern:
            x += o.jitter * (((i * 7 + j * 3) % 5) - 2) / 2.0;
            y += o.jitter * (((i * 2 + j * 5) % 5) - 2) / 2.0;
            break;
        }
      }
      m.points.push_back({x, y, 0.0});
    }
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  const int ac_parity = unit_square ? 1 : 0;
  auto id = [&o](int i, int j) { return uint32_t(j * (o.nx + 1) + i); };
  for (int j = 0; j < o.ny; ++j)
    for (int i = 0; i < o.nx; ++i) {
      const uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      bool cut = false;
      switch (o.cells) {
        case GridCells::Quads:
          break;
        case GridCells::Triangles:
          cut = true;
          break;
        case GridCells::MixedEveryThird:
          cut = (i + j) % 3 == 0;
          break;
        case GridCells::MixedRandom:
          cut = coin(rng) < o.split_fraction;
          break;
      }
      if (!cut) {
        m.add_element({a, b, c, d});
      } else if ((i + j) % 2 == ac_parity) {
        m.add_element({a, b, c});
        m.add_element({a, c, d});
      } else {
        m.add_element({a, b, d});
        m.add_element({b, c, d});
      }
    }
  validate_mesh(m, "grid_mesh");
  return m;
}

/// A honeycomb of rows x cols regular hexagons (unit circumradius), every node that is not on the
/// boundary moved by up to `jitter` (fraction of the edge length).
inline Mesh honeycomb(int rows, int cols, double jitter, uint32_t seed) {
  Mesh m;
  std::map<std::pair<long, long>, uint32_t> ids;
  auto node = [&](double x, double y) {
    std::pair<long, long> key{std::lround(x * 1e6), std::lround(y * 1e6)};
    auto it = ids.find(key);
    if (it != ids.end()) return it->second;
    uint32_t id = uint32_t(m.points.size());
    m.points.push_back({x, y, 0});
    ids[key] = id;
    return id;
  };
  const double w = std::sqrt(3.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double cx = w * c + (r % 2 ? w / 2 : 0), cy = 1.5 * r;
      uint32_t v[6];
      for (int k = 0; k < 6; ++k) {
        const double a = 3.14159265358979323846 / 6 + k * 3.14159265358979323846 / 3;
        v[k] = node(cx + std::cos(a), cy + std::sin(a));
      }
      m.add_element(v, 6);
    }
  build_topology(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (size_t i = 0; i < m.num_nodes(); ++i)
    if (!m.boundary[i]) {
      m.points[i].x += jitter * u(rng);
      m.points[i].y += jitter * u(rng);
    }
  validate_mesh(m, "honeycomb");
  return m;
}

/// One free node p = (0.5, 0.5) inside an L-shaped ring (the domain [0,2]^2 minus [1,2]x[1,2]),
/// with extra ring nodes on the far ends of the arms. The mean of the ring,
/// (8.5/8, 8.5/8) = (1.0625, 1.0625), lies in the notch, outside the L's kernel [0,1]^2: plain
/// Laplacian must invert the two triangles on the re-entrant corner (1, 1).
inline Mesh l_shape_fan() {
  Mesh m;
  m.points = {{0.5, 0.5, 0}, {0, 0, 0}, {2, 0, 0},   {2, 0.5, 0}, {2, 1, 0},
              {1, 1, 0},     {1, 2, 0}, {0.5, 2, 0}, {0, 2, 0}};
  for (uint32_t k = 1; k <= 8; ++k) m.add_element({0, k, k % 8 + 1});
  validate_mesh(m, "l_shape_fan");
  return m;
}

/// An L-shaped domain ([0,2]^2 minus (1,2]^2) fanned around one free node 7 at (0.9, 0.9), with a
/// re-entrant corner at node 6 = (1, 1). Node 7 is valid only inside (0,1)^2 (the kernel of its
/// star: left of edges 6->8 and 5->6), but the mean of its eight neighbours is
/// (9.4/8, 8.4/8) = (1.175, 1.05), inside the notch: plain Laplacian folds triangles (5,6,7) and
/// (6,8,7) over the corner in one cycle.
inline Mesh reentrant_l_shape() {
  Mesh m;
  // Nodes 0..5 boundary of the L, 6 the re-entrant corner, 7 the free node tucked next to it.
  m.points = {{0, 0, 0},   {2, 0, 0}, {2, 1, 0},     {1, 2, 0},  {0, 2, 0},
              {1.4, 1, 0}, {1, 1, 0}, {0.9, 0.9, 0}, {1, 1.4, 0}};
  // Boundary loop: 0 1 2 5 6 8 3 4 (counter-clockwise, the notch at 6).
  m.add_element({0, 1, 7});
  m.add_element({1, 2, 7});
  m.add_element({2, 5, 7});
  m.add_element({5, 6, 7});
  m.add_element({6, 8, 7});
  m.add_element({8, 3, 7});
  m.add_element({3, 4, 7});
  m.add_element({4, 0, 7});
  validate_mesh(m, "reentrant_l_shape");
  return m;
}

/// The quadrilateral mesh with every element e for which split(e) holds cut into the triangles
/// (0, 1, 2) and (0, 2, 3): a mixed mesh whose runs of triangles and quadrilaterals the test picks.
template <class Split>
inline Mesh split_quads(const Mesh& quads, Split split) {
  Mesh m;
  m.dim = 2;
  m.points = quads.points;
  for (size_t e = 0; e < quads.num_elements(); ++e) {
    const uint32_t* v = quads.element(e);
    if (split(e)) {
      m.add_element({v[0], v[1], v[2]});
      m.add_element({v[0], v[2], v[3]});
    } else {
      m.add_element({v[0], v[1], v[2], v[3]});
    }
  }
  validate_mesh(m, "split_quads");
  return m;
}

/// The mesh with its nodes and elements in a random order (same geometry): the numbering a
/// locality-blind mesh writer might give.
inline Mesh shuffled(const Mesh& mesh, uint64_t seed) {
  Reordering order;
  order.node_user.resize(mesh.num_nodes());
  order.elem_user.resize(mesh.num_elements());
  std::iota(order.node_user.begin(), order.node_user.end(), 0u);
  std::iota(order.elem_user.begin(), order.elem_user.end(), 0u);
  std::mt19937_64 rng(seed);
  std::shuffle(order.node_user.begin(), order.node_user.end(), rng);
  std::shuffle(order.elem_user.begin(), order.elem_user.end(), rng);
  return apply_order(mesh, order);
}

/// Small instances of every generator (generate/generate.h), several seeds: the baseline tests
/// check their properties on all of them as well as on the jittered grids.
inline std::vector<Mesh> generator_meshes() {
  std::vector<Mesh> out;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    QuadGridOptions q;
    q.seed = seed;
    q.nx = q.ny = 10;
    q.distortion = 0.4;
    out.push_back(generate_quad_grid(q).mesh);
    StructuredPlateOptions sp;
    sp.seed = seed;
    sp.tiles_x = 2;
    sp.tiles_y = 1;
    sp.cells = 4;
    sp.layers = 3;
    out.push_back(generate_plate_structured(sp).mesh);
    GearPlateOptions gp;
    gp.seed = seed;
    gp.target_elements = 800;
    gp.grading = 3;
    gp.distortion = 0.3;
    out.push_back(generate_plate_unstructured(gp).mesh);
    CurvedQuadOptions cq;
    cq.seed = seed;
    cq.n_radial = cq.n_angular = 12;
    out.push_back(generate_curved_quad(cq).mesh);
    MixedOptions mx;
    mx.seed = seed;
    mx.target_elements = 300;
    mx.target_mean = 0.5;
    out.push_back(generate_mixed(mx).mesh);
  }
  return out;
}

/// Appends the square [0, 1]^2 at height z as two triangles (node ids from the mesh's count).
inline void add_square(Mesh& m, double z) {
  const uint32_t b = uint32_t(m.points.size());
  for (Vec3 p : {Vec3{0, 0, z}, Vec3{1, 0, z}, Vec3{1, 1, z}, Vec3{0, 1, z}}) m.points.push_back(p);
  m.add_element({b, b + 1, b + 2});
  m.add_element({b, b + 2, b + 3});
}

/// Nodes 0-3: the square at z = 0; nodes 4-7: the same square at z = 1 (corners in the same
/// order), topology built.
inline Mesh stacked_squares() {
  Mesh m;
  m.dim = 3;
  add_square(m, 0.0);
  add_square(m, 1.0);
  build_topology(m);
  return m;
}

}  // namespace meshsmooth::testing
