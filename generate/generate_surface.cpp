#include "generate/generate_surface.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "core/mesh/error.h"
#include "core/quality/quality.h"
#include "core/surface/bvh.h"
#include "core/surface/features.h"
#include "generate/random.h"

namespace meshsmooth {

namespace {

// How the jitter may move a node so that it stays on the true surface.
enum class Freedom : uint8_t {
  Fixed,
  Sphere,    // tangent plane of the sphere about the origin, then back onto the sphere
  Plane,     // within the plane spanned by t1, t2
  Line,      // along t1
  Cylinder,  // around the z axis and along z, then back onto the cylinder
  Rim,       // around the z axis at constant z, then back onto the circle
};

struct NodeFreedom {
  Freedom kind = Freedom::Fixed;
  Vec3 t1, t2;
  double radius = 0;  // Sphere, Cylinder, Rim
};

Vec3 around_z(Vec3 p) {
  return normalized(Vec3{-p.y, p.x, 0});
}

Vec3 snap(const NodeFreedom& f, Vec3 p) {
  switch (f.kind) {
    case Freedom::Sphere:
      return f.radius * normalized(p);
    case Freedom::Cylinder:
    case Freedom::Rim: {
      const double r = std::hypot(p.x, p.y);
      return r > 0 ? Vec3{p.x * f.radius / r, p.y * f.radius / r, p.z} : p;
    }
    default:
      return p;
  }
}

// Random move of `node` within its freedom, amplitude * (its mean edge length): a uniform point
// of the disc (or segment) in the tangent directions, put back onto the surface.
Vec3 random_move(const NodeFreedom& f, Vec3 p, double size, SeededRandom& rng) {
  const Vec2 u = rng.in_unit_disc();
  Vec3 t1 = f.t1, t2 = f.t2;
  if (f.kind == Freedom::Sphere) {
    const Vec3 n = normalized(p);
    t1 = normalized(cross(n, std::fabs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
    t2 = cross(n, t1);
  } else if (f.kind == Freedom::Cylinder) {
    t1 = around_z(p);
    t2 = {0, 0, 1};
  } else if (f.kind == Freedom::Rim) {
    t1 = around_z(p);
    t2 = {};
  } else if (f.kind == Freedom::Line) {
    t2 = {};
  }
  return snap(f, p + (size * u.x) * t1 + (size * u.y) * t2);
}

double node_mean_edge(const Mesh& mesh, size_t i) {
  double sum = 0;
  int count = 0;
  for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j) {
    const uint32_t e = mesh.node_elems[j];
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int k = 0; k < n; ++k)
      if (v[k] == i) {
        sum += norm(mesh.points[v[(k + 1) % n]] - mesh.points[i]);
        sum += norm(mesh.points[v[(k + n - 1) % n]] - mesh.points[i]);
        count += 2;
      }
  }
  return count ? sum / count : 0.0;
}

// Jitters every movable node once, in a seeded random order: a move is kept when every element of
// the node keeps radius ratio >= floor (seen from its loaded normal, so a flip scores < 0), else
// retried at half the amplitude, twice.
void jitter_on_surface(Mesh& mesh, const std::vector<NodeFreedom>& freedom, double jitter,
                       double radial_noise, double floor, SeededRandom& rng) {
  std::vector<uint32_t> order(mesh.num_nodes());
  for (size_t i = 0; i < order.size(); ++i) order[i] = uint32_t(i);
  rng.shuffle(order);
  std::vector<double> size(mesh.num_nodes());
  for (size_t i = 0; i < size.size(); ++i) size[i] = node_mean_edge(mesh, i);
  auto acceptable = [&](size_t i) {
    for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j)
      if (!(element_quality(mesh, mesh.node_elems[j], Metric::Auto) >= floor)) return false;
    return true;
  };
  for (uint32_t i : order) {
    const NodeFreedom& f = freedom[i];
    if (f.kind == Freedom::Fixed || jitter <= 0) continue;
    const Vec3 start = mesh.points[i];
    double amplitude = jitter * size[i];
    bool kept = false;
    for (int attempt = 0; attempt < 3 && !kept; ++attempt, amplitude *= 0.5) {
      mesh.points[i] = random_move(f, start, amplitude, rng);
      kept = acceptable(i);
    }
    if (!kept) mesh.points[i] = start;
  }
  if (radial_noise > 0)
    for (size_t i = 0; i < mesh.num_nodes(); ++i) {
      const Vec3 start = mesh.points[i];
      mesh.points[i] =
          start + (radial_noise * size[i] * rng.uniform(-1.0, 1.0)) * normalized(start);
      if (!acceptable(i)) mesh.points[i] = start;
    }
}

}  // namespace

