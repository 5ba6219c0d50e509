#include "core/io/node_attributes.h"

#include <stdexcept>
#include <string>

#include "core/io/detail/formats.h"

namespace meshsmooth {

void refresh_moved_normals(Mesh& mesh, const std::vector<Vec3>& loaded_points) {
  if (mesh.node_normals.empty()) return;
  for (size_t i = 0; i < mesh.num_nodes(); ++i) {
    const Vec3& p = mesh.points[i];
    const Vec3& q = loaded_points[i];
    if (p.x == q.x && p.y == q.y && p.z == q.z) continue;
    Vec3 sum;
    for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j)
      sum += newell_normal(mesh, mesh.node_elems[j]);  // length: twice the element's area
    const double len = norm(sum);
    if (!(len > 0)) continue;
    Vec3& n = mesh.node_normals[i];
    const double signed_len = dot(sum, n) < 0 ? -len : len;  // division: exact for axis normals
    n = {sum.x / signed_len, sum.y / signed_len, sum.z / signed_len};
  }
}

void check_attribute_sizes(const Mesh& mesh) {
  auto check = [](size_t size, size_t per, size_t count, const char* what) {
    if (size != 0 && size != per * count)
      throw std::invalid_argument(std::string(what) + " has " + std::to_string(size) +
                                  " entries for " + std::to_string(count) + " (times " +
                                  std::to_string(per) + ")");
  };
  check(mesh.node_colors.size(), 4, mesh.num_nodes(), "node_colors");
  check(mesh.node_normals.size(), 1, mesh.num_nodes(), "node_normals");
  check(mesh.node_uvs.size(), 1, mesh.num_nodes(), "node_uvs");
  check(mesh.elem_colors.size(), 4, mesh.num_elements(), "elem_colors");
  check(mesh.elem_physical.size(), 1, mesh.num_elements(), "elem_physical");
  check(mesh.elem_entity.size(), 1, mesh.num_elements(), "elem_entity");
}

}  // namespace meshsmooth
