// Triangulation of element polygons, for display only: the mesh keeps its polygons. GL-free.
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"

namespace meshsmooth::render {

/// Ear-clipping triangulation of a simple counter-clockwise polygon p[0..n), n >= 3, convex or
/// not. Writes n-2 triangles as corner indices (0..n-1) to `tris` (3(n-2) entries). Returns false
/// when no valid ear exists at some step (self-intersecting, clockwise or degenerate polygon); the
/// remaining part is then fanned so that the count stays n-2 and the output is always usable.
/// Cost O(n^2) per polygon (n <= 64), no allocation beyond a small scratch vector.
bool triangulate_polygon(const Vec2* p, int n, uint32_t* tris);

/// True when every triangle of `tris` (corner indices into p) has positive area: the
/// triangulation still covers the polygon after its nodes moved.
bool triangulation_valid(const Vec2* p, int n, const uint32_t* tris);

/// Display triangles of a whole mesh, as node indices: element e owns the 3(n_e - 2) entries from
/// 3 * (elem_offsets[e] - 2e), so that one element can be re-triangulated in place.
std::vector<uint32_t> triangulate_mesh(const Mesh& mesh);

/// Re-triangulates, in place in `tris` (from triangulate_mesh), the elements whose triangulation
/// no longer covers them after their nodes moved. Returns the elements that changed.
std::vector<uint32_t> retriangulate_invalid(const Mesh& mesh, std::vector<uint32_t>& tris);

/// The unique edges of all elements (each once, as node pairs): the true element boundaries for
/// the wireframe, never triangulation diagonals.
std::vector<uint32_t> unique_edges(const Mesh& mesh);

}  // namespace meshsmooth::render
