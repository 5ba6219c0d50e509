// The CUDA backend on the Table 4 size mesh: 50 guarded default cycles, device time by CUDA
// events (counter "device_ms_50_cycles"), upload and download timed separately. Reports an error
// (and no figure) when the build has no CUDA or the machine has no device.
#include <benchmark/benchmark.h>

#include <chrono>

#include "bench/bench_meshes.h"
#include "core/smoother/smoother.h"
#ifdef MESHSMOOTH_HAVE_CUDA
#include "core/cuda/cuda_sso.h"
#endif

namespace meshsmooth::bench {
namespace {

void BM_CudaSso50Cycles(benchmark::State& state) {
#ifdef MESHSMOOTH_HAVE_CUDA
  const CudaProbe info = cuda_device_info();
  if (!info.available) {
    state.SkipWithError(("no CUDA device: " + info.message).c_str());
    return;
  }
  const Mesh& mesh = table4_mesh();
  SmoothOptions o;
  o.keep_history = false;
  const Smoother cpu(mesh, o);  // for the movable flags, exactly as the CLI
  const BackendCycleParams params = backend_cycle_params(effective_options(o));
  double device_ms = 0, upload_s = 0, download_s = 0;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    CudaSsoBackend gpu;
    gpu.upload(mesh, cpu.movable(), params);
    const auto t1 = Clock::now();
    device_ms = gpu.run(50);
    std::vector<Vec3> out = mesh.points;
    const auto t2 = Clock::now();
    gpu.download_positions(out);
    download_s = std::chrono::duration<double>(Clock::now() - t2).count();
    upload_s = std::chrono::duration<double>(t1 - t0).count();
  }
  state.counters["elements"] = double(mesh.num_elements());
  state.counters["device_ms_50_cycles"] = device_ms;
  state.counters["upload_ms"] = 1e3 * upload_s;
  state.counters["download_ms"] = 1e3 * download_s;
  state.SetLabel(info.message);
#else
  state.SkipWithError("built without CUDA");
#endif
}
BENCHMARK(BM_CudaSso50Cycles)->Iterations(3)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace meshsmooth::bench
