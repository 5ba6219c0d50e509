// Round trips through every format: read(write(m)) keeps connectivity, tags and coordinates.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <thread>

#include "core/io/atomic_file.h"
#include "core/io/detail/formats.h"
#include "tests/support/test_io_util.h"

using namespace meshsmooth;
using namespace meshsmooth::test;

namespace {

struct NamedMesh {
  std::string name;
  Mesh mesh;
};

std::vector<NamedMesh> round_trip_meshes() {
  return {{"triangles", triangle_grid(3, 2)},
          {"quads", quad_grid(3, 3)},
          {"polygons", mixed_polygons()},
          {"surface", bent_surface()}};
}

// Every text writer emits the shortest decimal that reads back to the same double; the only
// inexact reader is tinyobjloader (not correctly rounded: measured worst 9.3e-16 relative over
// 10^6 random 17-digit values), so OBJ is held to 1e-15 and all others to exactness.
double tolerance(const std::string& ext) {
  return ext == "obj" ? 1e-15 : 0.0;
}

struct Variant {
  std::string ext;
  WriteOptions options;
  std::string label;
};

// Every format that keeps the node numbering; STL, a triangle soup welded on reading, numbers
// nodes by first use and has its own round trips (tests/io/test_io_stl.cpp).
std::vector<Variant> write_variants() {
  std::vector<Variant> v;
  for (const std::string& ext : supported_extensions())
    if (ext != "stl") v.push_back({ext, {}, ext});
  for (const Variant& base : std::vector<Variant>(v)) {
    if (base.ext == "ply") {
      Variant b = base;
      b.options.binary = true;
      b.label = "ply-binary";
      v.push_back(b);
    }
    if (base.ext == "msh") {
      Variant b = base;
      b.options.msh_version = 22;
      b.label = "msh-2.2";
      v.push_back(b);
    }
  }
  return v;
}

bool can_store(const std::string& ext, const Mesh& m) {
  // Gmsh and Medit have triangles and quads, no general polygon; Medit lists all triangles
  // before all quads, so the element order of a mix does not survive it.
  if (ext != "msh" && ext != "mesh") return true;
  for (size_t e = 0; e < m.num_elements(); ++e)
    if (m.element_size(e) > 4 || (ext == "mesh" && m.element_size(e) != m.element_size(0)))
      return false;
  return true;
}

}  // namespace

TEST(IoRoundTrip, EveryFormatKeepsConnectivityAndCoordinates) {
  TempDir dir;
  for (const Variant& var : write_variants()) {
    for (NamedMesh& nm : round_trip_meshes()) {
      if (!can_store(var.ext, nm.mesh)) continue;
      const std::string path = dir.file(nm.name + "." + var.ext);
      write_mesh(nm.mesh, path, var.options);
      ReadReport report;
      Mesh back = read_mesh(path, &report);
      EXPECT_EQ(report.format, var.ext);
      EXPECT_FALSE(report.validation.flipped);
      Mesh expected = nm.mesh;
      // Formats without ids number nodes and elements by order; Gmsh gets 1..N written.
      if (var.ext == "msh") {
        for (size_t i = 0; i < expected.num_nodes(); ++i)
          expected.node_tags.push_back(int64_t(i) + 1);
        for (size_t e = 0; e < expected.num_elements(); ++e)
          expected.elem_tags.push_back(int64_t(e) + 1);
      }
      expect_same_mesh(expected, back, tolerance(var.ext), var.label + " " + nm.name);
      EXPECT_EQ(back.dim, nm.name == "surface" ? 3 : 2) << var.label << " " << nm.name;
    }
  }
}

TEST(IoRoundTrip, UnreferencedNodeIsKeptInPlace) {
  TempDir dir;
  for (const Variant& var : write_variants()) {
    Mesh m = mixed_polygons();
    if (!can_store(var.ext, m)) {
      // Keep only the triangle and the quad: still leaves nodes used by no element.
      Mesh t;
      t.points = m.points;
      t.add_element(m.element(2), 3);
      t.add_element(m.element(3), 4);
      m = t;
    }
    const std::string path = dir.file("unref." + var.ext);
    write_mesh(m, path, var.options);
    ReadReport report;
    Mesh back = read_mesh(path, &report);
    ASSERT_EQ(back.num_nodes(), m.num_nodes()) << var.label;
    EXPECT_GE(report.validation.unreferenced_nodes, 1u) << var.label;
    EXPECT_EQ(back.points[11].x, 7.0) << var.label;
  }
}

