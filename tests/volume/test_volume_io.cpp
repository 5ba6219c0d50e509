// Reading and writing volume meshes (core/volume/volume_io.h): Gmsh's own files in every
// format read to the same cells, every writer round-trips bit for bit, the surface read refuses
// volumes with VolumeMeshError, and malformed input fails with one located error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/mesh/error.h"
#include "core/volume/volume_io.h"
#include "core/volume/volume_quality.h"
#include "generate/generate_volume.h"
#include "tests/support/test_io_util.h"

namespace meshsmooth {
namespace {

using test::TempDir;
using test::write_text;

const std::string kVolumeData = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/volume/";

std::string volume_error(const std::string& path) {
  try {
    read_volume_mesh(path);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

size_t count_type(const VolumeMesh& m, CellType t) {
  return size_t(std::count(m.cell_types.begin(), m.cell_types.end(), t));
}

// The cells as lists of corner positions, cell `order[k]` of `a` against cell k of `b`: the
// same mesh whatever the node numbering.
void expect_same_cells(const VolumeMesh& a, const std::vector<uint32_t>& order, const VolumeMesh& b,
                       const std::string& what) {
  ASSERT_EQ(a.num_cells(), b.num_cells()) << what;
  for (size_t k = 0; k < a.num_cells(); ++k) {
    const size_t c = order[k];
    ASSERT_EQ(a.cell_types[c], b.cell_types[k]) << what << " cell " << c;
    for (int j = 0; j < a.cell_size(c); ++j) {
      const Vec3 p = a.points[a.cell(c)[j]], q = b.points[b.cell(k)[j]];
      ASSERT_EQ(std::memcmp(&p, &q, sizeof p), 0) << what << " cell " << c << " corner " << j;
    }
  }
}

TEST(VolumeIo, GmshTetBoxReadsTheSameInEveryFormat) {
  // tet-box.geo meshed by Gmsh 4.8.4 (tests/data/README.md): 100 tetrahedra, positively
  // oriented, whatever the format Gmsh wrote.
  const VolumeMesh reference = read_volume_mesh(kVolumeData + "tet-box-gmsh22.msh");
  EXPECT_EQ(reference.num_cells(), 100u);
  EXPECT_EQ(count_type(reference, CellType::Tetrahedron), 100u);
  const VolumeQualitySummary s = summarize_volume_quality(reference, VolumeMetric::MeanRatio);
  EXPECT_EQ(s.invalid, 0u);
  EXPECT_GT(s.min, 0.3);
  for (const char* name : {"tet-box-gmsh41-binary.msh", "tet-box.vtk", "tet-box.mesh"}) {
    VolumeReadReport report;
    const VolumeMesh m = read_volume_mesh(kVolumeData + name, &report);
    EXPECT_EQ(report.validation.inverted_cells, 0u) << name;
    const VolumeQualitySummary t = summarize_volume_quality(m, VolumeMetric::MeanRatio);
    // The same cells in the same order (Gmsh writes every format from one mesh); the text
    // formats round coordinates, so compare the summaries to their precision.
    EXPECT_EQ(m.num_cells(), 100u) << name;
    EXPECT_NEAR(t.mean, s.mean, 1e-9) << name;
    EXPECT_NEAR(t.min, s.min, 1e-9) << name;
    EXPECT_EQ(m.num_boundary_faces(), reference.num_boundary_faces()) << name;
  }
}

TEST(VolumeIo, GmshLayersOfHexahedraAndPrismsKeepTheirGroups) {
  // layers.geo: 27 hexahedra (physical 1) beside 2 x 3 x 13 prisms (physical 2) from Gmsh's
  // extrusion; VTK wedges come back in Gmsh order, so every cell is valid in both files.
  const VolumeMesh msh = read_volume_mesh(kVolumeData + "layers-gmsh41.msh");
  const VolumeMesh vtk = read_volume_mesh(kVolumeData + "layers.vtk");
  for (const VolumeMesh* m : {&msh, &vtk}) {
    EXPECT_EQ(count_type(*m, CellType::Hexahedron), 27u);
    EXPECT_GT(count_type(*m, CellType::Prism), 0u);
    EXPECT_EQ(summarize_volume_quality(*m, VolumeMetric::MeanRatio).invalid, 0u);
  }
  EXPECT_EQ(msh.num_cells(), vtk.num_cells());
  for (size_t c = 0; c < msh.num_cells(); ++c)
    EXPECT_EQ(msh.cell_physical[c], msh.cell_types[c] == CellType::Hexahedron ? 1 : 2);
}

TEST(VolumeIo, EveryWriterRoundTripsBitForBit) {
  VolumeGridOptions o;
  o.kind = VolumeGridKind::PrismTet;
  o.nx = 3, o.ny = 2, o.nz = 4;
  VolumeMesh mesh = generate_volume_grid(o);
  mesh.cell_physical.assign(mesh.num_cells(), 0);
  for (size_t c = 0; c < mesh.num_cells(); ++c) mesh.cell_physical[c] = 5 + int64_t(c % 3);
  // MSH and VTK keep the cell order; Medit lists the cells by type, each type in order.
  std::vector<uint32_t> in_order(mesh.num_cells()), by_type;
  for (size_t c = 0; c < mesh.num_cells(); ++c) in_order[c] = uint32_t(c);
  by_type = in_order;
  std::stable_sort(by_type.begin(), by_type.end(),
                   [&](uint32_t a, uint32_t b) { return mesh.cell_types[a] < mesh.cell_types[b]; });
  TempDir dir;
  for (const char* name : {"a.msh", "a.vtk", "a.mesh"}) {
    const bool medit = std::string(name) == "a.mesh";
    for (int version : {41, 22}) {
      VolumeWriteOptions w;
      w.msh_version = version;
      w.cell_quality.assign(mesh.num_cells(), 0.5);
      write_volume_mesh(mesh, dir.file(name), w);
      const VolumeMesh back = read_volume_mesh(dir.file(name));
      expect_same_cells(mesh, medit ? by_type : in_order, back, name);
      if (!medit) {
        EXPECT_EQ(back.cell_physical.empty(), std::string(name) == "a.vtk") << name;
      }
      if (std::string(name) == "a.msh") {
        EXPECT_EQ(back.cell_physical, mesh.cell_physical);
      }
    }
  }
}

TEST(VolumeIo, SurfaceReadRefusesVolumesWithVolumeMeshError) {
  for (const char* name :
       {"tet-box-gmsh22.msh", "tet-box-gmsh41-binary.msh", "tet-box.vtk", "tet-box.mesh"}) {
    try {
      read_mesh(kVolumeData + name);
      ADD_FAILURE() << name << " read as a surface";
    } catch (const VolumeMeshError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.find(kVolumeData + name + ": has 100 3-D "), 0u) << msg;
      EXPECT_NE(msg.find("read_volume_mesh"), std::string::npos) << msg;
    }
  }
}

TEST(VolumeIo, SurfaceFilesAreNotVolumes) {
  const std::string good = std::string(MESHSMOOTH_SOURCE_DIR) + "/tests/data/good/";
  const std::string msg = volume_error(good + "plate-gmsh41.msh");
  EXPECT_NE(msg.find("no 3-D cells"), std::string::npos) << msg;
  EXPECT_NE(volume_error(good + "plate.obj").find("unknown volume mesh format '.obj'"),
            std::string::npos);
}

TEST(VolumeIo, MalformedFilesGiveOneLocatedError) {
  TempDir dir;
  const std::string head =
      "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n"
      "0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";
  struct Case {
    const char* file;
    std::string text;
    const char* expect;
  };
  const Case cases[] = {
      {"range.mesh", head + "Tetrahedra\n1\n1 2 3 5 0\nEnd\n",
       "range.mesh:11: Tetrahedra 1: node index 5 out of range (4 vertices"},
      {"zero.mesh", head + "Tetrahedra\n1\n0 2 3 4 0\nEnd\n", "zero.mesh:11: Tetrahedra 1"},
      {"keyword.mesh", head + "Frobs\n1\nEnd\n", "keyword.mesh:9: unknown keyword 'Frobs'"},
      {"dim.mesh", "MeshVersionFormatted 2\nDimension 2\n", "dim.mesh:2: Dimension 2"},
      {"short.mesh", head + "Tetrahedra\n3\n1 2 3 4 0\n", "short.mesh:"},
      {"repeat.mesh", head + "Tetrahedra\n1\n1 2 3 3 0\nEnd\n",
       "repeat.mesh: cell 0: node 2 repeated"},
      {"novert.mesh", "MeshVersionFormatted 2\nDimension 3\nEnd\n", "novert.mesh: no Vertices"},
      {"nan.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\nnan 0 0 0\nEnd\n",
       "nan.mesh:5:"},
      {"wedge.vtk",
       "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
       "0 0 0\n1 0 0\n0 1 0\n0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n13\n",
       "wedge.vtk:13: cell 0 of type 13 has 4 nodes"},
      {"quadratic.vtk",
       "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
       "0 0 0\n1 0 0\n0 1 0\n0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n24\n",
       "quadratic.vtk:13: cell 0: VTK type 24 is not a linear"},
      {"tet10.msh",
       "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n10\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
       "5 .5 0 0\n6 .5 .5 0\n7 0 .5 0\n8 0 0 .5\n9 0 .5 .5\n10 .5 0 .5\n$EndNodes\n$Elements\n1\n"
       "1 11 2 0 1 1 2 3 4 5 6 7 8 9 10\n$EndElements\n",
       "tet10.msh: has 1 higher-order 3-D elements (1 tetrahedra)"},
      {"shared.msh",
       "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n6\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
       "5 0 0 -1\n6 1 1 1\n$EndNodes\n$Elements\n3\n1 4 2 0 1 1 2 3 4\n2 4 2 0 1 1 3 2 5\n"
       "3 4 2 0 1 2 3 1 6\n$EndElements\n",
       "shared.msh: cell 0: a face shared by 3 cells"},
  };
  for (const Case& c : cases) {
    write_text(dir.file(c.file), c.text);
    const std::string msg = volume_error(dir.file(c.file));
    EXPECT_EQ(msg.find(dir.file(c.expect)), 0u) << c.file << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace meshsmooth
