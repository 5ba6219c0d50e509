#include "core/mesh/physical_group.h"

#include <algorithm>
#include <charconv>
#include <set>

#include "core/mesh/error.h"

namespace meshsmooth {

namespace {

// The gmsh dimension of an unsmoothed element's type: points 15, lines 1, 8, 26-28; the rest
// kept are faces (mesh.msh holds no 3-D types).
int other_dim(int32_t type) {
  if (type == 15) return 0;
  if (type == 1 || type == 8 || (type >= 26 && type <= 28)) return 1;
  return 2;
}

std::string group_list(const Mesh& mesh) {
  std::string list;
  for (const MshPhysicalName& p : mesh.msh.physical_names)
    list += (list.empty() ? "" : ", ") + p.name + " (" + std::to_string(p.tag) + ")";
  return list.empty() ? "none named" : list;
}

// Which elements are in a physical group named by a user: its dimension and tag, and the 4.1
// entities that list it.
struct GroupMatch {
  int dim = -1;  // any
  int64_t tag = 0;
  std::set<std::pair<int, int64_t>> entities;  // (dim, tag) of 4.1 entities in the group

  GroupMatch(const Mesh& mesh, const std::string& group, const char* flag) {
    bool found = false;
    for (const MshPhysicalName& p : mesh.msh.physical_names)
      if (p.name == group) {
        dim = p.dim, tag = p.tag, found = true;
        break;
      }
    if (!found) {
      const char* end = group.data() + group.size();
      auto [ptr, ec] = std::from_chars(group.data(), end, tag);
      if (group.empty() || ec != std::errc() || ptr != end || tag <= 0)
        throw MeshError(std::string(flag) + ": no physical group '" + group +
                        "' (the mesh has: " + group_list(mesh) + ")");
    }
    for (const MshEntity& e : mesh.msh.entities)
      if ((dim < 0 || e.dim == dim) &&
          std::find(e.physical.begin(), e.physical.end(), tag) != e.physical.end())
        entities.insert({e.dim, e.tag});
  }
  bool contains(int d, int64_t physical, int64_t entity) const {
    return (dim < 0 || d == dim) && (physical == tag || entities.count({d, entity}) > 0);
  }
};

}  // namespace

std::vector<uint32_t> physical_group_nodes(const Mesh& mesh, const std::string& group) {
  const GroupMatch match(mesh, group, "--pin-group");
  std::vector<uint32_t> nodes;
  const MshGroups& g = mesh.msh;
  for (size_t k = 0; k < g.num_other(); ++k)
    if (match.contains(other_dim(g.other_types[k]), g.other_physical[k], g.other_entity[k]))
      nodes.insert(nodes.end(), g.other_nodes.begin() + g.other_offsets[k],
                   g.other_nodes.begin() + g.other_offsets[k + 1]);
  if (mesh.elem_physical.size() == mesh.num_elements())
    for (size_t e = 0; e < mesh.num_elements(); ++e)
      if (match.contains(2, mesh.elem_physical[e],
                         mesh.elem_entity.size() == mesh.num_elements() ? mesh.elem_entity[e] : 0))
        nodes.insert(nodes.end(), mesh.element(e), mesh.element(e) + mesh.element_size(e));
  if (nodes.empty())
    throw MeshError("--pin-group: physical group '" + group +
                    "' has no element (the mesh has: " + group_list(mesh) + ")");
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

std::vector<uint32_t> physical_group_edges(const Mesh& mesh, const std::string& group) {
  const GroupMatch match(mesh, group, "--slide-group");
  std::vector<uint32_t> edges;
  const MshGroups& g = mesh.msh;
  for (size_t k = 0; k < g.num_other(); ++k) {
    if (other_dim(g.other_types[k]) != 1 ||
        !match.contains(1, g.other_physical[k], g.other_entity[k]))
      continue;
    // Gmsh orders a line's nodes ends first, then the inner ones along it: (a, b, inner...).
    const uint32_t* v = g.other_nodes.data() + g.other_offsets[k];
    const uint32_t n = g.other_offsets[k + 1] - g.other_offsets[k];
    uint32_t from = v[0];
    for (uint32_t j = 2; j < n; ++j) edges.insert(edges.end(), {from, v[j]}), from = v[j];
    edges.insert(edges.end(), {from, v[1]});
  }
  if (edges.empty())
    throw MeshError("--slide-group: physical group '" + group +
                    "' has no line element: only physical curves slide (the mesh has: " +
                    group_list(mesh) + ")");
  return edges;
}

}  // namespace meshsmooth
