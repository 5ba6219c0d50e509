#include "core/surface/quadric.h"

namespace meshsmooth {

Quadric Quadric::plane(Vec3 n, Vec3 point, Vec3 origin) {
  const double d = -dot(n, point - origin);
  Quadric q;
  q.origin = origin;
  q.a00 = n.x * n.x;
  q.a01 = n.x * n.y;
  q.a02 = n.x * n.z;
  q.a11 = n.y * n.y;
  q.a12 = n.y * n.z;
  q.a22 = n.z * n.z;
  q.b0 = n.x * d;
  q.b1 = n.y * d;
  q.b2 = n.z * d;
  q.c = d * d;
  return q;
}

Quadric& Quadric::operator+=(const Quadric& o) {
  a00 += o.a00;
  a01 += o.a01;
  a02 += o.a02;
  a11 += o.a11;
  a12 += o.a12;
  a22 += o.a22;
  b0 += o.b0;
  b1 += o.b1;
  b2 += o.b2;
  c += o.c;
  return *this;
}

Vec3 Quadric::apply_a(Vec3 x) const {
  return {a00 * x.x + a01 * x.y + a02 * x.z, a01 * x.x + a11 * x.y + a12 * x.z,
          a02 * x.x + a12 * x.y + a22 * x.z};
}

double Quadric::evaluate(Vec3 x) const {
  const Vec3 y = x - origin;
  return dot(y, apply_a(y)) + 2.0 * dot(linear(), y) + c;
}

std::vector<Quadric> node_quadrics(const Mesh& mesh) {
  // Each element's plane (centroid, unit normal); a degenerate element (zero normal) has none
  // and contributes nothing.
  const size_t ne = mesh.num_elements();
  std::vector<Vec3> centroids(ne), normals(ne);
  for (size_t e = 0; e < ne; ++e) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    Vec3 c{};
    for (int i = 0; i < n; ++i) c += mesh.points[v[i]];
    centroids[e] = (1.0 / n) * c;
    normals[e] = normalized(newell_normal(mesh, e));
  }
  std::vector<Quadric> q(mesh.num_nodes());
  for (size_t i = 0; i < q.size(); ++i) {
    q[i].origin = mesh.points[i];
    for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j) {
      const uint32_t e = mesh.node_elems[j];
      if (norm(normals[e]) > 0) q[i] += Quadric::plane(normals[e], centroids[e], q[i].origin);
    }
  }
  return q;
}

}  // namespace meshsmooth
