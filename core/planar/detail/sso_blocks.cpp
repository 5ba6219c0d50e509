#include "core/planar/detail/sso_blocks.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/detail/huge_pages.h"
#include "core/detail/threads.h"
#include "core/planar/detail/sso_element_pass.h"
#include "core/planar/detail/triangle_lanes.h"

namespace meshsmooth {

namespace {

constexpr uint32_t kNone = 0xffffffffu;
/// Seam nodes are gathered, and their moves summed, in chunks of this many nodes.
constexpr size_t kSeamChunk = 1024;

void add_move(MoveSummary& m, Vec2 before, Vec2 after) {
  const double d = norm(after - before);
  m.sum += d;
  m.max = std::max(m.max, d);
  m.count++;
}

size_t seam_chunks(const SsoBlocks& blocks) {
  return (blocks.seam_nodes.size() + kSeamChunk - 1) / kSeamChunk;
}

// The per-block and per-seam-chunk sums, in that order.
MoveSummary total_moves(const std::vector<MoveSummary>& parts) {
  MoveSummary t;
  for (const MoveSummary& m : parts) {
    t.sum += m.sum;
    t.max = std::max(t.max, m.max);
    t.count += m.count;
  }
  return t;
}

}  // namespace

SsoBlocks build_sso_blocks(const Mesh& mesh, uint32_t block_elements) {
  if (block_elements == 0 || block_elements % kTriangleLanes != 0)
    throw std::invalid_argument("build_sso_blocks: block size " + std::to_string(block_elements) +
                                " is not a positive multiple of " + std::to_string(kTriangleLanes));
  SsoBlocks b;
  b.block_elements = block_elements;
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  const size_t nblocks = (ne + block_elements - 1) / block_elements;
  // The block holding all of a node's elements, or kNone for a seam or lone node.
  std::vector<uint32_t> owner(nn, kNone);
  for (size_t i = 0; i < nn; ++i) {
    const uint32_t begin = mesh.node_elem_offsets[i], end = mesh.node_elem_offsets[i + 1];
    if (begin == end) {
      b.lone_nodes.push_back(uint32_t(i));
      continue;
    }
    uint32_t lo = kNone, hi = 0;
    for (uint32_t j = begin; j < end; ++j) {
      const uint32_t block = mesh.node_elems[j] / block_elements;
      lo = std::min(lo, block);
      hi = std::max(hi, block);
    }
    if (lo == hi) {
      owner[i] = lo;
    } else {
      b.seam_nodes.push_back(uint32_t(i));
    }
  }
  // Interior nodes by block (a counting sort, so each block's come ascending, then by element
  // count), and where each node's copies start in interior_corners (its block's interior copies
  // follow those of the blocks before, in the block's node order).
  b.block_node_offsets.assign(nblocks + 1, 0);
  for (size_t i = 0; i < nn; ++i)
    if (owner[i] != kNone) b.block_node_offsets[owner[i] + 1]++;
  for (size_t k = 0; k < nblocks; ++k) b.block_node_offsets[k + 1] += b.block_node_offsets[k];
  b.block_nodes.resize(b.block_node_offsets.back());
  std::vector<uint32_t> fill(b.block_node_offsets.begin(), b.block_node_offsets.end() - 1);
  for (size_t i = 0; i < nn; ++i)
    if (owner[i] != kNone) b.block_nodes[fill[owner[i]]++] = uint32_t(i);
  auto degree = [&](uint32_t i) {
    return mesh.node_elem_offsets[i + 1] - mesh.node_elem_offsets[i];
  };
  // Each block's nodes by their number of elements (ascending node order within): the gather's
  // loop over a node's copies then runs the same count many times over, and its exit branch is
  // predicted; in node order it varied from node to node, and mispredictions stalled the gather.
  for (size_t k = 0; k < nblocks; ++k)
    std::stable_sort(b.block_nodes.begin() + b.block_node_offsets[k],
                     b.block_nodes.begin() + b.block_node_offsets[k + 1],
                     [&](uint32_t x, uint32_t y) { return degree(x) < degree(y); });
  std::vector<uint32_t> first_copy(nn, 0);
  b.interior_offsets.assign(nblocks + 1, 0);
  for (size_t k = 0; k < nblocks; ++k) {
    uint32_t copies = b.interior_offsets[k];
    for (uint32_t n = b.block_node_offsets[k]; n < b.block_node_offsets[k + 1]; ++n) {
      first_copy[b.block_nodes[n]] = copies;
      copies += degree(b.block_nodes[n]);
    }
    b.interior_offsets[k + 1] = copies;
  }
  for (size_t k = 0; k < nblocks; ++k)
    b.scratch_corners =
        std::max(b.scratch_corners, b.block_corner(mesh, k + 1) - b.block_corner(mesh, k));
  b.seam_offsets.assign(b.seam_nodes.size() + 1, 0);
  for (size_t k = 0; k < b.seam_nodes.size(); ++k) {
    const uint32_t i = b.seam_nodes[k];
    b.seam_offsets[k + 1] =
        b.seam_offsets[k] + mesh.node_elem_offsets[i + 1] - mesh.node_elem_offsets[i];
  }
  // Incidence j of node i (element e) is corner elem_offsets[e] + (place of i in e), at that
  // corner minus its block's first corner in the scratch buffer.
  auto scratch_corner = [&](uint32_t i, uint32_t j) {
    const uint32_t e = mesh.node_elems[j];
    const uint32_t* v = mesh.element(e);
    uint32_t local = 0;
    while (v[local] != i) ++local;
    return mesh.elem_offsets[e] + local - b.block_corner(mesh, e / block_elements);
  };
  reserve_on_huge_pages(b.interior_corners, b.interior_offsets.back());
  b.interior_corners.resize(b.interior_offsets.back());
  const long nodes = long(nn);
#pragma omp parallel for schedule(static) if (nodes >= kParallelMinItems)
  for (long i = 0; i < nodes; ++i) {
    if (owner[size_t(i)] == kNone) continue;
    const uint32_t begin = mesh.node_elem_offsets[size_t(i)];
    const uint32_t end = mesh.node_elem_offsets[size_t(i) + 1];
    for (uint32_t j = begin; j < end; ++j)
      b.interior_corners[first_copy[size_t(i)] + (j - begin)] = scratch_corner(uint32_t(i), j);
  }
  // The seam copies by the block that deforms them (a counting sort over the seam incidences).
  b.seam_export_offsets.assign(nblocks + 1, 0);
  for (uint32_t i : b.seam_nodes)
    for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j)
      b.seam_export_offsets[mesh.node_elems[j] / block_elements + 1]++;
  for (size_t k = 0; k < nblocks; ++k) b.seam_export_offsets[k + 1] += b.seam_export_offsets[k];
  b.seam_exports.resize(b.seam_export_offsets.back());
  b.seam_copies.resize(b.seam_export_offsets.back());
  fill.assign(b.seam_export_offsets.begin(), b.seam_export_offsets.end() - 1);
  for (size_t k = 0; k < b.seam_nodes.size(); ++k) {
    const uint32_t i = b.seam_nodes[k];
    const uint32_t begin = mesh.node_elem_offsets[i];
    for (uint32_t j = begin; j < mesh.node_elem_offsets[i + 1]; ++j) {
      const uint32_t entry = fill[mesh.node_elems[j] / block_elements]++;
      b.seam_exports[entry] = scratch_corner(i, j);
      b.seam_copies[b.seam_offsets[k] + (j - begin)] = entry;
    }
  }
  return b;
}

