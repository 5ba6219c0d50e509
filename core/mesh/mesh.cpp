#include "core/mesh/mesh.h"

#include <algorithm>
#include <cmath>

#include "core/detail/huge_pages.h"
#include "core/mesh/error.h"

namespace meshsmooth {

void Mesh::add_element(const uint32_t* nodes, int n) {
  elem_nodes.insert(elem_nodes.end(), nodes, nodes + n);
  elem_offsets.push_back(uint32_t(elem_nodes.size()));
}

namespace {

// Below this many elements a loop runs in one thread (starting threads would cost more).
constexpr long long kParallelElements = 16384;

// The node-to-element CSR: a counting sort of the corners by node, O(corners).
void build_node_elements(Mesh& mesh) {
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  reserve_on_huge_pages(mesh.node_elem_offsets, nn + 1);
  reserve_on_huge_pages(mesh.node_elems, mesh.elem_nodes.size());
  mesh.node_elem_offsets.assign(nn + 1, 0);
  for (uint32_t v : mesh.elem_nodes) mesh.node_elem_offsets[v + 1]++;
  for (size_t i = 0; i < nn; ++i) mesh.node_elem_offsets[i + 1] += mesh.node_elem_offsets[i];
  mesh.node_elems.resize(mesh.elem_nodes.size());
  std::vector<uint32_t> fill;
  reserve_on_huge_pages(fill, nn);
  fill.assign(mesh.node_elem_offsets.begin(), mesh.node_elem_offsets.end() - 1);
  for (size_t e = 0; e < ne; ++e) {
    const uint32_t* v = mesh.element(e);
    for (int i = 0; i < mesh.element_size(e); ++i) mesh.node_elems[fill[v[i]]++] = uint32_t(e);
  }
}

// One directed use of an edge by an element.
struct EdgeUse {
  uint32_t hi;  // the larger node of the edge (the smaller is the node being scanned)
  uint32_t element;
  uint32_t from;  // first node in element order
};

// What the edge scan found wrong: the first problem, or none.
struct EdgeProblem {
  enum Kind { None, NonManifold, Inconsistent } kind = None;
  uint32_t lo = 0, hi = 0;
  std::vector<uint32_t> elements;
};

// The edges seen from nodes [begin, end): boundary edges in scan order and the first problem.
struct EdgeScan {
  std::vector<uint32_t> boundary_edges;
  EdgeProblem problem;
};

// Visits every distinct edge once, from its smaller node, through the node-to-element CSR, so the
// cost is O(corners x node degree) with no global sort. Edges used once are boundary edges; twice
// must be in opposite directions; more is non-manifold.
void scan_edges_from(const Mesh& mesh, uint32_t begin, uint32_t end, EdgeScan& out) {
  EdgeProblem& problem = out.problem;
  std::vector<EdgeUse> uses;
  for (uint32_t a = begin; a < end; ++a) {
    uses.clear();
    for (uint32_t j = mesh.node_elem_offsets[a]; j < mesh.node_elem_offsets[a + 1]; ++j) {
      const uint32_t e = mesh.node_elems[j];
      const uint32_t* v = mesh.element(e);
      const int n = mesh.element_size(e);
      int k = 0;
      while (v[k] != a) ++k;
      const uint32_t next = v[(k + 1) % n], prev = v[(k + n - 1) % n];
      if (next > a) uses.push_back({next, e, a});
      if (prev > a) uses.push_back({prev, e, prev});
    }
    std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
      return x.hi != y.hi ? x.hi < y.hi : x.element < y.element;
    });
    for (size_t i = 0; i < uses.size();) {
      size_t j = i;
      while (j < uses.size() && uses[j].hi == uses[i].hi) ++j;
      const uint32_t hi = uses[i].hi;
      if (j - i == 1) {
        const uint32_t from = uses[i].from, to = from == a ? hi : a;
        out.boundary_edges.push_back(from);
        out.boundary_edges.push_back(to);
      } else if (problem.kind == EdgeProblem::None &&
                 (j - i > 2 || uses[i].from == uses[i + 1].from)) {
        problem.kind = j - i > 2 ? EdgeProblem::NonManifold : EdgeProblem::Inconsistent;
        problem.lo = a;
        problem.hi = hi;
        for (size_t k = i; k < j; ++k) problem.elements.push_back(uses[k].element);
      }
      i = j;
    }
  }
}

