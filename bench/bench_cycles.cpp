// Timings of one smoothing cycle: SSO (the bare cycle and the Smoother's full default
// step with guard and quality measurement), GETMe's simultaneous cycle and the plain Laplacian
// cycle, on the Table 4 size triangle mesh and on quad and mixed meshes of a million elements;
// the surface cycle (SSO-QEM) on a noisy sphere of 1.3 million triangles;
// a scaling sweep over element and thread counts; peak heap memory; loading a 10^6-element OBJ.
//
// Every cycle benchmark reports real time per cycle, elements per second (counter
// "elements_per_s") and its ratio to a plain Laplacian cycle on the same mesh with the same
// threads, timed in the same process just before (counter "x_laplace").
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <string>
#include <utility>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "bench/alloc_counter.h"
#include "bench/bench_meshes.h"
#include "core/baselines/getme.h"
#include "core/baselines/laplace.h"
#include "core/io/io.h"
#include "core/planar/detail/sso_blocks.h"
#include "core/planar/sso.h"
#include "core/smoother/smoother.h"
#include "generate/generate.h"

namespace meshsmooth::bench {
namespace {

void set_threads(int threads) {
#ifdef _OPENMP
  omp_set_num_threads(threads);
#else
  (void)threads;
#endif
}

const Mesh& mesh_by_id(int id) {
  switch (id) {
    case 0:
      return table4_mesh();
    case 1:
      return quad_mesh_1m();
    case 2:
      return mixed_mesh_1m();
    case 3:
      return table4_mesh_curve_ordered();
    default:
      return sphere_mesh_1m();
  }
}
const char* mesh_label(int id) {
  switch (id) {
    case 0:
      return "table4-triangles";
    case 1:
      return "quad-1M";
    case 2:
      return "mixed-1M";
    case 3:
      return "table4-curve";
    default:
      return "sphere-1.3M";
  }
}

using Clock = std::chrono::steady_clock;

// A plain Laplacian cycle in space, for a surface's "x_laplace" (laplace_cycle is planar only):
// every free node to the mean of its neighbours' positions, gathered into a second array as the
// planar cycle does.
void surface_laplace_cycle(Mesh& mesh, const NodeNeighbours& nb, std::vector<Vec3>& next) {
  const long nn = long(mesh.num_nodes());
  next.resize(size_t(nn));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nn; ++i) {
    const size_t n = size_t(i);
    if (!is_free_node(mesh, n) || nb.count(n) == 0) {
      next[n] = mesh.points[n];
      continue;
    }
    Vec3 sum{};
    for (uint32_t j = nb.offsets[n]; j < nb.offsets[n + 1]; ++j)
      sum = sum + mesh.points[nb.nodes[j]];
    next[n] = (1.0 / double(nb.count(n))) * sum;
  }
  mesh.points.swap(next);
}

// The naive tangential Laplacian the surface cycle is measured against (issue 13's baseline):
// every free node to the uniform mean of its neighbours, less the part of the move along its
// normal (the sum of its elements' Newell normals: area-weighted), Jacobi into `next`; no
// projection onto the input surface, no guard.
void naive_tangential_laplace(Mesh& mesh, const NodeNeighbours& nb, std::vector<Vec3>& next) {
  const long nn = long(mesh.num_nodes());
  next.resize(size_t(nn));
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nn; ++i) {
    const size_t n = size_t(i);
    next[n] = mesh.points[n];
    if (!is_free_node(mesh, n) || nb.count(n) == 0) continue;
    Vec3 sum{};
    for (uint32_t j = nb.offsets[n]; j < nb.offsets[n + 1]; ++j)
      sum = sum + mesh.points[nb.nodes[j]];
    Vec3 normal{};
    for (uint32_t j = mesh.node_elem_offsets[n]; j < mesh.node_elem_offsets[n + 1]; ++j) {
      const size_t e = mesh.node_elems[j];
      const uint32_t* v = mesh.element(e);
      const int k = mesh.element_size(e);
      for (int c = 0; c < k; ++c)
        normal = normal + cross(mesh.points[v[c]], mesh.points[v[(c + 1) % k]]);
    }
    const double len = norm(normal);
    const Vec3 move = (1.0 / double(nb.count(n))) * sum - mesh.points[n];
    next[n] = len > 0 ? mesh.points[n] + move - (dot(move, normal) / (len * len)) * normal
                      : mesh.points[n] + move;
  }
  mesh.points.swap(next);
}

