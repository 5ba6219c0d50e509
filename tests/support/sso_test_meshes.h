// Small planar meshes built in the tests themselves (no generator or file needed): perturbed
// grids of quads and triangles, a mixed triangle/quad grid, a jittered honeycomb of hexagons, and
// an L-shaped domain with a re-entrant corner. Every mesh goes through validate_mesh, as a read
// mesh would.
#pragma once
#include <cmath>
#include <cstdint>
#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/mesh/reorder.h"

namespace ms::testing {

/// Unit-square grid of nx * ny cells; interior nodes moved by up to `jitter` cell sizes in x and y
/// (jitter < 0.5 keeps a quad grid valid).
inline Mesh perturbed_grid(int nx, int ny, double jitter, uint32_t seed, bool triangles,
                           double split_fraction = 1.0) {
  Mesh m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), coin(0.0, 1.0);
  const double hx = 1.0 / nx, hy = 1.0 / ny;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      double x = i * hx, y = j * hy;
      if (i > 0 && i < nx && j > 0 && j < ny) {
        x += jitter * hx * u(rng);
        y += jitter * hy * u(rng);
      }
      m.points.push_back({x, y, 0});
    }
  auto id = [&](int i, int j) { return uint32_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (triangles && coin(rng) < split_fraction) {
        if ((i + j) % 2) {
          m.add_element({a, b, c});
          m.add_element({a, c, d});
        } else {
          m.add_element({a, b, d});
          m.add_element({b, c, d});
        }
      } else {
        m.add_element({a, b, c, d});
      }
    }
  validate_mesh(m, "perturbed_grid");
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

/// An L-shaped domain ([0,2]^2 minus (1,2]^2) fanned around one free node 7 at (0.9, 0.9), with a
/// re-entrant corner at node 6 = (1, 1). Node 7 is valid only inside (0,1)^2 (the kernel of its
/// star: left of edges 6->8 and 5->6), but the mean of its eight neighbours is
/// (9.4/8, 8.4/8) = (1.175, 1.05), inside the notch: plain Laplacian folds triangles (5,6,7) and
/// (6,8,7) over the corner in one cycle.
inline Mesh reentrant_l_shape() {
  Mesh m;
  // Nodes 0..5 boundary of the L, 6 the re-entrant corner, 7 the free node tucked next to it.
  m.points = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 2, 0}, {0, 2, 0}, {1.4, 1, 0},
              {1, 1, 0}, {0.9, 0.9, 0}, {1, 1.4, 0}};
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

}  // namespace ms::testing
