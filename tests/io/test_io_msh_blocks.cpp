// What an MSH file says about where its nodes and elements belong, kept through a write: the 4.1
// node blocks (each node on its entity, as Gmsh wrote it) and the 2.2 partition tags (number of
// tags > 2). Checked on files Gmsh wrote (tests/data/README.md), in both encodings.
#include <gtest/gtest.h>

#include <set>

#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

const std::string kGood = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/good/";

// A node block as (dim, entity, count), for comparing lists.
std::vector<std::vector<int64_t>> blocks_of(const Mesh& m) {
  std::vector<std::vector<int64_t>> out;
  for (const MshNodeBlock& b : m.msh.node_blocks)
    out.push_back({b.dim, b.entity, int64_t(b.count)});
  return out;
}

}  // namespace

TEST(IoMshBlocks, NodeBlocksOfGmshFilesComeBackWithTheirEntitiesAndTags) {
  TempDir dir;
  for (const char* name :
       {"plate-gmsh41.msh", "plate-gmsh41-binary.msh", "plate-gmsh41-parametric.msh"}) {
    SCOPED_TRACE(name);
    const Mesh m = read_mesh(kGood + name);
    // Gmsh puts each node on the entity it was meshed on: points, curves and surfaces.
    ASSERT_GT(m.msh.node_blocks.size(), 2u);
    std::set<int> dims;
    uint64_t nodes = 0;
    for (const MshNodeBlock& b : m.msh.node_blocks) dims.insert(b.dim), nodes += b.count;
    EXPECT_EQ(dims, (std::set<int>{0, 1, 2}));
    EXPECT_EQ(nodes, m.num_nodes());
    for (bool binary : {false, true}) {
      WriteOptions o;
      o.binary = binary;
      write_mesh(m, dir.file("out.msh"), o);
      const Mesh back = read_mesh(dir.file("out.msh"));
      EXPECT_EQ(blocks_of(back), blocks_of(m)) << (binary ? "binary" : "ascii");
      EXPECT_EQ(back.node_tags, m.node_tags);
      expect_same_mesh(m, back, 0.0, binary ? "binary" : "ascii");
    }
  }
}

TEST(IoMshBlocks, NodeBlocksThatNoLongerHoldEveryNodeGiveOneBlock) {
  Mesh m = read_mesh(kGood + std::string("plate-gmsh41.msh"));
  m.msh.node_blocks.pop_back();  // as after an edit that changed the node count
  TempDir dir;
  write_mesh(m, dir.file("out.msh"));
  const Mesh back = read_mesh(dir.file("out.msh"));
  ASSERT_EQ(back.msh.node_blocks.size(), 1u);
  EXPECT_EQ(back.msh.node_blocks[0].dim, 2);
  EXPECT_EQ(back.msh.node_blocks[0].count, m.num_nodes());
  EXPECT_EQ(back.node_tags, m.node_tags);
}

TEST(IoMshBlocks, PartitionTagsSurviveAnMsh22RoundTrip) {
  TempDir dir;
  for (const char* name : {"plate-partitioned-gmsh22.msh", "plate-partitioned-gmsh22-binary.msh"}) {
    SCOPED_TRACE(name);
    const Mesh m = read_mesh(kGood + name);
    // `gmsh -part 2`: every element has 4 tags, physical, elementary, 1 (its partition count)
    // and its partition, 1 or 2.
    const size_t elements = m.msh.num_other() + m.num_elements();
    ASSERT_EQ(m.msh.extra_tag_offsets.size(), elements + 1);
    ASSERT_EQ(m.msh.extra_tags.size(), 2 * elements);
    std::set<int64_t> partitions;
    for (size_t i = 0; i < elements; ++i) {
      EXPECT_EQ(m.msh.extra_tags[2 * i], 1);
      partitions.insert(m.msh.extra_tags[2 * i + 1]);
    }
    EXPECT_EQ(partitions, (std::set<int64_t>{1, 2}));
    for (bool binary : {false, true}) {
      WriteOptions o;
      o.msh_version = 22;
      o.binary = binary;
      write_mesh(m, dir.file("out.msh"), o);
      const Mesh back = read_mesh(dir.file("out.msh"));
      EXPECT_EQ(back.msh.extra_tag_offsets, m.msh.extra_tag_offsets);
      EXPECT_EQ(back.msh.extra_tags, m.msh.extra_tags);
      EXPECT_EQ(back.elem_tags, m.elem_tags);
      EXPECT_EQ(back.elem_physical, m.elem_physical);
      EXPECT_EQ(back.msh.other_tags, m.msh.other_tags);
    }
  }
}

TEST(IoMshBlocks, ElementsOfDifferentTagCountsSplitBinaryRuns) {
  // Binary 2.2 states the tag count once per run of elements: a run must not mix counts.
  Mesh m = quad_grid(3, 1);
  m.msh.extra_tag_offsets = {0, 2, 2, 5};
  m.msh.extra_tags = {1, 3, 2, -1, 3};
  TempDir dir;
  for (bool binary : {false, true}) {
    WriteOptions o;
    o.msh_version = 22;
    o.binary = binary;
    write_mesh(m, dir.file("out.msh"), o);
    const Mesh back = read_mesh(dir.file("out.msh"));
    EXPECT_EQ(back.msh.extra_tag_offsets, m.msh.extra_tag_offsets);
    EXPECT_EQ(back.msh.extra_tags, m.msh.extra_tags);
  }
  m.msh.extra_tag_offsets.pop_back();
  EXPECT_THROW(write_mesh(m, dir.file("bad.msh")), std::invalid_argument);
}