GeneratedMesh generate_noisy_sphere(const NoisySphereOptions& o) {
  if (o.subdivisions < 0 || o.subdivisions > 8)
    throw MeshError("noisy-sphere: subdivisions must be 0..8 (20 * 4^s triangles)");
  if (!(o.radius > 0)) throw MeshError("noisy-sphere: radius must be positive");
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> pts = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                           {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                           {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  std::vector<uint32_t> tris = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                                4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                                6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  for (Vec3& p : pts) p = normalized(p);
  for (int s = 0; s < o.subdivisions; ++s) {
    std::map<uint64_t, uint32_t> midpoint;
    auto mid = [&](uint32_t a, uint32_t b) {
      const uint64_t key = (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      pts.push_back(normalized(pts[a] + pts[b]));
      return midpoint[key] = uint32_t(pts.size() - 1);
    };
    std::vector<uint32_t> next;
    next.reserve(tris.size() * 4);
    for (size_t t = 0; t < tris.size(); t += 3) {
      const uint32_t a = tris[t], b = tris[t + 1], c = tris[t + 2];
      const uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    tris.swap(next);
  }
  GeneratedMesh g;
  g.kind = "noisy-sphere";
  Mesh& m = g.mesh;
  for (const Vec3& p : pts) m.points.push_back(o.radius * p);
  for (size_t t = 0; t < tris.size(); t += 3) {
    uint32_t a = tris[t], b = tris[t + 1], c = tris[t + 2];
    // Outward: the normal points away from the centre.
    if (dot(cross(m.points[b] - m.points[a], m.points[c] - m.points[a]), m.points[a]) < 0)
      std::swap(b, c);
    m.add_element({a, b, c});
  }
  validate_mesh(m, "noisy-sphere");
  std::vector<NodeFreedom> freedom(m.num_nodes());
  for (NodeFreedom& f : freedom) {
    f.kind = Freedom::Sphere;
    f.radius = o.radius;
  }
  SeededRandom rng(o.seed);
  jitter_on_surface(m, freedom, o.jitter, o.radial_noise, o.quality_floor, rng);
  validate_mesh(m, "noisy-sphere");
  return g;
}

GeneratedMesh generate_holed_block(const HoledBlockOptions& o) {
  const int N = o.around, L = o.radial, H = o.vertical;
  if (N < 8 || N % 8 != 0) throw MeshError("holed-block: around must be a multiple of 8");
  if (L < 1 || H < 1) throw MeshError("holed-block: radial and vertical need at least 1 layer");
  const double a = 0.5 * o.width, r = o.hole_radius, h = o.height;
  if (!(r > 0 && r < a && h > 0)) throw MeshError("holed-block: need 0 < hole radius < width / 2");

  GeneratedMesh g;
  g.kind = "holed-block";
  Mesh& m = g.mesh;
  std::vector<NodeFreedom> freedom;
  auto add = [&](Vec3 p, NodeFreedom f) {
    m.points.push_back(p);
    freedom.push_back(f);
    return uint32_t(m.points.size() - 1);
  };
  const int eighth = N / 8;
  auto is_corner = [&](int j) { return j % eighth == 0 && (j / eighth) % 2 == 1; };
  // Outline point j: the square's perimeter at equal steps, starting at (a, 0), counter-clockwise,
  // so that j = N/8, 3N/8, ... are the corners (at 45, 135, ... degrees like the circle's j).
  auto outline = [&](int j) {
    const double q = double(j) / eighth;  // in [0, 8)
    double x, y;
    if (q < 1)
      x = 1, y = q;
    else if (q < 3)
      x = 2 - q, y = 1;
    else if (q < 5)
      x = -1, y = 4 - q;
    else if (q < 7)
      x = q - 6, y = -1;
    else
      x = 1, y = q - 8;
    return Vec2{a * x, a * y};
  };
  // Direction along the outline side through j (not a corner).
  auto side_direction = [&](int j) {
    const Vec2 p = outline(j);
    return std::fabs(std::fabs(p.x) - a) < 1e-12 * a ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
  };
  auto circle = [&](int j) {
    const double t = 2.0 * kPi * j / N;
    return Vec2{r * std::cos(t), r * std::sin(t)};
  };
  const NodeFreedom rim{Freedom::Rim, {}, {}, r};
  const NodeFreedom wall{Freedom::Cylinder, {}, {}, r};
  const NodeFreedom face{Freedom::Plane, {1, 0, 0}, {0, 1, 0}, 0};
  const NodeFreedom fixed{};

  // Ids: top[j][l], bottom[j][l] (l = 0 on the rim, L on the outline), outer[j][k], hole[j][k]
  // (k = 0 at the bottom, H at the top; their end rows are the faces' rings).
  std::vector<std::vector<uint32_t>> top(N, std::vector<uint32_t>(L + 1)), bottom = top;
  std::vector<std::vector<uint32_t>> outer(N, std::vector<uint32_t>(H + 1)), hole = outer;
  for (int side = 0; side < 2; ++side) {
    const double z = side == 0 ? 0.0 : h;
    auto& ids = side == 0 ? bottom : top;
    for (int j = 0; j < N; ++j)
      for (int l = 0; l <= L; ++l) {
        const double t = double(l) / L;
        const Vec2 p = (1 - t) * circle(j) + t * outline(j);
        NodeFreedom f = face;
        if (l == 0)
          f = rim;
        else if (l == L)
          f = is_corner(j) ? fixed : NodeFreedom{Freedom::Line, side_direction(j), {}, 0};
        ids[size_t(j)][size_t(l)] = add({p.x, p.y, z}, f);
      }
  }
  for (int j = 0; j < N; ++j) {
    outer[size_t(j)][0] = bottom[size_t(j)][size_t(L)];
    outer[size_t(j)][size_t(H)] = top[size_t(j)][size_t(L)];
    hole[size_t(j)][0] = bottom[size_t(j)][0];
    hole[size_t(j)][size_t(H)] = top[size_t(j)][0];
    for (int k = 1; k < H; ++k) {
      const double z = h * k / H;
      const Vec2 p = outline(j), c = circle(j);
      const NodeFreedom f = is_corner(j)
                                ? NodeFreedom{Freedom::Line, {0, 0, 1}, {}, 0}
                                : NodeFreedom{Freedom::Plane, side_direction(j), {0, 0, 1}, 0};
      outer[size_t(j)][size_t(k)] = add({p.x, p.y, z}, f);
      hole[size_t(j)][size_t(k)] = add({c.x, c.y, z}, wall);
    }
  }
  // Each quad (counter-clockwise seen from outside the solid) kept, or split along its shorter
  // diagonal.
  auto quad = [&](uint32_t q0, uint32_t q1, uint32_t q2, uint32_t q3) {
    const Vec3 &p0 = m.points[q0], &p1 = m.points[q1], &p2 = m.points[q2], &p3 = m.points[q3];
    if (o.quads) {
      m.add_element({q0, q1, q2, q3});
    } else if (norm(p2 - p0) <= norm(p3 - p1)) {
      m.add_element({q0, q1, q2});
      m.add_element({q0, q2, q3});
    } else {
      m.add_element({q0, q1, q3});
      m.add_element({q1, q2, q3});
    }
  };
  for (int j = 0; j < N; ++j) {
    const size_t j0 = size_t(j), j1 = size_t((j + 1) % N);
    for (size_t l = 0; l < size_t(L); ++l) {
      quad(top[j0][l], top[j0][l + 1], top[j1][l + 1], top[j1][l]);  // radial x tangential = +z
      quad(bottom[j0][l], bottom[j1][l], bottom[j1][l + 1], bottom[j0][l + 1]);
    }
    for (size_t k = 0; k < size_t(H); ++k) {
      quad(outer[j0][k], outer[j1][k], outer[j1][k + 1], outer[j0][k + 1]);  // tangential x z = out
      quad(hole[j0][k], hole[j0][k + 1], hole[j1][k + 1], hole[j1][k]);  // z x tangential = to axis
    }
  }
  validate_mesh(m, "holed-block");
  SeededRandom rng(o.seed);
  jitter_on_surface(m, freedom, o.jitter, 0.0, o.quality_floor, rng);
  validate_mesh(m, "holed-block");
  return g;
}

GeneratedMesh generate_jittered_surface(const Mesh& surface, const SurfaceJitterOptions& o) {
  if (surface.dim != 3) throw MeshError("jittered-surface: the input must be a surface in space");
  GeneratedMesh g;
  g.kind = "jittered-surface";
  Mesh& m = g.mesh;
  m.points = surface.points;
  m.elem_offsets = surface.elem_offsets;
  m.elem_nodes = surface.elem_nodes;
  validate_mesh(m, "jittered-surface");
  const TriangleBvh bvh = TriangleBvh::from_mesh(m);
  FeatureOptions fo;
  fo.feature_angle_deg = o.feature_angle_deg;
  const FeatureLines features(m, fo);
  std::vector<uint32_t> order(m.num_nodes());
  for (size_t i = 0; i < order.size(); ++i) order[i] = uint32_t(i);
  SeededRandom rng(o.seed);
  rng.shuffle(order);
  auto acceptable = [&](size_t i) {
    for (uint32_t j = m.node_elem_offsets[i]; j < m.node_elem_offsets[i + 1]; ++j)
      if (!(element_quality(m, m.node_elems[j], Metric::RadiusRatio) >= o.quality_floor))
        return false;
    return true;
  };
  for (uint32_t i : order) {
    if (features.kind(i) != FeatureNodeKind::Free || o.jitter <= 0) continue;
    if (m.node_elem_offsets[i + 1] == m.node_elem_offsets[i]) continue;
    Vec3 normal{};
    for (uint32_t j = m.node_elem_offsets[i]; j < m.node_elem_offsets[i + 1]; ++j)
      normal += newell_normal(m, m.node_elems[j]);
    normal = normalized(normal);
    const Vec3 t1 =
        normalized(cross(normal, std::fabs(normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0}));
    const Vec3 t2 = cross(normal, t1);
    const Vec3 start = m.points[i];
    double amplitude = o.jitter * node_mean_edge(m, i);
    bool kept = false;
    for (int attempt = 0; attempt < 3 && !kept; ++attempt, amplitude *= 0.5) {
      const Vec2 u = rng.in_unit_disc();
      m.points[i] =
          bvh.closest_point(start + (amplitude * u.x) * t1 + (amplitude * u.y) * t2).point;
      kept = acceptable(i);
    }
    if (!kept) m.points[i] = start;
  }
  validate_mesh(m, "jittered-surface");
  return g;
}

}  // namespace meshsmooth
