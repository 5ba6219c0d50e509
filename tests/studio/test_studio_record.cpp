// The session recorder (recorder.h) and the script lines it writes (script_text): every
// command reads back as itself; a recorded session replays to the same positions and pins.
// GL-free (studio_logic_tests).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "app/studio/commands.h"
#include "app/studio/document.h"
#include "app/studio/recorder.h"
#include "app/studio/script.h"
#include "tests/support/test_meshes.h"

namespace meshsmooth::studio {
namespace {

Command make(CommandKind k, long n = 0, std::string text = {}) {
  Command c;
  c.kind = k;
  c.n = n;
  c.text = std::move(text);
  return c;
}

bool same(const Command& a, const Command& b) {
  return a.kind == b.kind && a.text == b.text && a.a == b.a && a.b == b.b && a.c == b.c &&
         a.d == b.d && a.n == b.n && a.value == b.value;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(StudioScriptText, EveryCommandWithAWordReadsBackAsItself) {
  std::vector<Command> commands;
  for (const CommandInfo& row : command_table()) {
    if (!row.word) continue;
    Command c = make(row.kind);
    switch (row.script_args) {
      case ScriptArgs::None:
        break;
      case ScriptArgs::Path:
        c.text = "some dir/mesh file.off";
        break;
      case ScriptArgs::Word:
        c.text = "stats";
        break;
      case ScriptArgs::OnOff:
        c.n = 1;
        break;
      case ScriptArgs::Integer:
      case ScriptArgs::Cycles:
      case ScriptArgs::Chunks:
        c.n = 7;
        break;
      case ScriptArgs::Number:
      case ScriptArgs::Interval:
      case ScriptArgs::Box:
        c.a = 0.1;  // no short decimal holds 0.1 exactly: 17 digits must come back bit for bit
        c.b = 1.0 / 3;
        c.c = -2.5e-300;
        c.d = 12345.678901234567;
        if (row.script_args != ScriptArgs::Box) c.c = c.d = 0;
        if (row.script_args == ScriptArgs::Number) c.b = 0;
        break;
      case ScriptArgs::ColourRange:
        c.text = "fixed";
        c.a = 0.1;
        c.b = 0.7;
        break;
    }
    commands.push_back(c);
  }
  commands.push_back(make(CommandKind::SetRange, 0, "auto"));
  commands.push_back(make(CommandKind::SetProgressive, -1));
  commands.push_back(make(CommandKind::SetProgressive, 0));
  Command option = make(CommandKind::SetOption, 0, "stretch");
  option.value = "1.5";
  commands.push_back(option);
  ASSERT_GT(commands.size(), 30u);
  for (const Command& c : commands) {
    const std::optional<std::string> line = script_text(c);
    ASSERT_TRUE(line) << int(c.kind);
    const std::optional<Command> back = parse_script_line(*line);
    ASSERT_TRUE(back) << *line;
    EXPECT_TRUE(same(*back, c)) << *line;
  }
  // What the UI alone issues has no line; a path with '#' would lose its tail to the comment.
  EXPECT_FALSE(script_text(make(CommandKind::TogglePlay)));
  EXPECT_FALSE(script_text(make(CommandKind::Export, 0, "a#b.off")));
}

TEST(StudioRecorder, ARecordedSessionReplaysToTheSamePositionsAndPins) {
  testing::GridOptions g;
  g.nx = g.ny = 6;
  g.jitter = 0.35;
  const Mesh mesh = testing::grid_mesh(g);
  const std::string path = ::testing::TempDir() + "studio_record.txt";
  Document live;
  live.load(mesh, "grid");
  SessionRecorder recorder(path);
  live.command_applied = [&](const Command& c) { recorder.applied(live, c); };
  apply(live, make(CommandKind::Step, 2));
  apply(live, make(CommandKind::Step, 3));  // merges with the line before: "step 5"
  apply(live, make(CommandKind::TogglePin, 10));
  apply(live, make(CommandKind::TogglePin, 0));               // a boundary node: unpinned
  EXPECT_FALSE(apply(live, make(CommandKind::Pin, 999)).ok);  // failed: not recorded
  apply(live, make(CommandKind::Step, 4));
  apply(live, make(CommandKind::Undo));
  apply(live, make(CommandKind::TogglePlay));  // no line: its cycles are recorded as they run
  recorder.adopted_cycles(2);                  // a background job's cycles
  EXPECT_EQ(recorder.lines(),
            (std::vector<std::string>{"step 5", "pin 10", "unpin 0", "step 4", "undo", "step 2"}));
  // The file holds them (after its comment line), and replays to the same state.
  const std::string text = read_file(path);
  EXPECT_NE(text.find("\nstep 5\npin 10\nunpin 0\nstep 4\nundo\nstep 2\n"), std::string::npos);
  Document replay;
  replay.load(mesh, "grid");
  for (const std::string& l : recorder.lines())
    ASSERT_TRUE(apply(replay, *parse_script_line(l)).ok);
  live.playing = false;
  live.step(2);  // what the background job ran
  ASSERT_EQ(replay.mesh().points.size(), live.mesh().points.size());
  for (size_t i = 0; i < live.mesh().points.size(); ++i) {
    EXPECT_EQ(replay.mesh().points[i].x, live.mesh().points[i].x) << i;
    EXPECT_EQ(replay.mesh().points[i].y, live.mesh().points[i].y) << i;
  }
  EXPECT_EQ(replay.mesh().pinned, live.mesh().pinned);
  std::remove(path.c_str());
}

}  // namespace meshsmooth::studio
