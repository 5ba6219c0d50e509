// CUDA backend of the SSO cycle: see cuda_sso.h. Device functions below transcribe
// core/planar/sso.cpp (sso_deform, polygon_is_valid), core/quality/quality.cpp (radius_ratio,
// mean_ratio) and the guard of core/passes/guard.h operation for operation: same expressions, same
// order, std::min/std::max spelled as their defining comparisons, so that with -fmad=false every
// result is bit-identical to the CPU's (IEEE double +, *, / and sqrt are correctly rounded on
// both).
#include <cuda_runtime.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/cuda/cuda_sso.h"
#include "core/mesh/error.h"

namespace meshsmooth {
namespace {

constexpr int kBlock = 256;

void check(cudaError_t e, const char* what) {
  if (e != cudaSuccess)
    throw std::runtime_error(std::string("CUDA: ") + what + ": " + cudaGetErrorString(e));
}

struct D2 {
  double x, y;
};
__device__ inline D2 add(D2 a, D2 b) {
  return {a.x + b.x, a.y + b.y};
}
__device__ inline D2 sub(D2 a, D2 b) {
  return {a.x - b.x, a.y - b.y};
}
__device__ inline D2 mul(double s, D2 a) {
  return {s * a.x, s * a.y};
}
__device__ inline double dot(D2 a, D2 b) {
  return a.x * b.x + a.y * b.y;
}
__device__ inline double cross(D2 a, D2 b) {
  return a.x * b.y - a.y * b.x;
}
__device__ inline double norm(D2 a) {
  return sqrt(dot(a, a));
}
__device__ inline D2 rot90ccw(D2 a) {
  return {-a.y, a.x};
}
// std::min(a, b) is (b < a) ? b : a and std::max(a, b) is (a < b) ? b : a, NaN and -0.0 included.
__device__ inline double std_min(double a, double b) {
  return (b < a) ? b : a;
}
__device__ inline double std_max(double a, double b) {
  return (a < b) ? b : a;
}

// cos and sin of the regular n-gon's interior angle, computed on the host exactly as
// core/quality/quality.cpp's table (same libm), so mean_ratio sees the same constants.
__constant__ double c_regular_cos[kMaxElementSize + 1];
__constant__ double c_regular_sin[kMaxElementSize + 1];

__device__ double clamp1(double q) {
  if (isnan(q)) return -1.0;
  return std_max(-1.0, std_min(1.0, q));
}

__device__ double radius_ratio(D2 a, D2 b, D2 c) {
  double la = norm(sub(c, b)), lb = norm(sub(a, c)), lc = norm(sub(b, a));
  double prod = la * lb * lc;
  if (!(prod > 0)) return 0.0;
  double area2 = cross(sub(b, a), sub(c, a));
  if (area2 == 0) return 0.0;
  double q = std_max(0.0, (lb + lc - la)) * std_max(0.0, (lc + la - lb)) *
             std_max(0.0, (la + lb - lc)) / prod;
  return clamp1(area2 > 0 ? q : -q);
}

__device__ double mean_ratio(const D2* p, int n) {
  const double ca = c_regular_cos[n], sa = c_regular_sin[n];
  double sum = 0, qmin = 2.0;
  bool all_positive = true;
  for (int k = 0; k < n; ++k) {
    D2 e1 = sub(p[(k + 1) % n], p[k]);
    D2 e2 = sub(p[(k + n - 1) % n], p[k]);
    D2 s1 = e1;
    D2 s2 = mul(1.0 / sa, sub(e2, mul(ca, e1)));
    double det = cross(s1, s2);
    double fro2 = dot(s1, s1) + dot(s2, s2);
    double qk = fro2 > 0 ? 2.0 * det / fro2 : 0.0;
    if (!(det > 0)) all_positive = false;
    sum += qk;
    if (!(qk >= qmin)) qmin = qk;
    if (isnan(qmin)) break;
  }
  if (isnan(qmin)) return -1.0;
  return clamp1(all_positive ? sum / n : std_min(qmin, 0.0));
}

// polygon_quality for the supported metrics: mean_ratio_only = metric is MeanRatio.
__device__ double quality(bool mean_ratio_only, const D2* p, int n) {
  if (!mean_ratio_only && n == 3) return radius_ratio(p[0], p[1], p[2]);
  return mean_ratio(p, n);
}

__device__ bool polygon_is_valid(const D2* p, int n) {
  for (int k = 0; k < n; ++k) {
    D2 e1 = sub(p[(k + 1) % n], p[k]);
    D2 e2 = sub(p[(k + n - 1) % n], p[k]);
    if (!(cross(e1, e2) > 0)) return false;
  }
  return true;
}

__device__ double mean_edge_length(const D2* p, int n) {
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += norm(sub(p[(i + 1) % n], p[i]));
  return sum / n;
}

__device__ D2 vertex_centroid(const D2* p, int n) {
  D2 c{0, 0};
  for (int i = 0; i < n; ++i) c = add(c, p[i]);
  return mul(1.0 / n, c);
}

__device__ D2 stretch_direction(const D2* p, int n, int i) {
  D2 d = rot90ccw(sub(p[(i + n - 1) % n], p[(i + 1) % n]));
  double len = norm(d);
  return len > 0 ? mul(1.0 / len, d) : D2{0, 0};
}

struct DeviceParams {
  bool mean_ratio_only;  // metric == MeanRatio (the lambda metric is the same, checked on host)
  bool quality_gain;     // weights QualityGain, else Equal
  double stretch, gain_floor;
};

// Kernels over elements are instantiated for MaxN = 8 (the usual meshes: local arrays stay small
// enough for registers and L1) and for kMaxElementSize.
// Stage 1 (eq. 3-6): element e deformed into its own corner slots, and its eq. 7 weight.
template <int MaxN>
__global__ void deform_kernel(const D2* pos, const uint32_t* offsets, const uint32_t* nodes,
                              long ne, DeviceParams prm, D2* corners, double* weight) {
  const long e = long(blockIdx.x) * blockDim.x + threadIdx.x;
  if (e >= ne) return;
  const uint32_t begin = offsets[e];
  const int n = int(offsets[e + 1] - begin);
  D2 p[MaxN], sp[MaxN];
  for (int i = 0; i < n; ++i) p[i] = pos[nodes[begin + i]];
  D2* shrunk = corners + begin;
  const double q_before = quality(prm.mean_ratio_only, p, n);
  const double l_mean = mean_edge_length(p, n);
  double q_after;
  if (!(l_mean > 0)) {
    for (int i = 0; i < n; ++i) shrunk[i] = p[i];
    q_after = q_before;
  } else {
    const double lambda = prm.stretch * (1.0 - q_before) * l_mean;
    for (int i = 0; i < n; ++i) sp[i] = add(p[i], mul(lambda, stretch_direction(p, n, i)));
    const D2 c = vertex_centroid(p, n);
    const D2 c_stretched = vertex_centroid(sp, n);
    const double l_stretched = mean_edge_length(sp, n);
    const double k = l_stretched > 0 ? l_mean / l_stretched : 1.0;
    for (int i = 0; i < n; ++i) {
      sp[i] = add(c, mul(k, sub(sp[i], c_stretched)));
      shrunk[i] = sp[i];
    }
    q_after = prm.quality_gain ? quality(prm.mean_ratio_only, sp, n) : 0.0;
  }
  const double w = prm.quality_gain ? q_after - q_before : 1.0;
  weight[e] = std_max(w, prm.gain_floor);
}

// Stage 2 (eq. 7): node i gathers its deformed copies in CSR order; `previous` keeps the old
// position for the guard.
__global__ void gather_kernel(D2* pos, D2* previous, const uint32_t* ne_offsets,
                              const uint32_t* ne_elems, const uint32_t* slots,
                              const uint8_t* movable, const D2* corners, const double* weight,
                              long nn) {
  const long i = long(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i >= nn) return;
  const D2 old = pos[i];
  previous[i] = old;
  const uint32_t begin = ne_offsets[i], end = ne_offsets[i + 1];
  if (!movable[i] || begin == end) return;
  D2 sum{0, 0};
  double wsum = 0;
  for (uint32_t j = begin; j < end; ++j) {
    const double w = weight[ne_elems[j]];
    sum = add(sum, mul(w, corners[slots[j]]));
    wsum += w;
  }
  pos[i] = mul(1.0 / wsum, sum);
}

template <int MaxN>
__global__ void validity_kernel(const D2* pos, const uint32_t* offsets, const uint32_t* nodes,
                                long ne, uint8_t* bad, unsigned int* bad_count) {
  const long e = long(blockIdx.x) * blockDim.x + threadIdx.x;
  if (e >= ne) return;
  const uint32_t begin = offsets[e];
  const int n = int(offsets[e + 1] - begin);
  D2 p[MaxN];
  for (int i = 0; i < n; ++i) p[i] = pos[nodes[begin + i]];
  const uint8_t b = polygon_is_valid(p, n) ? 0 : 1;
  bad[e] = b;
  if (b) atomicAdd(bad_count, 1u);  // an integer count: order-independent
}

// Guard round: every movable node of an invalid element is pulled back, halfway while
// `partial`, else fully to its previous position (core/passes/guard.h). counts[0] gets the nodes
// pulled this round, counts[1] the nodes pulled for the first time in this cycle.
__global__ void pull_back_kernel(D2* pos, const D2* previous, const uint32_t* ne_offsets,
                                 const uint32_t* ne_elems, const uint8_t* movable,
                                 const uint8_t* bad, long nn, bool partial, uint8_t* pulled,
                                 unsigned int* counts) {
  const long i = long(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i >= nn || !movable[i]) return;
  uint8_t off = 0;
  for (uint32_t j = ne_offsets[i]; j < ne_offsets[i + 1]; ++j) off |= bad[ne_elems[j]];
  if (!off) return;
  atomicAdd(&counts[0], 1u);  // integer counts: order-independent
  if (!pulled[i]) atomicAdd(&counts[1], 1u);
  pulled[i] = 1;
  const D2 cur = pos[i], prev = previous[i];
  pos[i] = partial ? mul(0.5, add(cur, prev)) : prev;
}

// Folds every thread's (sum, min) over the block, in a fixed tree order; thread 0 writes the
// block's into out_sum[blockIdx.x], out_min[blockIdx.x].
__device__ void block_sum_min(double sum, double m, double* out_sum, double* out_min) {
  __shared__ double s_sum[kBlock], s_min[kBlock];
  s_sum[threadIdx.x] = sum;
  s_min[threadIdx.x] = m;
  __syncthreads();
  for (int s = kBlock / 2; s > 0; s >>= 1) {
    if (int(threadIdx.x) < s) {
      s_sum[threadIdx.x] += s_sum[threadIdx.x + s];
      s_min[threadIdx.x] = std_min(s_min[threadIdx.x], s_min[threadIdx.x + s]);
    }
    __syncthreads();
  }
  if (threadIdx.x == 0) {
    out_sum[blockIdx.x] = s_sum[0];
    out_min[blockIdx.x] = s_min[0];
  }
}

template <int MaxN>
__global__ void quality_partials_kernel(const D2* pos, const uint32_t* offsets,
                                        const uint32_t* nodes, long ne, bool mean_ratio_only,
                                        double* block_sum, double* block_min) {
  const long e = long(blockIdx.x) * blockDim.x + threadIdx.x;
  double q = 0, m = 2.0;
  if (e < ne) {
    const uint32_t begin = offsets[e];
    const int n = int(offsets[e + 1] - begin);
    D2 p[MaxN];
    for (int i = 0; i < n; ++i) p[i] = pos[nodes[begin + i]];
    q = quality(mean_ratio_only, p, n);
    m = q;
  }
  block_sum_min(q, m, block_sum, block_min);
}

// The cycle's node moves |pos - previous| over movable nodes: their sum, and the minimum of
// their negatives (so that the (sum, min) reduction gives the largest move too).
__global__ void move_partials_kernel(const D2* pos, const D2* previous, const uint8_t* movable,
                                     long nn, double* block_sum, double* block_min) {
  const long i = long(blockIdx.x) * blockDim.x + threadIdx.x;
  double d = 0;
  if (i < nn && movable[i]) d = norm(sub(pos[i], previous[i]));
  block_sum_min(d, -d, block_sum, block_min);
}

// One block folds the per-block partials into [0] (sum) and [1] (min).
__global__ void partials_final_kernel(const double* block_sum, const double* block_min, long nb,
                                      double* result) {
  double sum = 0, m = 2.0;
  for (long b = threadIdx.x; b < nb; b += kBlock) {
    sum += block_sum[b];
    m = std_min(m, block_min[b]);
  }
  block_sum_min(sum, m, result, result + 1);
}

template <class T>
T* device_copy(const std::vector<T>& host) {
  T* d = nullptr;
  check(cudaMalloc(&d, host.size() * sizeof(T) + 1), "cudaMalloc");
  if (!host.empty())
    check(cudaMemcpy(d, host.data(), host.size() * sizeof(T), cudaMemcpyHostToDevice), "upload");
  return d;
}
template <class T>
T* device_alloc(size_t count) {
  T* d = nullptr;
  check(cudaMalloc(&d, count * sizeof(T) + 1), "cudaMalloc");
  return d;
}

unsigned blocks_for(long items) {
  return unsigned((items + kBlock - 1) / kBlock);
}

}  // namespace

CudaProbe cuda_device_info() {
  CudaProbe info;
  int count = 0;
  const cudaError_t e = cudaGetDeviceCount(&count);
  if (e != cudaSuccess) {
    info.message = cudaGetErrorString(e);
    return info;
  }
  if (count == 0) {
    info.message = "no CUDA-capable device is present";
    return info;
  }
  cudaDeviceProp prop{};
  check(cudaGetDeviceProperties(&prop, 0), "cudaGetDeviceProperties");
  info.available = true;
  info.message = prop.name;
  return info;
}

// Everything on the device for one uploaded mesh.
struct CudaSsoBackend::Impl {
  long nn = 0, ne = 0;
  bool small = true;  // every element has at most 8 corners: the MaxN = 8 kernels
  DeviceParams prm{};
  bool mean_ratio_report = false;  // the report's metric is the mean ratio
  bool guard = true;
  int partial_rounds = 2;
  size_t movable_count = 0;  // mean_move divides by it, as the CPU cycle
  long known_invalid = -1;   // invalid elements of pos as the last cycle counted them; -1: unknown
  D2 *pos = nullptr, *previous = nullptr, *corners = nullptr, *checkpoint = nullptr;
  uint32_t *offsets = nullptr, *nodes = nullptr, *ne_offsets = nullptr, *ne_elems = nullptr,
           *slots = nullptr;
  uint8_t *movable = nullptr, *bad = nullptr, *pulled = nullptr;
  double *weight = nullptr, *block_sum = nullptr, *block_min = nullptr, *result = nullptr;
  unsigned int* counter = nullptr;  // [0]: invalid or offending count, [1]: nodes pulled