TEST(IoRoundTrip, ClockwiseInputIsFlippedAndReported) {
  TempDir dir;
  Mesh cw = quad_grid(2, 2);
  for (size_t e = 0; e < cw.num_elements(); ++e)
    std::reverse(cw.elem_nodes.begin() + cw.elem_offsets[e],
                 cw.elem_nodes.begin() + cw.elem_offsets[e + 1]);
  for (const Variant& var : write_variants()) {
    const std::string path = dir.file("cw." + var.ext);
    write_mesh(cw, path, var.options);
    ReadReport report;
    Mesh back = read_mesh(path, &report);
    EXPECT_TRUE(report.validation.flipped) << var.label;
    bool said_so = false;
    for (const std::string& m : report.messages)
      said_so |= m.find("clockwise") != std::string::npos;
    EXPECT_TRUE(said_so) << var.label;
    for (size_t e = 0; e < back.num_elements(); ++e)
      EXPECT_GT(signed_area2(back, e), 0) << var.label;
  }
}

TEST(IoRoundTrip, QualityIsWrittenWhereTheFormatCarriesIt) {
  TempDir dir;
  Mesh m = quad_grid(2, 1);
  WriteOptions opt;
  opt.element_quality = {0.25, -0.5};
  opt.quality_name = "mean ratio";
  for (const std::string& ext : supported_extensions()) {
    if (ext == "stl") continue;  // triangles only, and no place for quality
    const std::string path = dir.file("q." + ext);
    write_mesh(m, path, opt);
    EXPECT_NO_THROW(read_mesh(path)) << ext;  // readers skip the extra data
  }
  opt.element_quality.push_back(1.0);  // one value too many
  EXPECT_THROW(write_mesh(m, dir.file("bad.obj"), opt), std::invalid_argument);
}

TEST(IoAtomicWrite, FailingWriteLeavesTargetIntact) {
  TempDir dir;
  const std::string path = dir.file("keep.obj");
  write_text(path, "old contents\n");
  // A mesh the writer rejects once the temporary file is open (MSH cannot store a hexagon) must
  // not touch the target.
  const std::string msh = dir.file("keep.msh");
  write_text(msh, "old contents\n");
  EXPECT_THROW(write_mesh(mixed_polygons(), msh), MeshError);
  EXPECT_EQ(read_text(msh), "old contents\n");
  // The writer throwing mid-stream, as a full disk would.
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& out) {
                                       out << "partial";
                                       throw MeshError("simulated failure");
                                     }),
               MeshError);
  EXPECT_EQ(read_text(path), "old contents\n");
  // An unwritable folder: MeshError naming the path.
  try {
    write_mesh(quad_grid(1, 1), dir.file("no/such/dir/out.obj"));
    ADD_FAILURE() << "expected MeshError";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("out.obj"), std::string::npos);
  }
  // No temporary files left behind.
  size_t files = 0;
  for (auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 2u);  // keep.obj and keep.msh
}

