#include "core/planar/boundary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/mesh/error.h"

namespace meshsmooth {

namespace {
Vec2 closest_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 d = b - a;
  double len2 = dot(d, d);
  if (!(len2 > 0)) return a;
  double t = std::clamp(dot(p - a, d) / len2, 0.0, 1.0);
  return a + t * d;
}
}  // namespace

bool is_straight(Vec2 a, Vec2 o, Vec2 b) {
  const Vec2 chord = b - a;
  const double length = norm(chord);
  if (!(length > 0) || dot(o - a, chord) <= 0 || dot(b - o, chord) <= 0) return false;
  // Off the chord by at most 1e-9 of its length, or by what rounding the coordinates allows
  // (a straight side at map coordinates is straight only to a few units in their last place).
  const double size = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(o.x), std::fabs(o.y),
                                std::fabs(b.x), std::fabs(b.y)});
  const double off = std::fabs(cross(chord, o - a)) / length;
  return off <= 1e-9 * length + 8 * std::numeric_limits<double>::epsilon() * size;
}

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  return norm(p - closest_on_segment(p, a, b));
}

BoundarySlide::BoundarySlide(const Mesh& mesh, double corner_angle_deg, bool boundary_slides,
                             const std::vector<uint32_t>& curve_edges) {
  const size_t nn = mesh.num_nodes();
  prev_.assign(nn, kNone);
  next_.assign(nn, kNone);
  original_.resize(nn);
  for (size_t i = 0; i < nn; ++i) original_[i] = xy(mesh.points[i]);
  const double threshold = corner_angle_deg * kPi / 180.0;
  // Slides between `from` and `to` when the polyline turns there by at most the corner angle
  // and, when `exact`, does not turn at all: a boundary node that left a bend would cut it off
  // the domain (or add to it), so only straight runs keep the domain's shape and area.
  auto slide_if_straight = [&](size_t i, uint32_t from, uint32_t to, bool exact) {
    const Vec2 d_in = original_[i] - original_[from];
    const Vec2 d_out = original_[to] - original_[i];
    if (std::fabs(std::atan2(cross(d_in, d_out), dot(d_in, d_out))) > threshold) return;
    if (exact && !is_straight(original_[from], original_[i], original_[to])) return;
    prev_[i] = from;
    next_[i] = to;
  };
  if (boundary_slides) {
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
    for (size_t i = 0; i < nn; ++i)
      if (mesh.boundary[i] && in_count[i] == 1 && out_count[i] == 1)
        slide_if_straight(i, in_from[i], out_to[i], true);
  }
  if (!curve_edges.empty()) {
    std::vector<std::pair<uint32_t, uint32_t>> edges;
    for (size_t j = 0; j + 1 < curve_edges.size(); j += 2) {
      const uint32_t a = curve_edges[j], b = curve_edges[j + 1];
      if (a >= nn || b >= nn)
        throw MeshError("slide curve: node " + std::to_string(std::max(a, b)) +
                        " out of range (mesh has " + std::to_string(nn) + " nodes)");
      if (a != b) edges.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    // Each curve node's neighbours along the curves: two for a node inside a curve.
    on_curve_.assign(nn, 0);
    std::vector<uint32_t> first(nn, kNone), second(nn, kNone);
    for (const auto& [a, b] : edges)
      for (const auto& [u, v] : {std::make_pair(a, b), std::make_pair(b, a)}) {
        (on_curve_[u] == 0 ? first : second)[u] = v;
        on_curve_[u] = uint8_t(std::min(on_curve_[u] + 1, 3));
      }
    for (size_t i = 0; i < nn; ++i) {
      if (!on_curve_[i]) continue;
      prev_[i] = next_[i] = kNone;  // the curve decides, not the boundary
      if (on_curve_[i] == 2) slide_if_straight(i, first[i], second[i], false);
    }
  }
  for (size_t i = 0; i < nn; ++i) {
    if (prev_[i] != kNone)
      sliding_++;
    else if ((boundary_slides && mesh.boundary[i]) || on_curve(i))
      corners_++;
  }
}

Vec2 BoundarySlide::project(size_t node, Vec2 p) const {
  const Vec2 o = original_[node];
  Vec2 a = closest_on_segment(p, original_[prev_[node]], o);
  Vec2 b = closest_on_segment(p, o, original_[next_[node]]);
  return dot(p - a, p - a) <= dot(p - b, p - b) ? a : b;
}

}  // namespace meshsmooth
