#include "core/sso.h"

#include <algorithm>
#include <cmath>

#include "core/corner_scratch.h"
#include "core/stats.h"
#include "core/sso_triangle.h"
#include "core/triangle_lanes.h"

namespace ms {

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
  const double q_drive = lambda_metric == metric ? f.q_before : polygon_quality(lambda_metric, p, n);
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
    case WeightMode::QualityGain: return "quality-gain";
    case WeightMode::Equal: return "equal";
    case WeightMode::OneMinusQ: return "one-minus-q";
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

namespace {

bool radius_ratio_metric(Metric m) { return m == Metric::Auto || m == Metric::RadiusRatio; }

bool unit_weights(const SsoCycleParams& params) {
  return params.weights == WeightMode::Equal && params.gain_floor <= 1.0;
}

// Stage 1 (Algorithm 1, step 2), optionally with the validity test and quality of every element
// (`valid` not null): each element deformed on its own, into its own slots. Blocks of
// kTriangleLanes elements that are all triangles go through the lane kernel (the same bits as
// sso_deform_triangle, polygon_is_valid and radius_ratio), any other block element by element.
// Returns the number of invalid elements (0 without `valid`).
size_t deform_elements(const Mesh& mesh, const SsoCycleParams& params, SsoCycleBuffers& buffers,
                       const SsoCycleLayout& layout, std::vector<uint8_t>* valid,
                       MeanMin* summary) {
  const std::vector<uint32_t>* incidence = layout.incidence;
  const Vec2* positions = layout.positions ? layout.positions->data() : nullptr;
  const long ne = long(mesh.num_elements());
  buffers.corners.resize(mesh.elem_nodes.size());
  // Triangles under the radius ratio take the specialised kernel (bit-identical to sso_deform);
  // with equal weights the shrunk quality is not needed at all.
  const bool triangle_kernel =
      radius_ratio_metric(params.metric) && radius_ratio_metric(params.lambda_metric);
  // Quadrilaterals: under auto, radius ratio and mean ratio alike their quality is the mean ratio.
  auto mean_ratio_for_quads = [](Metric m) { return radius_ratio_metric(m) || m == Metric::MeanRatio; };
  const bool quad_kernel =
      mean_ratio_for_quads(params.metric) && mean_ratio_for_quads(params.lambda_metric);
  const bool need_q_after = params.weights == WeightMode::QualityGain;
  const bool unit = unit_weights(params);
  // Unit weights need no weight array (8 bytes per element less).
  buffers.element_weight.resize(unit ? 0 : size_t(ne));
  if (valid) valid->resize(size_t(ne));

  auto weight_of = [&params](double q_before, double q_after) {
    double w = 1.0;
    switch (params.weights) {
      case WeightMode::QualityGain: w = q_after - q_before; break;
      case WeightMode::Equal: w = 1.0; break;
      case WeightMode::OneMinusQ: w = std::pow(std::max(0.0, 1.0 - q_before), params.eta); break;
    }
    return std::max(w, params.gain_floor);
  };

  // The blocks go in chunks of kQualitySumChunk elements: each chunk's quality sum and minimum
  // are taken in element order, the chunks' in chunk order, exactly as mean_and_min does, so the
  // summary has mean_and_min's bits without a quality array.
  const long blocks = (ne + kTriangleLanes - 1) / kTriangleLanes;
  static_assert(kQualitySumChunk % kTriangleLanes == 0, "chunks hold whole blocks");
  constexpr long kChunkBlocks = long(kQualitySumChunk) / kTriangleLanes;
  const long chunks = (blocks + kChunkBlocks - 1) / kChunkBlocks;
  std::vector<double> chunk_sum(summary ? size_t(chunks) : 0), chunk_min(chunk_sum.size());
  size_t invalid = 0;  // an integer sum: the same for any thread count
#pragma omp parallel for schedule(static) reduction(+ : invalid) if (ne >= kParallelMinItems)
  for (long c = 0; c < chunks; ++c) {
    double sum = 0, lowest = 2.0;
    auto add_quality = [&](double q) {
      sum += q;
      lowest = std::min(lowest, q);
    };
    for (long b = c * kChunkBlocks; b < std::min(blocks, (c + 1) * kChunkBlocks); ++b) {
      const size_t first = size_t(b) * kTriangleLanes;
      // A block through a lane kernel: its corners into their slots, weights, verdicts and
      // qualities (q_before is the element's quality under every metric the kernels take).
      double q_before[kTriangleLanes], q_after[kTriangleLanes];
      uint8_t ok[kTriangleLanes];
      auto store_block = [&](const auto& out, uint32_t corners_per_element) {
        const uint32_t c0 = mesh.elem_offsets[first];
        for (uint32_t l = 0; l < uint32_t(kTriangleLanes); ++l)
          for (uint32_t i = 0; i < corners_per_element; ++i) {
            const uint32_t c = c0 + corners_per_element * l + i;
            buffers.corners[incidence ? (*incidence)[c] : c] = {out.x[i][l], out.y[i][l]};
          }
        for (int l = 0; l < kTriangleLanes; ++l) {
          if (!unit)
            buffers.element_weight[first + size_t(l)] =
                weight_of(q_before[l], need_q_after ? q_after[l] : 0.0);
          if (valid) {
            (*valid)[first + size_t(l)] = ok[l];
            invalid += ok[l] ? 0 : 1;
            add_quality(q_before[l]);
          }
        }
      };
      if (triangle_kernel && triangle_block(mesh, first)) {
        TriangleLanes in, out;
        load_triangle_lanes(mesh, positions, first, &in);
        sso_deform_triangle_lanes(in, params.sigma, &out, q_before,
                                  need_q_after ? q_after : nullptr, valid ? ok : nullptr);
        store_block(out, 3);
        continue;
      }
      if (quad_kernel && quad_block(mesh, first)) {
        QuadLanes in, out;
        load_quad_lanes(mesh, positions, first, &in);
        sso_deform_quad_lanes(in, params.sigma, &out, q_before, need_q_after ? q_after : nullptr,
                              valid ? ok : nullptr);
        store_block(out, 4);
        continue;
      }
      const size_t last = std::min(first + kTriangleLanes, size_t(ne));
      for (size_t e = first; e < last; ++e) {
        const uint32_t* v = mesh.element(e);
        const int n = mesh.element_size(e);
        CornerScratch shrunk;
        SsoFactors f;
        CornerScratch p;
        for (int i = 0; i < n; ++i) p[i] = positions ? positions[v[i]] : xy(mesh.points[v[i]]);
        if (n == 3 && triangle_kernel) {
          sso_deform_triangle(p, params.sigma, shrunk, &f.q_before,
                              need_q_after ? &f.q_after : nullptr);
        } else {
          f = sso_deform(p, n, params.metric, params.lambda_metric, params.sigma, shrunk);
        }
        const uint32_t c0 = mesh.elem_offsets[e];
        for (int i = 0; i < n; ++i)
          buffers.corners[incidence ? (*incidence)[c0 + uint32_t(i)] : c0 + uint32_t(i)] =
              shrunk[i];
        if (!unit) buffers.element_weight[e] = weight_of(f.q_before, f.q_after);
        if (valid) {
          const bool ok = polygon_is_valid(p, n);
          (*valid)[e] = ok ? 1 : 0;
          invalid += ok ? 0 : 1;
          // q_before is polygon_quality(params.metric), element_quality of a planar element.
          add_quality(f.q_before);
        }
      }
    }
    if (summary) {
      chunk_sum[size_t(c)] = sum;
      chunk_min[size_t(c)] = lowest;
    }
  }
  if (summary) {
    double sum = 0, lowest = 2.0;
    for (long c = 0; c < chunks; ++c) {
      sum += chunk_sum[size_t(c)];
      lowest = std::min(lowest, chunk_min[size_t(c)]);
    }
    summary->mean = ne ? sum / double(ne) : 0.0;
    summary->min = ne ? lowest : 0.0;
  }
  return invalid;
}

}  // namespace

std::vector<uint32_t> corner_incidences(const std::vector<uint32_t>& slots) {
  std::vector<uint32_t> incidence(slots.size());
  for (size_t j = 0; j < slots.size(); ++j) incidence[slots[j]] = uint32_t(j);
  return incidence;
}

void sso_deform_elements(const Mesh& mesh, const SsoCycleParams& params, SsoCycleBuffers& buffers,
                         const SsoCycleLayout& layout) {
  deform_elements(mesh, params, buffers, layout, nullptr, nullptr);
}

size_t sso_deform_and_check(const Mesh& mesh, const SsoCycleParams& params,
                            SsoCycleBuffers& buffers, std::vector<uint8_t>& valid,
                            MeanMin& summary, const SsoCycleLayout& layout) {
  return deform_elements(mesh, params, buffers, layout, &valid, &summary);
}

void sso_gather_nodes(const Mesh& mesh, const std::vector<uint32_t>* slots,
                      const SsoCycleParams& params, const std::vector<uint8_t>& movable,
                      const SsoCycleBuffers& buffers, std::vector<Vec2>& out,
                      const std::vector<Vec2>* positions) {
  const long nn = long(mesh.num_nodes());
  out.resize(size_t(nn));
  const bool unit = unit_weights(params);
  // Stage 2 (step 3, eq. 7): each node gathers its copies in CSR order (deterministic).
#pragma omp parallel for schedule(static) if (nn >= kParallelMinItems)
  for (long i = 0; i < nn; ++i) {
    const uint32_t begin = mesh.node_elem_offsets[size_t(i)];
    const uint32_t end = mesh.node_elem_offsets[size_t(i) + 1];
    if (!movable[size_t(i)] || begin == end) {
      out[size_t(i)] = positions ? (*positions)[size_t(i)] : xy(mesh.points[size_t(i)]);
      continue;
    }
    Vec2 sum{};
    double wsum = 0;
    // Node order (no slots): the copies lie at begin .. end, read in one stream.
    auto copy = [&](uint32_t j) { return buffers.corners[slots ? (*slots)[j] : j]; };
    if (unit) {
      // Every weight is exactly 1: 1 * x == x and the count sums exactly, so skipping the
      // weight reads gives the same bits.
      for (uint32_t j = begin; j < end; ++j) {
        sum += copy(j);
        wsum += 1.0;
      }
    } else {
      for (uint32_t j = begin; j < end; ++j) {
        const double w = buffers.element_weight[mesh.node_elems[j]];
        sum += w * copy(j);
        wsum += w;
      }
    }
    out[size_t(i)] = (1.0 / wsum) * sum;
  }
}

void sso_cycle_positions(const Mesh& mesh, const std::vector<uint32_t>& slots,
                         const SsoCycleParams& params, const std::vector<uint8_t>& movable,
                         SsoCycleBuffers& buffers, std::vector<Vec2>& out) {
  sso_deform_elements(mesh, params, buffers);
  sso_gather_nodes(mesh, &slots, params, movable, buffers, out);
}

bool operator==(const SsoCycleParams& a, const SsoCycleParams& b) {
  return a.metric == b.metric && a.lambda_metric == b.lambda_metric && a.sigma == b.sigma &&
         a.weights == b.weights && a.eta == b.eta && a.gain_floor == b.gain_floor;
}

}  // namespace ms
