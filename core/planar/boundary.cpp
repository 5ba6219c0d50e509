#include "core/planar/boundary.h"

#include <algorithm>
#include <cmath>

namespace ms {

namespace {
Vec2 closest_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 d = b - a;
  double len2 = dot(d, d);
  if (!(len2 > 0)) return a;
  double t = std::clamp(dot(p - a, d) / len2, 0.0, 1.0);
  return a + t * d;
}
}  // namespace

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  return norm(p - closest_on_segment(p, a, b));
}

BoundarySlide::BoundarySlide(const Mesh& mesh, double corner_angle_deg) {
  const size_t nn = mesh.num_nodes();
  prev_.assign(nn, kNone);
  next_.assign(nn, kNone);
  original_.resize(nn);
  for (size_t i = 0; i < nn; ++i) original_[i] = xy(mesh.points[i]);
  // Count boundary edge ends: a node where two boundary loops touch has two incoming edges and
  // cannot be given one pair of segments, so it is treated as a corner.
  std::vector<uint8_t> in_count(nn, 0), out_count(nn, 0);
  std::vector<uint32_t> in_from(nn, kNone), out_to(nn, kNone);
  for (size_t j = 0; j + 1 < mesh.boundary_edges.size(); j += 2) {
    uint32_t a = mesh.boundary_edges[j], b = mesh.boundary_edges[j + 1];
    out_count[a]++;
    out_to[a] = b;
    in_count[b]++;
    in_from[b] = a;
  }
  const double threshold = corner_angle_deg * kPi / 180.0;
  for (size_t i = 0; i < nn; ++i) {
    if (!mesh.boundary[i]) continue;
    if (in_count[i] != 1 || out_count[i] != 1) {
      corners_++;
      continue;
    }
    Vec2 d_in = original_[i] - original_[in_from[i]];
    Vec2 d_out = original_[out_to[i]] - original_[i];
    double turn = std::fabs(std::atan2(cross(d_in, d_out), dot(d_in, d_out)));
    if (turn > threshold) {
      corners_++;
      continue;
    }
    prev_[i] = in_from[i];
    next_[i] = out_to[i];
    sliding_++;
  }
}

Vec2 BoundarySlide::project(size_t node, Vec2 p) const {
  const Vec2 o = original_[node];
  Vec2 a = closest_on_segment(p, original_[prev_[node]], o);
  Vec2 b = closest_on_segment(p, o, original_[next_[node]]);
  return dot(p - a, p - a) <= dot(p - b, p - b) ? a : b;
}

}  // namespace ms