  unsigned count_invalid() {
    check(cudaMemset(counter, 0, sizeof(unsigned)), "memset");
    if (small)
      validity_kernel<8><<<blocks_for(ne), kBlock>>>(pos, offsets, nodes, ne, bad, counter);
    else
      validity_kernel<kMaxElementSize>
          <<<blocks_for(ne), kBlock>>>(pos, offsets, nodes, ne, bad, counter);
    unsigned h = 0;
    check(cudaMemcpy(&h, counter, sizeof h, cudaMemcpyDeviceToHost), "count");
    return h;
  }

  // Mean and minimum quality of the positions (mean ratio or the auto / radius-ratio metric).
  void quality(bool mean_ratio, double* mean, double* min) {
    const unsigned nb = blocks_for(ne);
    if (small)
      quality_partials_kernel<8>
          <<<nb, kBlock>>>(pos, offsets, nodes, ne, mean_ratio, block_sum, block_min);
    else
      quality_partials_kernel<kMaxElementSize>
          <<<nb, kBlock>>>(pos, offsets, nodes, ne, mean_ratio, block_sum, block_min);
    partials_final_kernel<<<1, kBlock>>>(block_sum, block_min, long(nb), result);
    double h[2] = {0, 0};
    check(cudaMemcpy(h, result, sizeof h, cudaMemcpyDeviceToHost), "quality");
    *mean = ne ? h[0] / double(ne) : 0.0;
    *min = ne ? h[1] : 0.0;
  }

