#include "generate/distort.h"

#include <algorithm>
#include <cmath>

#include "core/quality/quality.h"

namespace meshsmooth {
namespace {

double quality(const Mesh& mesh, size_t e) {
  return element_quality(mesh, e, Metric::Auto);
}

std::vector<uint32_t> free_nodes(const Mesh& mesh) {
  std::vector<uint32_t> nodes;
  for (size_t i = 0; i < mesh.num_nodes(); ++i)
    if (!mesh.boundary[i] && !mesh.pinned[i] &&
        mesh.node_elem_offsets[i + 1] > mesh.node_elem_offsets[i])
      nodes.push_back(uint32_t(i));
  return nodes;
}

// Elements around node i, as a [begin, end) range of the node->element CSR.
struct Ring {
  const uint32_t* begin;
  const uint32_t* end;
};
Ring ring(const Mesh& mesh, size_t i) {
  return {mesh.node_elems.data() + mesh.node_elem_offsets[i],
          mesh.node_elems.data() + mesh.node_elem_offsets[i + 1]};
}

double ring_min_quality(const Mesh& mesh, Ring r) {
  double q = 2.0;
  for (const uint32_t* e = r.begin; e != r.end; ++e) q = std::min(q, quality(mesh, *e));
  return q;
}

}  // namespace

std::vector<double> node_local_size(const Mesh& mesh) {
  std::vector<double> sum(mesh.num_nodes(), 0.0);
  std::vector<uint32_t> count(mesh.num_nodes(), 0);
  for (size_t e = 0; e < mesh.num_elements(); ++e) {
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    for (int k = 0; k < n; ++k) {
      const uint32_t a = v[k], b = v[(k + 1) % n];
      const double l = norm(mesh.points[b] - mesh.points[a]);
      sum[a] += l;
      sum[b] += l;
      count[a]++;
      count[b]++;
    }
  }
  for (size_t i = 0; i < sum.size(); ++i) sum[i] = count[i] ? sum[i] / count[i] : 0.0;
  return sum;
}

void jitter_free_nodes(Mesh& mesh, double amplitude, double min_quality, SeededRandom& rng,
                       int tries) {
  if (amplitude <= 0) return;
  const std::vector<double> size = node_local_size(mesh);
  // Index order, not a shuffled one: each node's offset is independent of the order, and walking
  // the arrays in order is several times faster on a million-node mesh than random access.
  for (uint32_t i : free_nodes(mesh)) {
    const Vec3 old = mesh.points[i];
    double radius = amplitude * size[i];
    for (int t = 0; t < tries; ++t, radius *= 0.5) {
      const Vec2 d = radius * rng.in_unit_disc();
      mesh.points[i] = {old.x + d.x, old.y + d.y, old.z};
      if (ring_min_quality(mesh, ring(mesh, i)) >= min_quality) break;
      mesh.points[i] = old;
    }
  }
}

double distort_to_mean_quality(Mesh& mesh, const DistortOptions& options, SeededRandom& rng) {
  const size_t ne = mesh.num_elements();
  std::vector<double> q(ne);
  double total = 0;
  for (size_t e = 0; e < ne; ++e) total += (q[e] = quality(mesh, e));
  const double target_total = options.target_mean * double(ne);
  const std::vector<double> size = node_local_size(mesh);
  std::vector<uint32_t> order = free_nodes(mesh);
  std::vector<double> trial;
  for (int sweep = 0; sweep < options.max_sweeps && total > target_total; ++sweep) {
    rng.shuffle(order);
    for (uint32_t i : order) {
      if (total <= target_total) break;
      const Ring r = ring(mesh, i);
      const Vec3 old = mesh.points[i];
      const Vec2 d = options.step * size[i] * rng.in_unit_disc();
      mesh.points[i] = {old.x + d.x, old.y + d.y, old.z};
      trial.clear();
      double before = 0, after = 0;
      bool ok = true;
      for (const uint32_t* e = r.begin; e != r.end && ok; ++e) {
        const double qe = quality(mesh, *e);
        ok = qe >= options.min_quality;
        trial.push_back(qe);
        before += q[*e];
        after += qe;
      }
      if (!ok || after >= before) {
        mesh.points[i] = old;
        continue;
      }
      size_t k = 0;
      for (const uint32_t* e = r.begin; e != r.end; ++e) q[*e] = trial[k++];
      total += after - before;
    }
  }
  return ne ? total / double(ne) : 0.0;
}

int plant_bad_elements(Mesh& mesh, double target_quality, int count, SeededRandom& rng) {
  std::vector<uint32_t> order = free_nodes(mesh);
  rng.shuffle(order);
  int planted = 0;
  for (uint32_t i : order) {
    if (planted >= count) break;
    const Ring r = ring(mesh, i);
    const size_t degree = size_t(r.end - r.begin);
    const uint32_t e = r.begin[rng.below(degree)];
    // The corners before and after node i in element e: moving i onto the line through them makes
    // e degenerate (zero area for a triangle, a straight corner for a polygon).
    const uint32_t* v = mesh.element(e);
    const int n = mesh.element_size(e);
    int k = 0;
    while (v[k] != i) ++k;
    const Vec2 a = xy(mesh.points[v[(k + n - 1) % n]]), b = xy(mesh.points[v[(k + 1) % n]]);
    const Vec3 old = mesh.points[i];
    const Vec2 p = xy(old), ab = b - a;
    const Vec2 foot = a + (dot(p - a, ab) / dot(ab, ab)) * ab;
    auto place = [&](double t) {
      const Vec2 x = p + t * (foot - p);
      mesh.points[i] = {x.x, x.y, old.z};
    };
    // Bisection for quality(e) == target along p -> foot (quality falls towards the foot).
    double lo = 0, hi = 1;
    if (quality(mesh, e) <= target_quality) continue;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      place(mid);
      (quality(mesh, e) > target_quality ? lo : hi) = mid;
    }
    place(lo);
    const double qe = quality(mesh, e);
    bool ok = std::fabs(qe - target_quality) <= 0.1 * target_quality;
    for (const uint32_t* f = r.begin; f != r.end && ok; ++f)
      if (*f != e) ok = quality(mesh, *f) > target_quality;
    if (ok)
      ++planted;
    else
      mesh.points[i] = old;
  }
  return planted;
}

double tangle_free_nodes(Mesh& mesh, double inverted_fraction, SeededRandom& rng) {
  const std::vector<double> size = node_local_size(mesh);
  const std::vector<uint32_t> nodes = free_nodes(mesh);
  const std::vector<Vec3> original = mesh.points;
  const size_t ne = mesh.num_elements();
  double fraction = 0;
  for (double amplitude = 0.3; amplitude < 20; amplitude *= 1.25) {
    mesh.points = original;
    for (uint32_t i : nodes) {
      const Vec2 d = amplitude * size[i] * rng.in_unit_disc();
      mesh.points[i].x += d.x;
      mesh.points[i].y += d.y;
    }
    size_t inverted = 0;
    for (size_t e = 0; e < ne; ++e) inverted += signed_area2(mesh, e) <= 0 ? 1 : 0;
    fraction = ne ? double(inverted) / double(ne) : 0.0;
    if (fraction >= inverted_fraction) break;
  }
  return fraction;
}

}  // namespace meshsmooth
