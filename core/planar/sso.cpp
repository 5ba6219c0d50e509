#include "core/planar/sso.h"

#include <algorithm>
#include <cmath>

#include "core/detail/corner_scratch.h"
#include "core/planar/detail/sso_element_pass.h"
#include "core/quality/stats.h"

namespace meshsmooth {

Vec2 vertex_centroid(const Vec2* p, int n) {
  Vec2 c{};
  for (int i = 0; i < n; ++i) c += p[i];
  return (1.0 / n) * c;
}

double polygon_mean_edge_length(const Vec2* p, int n) {
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += norm(p[(i + 1) % n] - p[i]);
  return sum / n;
}

bool polygon_is_valid(const Vec2* p, int n) {
  if (n == 3)  // the loop below unrolled (no modulo): same products, same result
    return cross(p[1] - p[0], p[2] - p[0]) > 0 && cross(p[2] - p[1], p[0] - p[1]) > 0 &&
           cross(p[0] - p[2], p[1] - p[2]) > 0;
  for (int k = 0; k < n; ++k) {
    Vec2 e1 = p[(k + 1) % n] - p[k];
    Vec2 e2 = p[(k + n - 1) % n] - p[k];
    if (!(cross(e1, e2) > 0)) return false;
  }
  return true;
}

Vec2 stretch_direction(const Vec2* p, int n, int i) {
  // In a counter-clockwise polygon p_i lies to the left of the directed segment p_{i+1} -> p_{i-1},
  // and rot90ccw turns that direction to the left: towards p_i (for a triangle: away from the
  // opposite edge, as in Figure 1; for n >= 4 away from the diagonal, Figure 4).
  Vec2 d = rot90ccw(p[(i + n - 1) % n] - p[(i + 1) % n]);
  double len = norm(d);
  return len > 0 ? (1.0 / len) * d : Vec2{};
}

SsoFactors sso_deform(const Vec2* p, int n, Metric metric, Metric lambda_metric, double sigma,
                      Vec2* shrunk, Vec2* stretched) {
  SsoFactors f;
  f.q_before = polygon_quality(metric, p, n);
  const double q_drive =
      lambda_metric == metric ? f.q_before : polygon_quality(lambda_metric, p, n);
  const double l_mean = polygon_mean_edge_length(p, n);
  if (!(l_mean > 0)) {
    for (int i = 0; i < n; ++i) shrunk[i] = p[i];
    if (stretched)
      for (int i = 0; i < n; ++i) stretched[i] = p[i];
    f.q_after = f.q_before;
    return f;
  }
  // Eq. 4: the stretch shrinks to nothing as the element approaches the regular shape (q = 1).
  f.lambda = sigma * (1.0 - q_drive) * l_mean;

  CornerScratch local;
  Vec2* sp = stretched ? stretched : static_cast<Vec2*>(local);
  for (int i = 0; i < n; ++i) sp[i] = p[i] + f.lambda * stretch_direction(p, n, i);  // eq. 3, 6

  // Eq. 5: shrink about the original centroid c so the mean edge length (equivalently, the
  // perimeter) is that of the input; c' is the stretched polygon's centroid.
  const Vec2 c = vertex_centroid(p, n);
  const Vec2 c_stretched = vertex_centroid(sp, n);
  const double l_stretched = polygon_mean_edge_length(sp, n);
  f.k = l_stretched > 0 ? l_mean / l_stretched : 1.0;
  for (int i = 0; i < n; ++i) shrunk[i] = c + f.k * (sp[i] - c_stretched);
  f.q_after = polygon_quality(metric, shrunk, n);
  return f;
}

ElementDeformation deform_element(const std::vector<Vec2>& corners, Metric metric, double sigma,
                                  Metric lambda_metric) {
  ElementDeformation d;
  const int n = int(corners.size());
  d.corners = corners;
  d.directions.resize(n);
  d.stretched.resize(n);
  d.shrunk.resize(n);
  if (n < kMinElementSize || n > kMaxElementSize) return d;
  for (int i = 0; i < n; ++i) d.directions[i] = stretch_direction(corners.data(), n, i);
  d.factors = sso_deform(corners.data(), n, metric, lambda_metric, sigma, d.shrunk.data(),
                         d.stretched.data());
  d.centroid_before = vertex_centroid(corners.data(), n);
  d.centroid_stretched = vertex_centroid(d.stretched.data(), n);
  return d;
}

const char* weight_mode_name(WeightMode w) {
  switch (w) {
    case WeightMode::QualityGain:
      return "quality-gain";
    case WeightMode::Equal:
      return "equal";
    case WeightMode::OneMinusQ:
      return "one-minus-q";
  }
  return "?";
}

std::vector<uint32_t> incidence_corner_slots(const Mesh& mesh) {
  std::vector<uint32_t> slots(mesh.node_elems.size());
  for (size_t i = 0; i + 1 < mesh.node_elem_offsets.size(); ++i) {
    for (uint32_t j = mesh.node_elem_offsets[i]; j < mesh.node_elem_offsets[i + 1]; ++j) {
      const uint32_t e = mesh.node_elems[j];
      const uint32_t* v = mesh.element(e);
      const int n = mesh.element_size(e);
      int local = 0;
      while (local < n && v[local] != i) ++local;
      slots[j] = mesh.elem_offsets[e] + uint32_t(local);
    }
  }
  return slots;
}

void sso_deform_elements(const Mesh& mesh, const SsoCycleParams& params, SsoCycleBuffers& buffers) {
  const long ne = long(mesh.num_elements());
  buffers.corners.resize(mesh.elem_nodes.size());
  // Unit weights need no weight array (8 bytes per corner less).
  buffers.corner_weight.resize(detail::unit_weights(params) ? 0 : mesh.elem_nodes.size());
  const detail::ElementPass pass(mesh, params, nullptr);
  Vec2* corners = buffers.corners.data();
  double* weights = buffers.corner_weight.data();
  auto place = [corners](uint32_t c) { return corners + c; };
  auto weight_place = [weights](uint32_t c) { return weights + c; };
  constexpr size_t kRun = 1024;
  const long runs = long((size_t(ne) + kRun - 1) / kRun);
#pragma omp parallel for schedule(static) if (ne >= kParallelMinItems)
  for (long r = 0; r < runs; ++r)
    pass.deform(size_t(r) * kRun, std::min(size_t(r + 1) * kRun, size_t(ne)), place, weight_place,
                nullptr, [](size_t, double) {});
}

size_t sso_check_positions(const Mesh& mesh, Metric metric, const std::vector<Vec2>* positions,
                           std::vector<uint8_t>& valid, MeanMin& summary) {
  const long ne = long(mesh.num_elements());
  valid.resize(size_t(ne));
  SsoCycleParams params;
  params.metric = metric;
  const detail::ElementPass pass(mesh, params, positions ? positions->data() : nullptr);
  // Chunks of kQualitySumChunk elements, each summed in element order, the chunks in order:
  // mean_and_min's bits without a quality array.
  std::vector<QualityChunk> chunks((size_t(ne) + kQualitySumChunk - 1) / kQualitySumChunk);
  const long nchunks = long(chunks.size());
  size_t invalid = 0;  // an integer sum: the same for any thread count
#pragma omp parallel for schedule(static) reduction(+ : invalid) if (ne >= kParallelMinItems)
  for (long c = 0; c < nchunks; ++c) {
    QualityChunk& chunk = chunks[size_t(c)];
    invalid += pass.check(size_t(c) * kQualitySumChunk,
                          std::min(size_t(c + 1) * kQualitySumChunk, size_t(ne)), valid.data(),
                          [&chunk](size_t, double q) { chunk.add(q); });
  }
  combine_quality_chunks(chunks, size_t(ne), &summary.mean, &summary.min);
  return invalid;
}

void sso_gather_nodes(const Mesh& mesh, const std::vector<uint32_t>& slots,
                      const SsoCycleParams& params, const std::vector<uint8_t>& movable,
                      const SsoCycleBuffers& buffers, std::vector<Vec2>& out) {
  const long nn = long(mesh.num_nodes());
  out.resize(size_t(nn));
  const bool unit = detail::unit_weights(params);
  auto copy = [&](uint32_t j) { return buffers.corners[slots[j]]; };
  auto weight = [&](uint32_t j) { return buffers.corner_weight[slots[j]]; };
  // Stage 2 (step 3, eq. 7): each node gathers its copies in CSR order (deterministic).
#pragma omp parallel for schedule(static) if (nn >= kParallelMinItems)
  for (long i = 0; i < nn; ++i) {
    const uint32_t begin = mesh.node_elem_offsets[size_t(i)];
    const uint32_t end = mesh.node_elem_offsets[size_t(i) + 1];
    out[size_t(i)] = movable[size_t(i)] && begin < end
                         ? detail::node_mean(begin, end, unit, copy, weight)
                         : xy(mesh.points[size_t(i)]);
  }
}

void sso_cycle_positions(const Mesh& mesh, const std::vector<uint32_t>& slots,
                         const SsoCycleParams& params, const std::vector<uint8_t>& movable,
                         SsoCycleBuffers& buffers, std::vector<Vec2>& out) {
  sso_deform_elements(mesh, params, buffers);
  sso_gather_nodes(mesh, slots, params, movable, buffers, out);
}

bool operator==(const SsoCycleParams& a, const SsoCycleParams& b) {
  return a.metric == b.metric && a.lambda_metric == b.lambda_metric && a.stretch == b.stretch &&
         a.weights == b.weights && a.eta == b.eta && a.gain_floor == b.gain_floor;
}

}  // namespace meshsmooth
