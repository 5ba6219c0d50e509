// Culling of what lies outside the view: primitives are grouped in chunks of consecutive ones
// (in the order the mesh file gives them, which for generated and most real meshes is spatially
// coherent), each with the bounding box of its nodes; a chunk whose box lies wholly outside one
// plane of the clip volume is not drawn. GL-free.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace meshsmooth::render {

struct Chunk {
  uint32_t first = 0, count = 0;  ///< primitives [first, first + count)
  std::array<float, 3> lo{}, hi{};
};

/// Chunks of `per_chunk` primitives of `corners` node indices each (`indices`, or the nodes
/// themselves, one a primitive, when `indices` is null and `corners` is 1) over the node
/// positions `xyz` (3 floats a node). Cost O(indices).
std::vector<Chunk> make_chunks(const uint32_t* indices, size_t primitives, int corners,
                               size_t per_chunk, const std::vector<float>& xyz);

/// Runs (first primitive, count) of consecutive chunks not wholly outside the clip volume of
/// `mvp` (column-major 4x4, positions as in make_chunks -> clip coordinates). A box counts as
/// outside when all 8 corners are beyond the same clip plane (conservative: boxes crossing a
/// corner of the frustum are kept).
std::vector<std::array<uint32_t, 2>> visible_runs(const std::vector<Chunk>& chunks,
                                                  const std::array<double, 16>& mvp);

/// Primitives in the visible runs.
size_t visible_count(const std::vector<std::array<uint32_t, 2>>& runs);

}  // namespace meshsmooth::render