// Writing never replaces what the target stands for: a symbolic link keeps being a link (its
// target, existing or not, gets the file), an existing file keeps its permissions, a device or
// pipe is written into (renaming over /dev/full replaced the device node), and reading a device,
// a pipe or a folder is refused by name.
TEST(IoAtomicWrite, LinksModesAndDevicesAreKept) {
  TempDir dir;
  const std::string target = dir.file("target.obj"), link = dir.file("link.obj");
  std::filesystem::create_symlink("target.obj", link);  // dangling, relative
  write_mesh(quad_grid(1, 1), link);
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_TRUE(std::filesystem::is_regular_file(target));
  std::filesystem::permissions(target, std::filesystem::perms(0640));
  write_mesh(quad_grid(2, 1), link);
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_EQ(std::filesystem::status(target).permissions(), std::filesystem::perms(0640));
  EXPECT_EQ(read_mesh(target).num_elements(), 2u);
  // A pipe stands for a device here (a test must not risk /dev itself): written into, kept.
  const std::string fifo = dir.file("pipe.obj");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string drained;
  std::thread reader([&] { drained = read_text(fifo); });
  write_file_atomically(fifo, [](std::ostream& out) { out << "through the pipe"; });
  reader.join();
  EXPECT_EQ(drained, "through the pipe");
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  EXPECT_THROW(read_mesh(fifo), MeshError);  // no size to cap the read by
  EXPECT_THROW(read_mesh(dir.path()), MeshError);
  size_t files = 0;  // no temporary file left: target.obj, link.obj, pipe.obj
  for (auto& entry : std::filesystem::directory_iterator(dir.path())) {
    (void)entry;
    ++files;
  }
  EXPECT_LE(files, 3u);
}

TEST(IoFormats, ExtensionIsCaseInsensitiveAndUnknownIsRejected) {
  TempDir dir;
  write_mesh(triangle_grid(1, 1), dir.file("UP.OBJ"));
  EXPECT_EQ(read_mesh(dir.file("UP.OBJ")).num_elements(), 2u);
  std::string msg;
  try {
    write_mesh(triangle_grid(1, 1), dir.file("x.xyz"));
  } catch (const MeshError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("x.xyz"), std::string::npos);
  EXPECT_NE(msg.find(".xyz"), std::string::npos);
}

// --- OBJ specifics -------------------------------------------------------------------------

TEST(IoObj, PolygonsAreNotTriangulated) {
  TempDir dir;
  const std::string path = dir.file("pent.obj");
  write_text(path,
             "# a pentagon and a quad\nv 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\n"
             "v 0 -2 0\nv 2 -2 0\nf 1 2 3 4 5\nf 1 6 7 2\n");
  Mesh m = read_mesh(path);
  ASSERT_EQ(m.num_elements(), 2u);
  EXPECT_EQ(m.element_size(0), 5);
  EXPECT_EQ(m.element_size(1), 4);
  EXPECT_EQ(std::vector<uint32_t>(m.element(1), m.element(1) + 4),
            (std::vector<uint32_t>{0, 5, 6, 1}));
}

TEST(IoObj, SlashIndicesNegativeIndicesAndOtherStatementsAreRead) {
  TempDir dir;
  const std::string path = dir.file("misc.obj");
  write_text(path,
             "mtllib none.mtl\no thing\ng group\nv 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvn 0 0 1\n"
             "usemtl x\ns off\nf 1/1/1 2/1/1 3//1\nv 0 1 0\nf -4 -2 -1\nl 1 2\n");
  ReadReport report;
  Mesh m = read_mesh(path, &report);
  ASSERT_EQ(m.num_elements(), 2u);
  EXPECT_EQ(std::vector<uint32_t>(m.element(1), m.element(1) + 3),
            (std::vector<uint32_t>{0, 2, 3}));
  EXPECT_EQ(report.skipped_elements, 1u);  // the polyline
}

TEST(IoObj, TwoDimensionalVerticesArePlanar) {
  TempDir dir;
  const std::string path = dir.file("flat.obj");
  write_text(path, "v 0 0\nv 1 0\nv 0 1\nf 1 2 3\n");
  Mesh m = read_mesh(path);
  EXPECT_EQ(m.dim, 2);
  EXPECT_EQ(m.points[2].y, 1.0);
  EXPECT_EQ(m.points[2].z, 0.0);
}

TEST(IoObj, PlanarAtNonZeroHeightKeepsZ) {
  TempDir dir;
  const std::string path = dir.file("lifted.obj");
  write_text(path, "v 0 0 2.5\nv 1 0 2.5\nv 0 1 2.5\nf 1 2 3\n");
  Mesh m = read_mesh(path);
  EXPECT_EQ(m.dim, 2);
  EXPECT_EQ(m.points[0].z, 2.5);
}
