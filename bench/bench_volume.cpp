// Issue 19's speed figure: 50 volume SSO cycles (sso_volume_cycle with its guard, as `meshsmooth
// smooth` runs them) against 50 plain Laplacian cycles, timed one after the other in the same
// process with the same threads, on a jittered tetrahedral box of about 10^6 tetrahedra
// (55^3 cubes x 6). The ratio x_laplace is the figure (target: at most 3).
#include <benchmark/benchmark.h>

#include <chrono>

#include "core/volume/laplace_volume.h"
#include "core/volume/sso_volume.h"
#include "generate/generate_volume.h"
#ifdef _OPENMP
#include <omp.h>
#endif

namespace meshsmooth {
namespace {

using Clock = std::chrono::steady_clock;

const VolumeMesh& tet_box_1m() {
  static const VolumeMesh mesh = [] {
    VolumeGridOptions o;
    o.kind = VolumeGridKind::Tetrahedra;
    o.nx = o.ny = o.nz = 55;
    return generate_volume_grid(o);
  }();
  return mesh;
}

void BM_VolumeFiftyCycles(benchmark::State& state) {
  const int threads = int(state.range(0));
#ifdef _OPENMP
  omp_set_num_threads(threads);
#endif
  const VolumeMesh& mesh = tet_box_1m();
  std::vector<uint8_t> movable(mesh.num_nodes());
  for (size_t i = 0; i < mesh.num_nodes(); ++i) movable[i] = !mesh.is_fixed(i);
  const VolumeNeighbours neighbours = build_volume_neighbours(mesh);
  double sso_seconds = 0, laplace_seconds = 0;
  for (auto _ : state) {
    std::vector<Vec3> x = mesh.points, next;
    auto t0 = Clock::now();
    for (int c = 0; c < 50; ++c) {
      laplace_volume_cycle(mesh, neighbours, movable, x, next, threads);
      x.swap(next);
    }
    laplace_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    benchmark::DoNotOptimize(x.data());
    x = mesh.points;
    VolumeSsoParams params;
    params.threads = threads;
    VolumeSsoBuffers buffers;
    t0 = Clock::now();
    for (int c = 0; c < 50; ++c) {
      sso_volume_cycle(mesh, params, movable, x, buffers, next);
      x.swap(next);
    }
    sso_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["cells"] = double(mesh.num_cells());
  state.counters["threads"] = threads;
  state.counters["seconds_50_sso"] = sso_seconds;
  state.counters["seconds_50_laplace"] = laplace_seconds;
  state.counters["x_laplace"] = sso_seconds / laplace_seconds;
  state.SetLabel("tet-box-1M");
}

BENCHMARK(BM_VolumeFiftyCycles)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace meshsmooth