namespace {

// Sizes the cycle's buffers for `blocks` and the check asked for (no allocation once they have
// grown to it): the seam copies and their weights, each thread's block scratch, the per-part move
// sums, the validity verdicts and the quality summary's chunks.
void size_cycle_buffers(const Mesh& mesh, const SsoBlocks& blocks, bool unit,
                        const SsoBlockCheck& check, SsoBlockBuffers& buffers,
                        std::vector<Vec2>& out) {
  const size_t ne = mesh.num_elements();
  out.resize(mesh.num_nodes());
  reserve_on_huge_pages(buffers.seam, blocks.seam_corners());
  buffers.seam.resize(blocks.seam_corners());
  buffers.seam_weight.resize(unit ? 0 : blocks.seam_corners());
  const size_t threads = size_t(std::max(1, detail::max_threads()));
  buffers.scratch.resize(threads);
  for (std::vector<Vec2>& s : buffers.scratch) s.resize(blocks.scratch_corners);
  buffers.weight_scratch.resize(unit ? 0 : threads);
  for (std::vector<double>& s : buffers.weight_scratch) s.resize(blocks.scratch_corners);
  buffers.moves.assign(blocks.num_blocks() + seam_chunks(blocks), MoveSummary{});
  if (check.valid) check.valid->resize(ne);
  // The summary: each chunk of kQualitySumChunk elements summed in element order inside its
  // block (the deform reports its elements in order), the chunk sums in order at the end,
  // exactly as mean_and_min sums.
  if (check.summary && blocks.block_elements % kQualitySumChunk != 0)
    throw std::invalid_argument(
        "sso_cycle_blocked: a quality summary needs blocks of a multiple of " +
        std::to_string(kQualitySumChunk) + " elements, not " +
        std::to_string(blocks.block_elements));
  const size_t chunks = (ne + kQualitySumChunk - 1) / kQualitySumChunk;
  buffers.quality_chunks.assign(check.summary ? chunks : 0, QualityChunk{});
}

}  // namespace