// All edges, in node ranges scanned in parallel and joined in node order, so boundary_edges and
// the problem reported (the first in node order) do not depend on the number of threads.
EdgeProblem scan_edges(Mesh& mesh) {
  const uint32_t nn = uint32_t(mesh.num_nodes());
  constexpr uint32_t kNodesPerRange = 16384;
  const long long ranges = (long long)((nn + kNodesPerRange - 1) / kNodesPerRange);
  std::vector<EdgeScan> scans(size_t(std::max(1LL, ranges)));
#pragma omp parallel for schedule(dynamic, 4) if (ranges > 1)
  for (long long r = 0; r < ranges; ++r) {
    const uint32_t begin = uint32_t(r) * kNodesPerRange;
    scan_edges_from(mesh, begin, std::min(nn, begin + kNodesPerRange), scans[size_t(r)]);
  }
  EdgeProblem problem;
  size_t boundary_corners = 0;
  for (const EdgeScan& s : scans) boundary_corners += s.boundary_edges.size();
  mesh.boundary_edges.clear();
  mesh.boundary_edges.reserve(boundary_corners);
  mesh.boundary.assign(nn, 0);
  for (EdgeScan& s : scans) {
    mesh.boundary_edges.insert(mesh.boundary_edges.end(), s.boundary_edges.begin(),
                               s.boundary_edges.end());
    if (problem.kind == EdgeProblem::None) problem = std::move(s.problem);
  }
  for (uint32_t v : mesh.boundary_edges) mesh.boundary[v] = 1;
  return problem;
}

void reverse_element(Mesh& mesh, size_t e) {
  // Keep the first node, reverse the rest: (a b c d) -> (a d c b).
  std::reverse(mesh.elem_nodes.begin() + mesh.elem_offsets[e] + 1,
               mesh.elem_nodes.begin() + mesh.elem_offsets[e + 1]);
}

// The element across edge (a, b) of element e, or e itself on the boundary (the mesh is manifold
// here: at most one other element holds both nodes next to each other).
uint32_t element_across(const Mesh& mesh, uint32_t e, uint32_t a, uint32_t b) {
  for (uint32_t j = mesh.node_elem_offsets[a]; j < mesh.node_elem_offsets[a + 1]; ++j) {
    const uint32_t f = mesh.node_elems[j];
    if (f == e) continue;
    const uint32_t* v = mesh.element(f);
    const int n = mesh.element_size(f);
    for (int i = 0; i < n; ++i)
      if (v[i] == b && (v[(i + 1) % n] == a || v[(i + n - 1) % n] == a)) return f;
  }
  return e;
}

// Element components joined through shared edges, numbered in order of their first element:
// the parts whose orientation the edge scan ties together (elements that share only a node may
// run either way). One breadth-first pass, O(corners x node degree). Returns the count.
uint32_t edge_components(const Mesh& mesh, std::vector<uint32_t>& component) {
  const uint32_t ne = uint32_t(mesh.num_elements()), none = ~0u;
  component.assign(ne, none);
  std::vector<uint32_t> queue;
  uint32_t count = 0;
  for (uint32_t seed = 0; seed < ne; ++seed) {
    if (component[seed] != none) continue;
    component[seed] = count;
    queue.assign(1, seed);
    for (size_t q = 0; q < queue.size(); ++q) {
      const uint32_t e = queue[q];
      const uint32_t* v = mesh.element(e);
      const int n = mesh.element_size(e);
      for (int i = 0; i < n; ++i) {
        const uint32_t f = element_across(mesh, e, v[i], v[(i + 1) % n]);
        if (component[f] == none) {
          component[f] = count;
          queue.push_back(f);
        }
      }
    }
    ++count;
  }
  return count;
}

