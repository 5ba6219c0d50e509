// MSH in both versions and both encodings: files written by the gmsh binary agree with each other,
// every version/encoding round-trips exactly and is reported by the read (so `smooth` can write it
// back the same way), byte-swapped binary is honoured, and volume meshes are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/io/detail/formats.h"
#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

const std::string kGood = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/good/";
const std::string kBad = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/bad/";

// Binary MSH 2.2 by hand, in either byte order: 4 nodes (tags 4, 3, 2, 1), a line (type 1, skipped)
// and a quad (type 3) whose tags are 7 (physical) and 8 (elementary).
std::string binary_v22(bool big_endian) {
  std::string t = "$MeshFormat\n2.2 1 8\n";
  auto raw = [&](const void* p, size_t n) {
    std::string b(static_cast<const char*>(p), n);
    if (big_endian) std::reverse(b.begin(), b.end());  // the test machine is little-endian
    t += b;
  };
  auto i32 = [&](int32_t v) { raw(&v, sizeof v); };
  auto f64 = [&](double v) { raw(&v, sizeof v); };
  i32(1);
  t += "\n$EndMeshFormat\n$Nodes\n4\n";
  const double xy[4][2] = {{0, 0}, {1, 0}, {1.25, 1}, {0, 1}};
  for (int i = 0; i < 4; ++i) {
    i32(4 - i);
    f64(xy[i][0]);
    f64(xy[i][1]);
    f64(0.5);
  }
  t += "\n$EndNodes\n$Elements\n2\n";
  for (int32_t v : {1, 1, 2, 5, 7, 8, 4, 3}) i32(v);        // line 5: nodes 4 3
  for (int32_t v : {3, 1, 2, 6, 7, 8, 4, 3, 2, 1}) i32(v);  // quad 6: nodes 4 3 2 1
  t += "\n$EndElements\n";
  return t;
}

Mesh sparse_tagged_mesh() {
  Mesh m = quad_grid(3, 2);
  for (size_t i = 0; i < m.num_nodes(); ++i) m.node_tags.push_back(int64_t(1000 - 7 * i));
  for (size_t e = 0; e < m.num_elements(); ++e) m.elem_tags.push_back(int64_t(50 + 3 * e));
  return m;
}

}  // namespace

TEST(IoMshEncodings, FilesWrittenByGmshAreTheSameMeshInEveryVersionAndEncoding) {
  // plate.geo saved by Gmsh 4.8.4 four ways (tests/data/README.md).
  struct File {
    const char* name;
    int version;
    bool binary;
  };
  const File files[] = {{"plate-gmsh41.msh", 41, false},
                        {"plate-gmsh22.msh", 22, false},
                        {"plate-gmsh41-binary.msh", 41, true},
                        {"plate-gmsh22-binary.msh", 22, true}};
  ReadReport first_report;
  const Mesh first = read_mesh(kGood + files[0].name, &first_report);
  for (const File& f : files) {
    SCOPED_TRACE(f.name);
    ReadReport r;
    const Mesh m = read_mesh(kGood + f.name, &r);
    EXPECT_EQ(r.msh_version, f.version);
    EXPECT_EQ(r.msh_binary, f.binary);
    EXPECT_EQ(r.skipped_elements, 3u);  // the line elements of Physical Curve "wall"
    // Gmsh's ASCII has 16 significant digits, its binary all 17.
    expect_same_mesh(first, m, 1e-15, f.name);
  }
}

TEST(IoMshEncodings, EveryVersionAndEncodingRoundTripsExactly) {
  TempDir dir;
  Mesh m = sparse_tagged_mesh();
  for (Vec3& p : m.points) p = {awkward(p.x, int(p.y * 10)), awkward(p.y, 3), awkward(-2, 5)};
  for (int version : {22, 41})
    for (bool binary : {false, true}) {
      const std::string label = std::to_string(version) + (binary ? " binary" : " ascii");
      WriteOptions opt;
      opt.msh_version = version;
      opt.binary = binary;
      opt.element_quality.assign(m.num_elements(), 0.25);  // $ElementData is skipped on reading
      const std::string path =
          dir.file("m" + std::to_string(version) + (binary ? "b" : "a") + ".msh");
      write_mesh(m, path, opt);
      ReadReport r;
      const Mesh back = read_mesh(path, &r);
      EXPECT_EQ(r.msh_version, version) << label;
      EXPECT_EQ(r.msh_binary, binary) << label;
      expect_same_mesh(m, back, 0.0, label);
    }
}

