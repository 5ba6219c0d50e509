// The triangle kernels of the planar cycle, eight triangles at a time: the SSO of
// core/planar/detail/sso_triangle.h and the validity test plus radius ratio of every quality pass.
// Each lane performs exactly the scalar kernel's IEEE operations in the same order (branches become
// selects, and sqrt and division are correctly rounded in vector registers too), so the results
// are bit-identical to sso_deform_triangle, polygon_is_valid and radius_ratio. The compiler turns
// the lane loops into AVX-512, AVX2 or SSE2 code, picked at run time for the machine; the SSO of
// triangles also has a hand-written AVX-512 kernel, which the compiler's vectoriser does not
// match (tests/planar/test_triangle_lanes.cpp checks every implementation against the scalar
// kernels).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"

namespace meshsmooth {

constexpr int kTriangleLanes = 8;

/// Where a lane kernel reads its corners: corner i of lane l of an n-gon block is node
/// nodes[n * l + i], at (coords[stride * node], coords[stride * node + 1]). The kernels read them
/// straight into vector registers: filling a structure of arrays first and loading it as vectors
/// stalled on the store buffer (scalar stores cannot be forwarded to a vector load), a third of
/// the kernel's time.
struct LaneCorners {
  const double* coords = nullptr;  ///< x of node 0; a Vec2 array (stride 2) or points (stride 3)
  size_t stride = 2;
  const uint32_t* nodes = nullptr;  ///< n * kTriangleLanes node ids
  double x(int n, int l, int i) const { return coords[stride * nodes[n * l + i]]; }
  double y(int n, int l, int i) const { return coords[stride * nodes[n * l + i] + 1]; }
};

/// The corners of elements first .. first + 7 of a planar mesh (all of the same size), read from
/// `positions` (one per node), or from mesh.points when positions is null.
inline LaneCorners lane_corners(const Mesh& mesh, const Vec2* positions, size_t first) {
  static_assert(sizeof(Vec2) == 2 * sizeof(double) && sizeof(Vec3) == 3 * sizeof(double),
                "packed coordinates");
  LaneCorners c;
  c.coords = positions ? &positions[0].x : &mesh.points[0].x;
  c.stride = positions ? 2 : 3;
  c.nodes = mesh.elem_nodes.data() + mesh.elem_offsets[first];
  return c;
}

/// Where a lane kernel writes its shrunk corners: corner i of lane l of an n-gon block goes to
/// out[n * l + i] (the same numbering as LaneCorners::nodes), straight from vector registers: a
/// structure of arrays first, read back corner by corner to be stored, stalled on the store
/// buffer as the corner reads once did.
using LaneOutput = Vec2*;

/// sso_deform_triangle on each lane: shrunk corners, the input's radius ratio (which is
/// radius_ratio of the input, bit for bit), (q_after not null) the shrunk triangle's, and (valid
/// not null) polygon_is_valid of the input. Runs the AVX-512 kernel where the CPU has it, else
/// the portable lane loop; both give the same bits.
void sso_deform_triangle_lanes(const LaneCorners& in, double sigma, LaneOutput shrunk,
                               double* q_before, double* q_after, uint8_t* valid = nullptr);

/// One block of eight elements for a lane kernel: its corners and where its results go (the
/// kernels' arguments).
struct LaneBlock {
  LaneCorners in;
  LaneOutput shrunk = nullptr;
  double* q_before = nullptr;
  double* q_after = nullptr;
  uint8_t* valid = nullptr;
};

/// sso_deform_triangle_lanes on pair[0] and pair[1], which ask for the same outputs (q_after and
/// valid null in both or in neither): the same bits as two calls. The AVX-512 kernel interleaves
/// the two blocks' operations, so that one block's work fills the other's waits on its square
/// roots and divisions.
void sso_deform_triangle_lane_pair(const LaneBlock* pair, double sigma);

// An AVX-512 kernel exists on x86-64 builds by GCC (core/planar/detail/triangle_lanes_avx512.cpp:
// it selects the instruction set with GCC's target pragma).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define MS_TRIANGLE_LANES_AVX512 1
#else
#define MS_TRIANGLE_LANES_AVX512 0
#endif

namespace detail {
/// The two implementations behind sso_deform_triangle_lanes, for the tests that compare them.
void sso_deform_triangle_lanes_portable(const LaneCorners& in, double sigma, LaneOutput shrunk,
                                        double* q_before, double* q_after, uint8_t* valid);
/// Whether this CPU runs the AVX-512 kernel (AVX-512 F, DQ and VL).
bool cpu_has_avx512_lanes();
#if MS_TRIANGLE_LANES_AVX512
/// The AVX-512 kernel on one block and on a pair; only where cpu_has_avx512_lanes().
void sso_deform_triangle_lanes_avx512(const LaneBlock& block, double sigma);
void sso_deform_triangle_lane_pair_avx512(const LaneBlock* pair, double sigma);
#endif
}  // namespace detail

/// Per lane: valid[l] = polygon_is_valid of the triangle, quality[l] = its radius_ratio.
void check_triangle_lanes(const LaneCorners& in, uint8_t* valid, double* quality);

/// sso_deform(p, 4, MeanRatio, MeanRatio, sigma, shrunk) on each lane, bit for bit: shrunk
/// corners, the input's mean ratio (mean_ratio(p, 4), which is also element_quality of a planar
/// quadrilateral under every metric the cycle's kernels take), the shrunk one's when q_after is
/// not null, and polygon_is_valid of the input when valid is not null.
void sso_deform_quad_lanes(const LaneCorners& in, double sigma, LaneOutput shrunk, double* q_before,
                           double* q_after, uint8_t* valid = nullptr);

/// True when elements first .. first + kTriangleLanes - 1 exist and are all quadrilaterals.
inline bool quad_block(const Mesh& mesh, size_t first) {
  if (first + kTriangleLanes > mesh.num_elements()) return false;
  for (size_t e = first; e < first + kTriangleLanes; ++e)
    if (mesh.elem_offsets[e + 1] - mesh.elem_offsets[e] != 4) return false;
  return true;
}

/// True when elements first .. first + kTriangleLanes - 1 exist and are all triangles.
inline bool triangle_block(const Mesh& mesh, size_t first) {
  return first + kTriangleLanes <= mesh.num_elements() &&
         mesh.elem_offsets[first + kTriangleLanes] - mesh.elem_offsets[first] ==
             uint32_t(3 * kTriangleLanes);
}

}  // namespace meshsmooth
