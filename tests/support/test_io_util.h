// Helpers shared by the I/O tests: a temporary folder, hand-built meshes, mesh comparison.
#pragma once
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/io/io.h"
#include "core/mesh/error.h"
#include "core/mesh/mesh.h"

namespace meshsmooth::test {

/// A fresh folder under the system temp dir, removed with everything in it at the end of scope.
class TempDir {
 public:
  TempDir() {
    std::string templ = (std::filesystem::temp_directory_path() / "meshsmooth-io-XXXXXX").string();
    if (!::mkdtemp(templ.data())) throw std::runtime_error("mkdtemp failed");
    path_ = templ;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The MeshError message read_mesh() throws for `path`, or "" when it reads fine.
inline std::string read_error(const std::string& path) {
  try {
    read_mesh(path);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

/// Coordinates with all 17 significant digits in use, so a writer that rounds is caught.
inline double awkward(double base, int i) {
  return base + i / 3.0 + 1e-9 / (i + 7.0);
}

/// nx * ny unit quads in the plane, counter-clockwise, with awkward coordinates.
inline Mesh quad_grid(int nx, int ny) {
  Mesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.points.push_back({awkward(i, j), awkward(j, i), 0.0});
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      uint32_t a = uint32_t(j * (nx + 1) + i);
      m.add_element({a, a + 1, a + uint32_t(nx) + 2, a + uint32_t(nx) + 1});
    }
  return m;
}

/// The quad grid with every quad split into two triangles.
inline Mesh triangle_grid(int nx, int ny) {
  Mesh q = quad_grid(nx, ny), m;
  m.points = q.points;
  for (size_t e = 0; e < q.num_elements(); ++e) {
    const uint32_t* v = q.element(e);
    m.add_element({v[0], v[1], v[2]});
    m.add_element({v[0], v[2], v[3]});
  }
  return m;
}

/// A regular pentagon and a hexagon sharing an edge, plus a triangle and a quad: a mixed mesh
/// with n-gons, counter-clockwise, and one node used by no element (kept by every format).
inline Mesh mixed_polygons() {
  Mesh m;
  // Hexagon around the origin (nodes 0..5), pentagon on its right side (shares nodes 0 and 1).
  for (int k = 0; k < 6; ++k) {
    double a = kPi / 3 * k - kPi / 6;
    m.points.push_back({std::cos(a), std::sin(a), 0.0});
  }
  m.add_element({0, 1, 2, 3, 4, 5});
  m.points.push_back({1.9, -0.3, 0.0});  // 6
  m.points.push_back({2.2, 0.5, 0.0});   // 7
  m.points.push_back({1.6, 1.1, 0.0});   // 8
  m.add_element({0, 6, 7, 8, 1});
  m.points.push_back({0.3, -1.6, 0.0});  // 9
  m.add_element({0, 5, 9});
  m.points.push_back({2.0, -1.2, 0.0});  // 10
  m.add_element({0, 9, 10, 6});
  m.points.push_back({7.0, 7.0, 0.0});  // 11, unreferenced
  return m;
}

/// A non-planar surface: the quad grid bent over z = sin(x) cos(y), half its quads split.
inline Mesh bent_surface() {
  Mesh q = quad_grid(4, 3), m;
  m.points = q.points;
  for (Vec3& p : m.points) p.z = std::sin(p.x) * std::cos(p.y) + 1e-3;
  for (size_t e = 0; e < q.num_elements(); ++e) {
    const uint32_t* v = q.element(e);
    if (e % 2) {
      m.add_element({v[0], v[1], v[2]});
      m.add_element({v[0], v[2], v[3]});
    } else {
      m.add_element(v, 4);
    }
  }
  return m;
}

/// Same connectivity, tags and coordinates (each within `rel` of the first mesh's value).
inline void expect_same_mesh(const Mesh& a, const Mesh& b, double rel, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  ASSERT_EQ(a.elem_offsets, b.elem_offsets);
  ASSERT_EQ(a.elem_nodes, b.elem_nodes);
  EXPECT_EQ(a.node_tags, b.node_tags);
  EXPECT_EQ(a.elem_tags, b.elem_tags);
  size_t off = 0;
  for (size_t i = 0; i < a.num_nodes(); ++i) {
    const double pa[3] = {a.points[i].x, a.points[i].y, a.points[i].z};
    const double pb[3] = {b.points[i].x, b.points[i].y, b.points[i].z};
    for (int k = 0; k < 3; ++k)
      if (!(std::fabs(pa[k] - pb[k]) <= rel * std::fabs(pa[k]))) {
        if (++off <= 5)
          ADD_FAILURE() << "node " << i << " coordinate " << k << ": " << pa[k] << " vs " << pb[k];
      }
  }
  EXPECT_EQ(off, 0u);
}

}  // namespace meshsmooth::test
