// The triangle kernels of the planar cycle, eight triangles at a time: the SSO of
// core/sso_triangle.h and the validity test plus radius ratio of every quality pass. Each lane
// performs exactly the scalar kernel's IEEE operations in the same order (branches become
// selects, and sqrt and division are correctly rounded in vector registers too), so the results
// are bit-identical to sso_deform_triangle, polygon_is_valid and radius_ratio; the compiler turns
// the lane loops into AVX-512, AVX2 or SSE2 code, picked at run time for the machine
// (tests/test_triangle_lanes.cpp checks the bits against the scalar kernels).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "core/mesh.h"

namespace ms {

constexpr int kTriangleLanes = 8;

/// Eight triangles, structure of arrays: corner i of lane l is (x[i][l], y[i][l]).
struct TriangleLanes {
  double x[3][kTriangleLanes];
  double y[3][kTriangleLanes];
};

/// Loads triangles first .. first + 7 of a planar mesh whose elements first .. first + 7 are all
/// triangles.
void load_triangle_lanes(const Mesh& mesh, size_t first, TriangleLanes* lanes);
/// The same with the positions taken from `positions` (one per node) instead of mesh.points.
void load_triangle_lanes(const Mesh& mesh, const Vec2* positions, size_t first,
                         TriangleLanes* lanes);

/// sso_deform_triangle on each lane: shrunk corners, the input's radius ratio (which is
/// radius_ratio of the input, bit for bit), (q_after not null) the shrunk triangle's, and (valid
/// not null) polygon_is_valid of the input.
void sso_deform_triangle_lanes(const TriangleLanes& in, double sigma, TriangleLanes* shrunk,
                               double* q_before, double* q_after, uint8_t* valid = nullptr);

/// Per lane: valid[l] = polygon_is_valid of the triangle, quality[l] = its radius_ratio.
void check_triangle_lanes(const TriangleLanes& in, uint8_t* valid, double* quality);

/// True when elements first .. first + kTriangleLanes - 1 exist and are all triangles.
inline bool triangle_block(const Mesh& mesh, size_t first) {
  return first + kTriangleLanes <= mesh.num_elements() &&
         mesh.elem_offsets[first + kTriangleLanes] - mesh.elem_offsets[first] ==
             uint32_t(3 * kTriangleLanes);
}

}  // namespace ms
