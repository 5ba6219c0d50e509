// Small surface meshes shared by the editor's GL-free tests.
#pragma once
#include <cstdint>

#include "core/mesh/mesh.h"

namespace ms::testing {

/// Appends the square [0, 1]^2 at height z as two triangles (node ids from the mesh's count).
inline void add_square(Mesh& m, double z) {
  const uint32_t b = uint32_t(m.points.size());
  for (Vec3 p : {Vec3{0, 0, z}, Vec3{1, 0, z}, Vec3{1, 1, z}, Vec3{0, 1, z}}) m.points.push_back(p);
  m.add_element({b, b + 1, b + 2});
  m.add_element({b, b + 2, b + 3});
}

/// Nodes 0-3: the square at z = 0; nodes 4-7: the same square at z = 1 (corners in the same
/// order), topology built.
inline Mesh stacked_squares() {
  Mesh m;
  m.dim = 3;
  add_square(m, 0.0);
  add_square(m, 1.0);
  build_topology(m);
  return m;
}

}  // namespace ms::testing
