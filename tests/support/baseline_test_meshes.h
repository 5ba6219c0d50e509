// Small planar meshes shared by the baseline tests (test_laplace.cpp, test_getme.cpp): jittered
// structured grids, an L-shaped fan that plain Laplacian inverts, and small generator meshes.
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include "generate/generate.h"
#include "core/mesh/mesh.h"

namespace ms::testing {

// A structured grid on [0, nx] x [0, ny] with spacing 1: quads (`kind` 0), each cell split into two
// triangles along alternating diagonals (1), or mixed (2: every third cell split). Interior nodes
// are jittered uniformly by up to `jitter` in x and y.
inline Mesh jittered_grid(int nx, int ny, int kind, double jitter, unsigned seed) {
  Mesh m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const bool interior = i > 0 && j > 0 && i < nx && j < ny;
      m.points.push_back({i + (interior ? u(rng) : 0.0), j + (interior ? u(rng) : 0.0), 0.0});
    }
  auto id = [nx](int i, int j) { return uint32_t(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      const bool split = kind == 1 || (kind == 2 && (i + j) % 3 == 0);
      if (!split) {
        m.add_element({a, b, c, d});
      } else if ((i + j) % 2 == 0) {
        m.add_element({a, b, c});
        m.add_element({a, c, d});
      } else {
        m.add_element({a, b, d});
        m.add_element({b, c, d});
      }
    }
  validate_mesh(m, "jittered_grid");
  return m;
}

// One free node p = (0.5, 0.5) inside an L-shaped ring (the domain [0,2]^2 minus [1,2]x[1,2]),
// with extra ring nodes on the far ends of the arms. The mean of the ring,
// (8.5/8, 8.5/8) = (1.0625, 1.0625), lies in the notch, outside the L's kernel [0,1]^2: plain
// Laplacian must invert the two triangles on the re-entrant corner (1, 1).
inline Mesh l_shape_fan() {
  Mesh m;
  m.points = {{0.5, 0.5, 0}, {0, 0, 0}, {2, 0, 0},   {2, 0.5, 0}, {2, 1, 0},
              {1, 1, 0},     {1, 2, 0}, {0.5, 2, 0}, {0, 2, 0}};
  for (uint32_t k = 1; k <= 8; ++k) m.add_element({0, k, k % 8 + 1});
  validate_mesh(m, "l_shape_fan");
  return m;
}

// Small instances of every generator (generate/generate.h), several seeds: the
// properties below are checked on all of them as well as on the jittered grids.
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

}  // namespace ms::testing