SsoBlockedCycle sso_cycle_blocked(const Mesh& mesh, const SsoBlocks& blocks,
                                  const SsoCycleParams& params, const std::vector<uint8_t>& movable,
                                  const std::vector<Vec2>& positions, SsoBlockBuffers& buffers,
                                  std::vector<Vec2>& out, const BoundarySlide* slide,
                                  const SsoBlockCheck& check, std::vector<Vec3>* points) {
  const size_t ne = mesh.num_elements();
  const long nblocks = long(blocks.num_blocks());
  const long nseam = long(seam_chunks(blocks));
  const bool unit = detail::unit_weights(params);
  size_cycle_buffers(mesh, blocks, unit, check, buffers, out);
  uint8_t* const valid = check.valid ? check.valid->data() : nullptr;
  QualityChunk* chunk_sums = buffers.quality_chunks.data();
  const bool summing = check.summary != nullptr;

  const detail::ElementPass pass(mesh, params, positions.data());
  // The node loops work on plain pointers held in locals: through the vectors, every store to a
  // node made the compiler load their data pointers again.
  Vec2* const next = out.data();
  const Vec2* const now = positions.data();
  const uint8_t* const moves_freely = movable.data();
  const BoundarySlide* const sliding = slide && slide->num_sliding() > 0 ? slide : nullptr;
  // A movable node's new position: projected in slide mode, stored, its move counted; and the
  // position it starts from mirrored into `points`.
  Vec3* const mirror = points ? points->data() : nullptr;
  auto place = [=](uint32_t i, Vec2 x, MoveSummary& moves) {
    if (sliding && sliding->slides(i)) x = sliding->project(i, x);
    next[i] = x;
    const Vec2 from = now[i];
    add_move(moves, from, x);
    if (mirror) {
      mirror[i].x = from.x;
      mirror[i].y = from.y;
    }
  };
  Vec2* seam = buffers.seam.data();
  double* seam_weight = buffers.seam_weight.data();
  const uint32_t* interior_corners = blocks.interior_corners.data();
  const uint32_t* seam_copies = blocks.seam_copies.data();
  const uint32_t* offsets = mesh.node_elem_offsets.data();
  size_t invalid = 0;
#pragma omp parallel if (long(ne) >= kParallelMinItems) reduction(+ : invalid)
  {
    Vec2* scratch = buffers.scratch[size_t(detail::thread_index())].data();
    // Eq. 7's weights beside the copies, corner for corner (the deform writes them there): the
    // gathers read a copy's weight at the copy's own index. Through node_elems, the weights of a
    // seam node's elements lay anywhere in the mesh (reading weights as a constant ran the
    // paper's cycle 23 % faster; this layout gains about 15 %).
    double* weight_scratch =
        unit ? nullptr : buffers.weight_scratch[size_t(detail::thread_index())].data();
    // Dynamic: blocks differ in cost (seam copies, element kinds), and no result depends on
    // which thread takes which block.
#pragma omp for schedule(dynamic, 1)
    for (long k = 0; k < nblocks; ++k) {
      const size_t first = size_t(k) * blocks.block_elements;
      const size_t last = std::min(first + blocks.block_elements, ne);
      const uint32_t first_corner = blocks.block_corner(mesh, size_t(k));
      auto copy_place = [scratch, first_corner](uint32_t c) {
        return scratch + (c - first_corner);
      };
      auto weight_place = [weight_scratch, first_corner](uint32_t c) {
        return weight_scratch + (c - first_corner);
      };
      if (summing) {
        // Chunk by chunk, the running sum and minimum in registers.
        for (size_t c0 = first; c0 < last; c0 += kQualitySumChunk) {
          QualityChunk chunk;
          invalid += pass.deform(c0, std::min(c0 + kQualitySumChunk, last), copy_place,
                                 weight_place, valid, [&chunk](size_t, double q) { chunk.add(q); });
          chunk_sums[c0 / kQualitySumChunk] = chunk;
        }
      } else {
        invalid += pass.deform(first, last, copy_place, weight_place, valid, [](size_t, double) {});
      }
      // The seam nodes' copies to the shared buffer, and the block's interior nodes, while
      // their copies are in cache.
      for (uint32_t x = blocks.seam_export_offsets[size_t(k)];
           x < blocks.seam_export_offsets[size_t(k) + 1]; ++x) {
        seam[x] = scratch[blocks.seam_exports[x]];
        if (!unit) seam_weight[x] = weight_scratch[blocks.seam_exports[x]];
      }
      const uint32_t* copies = interior_corners + blocks.interior_offsets[size_t(k)];
      const uint32_t* const block_nodes = blocks.block_nodes.data();
      const uint32_t nodes_end = blocks.block_node_offsets[size_t(k) + 1];
      uint32_t base = 0;
      MoveSummary moves;  // a local: a sum in memory would wait on its own stores
      for (uint32_t n = blocks.block_node_offsets[size_t(k)]; n < nodes_end; ++n) {
        const uint32_t i = block_nodes[n];
        const uint32_t begin = offsets[i], end = offsets[i + 1];
        if (moves_freely[i]) {
          auto copy = [&](uint32_t j) { return scratch[copies[base + (j - begin)]]; };
          auto weight = [&](uint32_t j) { return weight_scratch[copies[base + (j - begin)]]; };
          place(i, detail::node_mean(begin, end, unit, copy, weight), moves);
        } else {
          next[i] = now[i];
        }
        base += end - begin;
      }
      buffers.moves[size_t(k)] = moves;
    }
    // Every block is deformed (the barrier above): the seam nodes now have all their copies.
#pragma omp for schedule(dynamic, 1)
    for (long k = 0; k < nseam; ++k) {
      MoveSummary moves;
      const size_t last = std::min(size_t(k + 1) * kSeamChunk, blocks.seam_nodes.size());
      for (size_t n = size_t(k) * kSeamChunk; n < last; ++n) {
        const uint32_t i = blocks.seam_nodes[n];
        const uint32_t begin = offsets[i], end = offsets[i + 1];
        if (moves_freely[i]) {
          const uint32_t* copies = seam_copies + blocks.seam_offsets[n];
          auto copy = [&](uint32_t j) { return seam[copies[j - begin]]; };
          auto weight = [&](uint32_t j) { return seam_weight[copies[j - begin]]; };
          place(i, detail::node_mean(begin, end, unit, copy, weight), moves);
        } else {
          next[i] = now[i];
        }
      }
      buffers.moves[size_t(nblocks + k)] = moves;
    }
  }
  for (uint32_t i : blocks.lone_nodes) out[i] = positions[i];
  if (summing)
    combine_quality_chunks(buffers.quality_chunks, ne, &check.summary->mean, &check.summary->min);
  SsoBlockedCycle result;
  result.moves = total_moves(buffers.moves);
  result.invalid = invalid;
  return result;
}

