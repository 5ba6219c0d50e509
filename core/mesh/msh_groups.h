// What a Gmsh MSH file carries besides the triangles and quads the engine smooths: physical
// group names, the 4.1 entities, and every other element (points, lines, second-order faces),
// kept so that the MSH writer gives them back unchanged. The engine never reads them; the other
// elements name nodes by index, so a line element follows its nodes wherever smoothing moved them.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace meshsmooth {

/// One $PhysicalNames entry.
struct MshPhysicalName {
  int dim = 0;
  int64_t tag = 0;
  std::string name;
};

/// One 4.1 $Entities entry: a point (box = x y z) or a curve, surface or volume (box = min x y z,
/// max x y z), its physical tags and its bounding entities (signed: orientation), as read.
struct MshEntity {
  int dim = 0;
  int64_t tag = 0;
  double box[6] = {0, 0, 0, 0, 0, 0};
  std::vector<int64_t> physical;
  std::vector<int64_t> bounding;
};

/// One 4.1 $Nodes entity block: its entity's dimension and tag, and how many nodes it holds (the
/// next ones in Mesh::points, which keeps the file's node order).
struct MshNodeBlock {
  int dim = 0;
  int64_t entity = 0;
  uint64_t count = 0;
};

struct MshGroups {
  std::vector<MshPhysicalName> physical_names;
  std::vector<MshEntity> entities;  ///< empty for 2.2 files (the writer derives them)
  /// Elements that are not smoothed, in file order: Gmsh type, tag, physical tag (0: none),
  /// elementary entity tag, and nodes (indices into Mesh::points) in CSR form.
  std::vector<int32_t> other_types;
  std::vector<int64_t> other_tags, other_physical, other_entity;
  std::vector<uint32_t> other_offsets{0};
  std::vector<uint32_t> other_nodes;

  /// 4.1 $Nodes blocks in file order (empty for 2.2), written back while they hold every node.
  std::vector<MshNodeBlock> node_blocks;
  /// MSH 2.2 element tags after the physical and elementary ones (Gmsh's partition count and
  /// partitions), CSR over the elements as the writer orders them (the unsmoothed ones, then the
  /// smoothed ones in element order); both empty when no element has any.
  std::vector<uint32_t> extra_tag_offsets;
  std::vector<int64_t> extra_tags;

  size_t num_other() const { return other_types.size(); }
};

}  // namespace meshsmooth
