// The planar SSO cycle (Algorithm 1) in cache-sized blocks of elements. The plain cycle
// (core/planar/sso.h) deforms every element into a per-corner buffer, then gathers every node from
// it: the buffer (16 bytes per corner, 43 MB on the paper's Table 4 mesh) goes to memory and back,
// most of a cycle's traffic on a machine whose cores wait on memory. Here the elements are cut
// into blocks of consecutive elements; a node all of whose elements lie in one block (an
// "interior" node: most nodes, when the mesh is numbered for locality, core/mesh/reorder.h) is
// gathered right after its block is deformed, from a per-thread scratch buffer that stays in cache.
// Only the copies of "seam" nodes, whose elements lie in several blocks, go to a shared buffer,
// gathered after all blocks. Every node sums the same copies in the same CSR order as
// sso_gather_nodes, so the positions are the plain cycle's bit for bit, for any thread count and
// any block size.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh/geometry.h"
#include "core/mesh/mesh.h"
#include "core/planar/boundary.h"
#include "core/planar/sso.h"
#include "core/quality/stats.h"

namespace meshsmooth {

/// Elements per block: mean_and_min's summing chunk (core/quality/stats.h), so that a block's
/// quality sum is that chunk's and the check needs no quality array. The deformed copies of a block
/// of triangles (about 3 per element, 16 bytes each) take 384 KiB, inside a core's L2 cache, and a
/// block of 8192 triangles in a local numbering leaves about 5 % of the nodes on seams.
constexpr uint32_t kSsoBlockElements = uint32_t(kQualitySumChunk);

/// Where every deformed corner goes and which nodes each block gathers. Built once per mesh
/// (connectivity only); memory 4 bytes per corner (8 for a seam node's) plus 4-8 per node.
struct SsoBlocks {
  uint32_t block_elements = kSsoBlockElements;
  /// A block's corners are deformed into a per-thread scratch buffer in element order (corner c
  /// at c - block_corner(block)): stores in sequence. Gathering them by node then reads scattered
  /// within the block, which costs less than scattered stores (on the Table 4 mesh the scattered
  /// stores took 14 % of a step; reading scattered instead, a step is about 3 % faster).
  uint32_t block_corner(const Mesh& mesh, size_t block) const {
    return mesh.elem_offsets[std::min(block * block_elements, mesh.num_elements())];
  }
  /// Interior nodes of block b: block_nodes[block_node_offsets[b] .. block_node_offsets[b + 1]),
  /// by their number of elements, then ascending.
  std::vector<uint32_t> block_node_offsets, block_nodes;
  /// The interior nodes' copies, block by block in that node order, each node's in CSR order:
  /// the scratch index of each. Block b's start at interior_offsets[b].
  std::vector<uint32_t> interior_corners, interior_offsets;
  /// The seam nodes' copies go to a shared buffer in the order the blocks deform them: block b's
  /// are seam buffer entries seam_export_offsets[b] .. seam_export_offsets[b + 1], copied from
  /// scratch indices seam_exports[..] (stores in sequence, again).
  std::vector<uint32_t> seam_export_offsets, seam_exports;
  /// Seam nodes, ascending; seam node k's copies, in CSR order, are the seam buffer entries
  /// seam_copies[seam_offsets[k] ..].
  std::vector<uint32_t> seam_nodes, seam_offsets, seam_copies;
  std::vector<uint32_t> lone_nodes;  ///< nodes in no element (they keep their position)
  uint32_t scratch_corners = 0;      ///< the most corners of one block

  size_t num_blocks() const {
    return block_node_offsets.empty() ? 0 : block_node_offsets.size() - 1;
  }
  size_t seam_corners() const { return seam_offsets.empty() ? 0 : seam_offsets.back(); }
};

/// Cuts the elements of `mesh` (topology built) into blocks of `block_elements` consecutive
/// elements (a positive multiple of kTriangleLanes). Throws std::invalid_argument otherwise. Cost
/// O(corners), parallel over nodes.
SsoBlocks build_sso_blocks(const Mesh& mesh, uint32_t block_elements = kSsoBlockElements);

/// Sum, maximum and count of the node moves of a cycle, over the movable nodes.
struct MoveSummary {
  double sum = 0, max = 0;
  size_t count = 0;
};

/// Buffers reused by sso_cycle_blocked across cycles (no allocation per cycle).
struct SsoBlockBuffers {
  std::vector<std::vector<Vec2>> scratch;  ///< one per thread: a block's deformed copies
  std::vector<Vec2> seam;                  ///< the seam nodes' copies
  /// Without unit weights: each copy's eq. 7 weight, beside scratch and seam.
  std::vector<std::vector<double>> weight_scratch;
  std::vector<double> seam_weight;
  std::vector<MoveSummary> moves;            ///< per block, then per chunk of seam nodes
  std::vector<QualityChunk> quality_chunks;  ///< the check's sum and minimum per summing chunk
};

/// Where sso_cycle_blocked puts its check of the positions it starts from.
struct SsoBlockCheck {
  std::vector<uint8_t>* valid = nullptr;  ///< valid[e] = polygon_is_valid
  /// Mean and minimum element quality under params.metric, mean_and_min's bits; needs blocks of
  /// a multiple of kQualitySumChunk elements.
  MeanMin* summary = nullptr;
};

/// What sso_cycle_blocked measured.
struct SsoBlockedCycle {
  MoveSummary moves;   ///< |out[i] - positions[i]| over the movable nodes
  size_t invalid = 0;  ///< with a check: the invalid elements of `positions`
};

/// One SSO cycle (eq. 3-7) from `positions` (one per node) into `out`, bit-identical to
/// sso_cycle_positions on the same positions: every node with movable[i] != 0 becomes the
/// weighted mean of its deformed copies (then, when `slide` says it slides, projected back onto
/// the boundary), every other node keeps its position. The moves are summed per block and per
/// seam chunk, in that fixed order: the same bits for any thread count.
/// With `check`, the same pass also checks `positions`, at no cost beyond the stores: the deform
/// computes every element's quality, and the validity takes three products more
/// (sso_check_positions' verdicts and summary, bit for bit). The Smoother thus checks the
/// positions a cycle proposed while it computes the cycle after. With `points`, x and y of every
/// movable node are set to `positions` on the way (the state the pass starts from), so that a
/// mesh's points follow it without a pass of their own. Throws std::invalid_argument for a
/// summary with blocks that are not a multiple of kQualitySumChunk.
SsoBlockedCycle sso_cycle_blocked(const Mesh& mesh, const SsoBlocks& blocks,
                                  const SsoCycleParams& params, const std::vector<uint8_t>& movable,
                                  const std::vector<Vec2>& positions, SsoBlockBuffers& buffers,
                                  std::vector<Vec2>& out, const BoundarySlide* slide = nullptr,
                                  const SsoBlockCheck& check = {},
                                  std::vector<Vec3>* points = nullptr);

/// The moves from `before` to `after` summed exactly as sso_cycle_blocked sums them (after the
/// guard moved nodes back, say).
MoveSummary sso_block_moves(const SsoBlocks& blocks, const std::vector<uint8_t>& movable,
                            const std::vector<Vec2>& before, const std::vector<Vec2>& after,
                            SsoBlockBuffers& buffers);

}  // namespace meshsmooth