// 3..64 nodes, each index in range, no node repeated: what element_error() reports otherwise.
bool element_is_valid(const Mesh& mesh, size_t e) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  if (n < kMinElementSize || n > kMaxElementSize) return false;
  for (int i = 0; i < n; ++i) {
    if (v[i] >= mesh.num_nodes()) return false;
    for (int j = 0; j < i; ++j)
      if (v[j] == v[i]) return false;
  }
  return true;
}

// The message for the first rule element `e` breaks, in the order the rules are checked.
MeshError element_error(const Mesh& mesh, size_t e, const std::string& source) {
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  const size_t nn = mesh.num_nodes();
  const auto fail = [&](const std::string& what) {
    return file_error(source, 0, "element " + std::to_string(e) + ": " + what);
  };
  if (n < kMinElementSize) return fail("has " + std::to_string(n) + " nodes (at least 3)");
  if (n > kMaxElementSize) return fail("has " + std::to_string(n) + " nodes (at most 64)");
  for (int i = 0; i < n; ++i) {
    if (v[i] >= nn)
      return fail("node index " + std::to_string(v[i]) + " out of range (mesh has " +
                  std::to_string(nn) + " nodes)");
    for (int j = 0; j < i; ++j)
      if (v[j] == v[i]) return fail("node " + std::to_string(v[i]) + " repeated");
  }
  return fail("internal: no rule broken");
}

}  // namespace

void build_topology(Mesh& mesh) {
  build_node_elements(mesh);
  scan_edges(mesh);
  if (mesh.pinned.size() != mesh.num_nodes()) mesh.pinned.assign(mesh.num_nodes(), 0);
}

std::vector<Vec3> world_points(const Mesh& mesh) {
  if (!mesh.plane.rotated) return mesh.points;
  std::vector<Vec3> world(mesh.points.size());
  for (size_t i = 0; i < world.size(); ++i) world[i] = to_world(mesh.plane, mesh.points[i]);
  return world;
}

void move_to_frame(Mesh& mesh, const MeshPlane& frame) {
  const MeshPlane from = mesh.plane;
  for (Vec3& p : mesh.points) {
    const Vec3 world = from.rotated ? to_world(from, p) : p;
    p = frame.rotated ? to_frame(frame, world) : world;
  }
  // The file's normals turn with the mesh (directions: no origin).
  for (Vec3& n : mesh.node_normals) {
    const Vec3 world = from.rotated ? n.x * from.u + n.y * from.v + n.z * from.normal : n;
    n = frame.rotated ? Vec3{dot(world, frame.u), dot(world, frame.v), dot(world, frame.normal)}
                      : world;
  }
  mesh.plane = frame;
}

double signed_area2(const Mesh& mesh, size_t e) {
  // The shoelace sum relative to the first corner: on absolute coordinates its products grow with
  // the distance from the origin and cancel (a unit square at 1e9 has terms of 1e18, whose
  // rounding is 128), so a valid element far away could come out inverted. The terms of the
  // first and last edge are zero relative to it and are left out.
  const uint32_t* v = mesh.element(e);
  const int n = mesh.element_size(e);
  const Vec2 o = xy(mesh.points[v[0]]);
  double s = 0;
  for (int i = 1; i + 1 < n; ++i)
    s += cross(xy(mesh.points[v[i]]) - o, xy(mesh.points[v[i + 1]]) - o);
  return s;
}

Vec3 newell_normal(const Mesh& mesh, size_t e) {
  const uint32_t* v = mesh.element(e);
  int n = mesh.element_size(e);
  Vec3 c{};
  for (int i = 0; i < n; ++i) c += mesh.points[v[i]];
  c = (1.0 / n) * c;
  Vec3 s{};
  for (int i = 0; i < n; ++i) s += cross(mesh.points[v[i]] - c, mesh.points[v[(i + 1) % n]] - c);
  return s;
}

