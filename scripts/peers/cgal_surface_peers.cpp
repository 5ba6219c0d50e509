// The surface smoothers a meshsmooth user would pick instead, for scripts/surface-results: CGAL's
// angle_and_area_smoothing (angles only: Debian's CGAL has no Ceres) with projection onto the
// input, CGAL's tangential_relaxation, and the naive tangential Laplacian (uniform neighbour
// average, tangent-plane projection, then closest point on the input through CGAL's AABB tree).
// A results-only tool: CGAL is not a build dependency of meshsmooth (scripts/setup results).
//   cgal_surface_peers angle|relax|tangential IN.obj OUT.obj [ITERATIONS]
#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/angle_and_area_smoothing.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/tangential_relaxation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OBJ.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using Vertex = SurfaceMesh::Vertex_index;
namespace PMP = CGAL::Polygon_mesh_processing;
using Tree = CGAL::AABB_tree<
    CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>>>;

// Boundary vertices stay, as meshsmooth's default does on surfaces.
static bool on_border(const SurfaceMesh& m, Vertex v) {
  return m.is_border(v, false);
}

// The naive tangential Laplacian: x <- x + (I - n n^T)(mean of neighbours - x), then the closest
// point on the input surface; Jacobi (all moves from the same state). Never flips a face is not
// guaranteed by the method itself: the results script counts flipped faces.
static void tangential_laplacian(SurfaceMesh& m, int iterations) {
  const SurfaceMesh input = m;
  Tree tree(faces(input).first, faces(input).second, input);
  tree.accelerate_distance_queries();
  std::vector<Point> next(m.number_of_vertices());
  for (int it = 0; it < iterations; ++it) {
    for (Vertex v : m.vertices()) {
      const Point x = m.point(v);
      next[v.idx()] = x;
      if (on_border(m, v)) continue;
      Vector sum(0, 0, 0);
      int count = 0;
      for (Vertex w : CGAL::vertices_around_target(m.halfedge(v), m)) {
        sum = sum + (m.point(w) - CGAL::ORIGIN);
        ++count;
      }
      if (count == 0) continue;
      const Vector d = (CGAL::ORIGIN + sum / count) - x;
      const Vector n = PMP::compute_vertex_normal(v, m);
      next[v.idx()] = tree.closest_point(x + (d - (d * n) * n));
    }
    for (Vertex v : m.vertices()) m.point(v) = next[v.idx()];
  }
}

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: cgal_surface_peers angle|relax|tangential IN.obj OUT.obj [ITERATIONS]\n";
    return 2;
  }
  const std::string method = argv[1];
  const int iterations = argc > 4 ? std::atoi(argv[4]) : 10;
  SurfaceMesh m;
  if (!CGAL::IO::read_OBJ(argv[2], m) || m.is_empty()) {
    std::cerr << "cgal_surface_peers: " << argv[2] << ": cannot read a triangle mesh\n";
    return 2;
  }
  auto constrained = m.add_property_map<Vertex, bool>("v:constrained", false).first;
  for (Vertex v : m.vertices()) constrained[v] = on_border(m, v);
  if (method == "angle") {
    PMP::angle_and_area_smoothing(m, CGAL::parameters::number_of_iterations(iterations)
                                         .use_area_smoothing(false)
                                         .use_safety_constraints(true)
                                         .do_project(true)
                                         .vertex_is_constrained_map(constrained));
  } else if (method == "relax") {
    PMP::tangential_relaxation(
        m,
        CGAL::parameters::number_of_iterations(iterations).vertex_is_constrained_map(constrained));
  } else if (method == "tangential") {
    tangential_laplacian(m, iterations);
  } else {
    std::cerr << "cgal_surface_peers: unknown method " << method << "\n";
    return 2;
  }
  if (!CGAL::IO::write_OBJ(argv[3], m, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cgal_surface_peers: " << argv[3] << ": cannot write\n";
    return 2;
  }
  return 0;
}
