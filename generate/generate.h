// Seeded mesh generators for tests, benchmarks, the editor's default mesh and the results tables.
//
// Every generator is deterministic for a given seed on every platform (std::mt19937_64 with the
// distributions of generate/random.h), returns a validated mesh (counter-clockwise, topology built)
// with no inverted element (except generate_tangled), and keeps boundary nodes exactly on the
// domain's true boundary: distortion moves interior nodes only, so fixed-boundary smoothing can
// reach good quality. Quality below means Metric::Auto (radius ratio for triangles, mean ratio for
// other elements).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh/mesh.h"

namespace meshsmooth {

struct Circle {
  Vec2 center;
  double radius = 0;
};

struct GeneratedMesh {
  Mesh mesh;
  std::string kind;           ///< the CLI's name for it: "quad-grid", "plate", ...
  std::vector<Circle> holes;  ///< circular holes; their boundary nodes lie on these circles
};

// ---- a. perturbed structured quad grid ------------------------------------------------------

struct QuadGridOptions {
  uint64_t seed = 1;
  int nx = 32, ny = 32;          ///< cells; nx*ny elements, (nx+1)(ny+1) nodes
  double width = 1, height = 1;  ///< the rectangle [0, width] x [0, height]
  /// Largest offset of an interior node, as a fraction of the cell size (in a disc). Below 0.25 no
  /// quad can fold; above it a move that would make a quad non-convex is retried smaller.
  double distortion = 0.3;
};
/// The regular grid, interior nodes jittered; the regular grid is its optimum (quality 1 when
/// width/nx == height/ny). About 1.5 s of CPU per million elements.
GeneratedMesh generate_quad_grid(const QuadGridOptions& options);

// ---- b. triangle plate with holes -------------------------------------------------------------

struct StructuredPlateOptions {
  uint64_t seed = 1;
  int tiles_x = 3, tiles_y = 2;  ///< unit square tiles, one centred circular hole in each
  int cells = 8;                 ///< cells along each quarter of a hole (4 blocks per tile)
  int layers = 6;                ///< cells from each hole out to its tile's side
  double hole_radius = 0.25;
  double distortion = 0.3;  ///< interior jitter, fraction of the local edge length
};
/// A mapped mesh: each tile is four blocks between a quarter of its hole and a side of the tile
/// (linear blending), each quad split into two triangles along alternating diagonals.
/// tiles_x * tiles_y * 8 * cells * layers triangles.
GeneratedMesh generate_plate_structured(const StructuredPlateOptions& options);

struct GearPlateOptions {
  uint64_t seed = 1;
  size_t target_elements = 20000;  ///< about this many triangles (within ~10%)
  int teeth = 12;                  ///< outer boundary r(t) = R + A tanh(s sin(teeth t)) / tanh(s)
  double radius = 1.0, tooth_height = 0.12, tooth_sharpness = 2.5;
  /// Element size ratio between the coarsest region and the finest (at the holes and the tooth
  /// roots, the re-entrant parts of the boundary); 1 = uniform size.
  double grading = 1.0;
  /// Small "pin" holes (radius pin_radius * radius) on a ring at 0.47 radius, their circles sampled
  /// pin_refinement times finer than the local element size: the nodes around them then have many
  /// neighbours on a tightly curved concave boundary, where plain Laplacian smoothing pulls them
  /// into the hole and inverts elements.
  int pin_holes = 0;
  double pin_radius = 0.02, pin_refinement = 16;
  /// Interior jitter of the point set before triangulating, fraction of the local size.
  double point_jitter = 0.3;
  /// After triangulating: random valid moves of the interior nodes, fraction of the local size
  /// (0 keeps the Delaunay mesh).
  double distortion = 0.0;
};
/// An unstructured Delaunay triangulation (generate/delaunay.h) of a gear-shaped plate with one
/// central and four smaller circular holes (and optional pin holes): boundary samples spaced by
/// the local element size, interior points from a graded quadtree kept a margin away from the
/// boundary (so every boundary segment is a Delaunay edge), triangles in the holes and outside
/// the gear dropped.
GeneratedMesh generate_plate_unstructured(const GearPlateOptions& options);

// ---- c. quad mesh of a curved domain ----------------------------------------------------------

struct CurvedQuadOptions {
  uint64_t seed = 1;
  int n_radial = 32, n_angular = 32;  ///< 32 x 32 = 1024 quads, 1089 nodes (the paper's Table 2)
  double target_mean = 0.4;           ///< mean ratio after distortion
  double target_min = 0.03;           ///< quality of the planted worst elements
};
/// A structured polar mesh of the annulus sector 1 <= r <= 2 + 0.2 sin(4t), 0 <= t <= pi/2 (a
/// wavy outer side), distorted to the target mean quality with the minimum planted at target_min.
GeneratedMesh generate_curved_quad(const CurvedQuadOptions& options);

// ---- d. mixed polygon mesh --------------------------------------------------------------------

struct MixedOptions {
  uint64_t seed = 1;
  size_t target_elements = 2000;  ///< about this many cells
  double width = 1.6, height = 1.0;
  int max_size = 8;  ///< cells with more corners are split by chords
  /// Fraction of the cells split by a chord, producing the triangles and quads.
  double chord_fraction = 0.25;
  /// Distortion: 0 keeps the Voronoi geometry; otherwise the mean quality is driven down to this.
  double target_mean = 0.0;
  double min_quality = 0.03;  ///< floor for the distortion
};
/// Clipped Voronoi cells of a jittered point set in the rectangle (the dual of
/// generate/delaunay.h's triangulation, with the points mirrored across the sides so the cells are
/// cut exactly at the boundary), near-zero Voronoi edges merged, some cells split by chords so that
/// every size from 3 to max_size occurs.
GeneratedMesh generate_mixed(const MixedOptions& options);

// ---- e. tangled mesh --------------------------------------------------------------------------

struct TangledOptions {
  uint64_t seed = 1;
  size_t target_elements = 2000;
  double inverted_fraction = 0.5;  ///< at least this fraction of the elements inverted
};
/// generate_mixed() with its interior nodes displaced until at least inverted_fraction of the
/// elements are inverted; connectivity and boundary unchanged.
GeneratedMesh generate_tangled(const TangledOptions& options);

// ---- f. the hard meshes for the results tables -------------------------------------------------

/// The analogue of the paper's Table 1 mesh: about 14,000 triangles (7,800 nodes) of a gear plate
/// with holes, graded (3:1) towards the holes and the tooth roots, with 6 pin holes (radius
/// 0.015) sampled 32 times finer than the local size; distorted to mean radius ratio 0.77 with
/// three elements planted at 0.002. Plain Laplacian smoothing (50 cycles, boundary fixed) inverts
/// elements around the pin holes.
GeneratedMesh generate_hard_plate(uint64_t seed = 1);

/// The default editor mesh: a poor mixed mesh of triangles to hexagons (about 1,000 cells, mean
/// quality about 0.45) that a few smoothing steps improve dramatically.
GeneratedMesh generate_default_mesh(uint64_t seed = 1);

/// A fan of n triangles round one free centre node, its rim jittered in radius by up to 5 %:
/// every element touches the one free node, the finish pass's worst case for its cost per
/// attempt (tests/passes/test_finish.cpp, bench/bench_cycles.cpp).
GeneratedMesh generate_jittered_fan(uint32_t n, uint64_t seed = 7);

}  // namespace meshsmooth
