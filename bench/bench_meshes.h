// The benchmark meshes, generated once per process and shared by the benchmarks.
#pragma once
#include <cstddef>

#include "core/mesh/mesh.h"

namespace meshsmooth::bench {

/// The analogue of the paper's Table 4 mesh (445,182 nodes / 887,622 triangles, initial radius
/// ratio mean 0.876 / min 0.246): the Delaunay gear plate with holes of
/// generate_plate_unstructured at that size (initial mean 0.86 / min 0.43: the closest this
/// project's generators come; the mapped plate reaches a mean of only 0.73 at this size).
const Mesh& table4_mesh();
/// table4_mesh() renumbered along the Hilbert curve (core/mesh/reorder.h).
const Mesh& table4_mesh_curve_ordered();
/// A perturbed structured quad grid of 1000 x 1000 = 10^6 quads.
const Mesh& quad_mesh_1m();
/// A clipped-Voronoi mixed mesh (triangles to octagons) of about 10^6 cells, distorted.
const Mesh& mixed_mesh_1m();
/// A noisy sphere (generate/generate_surface.h) of 20 * 4^8 = 1,310,720 triangles, for the surface
/// cycle (SSO-QEM, core/surface/sso_surface.h).
const Mesh& sphere_mesh_1m();
/// A perturbed quad grid of about `elements` elements, each quad split into two triangles
/// (alternating diagonals), for the scaling sweep. Cached per size.
const Mesh& triangle_grid(size_t elements);

}  // namespace meshsmooth::bench