MoveSummary sso_block_moves(const SsoBlocks& blocks, const std::vector<uint8_t>& movable,
                            const std::vector<Vec2>& before, const std::vector<Vec2>& after,
                            SsoBlockBuffers& buffers) {
  const long nblocks = long(blocks.num_blocks());
  const long parts = nblocks + long(seam_chunks(blocks));
  buffers.moves.assign(size_t(parts), MoveSummary{});
#pragma omp parallel for schedule(static) if (long(before.size()) >= kParallelMinItems)
  for (long k = 0; k < parts; ++k) {
    const uint32_t* nodes;
    size_t count;
    if (k < nblocks) {
      nodes = blocks.block_nodes.data() + blocks.block_node_offsets[size_t(k)];
      count = blocks.block_node_offsets[size_t(k) + 1] - blocks.block_node_offsets[size_t(k)];
    } else {
      const size_t first = size_t(k - nblocks) * kSeamChunk;
      nodes = blocks.seam_nodes.data() + first;
      count = std::min(kSeamChunk, blocks.seam_nodes.size() - first);
    }
    MoveSummary moves;
    for (size_t n = 0; n < count; ++n)
      if (movable[nodes[n]]) add_move(moves, before[nodes[n]], after[nodes[n]]);
    buffers.moves[size_t(k)] = moves;
  }
  return total_moves(buffers.moves);
}

}  // namespace meshsmooth