// Seconds of one naive tangential Laplacian iteration on `mesh` with the current thread count
// (best of 3, on a copy), cached per mesh and thread count: the denominator of "x_tangential".
double tangential_seconds(const Mesh& mesh, int threads) {
  static std::map<std::pair<const Mesh*, int>, double> cache;
  auto it = cache.find({&mesh, threads});
  if (it != cache.end()) return it->second;
  Mesh copy = mesh;
  const NodeNeighbours nb = build_node_neighbours(copy);
  std::vector<Vec3> next;
  double best = 1e30;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = Clock::now();
    naive_tangential_laplace(copy, nb, next);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  cache[{&mesh, threads}] = best;
  return best;
}

// Seconds of one plain Laplacian cycle on `mesh` with the current thread count (best of 3, on
// a copy), cached per mesh and thread count: the denominator of every "x_laplace" counter.
double laplace_seconds(const Mesh& mesh, int threads) {
  static std::map<std::pair<const Mesh*, int>, double> cache;
  auto it = cache.find({&mesh, threads});
  if (it != cache.end()) return it->second;
  Mesh copy = mesh;
  const NodeNeighbours nb = build_node_neighbours(copy);
  std::vector<Vec3> next;
  double best = 1e30;
  for (int k = 0; k < 3; ++k) {
    const auto t0 = Clock::now();
    if (copy.dim == 3) {
      surface_laplace_cycle(copy, nb, next);
    } else {
      laplace_cycle(copy, nb);
    }
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  cache[{&mesh, threads}] = best;
  return best;
}

// Process CPU time (all threads) in seconds: on a shared machine wall time includes the time the
// scheduler gave to others; CPU time does not.
double process_cpu_seconds() {
  return double(std::clock()) / CLOCKS_PER_SEC;
}

void report(benchmark::State& state, const Mesh& mesh, int threads, double seconds_total,
            double cpu_seconds_total = -1) {
  const double ne = double(mesh.num_elements());
  const double per_cycle = seconds_total / double(state.iterations());
  if (cpu_seconds_total >= 0)
    state.counters["cpu_ms_per_cycle"] = 1e3 * cpu_seconds_total / double(state.iterations());
  state.counters["elements"] = ne;
  state.counters["nodes"] = double(mesh.num_nodes());
  state.counters["threads"] = threads;
  state.counters["ms_per_cycle"] = 1e3 * per_cycle;
  state.counters["elements_per_s"] = ne / per_cycle;
  state.counters["x_laplace"] = per_cycle / laplace_seconds(mesh, threads);
  state.SetLabel(mesh_label(int(state.range(0))));
}

// Times `cycle()` once per benchmark iteration, wall and process CPU, and reports the figures
// for `mesh` (report() above).
template <class Cycle>
void time_cycles(benchmark::State& state, const Mesh& mesh, int threads, Cycle cycle) {
  double total = 0, cpu_total = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const double c0 = process_cpu_seconds();
    cycle();
    cpu_total += process_cpu_seconds() - c0;
    total += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  report(state, mesh, threads, total, cpu_total);
}

SsoCycleParams default_sso_params() {
  // The default pipeline's cycle: equal weights, sigma 2, radius ratio / mean ratio (Auto).
  return sso_cycle_params(effective_options(SmoothOptions{}));
}

std::vector<uint8_t> free_nodes(const Mesh& mesh) {
  std::vector<uint8_t> movable(mesh.num_nodes());
  for (size_t i = 0; i < movable.size(); ++i) movable[i] = is_free_node(mesh, i) ? 1 : 0;
  return movable;
}

// The bare SSO cycle (eq. 3-7, core/planar/sso.h) plus writing the new positions back.
void sso_cycle_on(benchmark::State& state, const Mesh& source, int threads) {
  set_threads(threads);
  Mesh mesh = source;
  const std::vector<uint32_t> slots = incidence_corner_slots(mesh);
  const std::vector<uint8_t> movable = free_nodes(mesh);
  const SsoCycleParams params = default_sso_params();
  SsoCycleBuffers buffers;
  std::vector<Vec2> out;
  time_cycles(state, source, threads, [&] {
    sso_cycle_positions(mesh, slots, params, movable, buffers, out);
    for (size_t i = 0; i < out.size(); ++i) {
      mesh.points[i].x = out[i].x;
      mesh.points[i].y = out[i].y;
    }
    benchmark::DoNotOptimize(mesh.points.data());
  });
}

void BM_SsoCycle(benchmark::State& state) {
  sso_cycle_on(state, mesh_by_id(int(state.range(0))), int(state.range(1)));
}

// Smoother::step() with the default options: the cycle, the validity guard, the move and
// quality measurements the report needs (what `meshsmooth smooth` does per cycle).
void BM_SmootherStep(benchmark::State& state) {
  const int threads = int(state.range(1));
  set_threads(threads);
  const Mesh& source = mesh_by_id(int(state.range(0)));
  SmoothOptions o;
  o.keep_history = false;
  Smoother s(source, o);
  // One step first: the first pays for allocating and faulting in the cycle's buffers, which
  // the 50-cycle run below includes and a per-cycle figure should not.
  benchmark::DoNotOptimize(s.step());
  time_cycles(state, source, threads, [&] { benchmark::DoNotOptimize(s.step()); });
}

// The surface cycle (Algorithm 2, SSO-QEM, core/surface/sso_surface.h) as the Smoother steps it:
// the default (projected onto the input surface, tangential moves, the validity guard) or the
// paper's variant (range 2 = 1), on the 1.3M-triangle noisy sphere.
void BM_SurfaceStep(benchmark::State& state) {
  const int threads = int(state.range(1));
  set_threads(threads);
  const Mesh& source = mesh_by_id(int(state.range(0)));
  SmoothOptions o;
  o.keep_history = false;
  if (state.range(2) == 1) o.sso.variant = SsoVariant::Paper;
  Smoother s(source, o);
  benchmark::DoNotOptimize(s.step());  // as BM_SmootherStep: the first step allocates
  time_cycles(state, source, threads, [&] { benchmark::DoNotOptimize(s.step()); });
  state.counters["paper_variant"] = double(state.range(2));
  state.counters["x_tangential"] =
      state.counters["ms_per_cycle"] / (1e3 * tangential_seconds(source, threads));
}

// One iteration of the naive tangential Laplacian (naive_tangential_laplace) on the noisy sphere.
void BM_SurfaceTangentialLaplace(benchmark::State& state) {
  const int threads = int(state.range(1));
  set_threads(threads);
  const Mesh& source = mesh_by_id(int(state.range(0)));
  Mesh mesh = source;
  const NodeNeighbours nb = build_node_neighbours(mesh);
  std::vector<Vec3> next;
  time_cycles(state, source, threads, [&] {
    naive_tangential_laplace(mesh, nb, next);
    benchmark::DoNotOptimize(mesh.points.data());
  });
}

// Issue 13's speed figure: 50 default surface cycles (Smoother::step, as `meshsmooth smooth` runs
// them before its finish pass) against 50 naive tangential Laplacian iterations, timed one after
// the other in the same process with the same threads, on the 1.3M-triangle noisy sphere.
void BM_SurfaceFiftyCycles(benchmark::State& state) {
  const int threads = int(state.range(0));
  set_threads(threads);
  const Mesh& source = sphere_mesh_1m();
  double sso_seconds = 0, naive_seconds = 0, sso_cpu = 0;
  for (auto _ : state) {
    Mesh mesh = source;
    const NodeNeighbours nb = build_node_neighbours(mesh);
    std::vector<Vec3> next;
    auto t0 = Clock::now();
    for (int c = 0; c < 50; ++c) naive_tangential_laplace(mesh, nb, next);
    naive_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    benchmark::DoNotOptimize(mesh.points.data());
    SmoothOptions o;
    o.keep_history = false;
    Smoother s(source, o);
    t0 = Clock::now();
    const double c0 = process_cpu_seconds();
    for (int c = 0; c < 50; ++c) benchmark::DoNotOptimize(s.step());
    sso_cpu = process_cpu_seconds() - c0;
    sso_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  state.counters["elements"] = double(source.num_elements());
  state.counters["threads"] = threads;
  state.counters["seconds_50_cycles"] = sso_seconds;
  state.counters["cpu_seconds_50_cycles"] = sso_cpu;
  state.counters["seconds_50_tangential"] = naive_seconds;
  state.counters["x_tangential"] = sso_seconds / naive_seconds;
  state.SetLabel("sphere-1.3M");
}

void BM_GetmeCycle(benchmark::State& state) {
  const int threads = int(state.range(1));
  set_threads(threads);
  const Mesh& source = mesh_by_id(int(state.range(0)));
  Mesh mesh = source;
  time_cycles(state, source, threads, [&] {
    benchmark::DoNotOptimize(getme_simultaneous_cycle(mesh, GetmeSimultaneousOptions{}));
  });
}

void BM_LaplaceCycle(benchmark::State& state) {
  const int threads = int(state.range(1));
  set_threads(threads);
  const Mesh& source = mesh_by_id(int(state.range(0)));
  Mesh mesh = source;
  const NodeNeighbours nb = build_node_neighbours(mesh);
  time_cycles(state, source, threads, [&] { benchmark::DoNotOptimize(laplace_cycle(mesh, nb)); });
}

// The paper's Table 4 run: 50 cycles (Smoother::step, without the finish pass) on the Table 4
// size mesh with all threads; quality before and after. Arg 0: the default pipeline's cycles; 1:
// the paper's variant (eq. 3-7 exactly, the cycles Table 4 times); 2, 3: the same on the mesh
// renumbered along the Hilbert curve, as `meshsmooth smooth` runs it (--reorder auto).
void BM_Table4FiftyCycles(benchmark::State& state) {
  const bool paper = state.range(0) % 2 == 1;
  const bool curve = state.range(0) >= 2;
  const Mesh& mesh = curve ? table4_mesh_curve_ordered() : table4_mesh();
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_num_procs();
#endif
  set_threads(threads);
  double seconds = 0, cpu_seconds = 0, mean0 = 0, min0 = 0, mean1 = 0, min1 = 0;
  mean_min_quality(mesh, Metric::RadiusRatio, &mean0, &min0);
  for (auto _ : state) {
    SmoothOptions o;
    o.keep_history = false;
    if (paper) o.sso.variant = SsoVariant::Paper;
    Smoother s(mesh, o);
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    for (int c = 0; c < 50; ++c) benchmark::DoNotOptimize(s.step());
    cpu_seconds = double(std::clock() - c0) / CLOCKS_PER_SEC;
    seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    mean_min_quality(s.mesh(), Metric::RadiusRatio, &mean1, &min1);
  }
  state.counters["elements"] = double(mesh.num_elements());
  state.counters["nodes"] = double(mesh.num_nodes());
  state.counters["threads"] = threads;
  state.counters["seconds_50_cycles"] = seconds;
  state.counters["cpu_seconds_50_cycles"] = cpu_seconds;
  state.counters["mean_before"] = mean0;
  state.counters["min_before"] = min0;
  state.counters["mean_after"] = mean1;
  state.counters["min_after"] = min1;
  state.SetLabel(std::string(paper ? "paper" : "default") + (curve ? ", curve order" : ""));
}

// Scaling sweep: default Smoother::step() cycles on split quad grids of 10^4 .. 10^7 triangles.
// A fan of 8,000 triangles around one free node (the rim jittered in radius): every element
// touches the one free node, the finish pass's worst case for its cost per attempt.
const Mesh& fan_mesh_8000() {
  static const Mesh mesh = generate_jittered_fan(8000).mesh;
  return mesh;
}

// Issue 16's figure: the whole default run (cycles, finish pass, polish: Smoother::run, what
// `meshsmooth smooth` does) against its cycles alone (the same count of Smoother::step), timed one
// after the other in the same process on all cores. Range 0: the mesh (0 Table 4, 1 quad-1M,
// 2 mixed-1M, 5 a fan of 8,000 triangles, 6 the 10^6-quad grid with 3 cycles, as the issue's
// adversary ran it).
void BM_WholeRun(benchmark::State& state) {
  const int id = int(state.range(0));
  const Mesh& mesh = id == 5 ? fan_mesh_8000() : id == 6 ? quad_mesh_1m() : mesh_by_id(id);
  const int cycles = id == 6 ? 3 : 50;
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_num_procs();
#endif
  set_threads(threads);
  double cycle_seconds = 0, whole_seconds = 0;
  RunReport r;
  for (auto _ : state) {
    SmoothOptions o;
    o.keep_history = false;
    o.stop.cycles = cycles;
    Smoother c(mesh, o);
    auto t0 = Clock::now();
    for (int k = 0; k < cycles; ++k) benchmark::DoNotOptimize(c.step());
    cycle_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    Smoother w(mesh, o);
    t0 = Clock::now();
    r = w.run();
    whole_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  state.counters["elements"] = double(mesh.num_elements());
  state.counters["threads"] = threads;
  state.counters["cycles"] = cycles;
  state.counters["seconds_cycles"] = cycle_seconds;
  state.counters["seconds_whole"] = whole_seconds;
  state.counters["seconds_finish"] = r.finish.seconds;
  state.counters["seconds_polish"] = r.polish.seconds;
  state.counters["x_cycles"] = whole_seconds / cycle_seconds;
  state.counters["mean_after"] = r.mean_after;
  state.counters["min_after"] = r.min_after;
  state.SetLabel(id == 5 ? "fan-8000" : id == 6 ? "quad-1M, 3 cycles" : "");
}

void BM_SsoScaling(benchmark::State& state) {
  const Mesh& mesh = triangle_grid(size_t(state.range(0)));
  const int threads = int(state.range(1));
  set_threads(threads);
  SmoothOptions o;
  o.keep_history = false;
  Smoother s(mesh, o);
  s.step();  // the first step allocates the cycle's buffers
  time_cycles(state, mesh, threads, [&] { benchmark::DoNotOptimize(s.step()); });
  state.SetLabel("triangle-grid");
}

// What one blocked cycle needs besides the mesh: the blocks, the movable flags, the positions
// now and next, the buffers and the check's outputs.
struct BlockedCycle {
  SsoBlocks blocks;
  std::vector<uint8_t> movable;
  std::vector<Vec2> now, next;
  SsoBlockBuffers buffers;
  std::vector<uint8_t> valid;
  MeanMin summary;
  explicit BlockedCycle(const Mesh& mesh)
      : blocks(build_sso_blocks(mesh)), movable(free_nodes(mesh)), now(mesh.num_nodes()) {
    for (size_t i = 0; i < now.size(); ++i) now[i] = xy(mesh.points[i]);
  }
  // One cycle, with the check of its start and (points not null) that start written into
  // `points`, as a step does; the new positions become the positions now.
  void run(const Mesh& mesh, std::vector<Vec3>* points) {
    sso_cycle_blocked(mesh, blocks, default_sso_params(), movable, now, buffers, next, nullptr,
                      SsoBlockCheck{&valid, &summary}, points);
    std::swap(now, next);
  }
};

// The blocked cycle the Smoother runs (core/planar/detail/sso_blocks.h): the same positions as the
// plain cycle, with the check of the positions it starts from (validity, mean and minimum quality)
// and those positions written into the mesh points, as a step does.
void BM_SsoBlockedCycle(benchmark::State& state) {
  const int threads = int(state.range(1));
  set_threads(threads);
  const Mesh& source = mesh_by_id(int(state.range(0)));
  Mesh mesh = source;
  BlockedCycle cycle(mesh);
  time_cycles(state, source, threads, [&] {
    cycle.run(mesh, &mesh.points);
    benchmark::DoNotOptimize(mesh.points.data());
  });
}

// Peak heap bytes per element beyond the loaded mesh: a Smoother built from the mesh (moved in,
// so the mesh itself is not counted twice) running 3 default steps; the same running the whole
// default run() (cycles, best state kept, finish pass, polish), as `meshsmooth smooth` does; and
// the blocked cycle's own buffers (one cycle with its check).
void BM_PeakMemory(benchmark::State& state) {
  const Mesh& source = table4_mesh();
  const double ne = double(source.num_elements());
  double smoother_bytes = 0, run_bytes = 0, cycle_bytes = 0;
  for (auto _ : state) {
    {
      Mesh mesh = source;
      const long long base = heap_live_bytes();
      reset_heap_peak();
      SmoothOptions o;
      o.keep_history = false;
      Smoother s(std::move(mesh), o);
      for (int k = 0; k < 3; ++k) benchmark::DoNotOptimize(s.step());
      smoother_bytes = double(heap_peak_bytes() - base);
    }
    {
      Mesh mesh = source;
      const long long base = heap_live_bytes();
      reset_heap_peak();
      SmoothOptions o;
      o.keep_history = false;
      Smoother s(std::move(mesh), o);
      benchmark::DoNotOptimize(s.run());
      run_bytes = double(heap_peak_bytes() - base);
    }
    {
      const long long base = heap_live_bytes();
      reset_heap_peak();
      BlockedCycle cycle(source);
      cycle.run(source, nullptr);
      cycle_bytes = double(heap_peak_bytes() - base);
    }
  }
  state.counters["elements"] = ne;
  state.counters["smoother_bytes_per_element"] = smoother_bytes / ne;
  state.counters["run_bytes_per_element"] = run_bytes / ne;
  state.counters["cycle_bytes_per_element"] = cycle_bytes / ne;
  state.SetLabel("table4-triangles");
}

// Reading a 10^6-quad OBJ (1001^2 nodes), validation and topology included.
void BM_LoadObj(benchmark::State& state) {
  static const std::string path = [] {
    std::string p = "/tmp/meshsmooth-bench-1M.obj";
    write_mesh(quad_mesh_1m(), p);
    return p;
  }();
  double total = 0, cpu_total = 0;
  size_t elements = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const double c0 = process_cpu_seconds();
    Mesh m = read_mesh(path);
    cpu_total += process_cpu_seconds() - c0;
    total += std::chrono::duration<double>(Clock::now() - t0).count();
    elements = m.num_elements();
  }
  state.counters["elements"] = double(elements);
  state.counters["cpu_seconds_per_load"] = cpu_total / double(state.iterations());
  state.counters["seconds_per_load"] = total / double(state.iterations());
  state.SetLabel("quad-1M.obj");
}

void cycle_args(benchmark::internal::Benchmark* b) {
  for (int mesh : {0, 1, 2})
    for (int threads : {1, 2}) b->Args({mesh, threads});
  b->ArgNames({"mesh", "threads"})->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(5);
}

// The Table 4 mesh renumbered along a Hilbert curve (core/mesh/reorder.h), for the locality lever.
void reordered_args(benchmark::internal::Benchmark* b) {
  for (int threads : {1, 2}) b->Args({3, threads});
  b->ArgNames({"mesh", "threads"})->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(5);
}

BENCHMARK(BM_SsoCycle)->Apply(cycle_args)->Apply(reordered_args);
BENCHMARK(BM_SsoBlockedCycle)->Apply(cycle_args)->Apply(reordered_args);
BENCHMARK(BM_SmootherStep)->Apply(cycle_args)->Apply(reordered_args);
BENCHMARK(BM_SurfaceStep)
    ->ArgsProduct({{4}, {1, 2}, {0, 1}})
    ->ArgNames({"mesh", "threads", "paper"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
BENCHMARK(BM_SurfaceTangentialLaplace)
    ->ArgsProduct({{4}, {1, 2}})
    ->ArgNames({"mesh", "threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK(BM_SurfaceFiftyCycles)
    ->DenseRange(1, 2)
    ->ArgName("threads")
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GetmeCycle)->Apply(cycle_args);
BENCHMARK(BM_LaplaceCycle)->Apply(cycle_args);
BENCHMARK(BM_Table4FiftyCycles)
    ->DenseRange(0, 3)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WholeRun)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(5)
    ->Arg(6)
    ->ArgName("mesh")
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
// At least half a second of cycles per size: five cycles of 10^4 elements last a millisecond, and
// one context switch on a shared machine would decide the figure.
BENCHMARK(BM_SsoScaling)
    ->ArgsProduct({{10000, 100000, 1000000, 10000000}, {1, 2}})
    ->ArgNames({"elements", "threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);
BENCHMARK(BM_PeakMemory)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadObj)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace meshsmooth::bench

BENCHMARK_MAIN();
