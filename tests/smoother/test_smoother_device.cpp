// The Smoother's device plumbing (SmoothOptions::device, core/smoother/detail/smoother_device.cpp)
// without a GPU: a CycleBackend that runs on the CPU (tests/support/cpu_cycle_backend.h) stands in
// for the CUDA device. Its cycles are the CPU Smoother's, so a Smoother running on it must give the
// plain CPU Smoother's positions bit for bit and the same reports; any state the host changes
// without sending it to the backend (positions, pins, options) shows as a difference. The backend
// counts its calls, so the tests also assert when positions cross: once at the start, once at the
// end of run(), and on a read after cycles.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/mesh/error.h"
#include "core/smoother/cycle_backend.h"
#include "core/smoother/smoother.h"
#include "generate/generate.h"
#include "generate/generate_surface.h"
#include "tests/support/cpu_cycle_backend.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth {
namespace {

using testing::BackendCalls;
using testing::CpuCycleBackend;

std::vector<Mesh> device_meshes() {
  std::vector<Mesh> out;
  for (uint32_t seed = 1; seed <= 2; ++seed) {
    out.push_back(
        testing::grid_mesh({8, 7, testing::GridCells::Quads, 0.3, seed}));  // quadrilaterals
    out.push_back(
        testing::grid_mesh({8, 7, testing::GridCells::Triangles, 0.3, seed}));  // triangles
    out.push_back(testing::honeycomb(4, 5, 0.25, seed));                        // hexagons
  }
  MixedOptions m;
  m.target_elements = 300;
  m.target_mean = 0.45;
  out.push_back(generate_mixed(m).mesh);
  // Valid: every cycle is guarded, so every cycle runs on the device.
  for (const Mesh& mesh : out) EXPECT_EQ(count_invalid_elements(mesh), 0u);
  return out;
}

SmoothOptions cycles_only(SmoothOptions o = {}) {
  o.stop.tol = 0;
  o.passes.finish = o.passes.polish = false;
  o.keep_history = false;
  return o;
}

/// A Smoother whose cycles run on a CpuCycleBackend counting into *calls.
Smoother on_test_backend(const Mesh& mesh, SmoothOptions o, BackendCalls* calls) {
  o.device = CycleDevice::Auto;  // cuda would look for a real device in the constructor
  Smoother s(mesh, o);
  s.use_backend(std::make_unique<CpuCycleBackend>(calls));
  return s;
}

bool same_positions(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

// Every CycleReport field but the wall-clock time.
void expect_same_report(const CycleReport& a, const CycleReport& b, const std::string& where) {
  EXPECT_EQ(a.cycle, b.cycle) << where;
  EXPECT_EQ(a.mean_quality, b.mean_quality) << where;
  EXPECT_EQ(a.min_quality, b.min_quality) << where;
  EXPECT_EQ(a.invalid, b.invalid) << where;
  EXPECT_EQ(a.nodes_reset, b.nodes_reset) << where;
  EXPECT_EQ(a.guard_rounds, b.guard_rounds) << where;
  EXPECT_EQ(a.guarded, b.guarded) << where;
  EXPECT_EQ(a.nodes_untangled, b.nodes_untangled) << where;
  EXPECT_EQ(a.max_move, b.max_move) << where;
  EXPECT_EQ(a.mean_move, b.mean_move) << where;
}

void expect_same_run(const RunReport& a, const RunReport& b, const std::string& where) {
  ASSERT_EQ(a.cycles.size(), b.cycles.size()) << where;
  for (size_t c = 0; c < a.cycles.size(); ++c)
    expect_same_report(a.cycles[c], b.cycles[c], where + ", cycle " + std::to_string(c + 1));
  EXPECT_EQ(a.best_cycle, b.best_cycle) << where;
  EXPECT_EQ(a.stop_reason, b.stop_reason) << where;
  EXPECT_EQ(a.untangled_at_cycle, b.untangled_at_cycle) << where;
  EXPECT_EQ(a.finished, b.finished) << where;
  EXPECT_EQ(a.polished, b.polished) << where;
  EXPECT_EQ(a.mean_after, b.mean_after) << where;
  EXPECT_EQ(a.min_after, b.min_after) << where;
  EXPECT_EQ(a.invalid_after, b.invalid_after) << where;
}

// Steps both smoothers n times, comparing each report and the positions after each.
void step_both(Smoother& cpu, Smoother& dev, int n, const std::string& where) {
  for (int c = 0; c < n; ++c) {
    const CycleReport a = cpu.step(), b = dev.step();
    expect_same_report(a, b, where + ", step " + std::to_string(c + 1));
  }
  EXPECT_TRUE(same_positions(cpu.mesh().points, dev.mesh().points)) << where;
}

TEST(SmootherDevice, StepsMatchTheCpuSmootherOnEveryMesh) {
  const std::vector<Mesh> meshes = device_meshes();
  for (size_t k = 0; k < meshes.size(); ++k)
    for (SsoVariant v : {SsoVariant::Default, SsoVariant::Paper})
      for (WeightMode w : {WeightMode::Equal, WeightMode::QualityGain}) {
        SmoothOptions o = cycles_only();
        o.sso.variant = v;
        o.sso.weights = w;
        BackendCalls calls;
        Smoother cpu(meshes[k], o);
        Smoother dev = on_test_backend(meshes[k], o, &calls);
        const std::string where =
            "mesh " + std::to_string(k) + " " + variant_name(v) + " " + weight_mode_name(w);
        step_both(cpu, dev, 20, where);
        EXPECT_EQ(calls.cycles, 20) << where;  // every cycle on the backend
        EXPECT_EQ(calls.uploads, 1) << where;
        EXPECT_EQ(calls.position_uploads, 0) << where;
        EXPECT_EQ(dev.device_status().cycles_on_device, 20) << where;
        EXPECT_EQ(dev.device_label(), "GPU test CPU backend") << where;
      }
}

TEST(SmootherDevice, RunDownloadsOnceAndMatchesTheCpuRun) {
  const Mesh mesh = testing::grid_mesh({10, 9, testing::GridCells::Triangles, 0.3, 3});
  ASSERT_EQ(count_invalid_elements(mesh), 0u);
  {
    SmoothOptions o = cycles_only();
    o.stop.cycles = 50;
    BackendCalls calls;
    Smoother cpu(mesh, o);
    Smoother dev = on_test_backend(mesh, o, &calls);
    const RunReport a = cpu.run(), b = dev.run();
    expect_same_run(a, b, "50 cycles");
    EXPECT_EQ(calls.cycles, 50);
    EXPECT_EQ(calls.uploads, 1);
    EXPECT_EQ(calls.position_uploads, 0);
    EXPECT_EQ(calls.downloads, 1);  // the end of run(), nothing per cycle
    EXPECT_EQ(dev.device_status().downloads, 1u);
    EXPECT_EQ(dev.device_status().uploads, 1u);
    EXPECT_TRUE(same_positions(cpu.mesh().points, dev.mesh().points));
    EXPECT_EQ(calls.downloads, 1);  // reading after run() needs no second download
  }
  {  // The default pipeline: stopping rule, best state, finish pass and polish on the host.
    SmoothOptions o;
    o.keep_history = false;
    BackendCalls calls;
    Smoother cpu(mesh, o);
    Smoother dev = on_test_backend(mesh, o, &calls);
    const RunReport a = cpu.run(), b = dev.run();
    expect_same_run(a, b, "default run");
    EXPECT_TRUE(a.finished);
    EXPECT_EQ(calls.downloads, 1);
    EXPECT_EQ(calls.cycles, int(b.cycles.size()));
    EXPECT_TRUE(same_positions(cpu.mesh().points, dev.mesh().points));
  }
}

TEST(SmootherDevice, BestStateIsKeptOnTheDevice) {
  // Under the min-angle metric SSO's cycles (which raise the radius ratio) lower the mean after a
  // few cycles on this mesh (checked on the CPU below), so run() goes back to its best state.
  const Mesh mesh = testing::grid_mesh({8, 7, testing::GridCells::Triangles, 0.3, 1});
  SmoothOptions o = cycles_only();
  o.stop.cycles = 30;
  o.metric = Metric::MinAngle;
  Smoother cpu(mesh, o);
  const RunReport a = cpu.run();
  ASSERT_LT(a.best_cycle, int(a.cycles.size())) << "the last cycle was the best";
  ASSERT_GT(a.best_cycle, 0);
  BackendCalls calls;
  Smoother dev = on_test_backend(mesh, o, &calls);
  const RunReport b = dev.run();
  expect_same_run(a, b, "best state");
  EXPECT_EQ(calls.restores, 1);
  EXPECT_EQ(calls.checkpoints, b.best_cycle);  // one per improving cycle: each one was the best
  EXPECT_EQ(calls.downloads, 1);
  EXPECT_EQ(calls.position_uploads, 0);
  EXPECT_TRUE(same_positions(cpu.mesh().points, dev.mesh().points));
}

TEST(SmootherDevice, PositionsAreDownloadedOnlyWhenRead) {
  const Mesh mesh = testing::grid_mesh({8, 8, testing::GridCells::Triangles, 0.3, 5});
  BackendCalls calls;
  Smoother dev = on_test_backend(mesh, cycles_only(), &calls);
  for (int c = 0; c < 5; ++c) dev.step();
  EXPECT_EQ(calls.downloads, 0);
  dev.mesh();
  EXPECT_EQ(calls.downloads, 1);
  dev.mesh();
  EXPECT_EQ(calls.downloads, 1);  // still current
  dev.step();
  dev.qualities();
  EXPECT_EQ(calls.downloads, 2);
  dev.step();
  dev.explain_worst(3);
  EXPECT_EQ(calls.downloads, 3);
  dev.step();
  dev.finish();
  EXPECT_EQ(calls.downloads, 4);
  // With history, every step's snapshot reads the positions: one download per cycle.
  SmoothOptions h = cycles_only();
  h.keep_history = true;
  BackendCalls hcalls;
  Smoother hist = on_test_backend(mesh, h, &hcalls);
  for (int c = 0; c < 4; ++c) hist.step();
  EXPECT_EQ(hcalls.downloads, 4);
  EXPECT_EQ(hist.history().size(), 5u);
  hist.mesh();
  EXPECT_EQ(hcalls.downloads, 4);
}

TEST(SmootherDevice, HostEditsAreSentBeforeTheNextCycle) {
  const Mesh mesh = testing::grid_mesh({9, 8, testing::GridCells::Triangles, 0.3, 7});
  SmoothOptions o = cycles_only();
  o.keep_history = true;  // for jump_to
  BackendCalls calls;
  Smoother cpu(mesh, o);
  Smoother dev = on_test_backend(mesh, o, &calls);
  step_both(cpu, dev, 3, "start");

  // New positions: uploaded at the next cycle, once.
  std::vector<Vec3> moved = cpu.mesh().points;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (size_t i = 0; i < moved.size(); ++i)
    if (cpu.movable()[i]) moved[i].x += jitter(rng);
  cpu.set_positions(moved);
  dev.set_positions(moved);
  EXPECT_EQ(calls.position_uploads, 0);
  step_both(cpu, dev, 3, "set_positions");
  EXPECT_EQ(calls.position_uploads, 1);

  // Pins: the movable flags go up again.
  std::vector<uint8_t> pins = cpu.mesh().pinned;
  for (size_t i = 0; i < pins.size(); i += 5) pins[i] = 1;
  cpu.set_pinned_flags(pins);
  dev.set_pinned_flags(pins);
  step_both(cpu, dev, 3, "set_pinned_flags");
  EXPECT_EQ(calls.movable_uploads, 1);
  cpu.set_pinned(10, false);
  dev.set_pinned(10, false);
  step_both(cpu, dev, 2, "set_pinned");
  EXPECT_EQ(calls.movable_uploads, 2);

  // Live option changes: the parameters go up again.
  cpu.options().sso.stretch = dev.options().sso.stretch = 1.3;
  step_both(cpu, dev, 2, "stretch");
  EXPECT_EQ(calls.param_uploads, 1);
  cpu.options().sso.weights = dev.options().sso.weights = WeightMode::QualityGain;
  step_both(cpu, dev, 2, "weights");
  cpu.options().guard.partial_rounds = dev.options().guard.partial_rounds = 0;
  step_both(cpu, dev, 2, "guard rounds");
  cpu.options().metric = dev.options().metric = Metric::MeanRatio;
  step_both(cpu, dev, 2, "metric");
  EXPECT_EQ(calls.param_uploads, 4);

  // Undo to a snapshot, reset, and the sequential passes on the host.
  const int before_jumps = calls.position_uploads;
  cpu.jump_to(2);
  dev.jump_to(2);
  step_both(cpu, dev, 2, "jump_to");
  cpu.reset();
  dev.reset();
  step_both(cpu, dev, 2, "reset");
  cpu.finish();
  dev.finish();
  step_both(cpu, dev, 2, "finish");
  cpu.polish();
  dev.polish();
  step_both(cpu, dev, 2, "polish");
  EXPECT_EQ(calls.position_uploads, before_jumps + 4);
  EXPECT_EQ(calls.uploads, 1);  // the mesh itself went up once
  EXPECT_EQ(cpu.history().size(), dev.history().size());
  for (size_t i = 0; i < cpu.history().size(); ++i)
    EXPECT_TRUE(same_positions(cpu.history()[i], dev.history()[i])) << "snapshot " << i;
}

TEST(SmootherDevice, SwitchingDeviceLiveContinuesFromTheSameState) {
  const Mesh mesh = testing::honeycomb(5, 5, 0.3, 2);
  BackendCalls calls;
  Smoother cpu(mesh, cycles_only());
  Smoother dev = on_test_backend(mesh, cycles_only(), &calls);
  step_both(cpu, dev, 3, "auto");
  dev.options().device = CycleDevice::Cpu;
  step_both(cpu, dev, 3, "cpu");
  EXPECT_EQ(calls.cycles, 3);
  EXPECT_EQ(dev.device_label(), "CPU");
  dev.options().device = CycleDevice::Auto;
  step_both(cpu, dev, 3, "auto again");
  EXPECT_EQ(calls.cycles, 6);
  EXPECT_EQ(calls.position_uploads, 1);  // the CPU cycles' positions
  // The method changes live: laplace runs on the CPU, from the device's positions.
  cpu.options().method = dev.options().method = SmoothMethod::Laplace;
  step_both(cpu, dev, 2, "laplace");
  EXPECT_EQ(calls.cycles, 6);
  EXPECT_NE(dev.device_status().cpu_reason.find("sso"), std::string::npos);
}

/// The plain CPU Smoother and one on the test backend, from the same mesh and options.
struct CpuAndDevice {
  std::unique_ptr<BackendCalls> owned_calls = std::make_unique<BackendCalls>();
  BackendCalls& calls = *owned_calls;
  Smoother cpu, dev;
  CpuAndDevice(const Mesh& mesh, const SmoothOptions& o)
      : cpu(mesh, o), dev(on_test_backend(mesh, o, owned_calls.get())) {}
};

/// Under `o`, both smoothers step alike and the backend runs no cycle; `dev` is left for more.
void expect_runs_on_cpu(CpuAndDevice& s, int steps, const std::string& what) {
  step_both(s.cpu, s.dev, steps, what);
  EXPECT_EQ(s.calls.cycles, 0) << what;
  EXPECT_FALSE(s.dev.device_status().cpu_reason.empty()) << what;
  EXPECT_EQ(s.dev.device_label().rfind("CPU (", 0), 0u) << what << ": " << s.dev.device_label();
}

/// With device cuda, the next step refuses with a message naming `what`.
void expect_cuda_refuses(Smoother& dev, const std::string& what) {
  dev.options().device = CycleDevice::Cuda;
  try {
    dev.step();
    ADD_FAILURE() << "device cuda ran " << what;
  } catch (const MeshError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("device cuda: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(SmootherDevice, UnsupportedOptionsRunOnTheCpuOrRefuse) {
  const Mesh mesh = testing::grid_mesh({7, 7, testing::GridCells::Quads, 0.3, 4});
  SmoothOptions slide = cycles_only(), jacobian = cycles_only(), getme = cycles_only(),
                unguarded = cycles_only();
  slide.boundary.mode = BoundaryMode::Slide;
  jacobian.metric = Metric::ScaledJacobian;  // a metric the backend lacks
  getme.method = SmoothMethod::Getme;
  unguarded.guard.enabled = false;  // the default variant's node search may be needed: the CPU
  CpuAndDevice s(mesh, slide), j(mesh, jacobian), g(mesh, getme), u(mesh, unguarded);
  expect_runs_on_cpu(s, 3, "slide");
  expect_cuda_refuses(s.dev, "slide");
  expect_runs_on_cpu(j, 2, "scaled-jacobian");
  expect_cuda_refuses(j.dev, "scaled-jacobian");
  expect_runs_on_cpu(g, 2, "getme");
  expect_cuda_refuses(g.dev, "sso");
  expect_runs_on_cpu(u, 2, "guard off");
  // Surfaces (SSO-QEM) run on the CPU, and nothing goes up.
  NoisySphereOptions n;
  n.subdivisions = 2;
  CpuAndDevice sphere(generate_noisy_sphere(n).mesh, cycles_only());
  expect_runs_on_cpu(sphere, 2, "surface");
  EXPECT_EQ(sphere.calls.uploads, 0);
  expect_cuda_refuses(sphere.dev, "surface");
}

TEST(SmootherDevice, TangledCyclesRunOnTheCpuThenTheDevice) {
  TangledOptions t;
  t.target_elements = 300;
  const Mesh mesh = generate_tangled(t).mesh;
  ASSERT_GT(count_invalid_elements(mesh), 0u);
  BackendCalls calls;
  Smoother cpu(mesh, cycles_only());
  Smoother dev = on_test_backend(mesh, cycles_only(), &calls);
  EXPECT_NE(dev.device_label().find("tangled"), std::string::npos) << dev.device_label();
  int tangled_cycles = 0;
  for (int c = 0; c < 30; ++c) {
    const bool tangled = count_invalid_elements(cpu.mesh()) > 0;
    tangled_cycles += tangled;
    const CycleReport a = cpu.step(), b = dev.step();
    expect_same_report(a, b, "cycle " + std::to_string(c + 1));
  }
  EXPECT_TRUE(same_positions(cpu.mesh().points, dev.mesh().points));
  ASSERT_GT(tangled_cycles, 0);
  ASSERT_LT(tangled_cycles, 30) << "never untangled";
  EXPECT_EQ(calls.cycles, 30 - tangled_cycles);
  // The whole pipeline too.
  BackendCalls rcalls;
  Smoother cpu_run(mesh, SmoothOptions{});
  Smoother dev_run = on_test_backend(mesh, SmoothOptions{}, &rcalls);
  expect_same_run(cpu_run.run(), dev_run.run(), "tangled run");
  EXPECT_TRUE(same_positions(cpu_run.mesh().points, dev_run.mesh().points));
  EXPECT_GT(rcalls.cycles, 0);
}

TEST(SmootherDevice, WithoutAGpuAutoRunsOnTheCpuAndCudaRefusesInOneLine) {
  const CudaProbe probe = probe_cuda();
  if (probe.available) GTEST_SKIP() << "a CUDA device is present: " << probe.message;
  const Mesh mesh = testing::grid_mesh({6, 6, testing::GridCells::Triangles, 0.3, 1});
  SmoothOptions o = cycles_only();
  o.device = CycleDevice::Auto;
  Smoother cpu(mesh, cycles_only()), dev(mesh, o);
  EXPECT_EQ(dev.device_label().rfind("CPU (no CUDA device: ", 0), 0u) << dev.device_label();
  step_both(cpu, dev, 3, "auto without a GPU");
  EXPECT_EQ(dev.device_status().cycles_on_device, 0);
  o.device = CycleDevice::Cuda;
  try {
    Smoother refused(mesh, o);
    ADD_FAILURE() << "device cuda without a GPU was accepted";
  } catch (const MeshError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("no CUDA device: ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace meshsmooth
