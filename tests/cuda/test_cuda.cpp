// The CUDA backend against the CPU Smoother: after 50 guarded default cycles every node
// agrees to 1e-12 relative (the kernels transcribe the CPU operations in the same order, so in
// practice bit for bit), on a triangle plate and a mixed mesh, with both weight modes, directly
// on the backend and through the Smoother (SmoothOptions::device cuda); the device's report
// figures agree with the CPU's. Skipped (never failed) when the build has no CUDA or the machine
// no CUDA device.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/mesh/error.h"
#include "core/smoother/cycle_backend.h"
#include "core/smoother/smoother.h"
#include "generate/generate.h"
#ifdef MESHSMOOTH_HAVE_CUDA
#include "core/cuda/cuda_sso.h"
#endif

namespace meshsmooth {
namespace {

#define SKIP_WITHOUT_GPU()                               \
  do {                                                   \
    const CudaProbe probe = probe_cuda();                \
    if (!probe.available) GTEST_SKIP() << probe.message; \
  } while (0)

SmoothOptions cycles_only(WeightMode weights) {
  SmoothOptions o;
  o.sso.weights = weights;
  o.stop.tol = 0;
  o.passes.finish = o.passes.polish = false;
  o.keep_history = false;
  return o;
}

double worst_relative_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double scale = std::max({1.0, std::fabs(a[i].x), std::fabs(a[i].y)});
    worst =
        std::max({worst, std::fabs(a[i].x - b[i].x) / scale, std::fabs(a[i].y - b[i].y) / scale});
  }
  return worst;
}

void expect_close_reports(const CycleReport& c, const CycleReport& g, int cycle) {
  ASSERT_EQ(c.guarded, g.guarded) << "cycle " << cycle;
  ASSERT_EQ(c.nodes_reset, g.nodes_reset) << "cycle " << cycle;
  ASSERT_EQ(c.guard_rounds, g.guard_rounds) << "cycle " << cycle;
  ASSERT_EQ(c.invalid, g.invalid) << "cycle " << cycle;
  // Tree-order sums on the device: the last bits may differ.
  EXPECT_NEAR(c.mean_quality, g.mean_quality, 1e-12) << "cycle " << cycle;
  EXPECT_NEAR(c.min_quality, g.min_quality, 1e-12) << "cycle " << cycle;
  EXPECT_NEAR(c.max_move, g.max_move, 1e-12 * std::max(1.0, c.max_move)) << "cycle " << cycle;
  EXPECT_NEAR(c.mean_move, g.mean_move, 1e-12 * std::max(1.0, c.mean_move)) << "cycle " << cycle;
}

#ifdef MESHSMOOTH_HAVE_CUDA
void expect_backend_matches_cpu(const Mesh& mesh, WeightMode weights) {
  const SmoothOptions o = cycles_only(weights);
  Smoother cpu(mesh, o);
  CudaSsoBackend gpu;
  gpu.upload(mesh, cpu.movable(), backend_cycle_params(effective_options(o)));
  for (int c = 1; c <= 50; ++c) expect_close_reports(cpu.step(), gpu.cycle(), c);
  std::vector<Vec3> out = mesh.points;
  gpu.download_positions(out);
  EXPECT_LE(worst_relative_difference(cpu.mesh().points, out), 1e-12);
  double mean_cpu = 0, min_cpu = 0, mean_gpu = 0, min_gpu = 0;
  size_t invalid_gpu = 1;
  mean_min_quality(cpu.mesh(), o.metric, &mean_cpu, &min_cpu);
  gpu.quality(o.metric, &mean_gpu, &min_gpu, &invalid_gpu);
  EXPECT_NEAR(mean_gpu, mean_cpu, 1e-12);
  EXPECT_NEAR(min_gpu, min_cpu, 1e-12);
  EXPECT_EQ(invalid_gpu, count_invalid_elements(cpu.mesh()));
  EXPECT_GT(gpu.device_ms(), 0.0);
}
#endif

