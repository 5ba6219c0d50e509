// What an MSH file carries besides the smoothed elements (issue 14): $PhysicalNames, entities,
// each element's physical and entity tags, and the elements the engine does not smooth. Checked
// on the plate Gmsh wrote from tests/data/plate.geo in every version and encoding, whose groups
// are known from the .geo: Physical Curve "wall" (tag 1) = the edge x = 0, Physical Surface
// "plate" (tag 2) = surfaces 1 and 2. Also the nodes of a physical group (--pin-group).
#include <gtest/gtest.h>

#include <algorithm>

#include "core/mesh/physical_group.h"
#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

const std::string kGood = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/good/";
const char* const kPlateFiles[] = {"plate-gmsh41.msh", "plate-gmsh22.msh",
                                   "plate-gmsh41-binary.msh", "plate-gmsh22-binary.msh"};

// An unsmoothed element as written: type, tag, physical, entity, node tags.
std::vector<std::vector<int64_t>> other_elements(const Mesh& m) {
  const MshGroups& g = m.msh;
  std::vector<std::vector<int64_t>> out;
  for (size_t k = 0; k < g.num_other(); ++k) {
    std::vector<int64_t> row{g.other_types[k], g.other_tags[k], g.other_physical[k],
                             g.other_entity[k]};
    for (uint32_t j = g.other_offsets[k]; j < g.other_offsets[k + 1]; ++j)
      row.push_back(m.node_tags[g.other_nodes[j]]);
    out.push_back(row);
  }
  return out;
}

void expect_same_groups(const Mesh& a, const Mesh& b, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.msh.physical_names.size(), b.msh.physical_names.size());
  for (size_t k = 0; k < a.msh.physical_names.size(); ++k) {
    EXPECT_EQ(a.msh.physical_names[k].dim, b.msh.physical_names[k].dim);
    EXPECT_EQ(a.msh.physical_names[k].tag, b.msh.physical_names[k].tag);
    EXPECT_EQ(a.msh.physical_names[k].name, b.msh.physical_names[k].name);
  }
  EXPECT_EQ(a.elem_tags, b.elem_tags);
  EXPECT_EQ(a.elem_physical, b.elem_physical);
  EXPECT_EQ(a.elem_entity, b.elem_entity);
  EXPECT_EQ(other_elements(a), other_elements(b));
}

}  // namespace

TEST(IoMshGroups, GmshPlateCarriesItsGroupsInEveryVersionAndEncoding) {
  for (const char* name : kPlateFiles) {
    SCOPED_TRACE(name);
    const Mesh m = read_mesh(kGood + name);
    ASSERT_EQ(m.msh.physical_names.size(), 2u);
    EXPECT_EQ(m.msh.physical_names[0].dim, 1);
    EXPECT_EQ(m.msh.physical_names[0].tag, 1);
    EXPECT_EQ(m.msh.physical_names[0].name, "wall");
    EXPECT_EQ(m.msh.physical_names[1].dim, 2);
    EXPECT_EQ(m.msh.physical_names[1].tag, 2);
    EXPECT_EQ(m.msh.physical_names[1].name, "plate");
    // Every face is in "plate", on surface 1 or 2.
    ASSERT_EQ(m.elem_physical.size(), m.num_elements());
    for (size_t e = 0; e < m.num_elements(); ++e) {
      EXPECT_EQ(m.elem_physical[e], 2);
      EXPECT_TRUE(m.elem_entity[e] == 1 || m.elem_entity[e] == 2);
    }
    // "wall": line elements (type 1) on curve 4, x = 0, chaining (0, 1) down to (0, 0).
    ASSERT_EQ(m.msh.num_other(), 3u);
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(m.msh.other_types[k], 1);
      EXPECT_EQ(m.msh.other_physical[k], 1);
      EXPECT_EQ(m.msh.other_entity[k], 4);
      const uint32_t a = m.msh.other_nodes[2 * k], b = m.msh.other_nodes[2 * k + 1];
      EXPECT_EQ(m.points[a].x, 0.0);
      EXPECT_EQ(m.points[b].x, 0.0);
      EXPECT_GT(m.points[a].y, m.points[b].y);
      if (k > 0) {
        EXPECT_EQ(a, m.msh.other_nodes[2 * k - 1]);
      }
    }
    EXPECT_EQ(m.points[m.msh.other_nodes[0]].y, 1.0);
    EXPECT_EQ(m.points[m.msh.other_nodes[5]].y, 0.0);
  }
  // The four files are the same mesh: the same groups on the same tags.
  const Mesh first = read_mesh(kGood + kPlateFiles[0]);
  for (const char* name : kPlateFiles) expect_same_groups(first, read_mesh(kGood + name), name);
}

