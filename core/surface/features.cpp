#include "core/surface/features.h"

#include <algorithm>
#include <cmath>

#include "core/quality/quality.h"

namespace ms {

Vec3 closest_point_on_segment(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

namespace {

struct EdgeUse {
  uint64_t key;  // (min << 32) | max
  uint32_t element;
};

}  // namespace

FeatureLines::FeatureLines(const Mesh& mesh, const FeatureOptions& options)
    : original_(mesh.points) {
  const size_t nn = mesh.num_nodes();
  std::vector<EdgeUse> uses;
  uses.reserve(mesh.elem_nodes.size());
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int i = 0; i < n; ++i) {
      const uint32_t a = v[i], b = v[(i + 1) % n];
      uses.push_back({(uint64_t(std::min(a, b)) << 32) | std::max(a, b), uint32_t(e)});
    }
  }
  std::sort(uses.begin(), uses.end(),
            [](const EdgeUse& s, const EdgeUse& t) { return s.key < t.key; });

  std::vector<Vec3> normals(mesh.num_elements());
  for (size_t e = 0; e < normals.size(); ++e) normals[e] = normalized(newell_normal(mesh, e));
  const double cos_feature = std::cos(options.feature_angle_deg * kPi / 180.0);
  std::vector<double> quality;  // with a quality floor only: 0 judges every edge
  if (options.min_quality > 0) {
    quality.resize(mesh.num_elements());
    for (size_t e = 0; e < quality.size(); ++e)
      quality[e] = element_quality(mesh, e, Metric::RadiusRatio);
  }
  auto judged = [&](uint32_t e) { return quality.empty() || quality[e] >= options.min_quality; };

  std::vector<std::vector<uint32_t>> line_neighbours(nn);
  std::vector<uint8_t> fixed_boundary(nn, 0);
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const uint32_t a = uint32_t(uses[i].key >> 32), b = uint32_t(uses[i].key & 0xffffffffu);
    bool feature = false;
    if (j - i == 1) {
      if (options.boundary_slides)
        feature = true;
      else
        fixed_boundary[a] = fixed_boundary[b] = 1;
    } else if (j - i == 2) {
      // Dihedral angle above the threshold <=> the normals' cosine below cos(threshold). A
      // degenerate element (zero normal) has cosine 0 with anything: its edges count as
      // features whenever the threshold is below 90 degrees, which keeps such nodes still.
      feature = options.feature_angle_deg < 180.0 && judged(uses[i].element) &&
                judged(uses[i + 1].element) &&
                dot(normals[uses[i].element], normals[uses[i + 1].element]) < cos_feature;
    }
    if (feature) {
      edges_.insert(edges_.end(), {a, b});
      line_neighbours[a].push_back(b);
      line_neighbours[b].push_back(a);
    }
    i = j;
  }

  kind_.assign(nn, FeatureNodeKind::Free);
  prev_.assign(nn, 0);
  next_.assign(nn, 0);
  const double cos_corner = std::cos(options.corner_angle_deg * kPi / 180.0);
  for (size_t i = 0; i < nn; ++i) {
    const std::vector<uint32_t>& nb = line_neighbours[i];
    if (fixed_boundary[i]) {
      kind_[i] = FeatureNodeKind::Fixed;
      continue;
    }
    if (nb.empty()) continue;
    bool corner = nb.size() != 2;
    if (!corner) {
      // Turning angle of the line at i: the angle between the incoming and outgoing directions.
      const Vec3 in = normalized(mesh.points[i] - mesh.points[nb[0]]);
      const Vec3 out = normalized(mesh.points[nb[1]] - mesh.points[i]);
      corner = dot(in, out) < cos_corner;
    }
    if (corner) {
      kind_[i] = FeatureNodeKind::Fixed;
      corners_++;
    } else {
      kind_[i] = FeatureNodeKind::Line;
      prev_[i] = nb[0];
      next_[i] = nb[1];
      line_nodes_++;
    }
  }
}

Vec3 FeatureLines::project(size_t node, Vec3 p) const {
  const Vec3 x = original_[node];
  const Vec3 a = closest_point_on_segment(p, original_[prev_[node]], x);
  const Vec3 b = closest_point_on_segment(p, x, original_[next_[node]]);
  return dot(a - p, a - p) <= dot(b - p, b - p) ? a : b;
}

}  // namespace ms
