// The unstructured gear plate with holes (Delaunay of graded boundary and interior samples), and
// the hard plate for the results tables.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_set>

#include "core/mesh/error.h"
#include "generate/delaunay.h"
#include "generate/distort.h"
#include "generate/generate.h"

namespace meshsmooth {
namespace {

uint64_t edge_key(uint32_t a, uint32_t b) {
  return (uint64_t(std::min(a, b)) << 32) | uint64_t(std::max(a, b));
}

// The plate: inside the gear curve r(t) = R + A tanh(s sin(N t)) / tanh(s) and outside the holes.
// tanh flattens the sine into teeth with steep flanks and concave roots, the re-entrant parts of
// the boundary where graded meshes are hardest to smooth.
struct GearPlate {
  int teeth;
  double R, A, s, tanh_s;
  std::vector<Circle> holes;  // the central hole, four bolt holes, then the pin holes
  size_t first_pin = 0;

  explicit GearPlate(const GearPlateOptions& o)
      : teeth(o.teeth),
        R(o.radius),
        A(o.tooth_height),
        s(o.tooth_sharpness),
        tanh_s(std::tanh(o.tooth_sharpness)) {
    holes.push_back({{0, 0}, 0.3 * R});
    for (int k = 0; k < 4; ++k) {
      const double t = 0.25 * kPi + 0.5 * kPi * k;
      holes.push_back({{0.62 * R * std::cos(t), 0.62 * R * std::sin(t)}, 0.1 * R});
    }
    first_pin = holes.size();
    for (int k = 0; k < o.pin_holes; ++k) {
      const double t = kPi * (2 * k + 1) / o.pin_holes;
      holes.push_back({{0.47 * R * std::cos(t), 0.47 * R * std::sin(t)}, o.pin_radius * R});
    }
  }
  double gear_radius(double t) const { return R + A * std::tanh(s * std::sin(teeth * t)) / tanh_s; }
  Vec2 gear_point(double t) const {
    const double r = gear_radius(t);
    return {r * std::cos(t), r * std::sin(t)};
  }
  double outer_radius() const { return R + A; }
  bool inside(Vec2 p) const {
    if (norm(p) >= gear_radius(std::atan2(p.y, p.x))) return false;
    for (const Circle& h : holes)
      if (norm(p - h.center) <= h.radius) return false;
    return true;
  }
  // Distance to the nearest place that is refined: a hole's circle or a tooth root (where
  // sin(N t) = -1, at radius R - A).
  double feature_distance(Vec2 p) const {
    double d = 1e300;
    for (const Circle& h : holes) d = std::min(d, std::fabs(norm(p - h.center) - h.radius));
    const double t = std::atan2(p.y, p.x);
    const double k = std::round((teeth * t + 0.5 * kPi) / (2 * kPi));
    const double root = (2 * kPi * k - 0.5 * kPi) / teeth;
    const Vec2 rp{(R - A) * std::cos(root), (R - A) * std::sin(root)};
    return std::min(d, norm(p - rp));
  }
};

// Target element size, relative to the coarsest: 1/grading at the features, rising linearly to 1
// at distance 0.35 R.
struct Sizing {
  const GearPlate* plate;
  double scale, grading;
  double operator()(Vec2 p) const {
    if (grading <= 1) return scale;
    const double g = 1.0 / grading;
    const double d = plate->feature_distance(p) / (0.35 * plate->R);
    return scale * std::min(1.0, g + (1 - g) * d);
  }
};

// Parameters t in [0, 2 pi) of samples along a closed curve spaced by the sizing: the curve is
// walked on a fine polyline, accumulating length / h, and cut into round(total) equal parts.
template <class Curve>
std::vector<double> sample_closed_curve(const Curve& point, const Sizing& h, size_t fine) {
  std::vector<double> cumulative(fine + 1, 0.0);
  Vec2 prev = point(0.0);
  for (size_t i = 1; i <= fine; ++i) {
    const double t = 2 * kPi * double(i) / double(fine);
    const Vec2 p = point(t);
    cumulative[i] = cumulative[i - 1] + norm(p - prev) / h(0.5 * (p + prev));
    prev = p;
  }
  const size_t n = std::max<size_t>(8, size_t(std::llround(cumulative[fine])));
  std::vector<double> ts(n);
  size_t i = 0;
  for (size_t k = 0; k < n; ++k) {
    const double target = cumulative[fine] * double(k) / double(n);
    while (i + 1 < fine && cumulative[i + 1] < target) ++i;
    const double w = cumulative[i + 1] - cumulative[i];
    const double f = w > 0 ? (target - cumulative[i]) / w : 0.0;
    ts[k] = 2 * kPi * (double(i) + f) / double(fine);
  }
  return ts;
}

// Buckets of boundary samples, for "is this point at least a margin away from the boundary".
class SampleGrid {
 public:
  SampleGrid(const std::vector<Vec2>& pts, const std::vector<double>& spacing, double extent,
             double cell)
      : pts_(pts), spacing_(spacing), lo_(-extent), cell_(cell) {
    dim_ = std::max(1, int(std::ceil(2 * extent / cell)));
    start_.assign(size_t(dim_) * size_t(dim_) + 1, 0);
    for (Vec2 p : pts) start_[bucket(p) + 1]++;
    for (size_t b = 0; b + 1 < start_.size(); ++b) start_[b + 1] += start_[b];
    items_.resize(pts.size());
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    for (size_t i = 0; i < pts.size(); ++i) items_[fill[bucket(pts[i])]++] = uint32_t(i);
  }
  // True when no sample b lies closer than margin * max(h, spacing of b).
  bool clear_of(Vec2 p, double h, double max_spacing, double margin) const {
    const double r = margin * std::max(h, max_spacing);
    const int x0 = clampi(int(std::floor((p.x - r - lo_) / cell_)));
    const int x1 = clampi(int(std::floor((p.x + r - lo_) / cell_)));
    const int y0 = clampi(int(std::floor((p.y - r - lo_) / cell_)));
    const int y1 = clampi(int(std::floor((p.y + r - lo_) / cell_)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const size_t b = size_t(y) * size_t(dim_) + size_t(x);
        for (uint32_t k = start_[b]; k < start_[b + 1]; ++k) {
          const uint32_t i = items_[k];
          if (norm(p - pts_[i]) < margin * std::max(h, spacing_[i])) return false;
        }
      }
    return true;
  }

 private:
  const std::vector<Vec2>& pts_;
  const std::vector<double>& spacing_;
  double lo_, cell_;
  int dim_;
  std::vector<uint32_t> start_, items_;
  int clampi(int v) const { return std::max(0, std::min(dim_ - 1, v)); }
  size_t bucket(Vec2 p) const {
    return size_t(clampi(int((p.y - lo_) / cell_))) * size_t(dim_) +
           size_t(clampi(int((p.x - lo_) / cell_)));
  }
};

// Interior samples keep this multiple of the local size away from every boundary sample: then a
// point is at least sqrt(0.8^2 - 0.5^2) h = 0.62 h from any boundary segment of length h, outside
// its diametral circle, so the segment is a Delaunay edge.
constexpr double kMargin = 0.8;

struct BoundaryCurves {
  std::vector<std::vector<double>> params;  // curve 0: the gear; curve 1 + k: hole k
};

Vec2 curve_point(const GearPlate& plate, size_t curve, double t) {
  if (curve == 0) return plate.gear_point(t);
  const Circle& c = plate.holes[curve - 1];
  return {c.center.x + c.radius * std::cos(t), c.center.y + c.radius * std::sin(t)};
}

BoundaryCurves sample_boundary(const GearPlate& plate, const Sizing& h, double pin_refinement) {
  BoundaryCurves b;
  Sizing pin = h;
  pin.scale /= pin_refinement;
  const double min_h = h.scale / std::max(1.0, h.grading);
  const double gear_length = 2 * kPi * plate.R + 4.0 * plate.teeth * plate.A;
  const size_t fine = std::max<size_t>(4096, size_t(4 * gear_length / min_h));
  b.params.push_back(sample_closed_curve([&](double t) { return plate.gear_point(t); }, h, fine));
  for (size_t k = 0; k < plate.holes.size(); ++k) {
    const bool is_pin = k >= plate.first_pin;
    const double spacing = is_pin ? min_h / pin_refinement : min_h;
    b.params.push_back(sample_closed_curve(
        [&](double t) { return curve_point(plate, k + 1, t); }, is_pin ? pin : h,
        std::max<size_t>(1024, size_t(4 * 2 * kPi * plate.holes[k].radius / spacing))));
  }
  return b;
}

struct PointSet {
  std::vector<Vec2> points;  // boundary samples first, then interior points
  size_t boundary_count = 0;
};

PointSet place_points(const GearPlate& plate, const Sizing& h, const BoundaryCurves& curves,
                      double jitter, SeededRandom& rng) {
  PointSet ps;
  std::vector<double> spacing;
  double max_spacing = 0;
  for (size_t c = 0; c < curves.params.size(); ++c) {
    const std::vector<double>& ts = curves.params[c];
    for (size_t k = 0; k < ts.size(); ++k) {
      const Vec2 p = curve_point(plate, c, ts[k]);
      const Vec2 q = curve_point(plate, c, ts[(k + 1) % ts.size()]);
      const Vec2 r = curve_point(plate, c, ts[(k + ts.size() - 1) % ts.size()]);
      ps.points.push_back(p);
      spacing.push_back(std::max(norm(q - p), norm(p - r)));
      max_spacing = std::max(max_spacing, spacing.back());
    }
  }
  ps.boundary_count = ps.points.size();
  const double extent = plate.outer_radius() * 1.001;
  const double min_h = h.scale / std::max(1.0, h.grading);
  // Buckets as large as the widest query, so a query visits at most 3 x 3 of them.
  const SampleGrid grid(ps.points, spacing, extent,
                        std::max(2 * extent / 2048, kMargin * std::max(max_spacing, h.scale)));
  // A base grid of cells of the coarsest size, each refined as a quadtree until a cell is no
  // larger than the sizing at its centre; one jittered point per leaf.
  const int base = std::max(1, int(std::ceil(2 * extent / h.scale)));
  const double s0 = 2 * extent / base;
  std::vector<std::pair<Vec2, double>> stack;
  for (int j = 0; j < base; ++j)
    for (int i = 0; i < base; ++i) {
      stack.push_back({{-extent + (i + 0.5) * s0, -extent + (j + 0.5) * s0}, s0});
      while (!stack.empty()) {
        const auto [c, s] = stack.back();
        stack.pop_back();
        if (s > 1.0001 * h(c) && s > 0.5 * min_h) {
          const double q = 0.25 * s;
          stack.push_back({{c.x - q, c.y - q}, 0.5 * s});
          stack.push_back({{c.x + q, c.y - q}, 0.5 * s});
          stack.push_back({{c.x - q, c.y + q}, 0.5 * s});
          stack.push_back({{c.x + q, c.y + q}, 0.5 * s});
          continue;
        }
        const Vec2 p = c + (0.5 * jitter * s) * rng.in_unit_disc();
        if (plate.inside(p) && grid.clear_of(p, h(p), max_spacing, kMargin)) ps.points.push_back(p);
      }
    }
  return ps;
}

}  // namespace

GeneratedMesh generate_plate_unstructured(const GearPlateOptions& o) {
  if (o.target_elements < 100 || o.target_elements > 50'000'000)
    throw MeshError("plate-unstructured: target elements must be in [100, 5e7]");
  if (o.teeth < 3 || o.teeth > 64 || o.tooth_height <= 0 || o.tooth_height > 0.2 * o.radius ||
      o.radius <= 0 || o.tooth_sharpness <= 0)
    throw MeshError("plate-unstructured: teeth in [3, 64], 0 < tooth height <= 0.2 radius");
  if (o.grading < 1 || o.grading > 100)
    throw MeshError("plate-unstructured: grading must be in [1, 100]");
  if (o.pin_holes < 0 || o.pin_holes > 64 || o.pin_radius <= 0 || o.pin_radius > 0.05 ||
      o.pin_refinement < 1 || o.pin_refinement > 64)
    throw MeshError(
        "plate-unstructured: pin holes in [0, 64], pin radius in (0, 0.05], "
        "pin refinement in [1, 64]");
  if (o.point_jitter < 0 || o.point_jitter > 0.8 || o.distortion < 0 || o.distortion >= 1)
    throw MeshError("plate-unstructured: point jitter in [0, 0.8], distortion in [0, 1)");
  const GearPlate plate(o);
  // Triangles of a triangulation with B boundary nodes, I interior nodes and H holes number
  // 2 I + B - 2 + 2 H; calibrate the size scale on that count (two passes of point placement,
  // which is cheap next to the triangulation).
  double area = kPi * plate.R * plate.R;
  for (const Circle& c : plate.holes) area -= kPi * c.radius * c.radius;
  Sizing h{&plate, std::sqrt(2.0 * area / double(o.target_elements)), o.grading};
  BoundaryCurves curves;
  PointSet ps;
  for (int pass = 0; pass < 3; ++pass) {
    curves = sample_boundary(plate, h, o.pin_refinement);
    SeededRandom rng(o.seed);
    ps = place_points(plate, h, curves, o.point_jitter, rng);
    const double count =
        2.0 * double(ps.points.size() - ps.boundary_count) + double(ps.boundary_count);
    if (pass < 2) h.scale *= std::sqrt(count / double(o.target_elements));
  }
  // Boundary segments: consecutive samples of each curve.
  std::vector<std::pair<uint32_t, uint32_t>> segments;
  {
    uint32_t base = 0;
    for (const auto& ts : curves.params) {
      for (size_t k = 0; k < ts.size(); ++k)
        segments.push_back({base + uint32_t(k), base + uint32_t((k + 1) % ts.size())});
      base += uint32_t(ts.size());
    }
  }
  const DelaunayTriangulation dt = delaunay_triangulate(ps.points);
  std::unordered_set<uint64_t> edges, constrained;
  edges.reserve(dt.triangles.size() * 3);
  for (const auto& t : dt.triangles)
    for (int i = 0; i < 3; ++i) edges.insert(edge_key(t[size_t(i)], t[size_t((i + 1) % 3)]));
  for (const auto& [a, b] : segments) {
    if (!edges.count(edge_key(a, b)))
      throw std::logic_error("plate-unstructured: boundary segment (" + std::to_string(a) + ", " +
                             std::to_string(b) + ") is not a Delaunay edge");
    constrained.insert(edge_key(a, b));
  }
  // Regions of triangles connected without crossing a boundary segment lie wholly inside or
  // outside the plate: classify each by the centroid of its largest triangle.
  const size_t nt = dt.triangles.size();
  std::vector<int32_t> region(nt, -1);
  std::vector<uint8_t> region_inside;
  std::vector<size_t> queue;
  for (size_t seed = 0; seed < nt; ++seed) {
    if (region[seed] >= 0) continue;
    const int32_t r = int32_t(region_inside.size());
    region[seed] = r;
    queue.assign(1, seed);
    size_t largest = seed;
    double largest_area = -1;
    for (size_t k = 0; k < queue.size(); ++k) {
      const size_t t = queue[k];
      const auto& v = dt.triangles[t];
      const Vec2 a = ps.points[v[0]], b = ps.points[v[1]], c = ps.points[v[2]];
      const double ar = cross(b - a, c - a);
      if (ar > largest_area) largest_area = ar, largest = t;
      for (int i = 0; i < 3; ++i) {
        const int32_t nb = dt.neighbors[t][size_t(i)];
        if (nb < 0 || region[size_t(nb)] >= 0) continue;
        if (constrained.count(edge_key(v[size_t((i + 1) % 3)], v[size_t((i + 2) % 3)]))) continue;
        region[size_t(nb)] = r;
        queue.push_back(size_t(nb));
      }
    }
    const auto& v = dt.triangles[largest];
    const Vec2 centroid = (1.0 / 3.0) * (ps.points[v[0]] + ps.points[v[1]] + ps.points[v[2]]);
    region_inside.push_back(plate.inside(centroid) ? 1 : 0);
  }
  // Keep the plate's triangles and the nodes they use (renumbered in input order).
  Mesh mesh;
  std::vector<uint32_t> id(ps.points.size(), UINT32_MAX);
  for (size_t t = 0; t < nt; ++t) {
    if (!region_inside[size_t(region[t])]) continue;
    uint32_t tri[3];
    for (int i = 0; i < 3; ++i) {
      const uint32_t v = dt.triangles[t][size_t(i)];
      if (id[v] == UINT32_MAX) {
        id[v] = uint32_t(mesh.points.size());
        mesh.points.push_back({ps.points[v].x, ps.points[v].y, 0.0});
      }
      tri[i] = id[v];
    }
    mesh.add_element(tri, 3);
  }
  GeneratedMesh g;
  g.mesh = std::move(mesh);
  g.kind = "plate-unstructured";
  g.holes = plate.holes;
  validate_mesh(g.mesh, g.kind);
  SeededRandom rng(o.seed ^ 0x9e3779b97f4a7c15ull);
  jitter_free_nodes(g.mesh, o.distortion, 0.02, rng);
  return g;
}

GeneratedMesh generate_hard_plate(uint64_t seed) {
  GearPlateOptions o;
  o.seed = seed;
  o.target_elements = 14000;
  o.grading = 3;
  o.pin_holes = 6;
  o.pin_radius = 0.015;
  o.pin_refinement = 32;
  GeneratedMesh g = generate_plate_unstructured(o);
  g.kind = "hard-plate";
  SeededRandom rng(seed ^ 0x5851f42d4c957f2dull);
  DistortOptions d;
  d.target_mean = 0.77;
  d.min_quality = 0.02;
  distort_to_mean_quality(g.mesh, d, rng);
  plant_bad_elements(g.mesh, 0.002, 3, rng);
  return g;
}

}  // namespace meshsmooth
