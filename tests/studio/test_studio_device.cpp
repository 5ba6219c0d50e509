// The editor's choice of where the cycles run (Document::cycle_device, SmoothOptions::device
// auto), GL-free: without a GPU the document says CPU and smooths exactly as the CPU engine;
// with a backend standing in for the GPU (tests/support/cpu_cycle_backend.h) it says so, gives the
// same states, and reads the positions back once per cycle shown (each cycle is an undo step).
#include <gtest/gtest.h>

#include <cstring>

#include "app/studio/commands.h"
#include "app/studio/document.h"
#include "core/smoother/cycle_backend.h"
#include "core/smoother/smoother.h"
#include "tests/support/cpu_cycle_backend.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth::studio {
namespace {

Mesh grid() {
  return meshsmooth::testing::grid_mesh({8, 8, meshsmooth::testing::GridCells::Triangles, 0.3, 2});
}

Command command(CommandKind k, long n = 0) {
  Command c;
  c.kind = k;
  c.n = n;
  return c;
}

bool same_positions(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

/// The CPU engine on the document's start: boundary pinned (load() pins it), no history.
std::vector<Vec3> cpu_after(int cycles) {
  SmoothOptions o;
  o.keep_history = false;
  Mesh m = grid();
  for (size_t i = 0; i < m.num_nodes(); ++i)
    if (m.boundary[i]) m.pinned[i] = 1;
  Smoother s(std::move(m), o);
  for (int c = 0; c < cycles; ++c) s.step();
  return s.mesh().points;
}

TEST(StudioDevice, WithoutAGpuTheDocumentSaysCpuAndSmoothsAsBefore) {
  const CudaProbe probe = probe_cuda();
  if (probe.available) GTEST_SKIP() << "a CUDA device is present: " << probe.message;
  Document doc;
  EXPECT_EQ(doc.smooth_options().device, CycleDevice::Auto);
  doc.load(grid(), "grid");
  EXPECT_EQ(doc.cycle_device().rfind("CPU (no CUDA device: ", 0), 0u) << doc.cycle_device();
  ASSERT_TRUE(apply(doc, command(CommandKind::Step, 4)).ok);
  EXPECT_EQ(doc.cycle_device().rfind("CPU (no CUDA device: ", 0), 0u) << doc.cycle_device();
  EXPECT_TRUE(same_positions(doc.mesh().points, cpu_after(4)));
}

TEST(StudioDevice, OnADeviceTheDocumentSaysSoAndReadsOncePerCycle) {
  meshsmooth::testing::BackendCalls calls;
  Document doc;
  doc.cycle_backend_factory = [&calls] {
    return std::make_unique<meshsmooth::testing::CpuCycleBackend>(&calls);
  };
  doc.load(grid(), "grid");
  ASSERT_TRUE(apply(doc, command(CommandKind::Step, 5)).ok);
  EXPECT_EQ(doc.cycle_device(), "GPU test CPU backend");
  EXPECT_EQ(calls.cycles, 5);
  EXPECT_EQ(calls.downloads, 5);  // each cycle is an undo step: one read per cycle, no more
  EXPECT_TRUE(same_positions(doc.mesh().points, cpu_after(5)));
  // Undo: the engine continues from the state shown, which goes up to the device again.
  ASSERT_TRUE(apply(doc, command(CommandKind::Undo)).ok);
  ASSERT_TRUE(apply(doc, command(CommandKind::Step, 1)).ok);
  EXPECT_EQ(calls.position_uploads, 1);
  EXPECT_TRUE(same_positions(doc.mesh().points, cpu_after(5)));
  // An option the device lacks: the next cycles run on the CPU, and the document says why.
  Command slide = command(CommandKind::SetOption);
  slide.text = "boundary";
  slide.value = "slide";
  ASSERT_TRUE(apply(doc, slide).ok);
  ASSERT_TRUE(apply(doc, command(CommandKind::Step, 1)).ok);
  EXPECT_EQ(calls.cycles, 6);
  EXPECT_NE(doc.cycle_device().find("slide"), std::string::npos) << doc.cycle_device();
  bool logged = false;
  for (const LogLine& l : doc.log_lines())
    logged = logged || l.text.rfind("cycles on CPU (", 0) == 0;
  EXPECT_TRUE(logged) << "no log line says the cycles moved to the CPU";
}

TEST(StudioDevice, BackgroundCyclesOnADeviceMatchTheCpu) {
  meshsmooth::testing::BackendCalls calls;
  Document doc;
  doc.cycle_backend_factory = [&calls] {
    return std::make_unique<meshsmooth::testing::CpuCycleBackend>(&calls);
  };
  doc.background_jobs = true;
  doc.load(grid(), "grid");
  ASSERT_TRUE(apply(doc, command(CommandKind::Step, 4)).ok);
  doc.finish_job();  // the engine ran on the worker thread
  EXPECT_EQ(doc.cycle(), 4);
  EXPECT_EQ(calls.cycles, 4);
  EXPECT_EQ(calls.downloads, 4);
  EXPECT_TRUE(same_positions(doc.mesh().points, cpu_after(4)));
}

}  // namespace
}  // namespace meshsmooth::studio