  // Largest and mean move of the movable nodes in the last cycle.
  void moves(double* max_move, double* mean_move) {
    const unsigned nb = blocks_for(nn);
    move_partials_kernel<<<nb, kBlock>>>(pos, previous, movable, nn, block_sum, block_min);
    partials_final_kernel<<<1, kBlock>>>(block_sum, block_min, long(nb), result);
    double h[2] = {0, 0};
    check(cudaMemcpy(h, result, sizeof h, cudaMemcpyDeviceToHost), "moves");
    *max_move = -h[1];
    *mean_move = movable_count ? h[0] / double(movable_count) : 0.0;
  }

  // One cycle: deform, gather, and the guard from a valid state on; sets r.invalid too.
  CycleReport cycle() {
    CycleReport r;
    // As the Smoother: the guard acts only from a valid state on (SSO untangles unguarded).
    const long invalid_before = known_invalid >= 0 ? known_invalid : long(count_invalid());
    r.guarded = guard && invalid_before == 0;
    if (small)
      deform_kernel<8><<<blocks_for(ne), kBlock>>>(pos, offsets, nodes, ne, prm, corners, weight);
    else
      deform_kernel<kMaxElementSize>
          <<<blocks_for(ne), kBlock>>>(pos, offsets, nodes, ne, prm, corners, weight);
    gather_kernel<<<blocks_for(nn), kBlock>>>(pos, previous, ne_offsets, ne_elems, slots, movable,
                                              corners, weight, nn);
    check(cudaGetLastError(), "cycle kernels");
    if (!r.guarded) {
      r.invalid = count_invalid();
      known_invalid = long(r.invalid);
      return r;
    }
    pull_back_rejected(r);
    return r;
  }