double mean_edge_length(const Mesh& mesh) {
  double sum = 0;
  size_t count = 0;
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i) sum += norm(mesh.points[v[(i + 1) % n]] - mesh.points[v[i]]);
    count += size_t(n);
  }
  return count ? sum / double(count) : 0.0;
}

ValidationReport validate_mesh(Mesh& mesh, const std::string& source) {
  ValidationReport report;
  const size_t nn = mesh.num_nodes(), ne = mesh.num_elements();
  if (ne == 0) throw file_error(source, 0, "mesh has no elements");
  if (mesh.elem_offsets.empty() || mesh.elem_offsets[0] != 0 ||
      mesh.elem_offsets.back() != mesh.elem_nodes.size())
    throw file_error(source, 0, "internal: element offsets are inconsistent");

  // Nodes and elements are checked in parallel for the first one (in order) that breaks a rule;
  // only that one is then checked again with its message.
  const long long nodes = (long long)nn, elements = (long long)ne;
  size_t first_bad_node = nn;
#pragma omp parallel for schedule(static) \
    reduction(min                         \
              : first_bad_node) if (nodes >= kParallelElements)
  for (long long i = 0; i < nodes; ++i) {
    const Vec3& p = mesh.points[size_t(i)];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      first_bad_node = std::min(first_bad_node, size_t(i));
  }
  if (first_bad_node < nn)
    throw file_error(source, 0,
                     "node " + std::to_string(first_bad_node) + ": non-finite coordinate");
  size_t first_bad_element = ne;
#pragma omp parallel for schedule(static) \
    reduction(min                         \
              : first_bad_element) if (elements >= kParallelElements)
  for (long long e = 0; e < elements; ++e)
    if (!element_is_valid(mesh, size_t(e)))
      first_bad_element = std::min(first_bad_element, size_t(e));
  if (first_bad_element < ne) throw element_error(mesh, first_bad_element, source);

  // Connectivity: every edge used once (boundary) or twice in opposite directions.
  build_node_elements(mesh);
  const EdgeProblem problem = scan_edges(mesh);
  if (problem.kind != EdgeProblem::None) {
    const std::string edge =
        "edge (" + std::to_string(problem.lo) + ", " + std::to_string(problem.hi) + ")";
    std::string elements;
    for (size_t k = 0; k < problem.elements.size() && k < 4; ++k)
      elements += (k ? ", " : "") + std::to_string(problem.elements[k]);
    if (problem.kind == EdgeProblem::NonManifold)
      throw file_error(source, 0,
                       "non-manifold " + edge + ": used by " +
                           std::to_string(problem.elements.size()) + " elements (" + elements +
                           ")");
    throw file_error(source, 0,
                     "inconsistent orientation: elements " + elements + " traverse " + edge +
                         " in the same direction");
  }

  // Planar when every node lies on one plane: such a mesh is handled in 2D and oriented
  // counter-clockwise. All z equal is the common case and keeps the points as loaded, as does a
  // mesh within the tolerance of a plane z = const (one node at z = 1e-12): the engine ignores z.
  // Within the tolerance of a plane x or y = const the axes are only renamed (origin 0, unit axis
  // vectors: exact both ways, so the mesh smooths bit for bit as in xy). Any other plane is
  // moved into its own frame. A mesh validated again is first moved back.
  if (mesh.plane.rotated) move_to_frame(mesh, MeshPlane{});
  bool planar = true;
  for (size_t i = 1; i < nn && planar; ++i) planar = mesh.points[i].z == mesh.points[0].z;
  if (!planar) {
    const PlaneFit fit = fit_plane(mesh.points);
    planar = fit.planar;
    if (fit.planar && fit.axis != 2) {
      // The normal the elements face (their Newell normals, each relative to its own centroid,
      // summed in element order), so that the mesh is counter-clockwise in the frame and no
      // element is reversed; a mesh whose areas cancel keeps the fit's sign and is oriented below.
      Vec3 facing{0, 0, 0};
      for (size_t e = 0; e < ne; ++e) facing += newell_normal(mesh, e);
      const Vec3 axis{fit.axis == 0 ? 1.0 : 0.0, fit.axis == 1 ? 1.0 : 0.0, 0.0};
      const Vec3 normal = fit.axis >= 0 ? axis : fit.normal;
      const Vec3 origin = fit.axis >= 0 ? Vec3{0, 0, 0} : fit.centroid;
      move_to_frame(mesh, frame_of_plane(origin, dot(facing, normal) < 0 ? -normal : normal));
    }
  }
  mesh.dim = planar ? 2 : 3;
  if (planar) {
    // Areas in parallel, their total summed in element order, so that the orientation decision
    // is the same bits for any number of threads.
    std::vector<double> area2;
    reserve_on_huge_pages(area2, ne);
    area2.resize(ne);
#pragma omp parallel for schedule(static) if (elements >= kParallelElements)
    for (long long e = 0; e < elements; ++e) area2[size_t(e)] = signed_area2(mesh, size_t(e));
    double total = 0;
    bool positive = false, negative = false;
    for (double a : area2) {
      total += a;
      positive |= a > 0;
      negative |= a < 0;
    }
    // Each part joined through edges is oriented on its own: a smaller part that runs the other
    // way is reversed too, not called inverted. Only a mesh with areas of both signs can hold such
    // parts (or be tangled); otherwise the total decides for all of it, as for one part.
    std::vector<uint32_t> component;
    std::vector<double> component_total(1, total);
    if (positive && negative) {
      component_total.assign(edge_components(mesh, component), 0.0);
      for (size_t e = 0; e < ne; ++e) component_total[component[e]] += area2[e];
    }
    size_t clockwise = 0;
    for (double t : component_total) clockwise += t < 0;
    if (clockwise) {
      for (size_t e = 0; e < ne; ++e)
        if (component_total[component.empty() ? 0 : component[e]] < 0) reverse_element(mesh, e);
      report.flipped = true;
      report.messages.push_back(
          source + (clockwise == component_total.size()
                        ? ": mesh was oriented clockwise; reversed to counter-clockwise"
                        : ": " + std::to_string(clockwise) + " of " +
                              std::to_string(component_total.size()) +
                              " connected parts were oriented clockwise; reversed to "
                              "counter-clockwise"));
    }
    size_t inverted = 0;
#pragma omp parallel for schedule(static) reduction(+ : inverted) if (elements >= kParallelElements)
    for (long long e = 0; e < elements; ++e)
      // Reversed elements are measured again: their shoelace sum runs in another order.
      if ((report.flipped ? signed_area2(mesh, size_t(e)) : area2[size_t(e)]) <= 0) ++inverted;
    report.inverted_elements = inverted;
    if (report.inverted_elements)
      report.messages.push_back(source + ": " + std::to_string(report.inverted_elements) +
                                " inverted or degenerate elements (mesh is tangled)");
    mesh.ref_normals.clear();
  } else {
    reserve_on_huge_pages(mesh.ref_normals, ne);
    mesh.ref_normals.resize(ne);
#pragma omp parallel for schedule(static) if (elements >= kParallelElements)
    for (long long e = 0; e < elements; ++e)
      mesh.ref_normals[size_t(e)] = normalized(newell_normal(mesh, size_t(e)));
  }

  // A node no element uses has an empty range in the node-to-element CSR.
  for (size_t i = 0; i < nn; ++i)
    report.unreferenced_nodes += mesh.node_elem_offsets[i + 1] == mesh.node_elem_offsets[i];
  if (report.unreferenced_nodes)
    report.messages.push_back(source + ": " + std::to_string(report.unreferenced_nodes) +
                              " nodes are used by no element (kept, numbering unchanged)");
  if (report.flipped) scan_edges(mesh);  // boundary edges follow the new orientation
  if (mesh.pinned.size() != nn) mesh.pinned.assign(nn, 0);
  return report;
}

}  // namespace meshsmooth