// The Smoother on the device against the CPU Smoother: 50 steps, then a default run() whose
// positions come back once.
void expect_smoother_matches_cpu(const Mesh& mesh, WeightMode weights) {
  ASSERT_EQ(count_invalid_elements(mesh), 0u) << "valid: every cycle guarded, on the device";
  SmoothOptions o = cycles_only(weights);
  Smoother cpu(mesh, o);
  o.device = CycleDevice::Cuda;
  Smoother gpu(mesh, o);
  for (int c = 1; c <= 50; ++c) expect_close_reports(cpu.step(), gpu.step(), c);
  EXPECT_EQ(gpu.device_status().cycles_on_device, 50);
  EXPECT_EQ(gpu.device_status().downloads, 0u);
  EXPECT_LE(worst_relative_difference(cpu.mesh().points, gpu.mesh().points), 1e-12);
  EXPECT_EQ(gpu.device_status().downloads, 1u);

  SmoothOptions d;
  d.keep_history = false;
  d.sso.weights = weights;
  Smoother cpu_run(mesh, d);
  d.device = CycleDevice::Cuda;
  Smoother gpu_run(mesh, d);
  const RunReport a = cpu_run.run(), b = gpu_run.run();
  EXPECT_EQ(gpu_run.device_status().downloads, 1u);
  EXPECT_EQ(gpu_run.device_status().cycles_on_device, int(b.cycles.size()));
  // The stopping rule reads the device's mean, whose last bits may differ: the same cycles unless
  // a gain sits within 1e-12 of tol.
  EXPECT_EQ(a.cycles.size(), b.cycles.size());
  if (a.cycles.size() == b.cycles.size() && a.best_cycle == b.best_cycle) {
    EXPECT_LE(worst_relative_difference(cpu_run.mesh().points, gpu_run.mesh().points), 1e-12);
  }
}

Mesh triangle_plate() {
  GearPlateOptions g;
  g.target_elements = 20000;
  g.distortion = 0.3;
  return generate_plate_unstructured(g).mesh;
}

Mesh mixed_mesh() {
  MixedOptions m;
  m.target_elements = 20000;
  m.target_mean = 0.5;
  return generate_mixed(m).mesh;
}

TEST(Cuda, FiftyCyclesMatchCpuOnTrianglePlate) {
  SKIP_WITHOUT_GPU();
#ifdef MESHSMOOTH_HAVE_CUDA
  const Mesh mesh = triangle_plate();
  expect_backend_matches_cpu(mesh, WeightMode::Equal);
  expect_backend_matches_cpu(mesh, WeightMode::QualityGain);
#endif
}

TEST(Cuda, FiftyCyclesMatchCpuOnMixedMesh) {
  SKIP_WITHOUT_GPU();
#ifdef MESHSMOOTH_HAVE_CUDA
  expect_backend_matches_cpu(mixed_mesh(), WeightMode::Equal);
#endif
}

TEST(Cuda, SmootherOnTheDeviceMatchesTheCpuSmoother) {
  SKIP_WITHOUT_GPU();
  expect_smoother_matches_cpu(triangle_plate(), WeightMode::Equal);
  expect_smoother_matches_cpu(mixed_mesh(), WeightMode::QualityGain);
}

TEST(Cuda, WithoutDeviceTheBackendRefusesInOneLine) {
  const CudaProbe probe = probe_cuda();
  if (probe.available) GTEST_SKIP() << "a CUDA device is present: " << probe.message;
  EXPECT_FALSE(probe.message.empty());
  EXPECT_EQ(probe.message.find('\n'), std::string::npos);
  std::string why;
  EXPECT_EQ(make_cuda_backend(&why), nullptr);
  EXPECT_EQ(why.rfind("no CUDA device: ", 0), 0u) << why;
#ifdef MESHSMOOTH_HAVE_CUDA
  EXPECT_THROW(CudaSsoBackend(), MeshError);
#endif
}

}  // namespace
}  // namespace meshsmooth