  // The guard of core/passes/guard.h (pull_back_rejected), round for round: the movable nodes of
  // every invalid element are pulled back halfway for the first `partial_rounds` rounds, then
  // fully, until no element is invalid or no invalid element has a movable node. The re-check
  // after a round runs the validity kernel over every element, not only those around the pulled
  // nodes: the verdicts are the same. The shared guard's restore for extra offenders has no
  // counterpart: the device cycle's only offence is invalidity.
  // Sets r.guard_rounds, r.nodes_reset and r.invalid.
  void pull_back_rejected(CycleReport& r) {
    check(cudaMemset(pulled, 0, size_t(nn)), "memset");
    check(cudaMemset(counter + 1, 0, sizeof(unsigned)), "memset");
    unsigned invalid = 0;  // of the positions as they are after each round
    for (int round = 0;; ++round) {
      invalid = count_invalid();
      if (invalid == 0) break;
      check(cudaMemset(counter, 0, sizeof(unsigned)), "memset");
      pull_back_kernel<<<blocks_for(nn), kBlock>>>(pos, previous, ne_offsets, ne_elems, movable,
                                                   bad, nn, round < partial_rounds, pulled,
                                                   counter);
      unsigned offending = 0;
      check(cudaMemcpy(&offending, counter, sizeof offending, cudaMemcpyDeviceToHost), "guard");
      // Invalid elements with no movable node: nothing was pulled, `invalid` still holds.
      if (offending == 0) break;
      r.guard_rounds = round + 1;
    }
    r.invalid = invalid;
    known_invalid = long(invalid);
    unsigned pulled_nodes = 0;
    check(cudaMemcpy(&pulled_nodes, counter + 1, sizeof pulled_nodes, cudaMemcpyDeviceToHost),
          "pulled");
    r.nodes_reset = pulled_nodes;
  }

