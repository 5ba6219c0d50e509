#include "bench/bench_meshes.h"

#include <cmath>
#include <map>
#include <memory>

#include "core/mesh/reorder.h"
#include "generate/generate.h"
#include "generate/generate_surface.h"

namespace meshsmooth::bench {

const Mesh& table4_mesh() {
  static const Mesh mesh = [] {
    GearPlateOptions g;
    // 887,460 asked for gives about 887,600 triangles on about 446,700 nodes (the generator lands
    // within a fraction of a percent of its target).
    g.target_elements = 887460;
    return generate_plate_unstructured(g).mesh;
  }();
  return mesh;
}

const Mesh& table4_mesh_curve_ordered() {
  static const Mesh mesh = apply_order(table4_mesh(), spatial_order(table4_mesh()));
  return mesh;
}

const Mesh& quad_mesh_1m() {
  static const Mesh mesh = [] {
    QuadGridOptions q;
    q.nx = q.ny = 1000;
    return generate_quad_grid(q).mesh;
  }();
  return mesh;
}

const Mesh& mixed_mesh_1m() {
  static const Mesh mesh = [] {
    MixedOptions m;
    m.target_elements = 1000000;
    m.target_mean = 0.6;
    return generate_mixed(m).mesh;
  }();
  return mesh;
}

const Mesh& sphere_mesh_1m() {
  static const Mesh mesh = [] {
    NoisySphereOptions o;
    o.subdivisions = 8;
    return generate_noisy_sphere(o).mesh;
  }();
  return mesh;
}

const Mesh& triangle_grid(size_t elements) {
  static std::map<size_t, std::unique_ptr<Mesh>> cache;
  auto& slot = cache[elements];
  if (!slot) {
    QuadGridOptions q;
    q.nx = q.ny = int(std::lround(std::sqrt(double(elements) / 2.0)));
    q.distortion = 0.2;
    const Mesh quads = generate_quad_grid(q).mesh;
    slot = std::make_unique<Mesh>();
    slot->points = quads.points;
    for (size_t e = 0; e < quads.num_elements(); ++e) {
      const uint32_t* v = quads.element(e);
      // Alternating diagonals, so no direction is preferred.
      if (e % 2 == 0) {
        slot->add_element({v[0], v[1], v[2]});
        slot->add_element({v[0], v[2], v[3]});
      } else {
        slot->add_element({v[0], v[1], v[3]});
        slot->add_element({v[1], v[2], v[3]});
      }
    }
    validate_mesh(*slot, "triangle_grid");
  }
  return *slot;
}

}  // namespace meshsmooth::bench