TEST(IoMshGroups, GroupsSurviveEveryVersionAndEncodingWritten) {
  TempDir dir;
  for (const char* name : kPlateFiles) {
    const Mesh m = read_mesh(kGood + name);
    for (int version : {22, 41})
      for (bool binary : {false, true}) {
        const std::string label =
            std::string(name) + " as " + std::to_string(version) + (binary ? " binary" : " ascii");
        WriteOptions opt;
        opt.msh_version = version;
        opt.binary = binary;
        const std::string path = dir.file("out.msh");
        write_mesh(m, path, opt);
        const Mesh back = read_mesh(path);
        expect_same_mesh(m, back, 0.0, label);
        expect_same_groups(m, back, label);
        // Written twice, the file is the same: nothing is added on the way.
        write_mesh(back, dir.file("again.msh"), opt);
        EXPECT_EQ(read_text(path), read_text(dir.file("again.msh"))) << label;
      }
  }
}

TEST(IoMshGroups, LineElementsFollowTheirNodes) {
  // Smoothing moves nodes; a line element keeps its node tags and lies where they went.
  TempDir dir;
  Mesh m = read_mesh(kGood + std::string("plate-gmsh41.msh"));
  for (size_t i = 0; i < m.num_nodes(); ++i)
    m.points[i] = {m.points[i].x + 0.001 * double(i % 7), m.points[i].y - 0.002 * double(i % 3),
                   0.0};
  for (int version : {22, 41}) {
    WriteOptions opt;
    opt.msh_version = version;
    write_mesh(m, dir.file("moved.msh"), opt);
    const Mesh back = read_mesh(dir.file("moved.msh"));
    ASSERT_EQ(other_elements(back), other_elements(m));
    for (size_t j = 0; j < m.msh.other_nodes.size(); ++j) {
      const Vec3& p = m.points[m.msh.other_nodes[j]];
      const Vec3& q = back.points[back.msh.other_nodes[j]];
      EXPECT_EQ(p.x, q.x);
      EXPECT_EQ(p.y, q.y);
    }
  }
}

TEST(IoMshGroups, OtherFormatsIgnoreTheGroups) {
  TempDir dir;
  const Mesh m = read_mesh(kGood + std::string("plate-gmsh22.msh"));
  for (const char* ext : {"obj", "off", "ply", "vtk"}) {
    const std::string path = dir.file(std::string("plate.") + ext);
    write_mesh(m, path);
    const Mesh back = read_mesh(path);
    EXPECT_EQ(back.num_elements(), m.num_elements()) << ext;
    EXPECT_EQ(back.msh.num_other(), 0u) << ext;
  }
}

TEST(IoMshGroups, WriterRefusesUnsmoothedElementsItCannotWrite) {
  Mesh m = read_mesh(kGood + std::string("plate-gmsh41.msh"));
  TempDir dir;
  Mesh bad_node = m;
  bad_node.msh.other_nodes[0] = uint32_t(m.num_nodes());
  EXPECT_THROW(write_mesh(bad_node, dir.file("x.msh")), std::invalid_argument);
  Mesh bad_type = m;
  bad_type.msh.other_types[0] = 4;  // a tetrahedron with two nodes
  EXPECT_THROW(write_mesh(bad_type, dir.file("x.msh")), std::invalid_argument);
  Mesh bad_size = m;
  bad_size.elem_physical.pop_back();
  EXPECT_THROW(write_mesh(bad_size, dir.file("x.msh")), std::invalid_argument);
}

TEST(IoMshGroups, PhysicalGroupNodesByNameOrTag) {
  for (const char* name : kPlateFiles) {
    SCOPED_TRACE(name);
    const Mesh m = read_mesh(kGood + name);
    // "wall" is the edge x = 0 from (0, 0) to (0, 1): its three line elements' four nodes.
    const std::vector<uint32_t> wall = physical_group_nodes(m, "wall");
    ASSERT_EQ(wall.size(), 4u);
    for (uint32_t v : wall) EXPECT_EQ(m.points[v].x, 0.0);
    EXPECT_EQ(physical_group_nodes(m, "1"), wall);
    // "plate" holds every face: every node a face uses.
    std::vector<uint32_t> used;
    for (uint32_t v : m.elem_nodes) used.push_back(v);
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    EXPECT_EQ(physical_group_nodes(m, "plate"), used);
    EXPECT_THROW(physical_group_nodes(m, "roof"), MeshError);
    EXPECT_THROW(physical_group_nodes(m, "7"), MeshError);  // no element has tag 7
  }
}
