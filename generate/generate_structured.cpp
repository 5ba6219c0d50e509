// The structured generators: perturbed quad grid, mapped plate with holes, curved-domain quads.
#include <cmath>
#include <map>
#include <utility>

#include "core/mesh/error.h"
#include "generate/distort.h"
#include "generate/generate.h"

namespace meshsmooth {
namespace {

// Smallest quality a random jitter may leave: any positive value keeps every element valid; a
// little more keeps the jittered meshes free of needless slivers.
constexpr double kValidFloor = 0.02;

GeneratedMesh finish(Mesh&& mesh, const std::string& kind) {
  GeneratedMesh g;
  g.mesh = std::move(mesh);
  g.kind = kind;
  validate_mesh(g.mesh, kind);
  return g;
}

void require(bool ok, const std::string& kind, const std::string& what) {
  if (!ok) throw MeshError(kind + ": " + what);
}

}  // namespace

GeneratedMesh generate_quad_grid(const QuadGridOptions& o) {
  require(o.nx >= 1 && o.ny >= 1 && size_t(o.nx) * size_t(o.ny) <= 100'000'000, "quad-grid",
          "nx and ny must be >= 1 (at most 1e8 cells)");
  require(o.width > 0 && o.height > 0, "quad-grid", "width and height must be positive");
  require(o.distortion >= 0 && o.distortion < 1, "quad-grid", "distortion must be in [0, 1)");
  Mesh mesh;
  const uint32_t nx = uint32_t(o.nx), ny = uint32_t(o.ny);
  mesh.points.resize(size_t(nx + 1) * (ny + 1));
  // The last row and column are set to width and height themselves, so boundary nodes lie on the
  // rectangle exactly (width * nx / nx need not round back to width).
  for (uint32_t j = 0; j <= ny; ++j)
    for (uint32_t i = 0; i <= nx; ++i)
      mesh.points[size_t(j) * (nx + 1) + i] = {i == nx ? o.width : o.width * i / nx,
                                               j == ny ? o.height : o.height * j / ny, 0.0};
  mesh.elem_nodes.reserve(size_t(nx) * ny * 4);
  mesh.elem_offsets.reserve(size_t(nx) * ny + 1);
  for (uint32_t j = 0; j < ny; ++j)
    for (uint32_t i = 0; i < nx; ++i) {
      const uint32_t a = j * (nx + 1) + i;
      mesh.add_element({a, a + 1, a + nx + 2, a + nx + 1});
    }
  GeneratedMesh g = finish(std::move(mesh), "quad-grid");
  SeededRandom rng(o.seed);
  // Local size is the mean edge length at the node, so the offset is a fraction of the cell.
  jitter_free_nodes(g.mesh, o.distortion, kValidFloor, rng);
  return g;
}

GeneratedMesh generate_plate_structured(const StructuredPlateOptions& o) {
  require(o.tiles_x >= 1 && o.tiles_y >= 1 && o.cells >= 1 && o.layers >= 1, "plate",
          "tiles, cells and layers must be >= 1");
  require(
      size_t(o.tiles_x) * size_t(o.tiles_y) * size_t(o.cells) * size_t(o.layers) * 8 <= 100'000'000,
      "plate", "too many elements (at most 1e8)");
  require(o.hole_radius > 0 && o.hole_radius < 0.45, "plate", "hole radius must be in (0, 0.45)");
  require(o.distortion >= 0 && o.distortion < 1, "plate", "distortion must be in [0, 1)");
  const int m = o.cells, L = o.layers, per = 4 * m;  // per: nodes around one hole
  Mesh mesh;
  std::vector<Circle> holes;
  // Nodes on tile sides (layer L) are shared between tiles: keyed by their integer position on the
  // global lattice of spacing 1/m, from which both tiles compute bit-identical coordinates.
  std::map<std::pair<int, int>, uint32_t> side_nodes;
  for (int tj = 0; tj < o.tiles_y; ++tj)
    for (int ti = 0; ti < o.tiles_x; ++ti) {
      const Vec2 c{ti + 0.5, tj + 0.5};
      holes.push_back({c, o.hole_radius});
      std::vector<uint32_t> id(size_t(per) * size_t(L + 1));
      for (int k = 0; k < per; ++k) {
        // Perimeter point k of the tile on the integer lattice (counter-clockwise from the
        // bottom-left corner), and the hole point at the matching angle (from -3pi/4).
        const int side = k / m, a = k % m;
        const int X = side == 0 ? a : side == 1 ? m : side == 2 ? m - a : 0;
        const int Y = side == 0 ? 0 : side == 1 ? a : side == 2 ? m : m - a;
        const int gx = ti * m + X, gy = tj * m + Y;
        const Vec2 sp{double(gx) / m, double(gy) / m};
        const double t = -0.75 * kPi + 2 * kPi * k / per;
        const Vec2 hp{c.x + o.hole_radius * std::cos(t), c.y + o.hole_radius * std::sin(t)};
        for (int b = 0; b <= L; ++b) {
          uint32_t& slot = id[size_t(k) * size_t(L + 1) + size_t(b)];
          if (b == L) {
            auto it = side_nodes.find({gx, gy});
            if (it != side_nodes.end()) {
              slot = it->second;
              continue;
            }
            slot = uint32_t(mesh.points.size());
            side_nodes[{gx, gy}] = slot;
            mesh.points.push_back({sp.x, sp.y, 0.0});
            continue;
          }
          // Linear blend between the hole (b = 0, exactly on the circle) and the side.
          const double s = double(b) / L;
          const Vec2 p = b == 0 ? hp : (1 - s) * hp + s * sp;
          slot = uint32_t(mesh.points.size());
          mesh.points.push_back({p.x, p.y, 0.0});
        }
      }
      for (int k = 0; k < per; ++k)
        for (int b = 0; b < L; ++b) {
          auto node = [&](int kk, int bb) {
            return id[size_t(kk % per) * size_t(L + 1) + size_t(bb)];
          };
          // k runs counter-clockwise and b outwards, so (k,b) (k,b+1) (k+1,b+1) (k+1,b) is
          // counter-clockwise; alternate the diagonal so the mesh has no preferred direction.
          const uint32_t q0 = node(k, b), q1 = node(k, b + 1), q2 = node(k + 1, b + 1),
                         q3 = node(k + 1, b);
          if ((k + b) % 2 == 0) {
            mesh.add_element({q0, q1, q2});
            mesh.add_element({q0, q2, q3});
          } else {
            mesh.add_element({q0, q1, q3});
            mesh.add_element({q1, q2, q3});
          }
        }
    }
  GeneratedMesh done = finish(std::move(mesh), "plate");
  done.holes = std::move(holes);
  SeededRandom rng(o.seed);
  jitter_free_nodes(done.mesh, o.distortion, kValidFloor, rng);
  return done;
}

GeneratedMesh generate_curved_quad(const CurvedQuadOptions& o) {
  require(o.n_radial >= 2 && o.n_angular >= 2 &&
              size_t(o.n_radial) * size_t(o.n_angular) <= 100'000'000,
          "curved-quad", "n_radial and n_angular must be >= 2 (at most 1e8 cells)");
  require(o.target_min > 0 && o.target_min < 1 && o.target_mean > 0 && o.target_mean <= 1,
          "curved-quad", "target mean and min must be in (0, 1]");
  const int nr = o.n_radial, na = o.n_angular;
  Mesh mesh;
  for (int j = 0; j <= na; ++j) {
    const double t = 0.5 * kPi * j / na;
    // The straight sides t = 0 and t = pi/2 get exact 0/1 so their nodes lie on the axes exactly.
    const double ct = j == 0 ? 1.0 : j == na ? 0.0 : std::cos(t);
    const double st = j == 0 ? 0.0 : j == na ? 1.0 : std::sin(t);
    const double outer = 2.0 + 0.2 * std::sin(4 * t);
    for (int i = 0; i <= nr; ++i) {
      const double r = i == 0 ? 1.0 : i == nr ? outer : 1.0 + (outer - 1.0) * i / nr;
      mesh.points.push_back({r * ct, r * st, 0.0});
    }
  }
  for (int j = 0; j < na; ++j)
    for (int i = 0; i < nr; ++i) {
      const uint32_t a = uint32_t(j * (nr + 1) + i);
      mesh.add_element({a, a + 1, a + uint32_t(nr) + 2, a + uint32_t(nr) + 1});
    }
  GeneratedMesh g = finish(std::move(mesh), "curved-quad");
  SeededRandom rng(o.seed);
  DistortOptions d;
  d.target_mean = o.target_mean;
  d.min_quality = std::min(0.1, 3 * o.target_min);
  distort_to_mean_quality(g.mesh, d, rng);
  plant_bad_elements(g.mesh, o.target_min, 2, rng);
  return g;
}

GeneratedMesh generate_jittered_fan(uint32_t n, uint64_t seed) {
  GeneratedMesh g;
  g.kind = "fan";
  Mesh& m = g.mesh;
  SeededRandom rng(seed);
  m.points.push_back({0.01, 0.02, 0});
  for (uint32_t k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n, r = 1 + rng.uniform(0.0, 0.05);
    m.points.push_back({r * std::cos(a), r * std::sin(a), 0});
  }
  for (uint32_t k = 0; k < n; ++k) m.add_element({0, 1 + k, 1 + (k + 1) % n});
  validate_mesh(m, "fan");
  return g;
}

}  // namespace meshsmooth
