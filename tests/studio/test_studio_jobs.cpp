// The editor's engine jobs (issue 16: the worst-element pass and the whole default run never
// block the window) and the bounds of the script's words (issue 15): a background run or pass
// gives the same positions as the synchronous one and as the engine's own run; a cancelled
// background run is recorded so that it replays to the same positions; every numeric script
// argument is bounded; the overwrite question sees a pins file. GL-free (studio_logic_tests).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/studio/commands.h"
#include "app/studio/document.h"
#include "app/studio/recorder.h"
#include "app/studio/script.h"
#include "core/mesh/error.h"
#include "core/smoother/smoother.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth::studio {
namespace {

Mesh jittered_grid(int n) {
  testing::GridOptions g;
  g.nx = g.ny = n;
  g.jitter = 0.35;
  return testing::grid_mesh(g);
}

Command make(CommandKind k, long n = 0) {
  Command c;
  c.kind = k;
  c.n = n;
  return c;
}

Command option(const char* key, const char* value) {
  Command c;
  c.kind = CommandKind::SetOption;
  c.text = key;
  c.value = value;
  return c;
}

void expect_same_points(const Document& a, const std::vector<Vec3>& b) {
  ASSERT_EQ(a.mesh().points.size(), b.size());
  for (size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(a.mesh().points[i].x, b[i].x) << i;
    EXPECT_EQ(a.mesh().points[i].y, b[i].y) << i;
  }
}

}  // namespace

TEST(StudioJobs, BackgroundRunAndPassEqualTheSynchronousOnesAndTheEngines) {
  const Mesh mesh = jittered_grid(12);
  for (CommandKind kind : {CommandKind::Run, CommandKind::Finish}) {
    Document sync, async;
    sync.load(mesh, "grid");
    async.load(mesh, "grid");
    async.background_jobs = true;
    ASSERT_TRUE(apply(sync, make(kind)).ok);
    ASSERT_TRUE(apply(async, make(kind)).ok);
    if (async.busy()) {  // the window shows the state before and refuses edits until adopted
      expect_same_points(async, mesh.points);
      EXPECT_FALSE(apply(async, make(CommandKind::Pin, 40)).ok);
    }
    async.finish_job();
    EXPECT_FALSE(async.busy());
    expect_same_points(async, sync.mesh().points);
    EXPECT_EQ(async.cycle(), sync.cycle());
    EXPECT_EQ(async.quality(), sync.quality());
    ASSERT_EQ(async.convergence().size(), sync.convergence().size());
    EXPECT_EQ(async.convergence().back().mean, sync.convergence().back().mean);
    // One undo step goes back to the mesh as loaded.
    ASSERT_TRUE(apply(async, make(CommandKind::Undo)).ok);
    expect_same_points(async, mesh.points);
    EXPECT_EQ(async.cycle(), 0);
  }
  // The editor's default run is the engine's (what `meshsmooth smooth` runs): the same
  // positions, bit for bit, and it raised the mean.
  Document doc;
  doc.load(mesh, "grid");
  ASSERT_TRUE(apply(doc, make(CommandKind::Run)).ok);
  Mesh pinned = mesh;
  pinned.pinned = doc.mesh().pinned;  // the editor pins the boundary, as the engine does
  Smoother engine(pinned);
  engine.run();
  expect_same_points(doc, engine.mesh().points);
  EXPECT_GT(doc.convergence().back().mean, doc.convergence().front().mean);
  EXPECT_GT(doc.cycle(), 0);
}

TEST(StudioJobs, ACancelledBackgroundRunIsRecordedToReplayTheSamePositions) {
  const Mesh mesh = jittered_grid(30);
  const std::string path = ::testing::TempDir() + "studio_jobs_record.txt";
  Document live;
  live.load(mesh, "grid");
  SessionRecorder recorder(path);
  live.command_applied = [&](const Command& c) { recorder.applied(live, c); };
  live.background_jobs = true;
  ASSERT_TRUE(apply(live, option("tol", "0")).ok);  // no early stop: only the cancel ends it
  ASSERT_TRUE(apply(live, option("cycles", "100000")).ok);
  ASSERT_TRUE(apply(live, make(CommandKind::Run)).ok);
  ASSERT_TRUE(apply(live, make(CommandKind::Cancel)).ok);
  live.finish_job();
  const long cycles = live.cycle();
  ASSERT_LT(cycles, 100000);
  recorder.adopted_run(cycles, true, 100000);
  const std::vector<std::string> want = {
      "tol 0", "cycles 100000", "cycles " + std::to_string(cycles), "run", "cycles 100000"};
  EXPECT_EQ(recorder.lines(), want);
  Document replay;
  replay.load(mesh, "grid");
  for (const std::string& l : recorder.lines())
    ASSERT_TRUE(apply(replay, *parse_script_line(l)).ok) << l;
  expect_same_points(replay, live.mesh().points);
  EXPECT_EQ(replay.smooth_options().stop.cycles, 100000);
  std::filesystem::remove(path);
}

TEST(StudioJobs, EveryNumericScriptArgumentIsBounded) {
  // Each fails as the line is read, naming the word and its bounds or what is wrong.
  const std::vector<std::pair<const char*, const char*>> refused = {
      {"step 100001", "out of range [1, 100000]"},
      {"step 99999999999999999999", "out of range [1, 100000]"},
      {"pin 2147483648", "out of range [-1, 2147483647]"},
      {"jump -2", "out of range [-1, 2147483647]"},
      {"progressive 0", "out of range [1, 1000000]"},
      {"range nan 1", "not a finite number"},
      {"select-range 0 inf", "not a finite number"},
      {"stretch inf", "not a finite number"},
      {"cycles 99999999999999999999999", "out of range"},
  };
  for (const auto& [line, why] : refused) {
    try {
      parse_script_line(line);
      ADD_FAILURE() << "accepted '" << line << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << line << ": " << e.what();
    }
  }
  EXPECT_EQ(parse_script_line("step 100000")->n, 100000);
  EXPECT_EQ(parse_script_line("pin 2147483647")->n, 2147483647);
  // The window's own counts are read with the file (naming the line).
  const std::string path = ::testing::TempDir() + "studio_jobs_frames.txt";
  for (const char* frames : {"frames 2147483648", "frames 100001", "frames 0"}) {
    std::ofstream(path) << "fit\n" << frames << "\n";
    try {
      read_script(path);
      ADD_FAILURE() << "accepted '" << frames << "'";
    } catch (const MeshError& e) {
      EXPECT_NE(std::string(e.what()).find(":2: frames: "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("out of range [1, 100000]"), std::string::npos)
          << e.what();
    }
  }
  std::ofstream(path) << "frames 100000\n";
  EXPECT_EQ(read_script(path).at(0).wait_frames, 100000);
  std::filesystem::remove(path);
}

TEST(StudioJobs, TheOverwriteQuestionSeesTheMeshAndItsPinsFile) {
  const std::string dir = ::testing::TempDir() + "studio_jobs_export/";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string mesh = dir + "out.off", pins = dir + "out.pins";
  EXPECT_TRUE(export_targets_present(mesh).empty());
  std::ofstream(pins) << "# written by hand\n3\n";
  EXPECT_EQ(export_targets_present(mesh), std::vector<std::string>{pins});
  std::ofstream(mesh) << "OFF\n";
  EXPECT_EQ(export_targets_present(mesh), (std::vector<std::string>{mesh, pins}));
  std::filesystem::remove_all(dir);
}

}  // namespace meshsmooth::studio