TEST(IoMshEncodings, BinaryIsReadInEitherByteOrder) {
  TempDir dir;
  write_text(dir.file("le.msh"), binary_v22(false));
  write_text(dir.file("be.msh"), binary_v22(true));
  ReadReport rle, rbe;
  const Mesh le = read_mesh(dir.file("le.msh"), &rle);
  const Mesh be = read_mesh(dir.file("be.msh"), &rbe);
  ASSERT_EQ(le.num_elements(), 1u);
  EXPECT_EQ(le.node_tags, (std::vector<int64_t>{4, 3, 2, 1}));
  EXPECT_EQ(le.elem_tags, (std::vector<int64_t>{6}));
  EXPECT_EQ(le.points[2].x, 1.25);
  EXPECT_EQ(le.points[2].z, 0.5);
  EXPECT_EQ(rle.skipped_elements, 1u);
  EXPECT_TRUE(rbe.msh_binary);
  expect_same_mesh(le, be, 0.0, "big-endian");
}

TEST(IoMshEncodings, TruncatedOrLyingBinaryFailsWithOneErrorNamingTheFile) {
  TempDir dir;
  const std::string good = binary_v22(false);
  // Cut inside the last element, cut inside the nodes (the counts then exceed what is left), a
  // node count the file cannot hold, a bad endianness marker.
  std::string huge = good;
  huge.replace(good.find("$Nodes\n4\n"), 9, "$Nodes\n999999999\n");
  std::string marker = good;
  marker[good.find("8\n") + 2] = 5;
  const std::pair<std::string, std::string> cases[] = {
      {good.substr(0, good.size() - std::strlen("\n$EndElements\n") - 4), "truncated binary data"},
      {good.substr(0, good.find("$Nodes\n4\n") + 30), "node count 4 exceeds what the file holds"},
      {huge, "exceeds what the file holds"},
      {marker, "endianness marker"}};
  for (const auto& [text, expected] : cases) {
    write_text(dir.file("cut.msh"), text);
    const std::string msg = read_error(dir.file("cut.msh"));
    EXPECT_NE(msg.find("cut.msh:"), std::string::npos) << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(IoMshEncodings, BinaryV22RefusesTagsOver32Bits) {
  TempDir dir;
  Mesh m = sparse_tagged_mesh();
  m.node_tags[0] = int64_t(1) << 33;
  WriteOptions opt;
  opt.msh_version = 22;
  opt.binary = true;
  EXPECT_THROW(write_mesh(m, dir.file("big.msh"), opt), MeshError);
  opt.msh_version = 41;  // size_t tags: fine
  write_mesh(m, dir.file("big.msh"), opt);
  EXPECT_EQ(read_mesh(dir.file("big.msh")).node_tags[0], int64_t(1) << 33);
}

TEST(IoVolumes, TetrahedralMeshesWrittenByGmshAreRefusedNamingFileAndCount) {
  // tet-box.geo meshed by Gmsh 4.8.4: 100 tetrahedra and their boundary triangles. Smoothing
  // the triangles alone would drop the volume: the surface read must refuse, in every format,
  // with the VolumeMeshError that sends the CLI to the volume read (tests/volume).
  const std::string volumes = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/volume/";
  for (const char* name : {"tet-box-gmsh22.msh", "tet-box-gmsh41-binary.msh", "tet-box.vtk"}) {
    const std::string msg = read_error(volumes + name);
    EXPECT_NE(msg.find(std::string(name) + ": has 100 3-D "), std::string::npos) << msg;
    EXPECT_NE(msg.find("a volume mesh, read as one by read_volume_mesh"), std::string::npos) << msg;
    EXPECT_THROW(read_mesh(volumes + name), VolumeMeshError);
  }
}

TEST(IoVolumes, EveryVolumeFamilyIsCountedByName) {
  TempDir dir;
  // A quad and a triangle beside a hexahedron, a prism and a pyramid (ASCII 2.2): refused.
  write_text(dir.file("mixed.msh"),
             "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n8\n"
             "1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n$EndNodes\n"
             "$Elements\n5\n1 3 2 0 1 1 2 3 4\n2 2 2 0 1 5 6 7\n3 5 2 0 1 1 2 3 4 5 6 7 8\n"
             "4 6 2 0 1 1 2 3 5 6 7\n5 7 2 0 1 1 2 3 4 5\n$EndElements\n");
  const std::string msg = read_error(dir.file("mixed.msh"));
  EXPECT_NE(msg.find("has 3 3-D elements (1 hexahedra, 1 prisms, 1 pyramids)"), std::string::npos)
      << msg;
}