  ~Impl() {
    for (void* p : {(void*)pos, (void*)previous, (void*)corners, (void*)checkpoint, (void*)offsets,
                    (void*)nodes, (void*)ne_offsets, (void*)ne_elems, (void*)slots, (void*)movable,
                    (void*)bad, (void*)pulled, (void*)weight, (void*)block_sum, (void*)block_min,
                    (void*)result, (void*)counter})
      if (p) cudaFree(p);
  }
};

namespace {
// Device time between construction and stop(), in milliseconds.
struct EventTimer {
  cudaEvent_t start{}, stop_event{};
  EventTimer() {
    check(cudaEventCreate(&start), "event");
    check(cudaEventCreate(&stop_event), "event");
    check(cudaEventRecord(start), "event");
  }
  double stop() {
    check(cudaEventRecord(stop_event), "event");
    check(cudaEventSynchronize(stop_event), "event");
    float ms = 0;
    check(cudaEventElapsedTime(&ms, start, stop_event), "event");
    return double(ms);
  }
  ~EventTimer() {
    cudaEventDestroy(start);
    cudaEventDestroy(stop_event);
  }
};

bool device_metric(Metric m) {
  return m == Metric::Auto || m == Metric::RadiusRatio || m == Metric::MeanRatio;
}

std::vector<D2> packed_xy(const std::vector<Vec3>& points) {
  std::vector<D2> xy(points.size());
  for (size_t i = 0; i < xy.size(); ++i) xy[i] = {points[i].x, points[i].y};
  return xy;
}
}  // namespace

CudaSsoBackend::CudaSsoBackend() {
  const CudaProbe info = cuda_device_info();
  if (!info.available) throw MeshError("no CUDA device: " + info.message);
  name_ = info.message;
}

CudaSsoBackend::~CudaSsoBackend() = default;

const CudaSsoBackend::Impl& CudaSsoBackend::state() const {
  if (!impl_) throw std::logic_error("CudaSsoBackend: no mesh uploaded");
  return *impl_;
}

std::string CudaSsoBackend::unsupported(const BackendCycleParams& params) const {
  const SsoCycleParams& p = params.cycle;
  const bool mr = p.metric == Metric::MeanRatio;
  const bool lambda_same =
      p.lambda_metric == p.metric || (!mr && p.lambda_metric != Metric::MeanRatio);
  if (!device_metric(p.metric) || !device_metric(p.lambda_metric) || !lambda_same)
    return "metric not supported on the device (auto, radius-ratio, mean-ratio; lambda by the "
           "same metric)";
  if (p.weights == WeightMode::OneMinusQ) return "weights one-minus-q not supported on the device";
  return "";
}

void CudaSsoBackend::upload(const Mesh& mesh, const std::vector<uint8_t>& movable,
                            const BackendCycleParams& params) {
  if (mesh.dim != 2) throw MeshError("device cuda: planar meshes only");
  const std::string why = unsupported(params);
  if (!why.empty()) throw MeshError("device cuda: " + why);
  impl_.reset();  // frees the previous mesh's buffers first
  auto d = std::make_unique<Impl>();
  d->nn = long(mesh.num_nodes());
  d->ne = long(mesh.num_elements());
  for (size_t e = 0; e < mesh.num_elements(); ++e) d->small = d->small && mesh.element_size(e) <= 8;

  double cosines[kMaxElementSize + 1] = {}, sines[kMaxElementSize + 1] = {};
  for (int k = kMinElementSize; k <= kMaxElementSize; ++k) {
    const double a = kPi * double(k - 2) / double(k);  // as core/quality/quality.cpp's table
    cosines[k] = std::cos(a);
    sines[k] = std::sin(a);
  }
  check(cudaMemcpyToSymbol(c_regular_cos, cosines, sizeof cosines), "constants");
  check(cudaMemcpyToSymbol(c_regular_sin, sines, sizeof sines), "constants");

  d->pos = device_copy(packed_xy(mesh.points));
  d->previous = device_alloc<D2>(size_t(d->nn));
  d->corners = device_alloc<D2>(mesh.elem_nodes.size());
  d->offsets = device_copy(mesh.elem_offsets);
  d->nodes = device_copy(mesh.elem_nodes);
  d->ne_offsets = device_copy(mesh.node_elem_offsets);
  d->ne_elems = device_copy(mesh.node_elems);
  d->slots = device_copy(incidence_corner_slots(mesh));
  d->movable = device_alloc<uint8_t>(size_t(d->nn));
  d->bad = device_alloc<uint8_t>(size_t(d->ne));
  d->pulled = device_alloc<uint8_t>(size_t(d->nn));
  d->weight = device_alloc<double>(size_t(d->ne));
  const size_t most_blocks = std::max(blocks_for(d->ne), blocks_for(d->nn));
  d->block_sum = device_alloc<double>(most_blocks);
  d->block_min = device_alloc<double>(most_blocks);
  d->result = device_alloc<double>(2);
  d->counter = device_alloc<unsigned int>(2);
  impl_ = std::move(d);
  set_movable(movable);
  set_params(params);
}

void CudaSsoBackend::upload_positions(const std::vector<Vec3>& points) {
  const Impl& d = state();
  if (long(points.size()) != d.nn) throw std::logic_error("CudaSsoBackend: node count changed");
  const std::vector<D2> xy = packed_xy(points);
  check(cudaMemcpy(d.pos, xy.data(), xy.size() * sizeof(D2), cudaMemcpyHostToDevice), "upload");
  impl_->known_invalid = -1;
}

void CudaSsoBackend::set_movable(const std::vector<uint8_t>& movable) {
  state();
  Impl& d = *impl_;
  if (long(movable.size()) != d.nn) throw std::logic_error("CudaSsoBackend: node count changed");
  check(cudaMemcpy(d.movable, movable.data(), movable.size(), cudaMemcpyHostToDevice), "upload");
  d.movable_count = 0;
  for (uint8_t m : movable) d.movable_count += m ? 1 : 0;
}

void CudaSsoBackend::set_params(const BackendCycleParams& params) {
  const std::string why = unsupported(params);
  if (!why.empty()) throw MeshError("device cuda: " + why);
  state();
  Impl& d = *impl_;
  const SsoCycleParams& p = params.cycle;
  d.prm = {p.metric == Metric::MeanRatio, p.weights == WeightMode::QualityGain, p.stretch,
           p.gain_floor};
  d.mean_ratio_report = p.metric == Metric::MeanRatio;
  d.guard = params.guard.enabled;
  d.partial_rounds = params.guard.partial_rounds;
}

CycleReport CudaSsoBackend::cycle() {
  state();
  Impl& d = *impl_;
  EventTimer timer;
  CycleReport r = d.cycle();
  d.quality(d.mean_ratio_report, &r.mean_quality, &r.min_quality);
  d.moves(&r.max_move, &r.mean_move);
  device_ms_ += timer.stop();
  return r;
}

double CudaSsoBackend::run(int cycles) {
  state();
  EventTimer timer;
  for (int c = 0; c < cycles; ++c) impl_->cycle();
  const double ms = timer.stop();
  device_ms_ += ms;
  return ms;
}

void CudaSsoBackend::download_positions(std::vector<Vec3>& points) const {
  const Impl& d = state();
  if (long(points.size()) != d.nn) throw std::logic_error("CudaSsoBackend: node count changed");
  std::vector<D2> xy(size_t(d.nn));
  check(cudaMemcpy(xy.data(), d.pos, xy.size() * sizeof(D2), cudaMemcpyDeviceToHost), "download");
  for (size_t i = 0; i < xy.size(); ++i) {
    points[i].x = xy[i].x;
    points[i].y = xy[i].y;
  }
}

void CudaSsoBackend::store_checkpoint() {
  state();
  Impl& d = *impl_;
  if (!d.checkpoint) d.checkpoint = device_alloc<D2>(size_t(d.nn));
  check(cudaMemcpy(d.checkpoint, d.pos, size_t(d.nn) * sizeof(D2), cudaMemcpyDeviceToDevice),
        "checkpoint");
}

void CudaSsoBackend::restore_checkpoint() {
  const Impl& d = state();
  if (!d.checkpoint) throw std::logic_error("CudaSsoBackend: no checkpoint stored");
  check(cudaMemcpy(d.pos, d.checkpoint, size_t(d.nn) * sizeof(D2), cudaMemcpyDeviceToDevice),
        "checkpoint");
  impl_->known_invalid = -1;
}

void CudaSsoBackend::quality(Metric metric, double* mean, double* min, size_t* invalid) const {
  state();
  if (!device_metric(metric))
    throw MeshError("device cuda: quality metric not supported on the device");
  impl_->quality(metric == Metric::MeanRatio, mean, min);
  *invalid = impl_->count_invalid();
}

}  // namespace meshsmooth
