// The CLI's progress line, driven by a fake clock into a string.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "app/cli/progress.h"

using meshsmooth::cli::Progress;
using meshsmooth::cli::ProgressOptions;

TEST(Progress, SilentWhenWorkIsQuick) {
  // Work that ends before the 1 s delay prints nothing, not even a newline.
  std::ostringstream out;
  double t = 0;
  {
    Progress p("smooth", 100, {}, out, true, [&t] { return t; });
    for (int i = 1; i <= 100; ++i) {
      t = 0.009 * i;  // 0.9 s in all
      p.update(uint64_t(i));
    }
  }
  EXPECT_EQ(out.str(), "");
}

TEST(Progress, SilentWhenNotATerminal) {
  // Disabled (stderr not a terminal): nothing, however long the work takes.
  std::ostringstream out;
  double t = 0;
  Progress p("smooth", 10, {}, out, false, [&t] { return t; });
  for (int i = 1; i <= 10; ++i) t = 10.0 * i, p.update(uint64_t(i));
  p.finish();
  EXPECT_EQ(out.str(), "");
}

TEST(Progress, RedrawsInPlaceAfterDelayAndEndsWithNewline) {
  std::ostringstream out;
  double t = 0;
  Progress p("smooth", 4, {}, out, true, [&t] { return t; });
  t = 0.5;
  p.update(1);  // before the delay: nothing
  EXPECT_EQ(out.str(), "");
  t = 1.5;
  p.update(2, "min 0.31");
  EXPECT_EQ(out.str(), "\rsmooth:  50% (2/4)  1.5 s  min 0.31");
  t = 1.55;
  p.update(3);  // within the 0.1 s redraw interval: not drawn
  EXPECT_EQ(out.str(), "\rsmooth:  50% (2/4)  1.5 s  min 0.31");
  t = 2.0;
  p.update(4);
  p.finish();
  p.finish();  // idempotent
  // The shorter line blanks the rest of the longer one ("  min 0.31" = 10 characters); finish
  // redraws the final state (already blank beyond it) and ends the line.
  const std::string expected =
      "\rsmooth:  50% (2/4)  1.5 s  min 0.31"
      "\rsmooth: 100% (4/4)  2.0 s" +
      std::string(10, ' ') + "\rsmooth: 100% (4/4)  2.0 s\n";
  EXPECT_EQ(out.str(), expected);
  // Only carriage returns before the final newline: each redraw overwrites one line.
  EXPECT_EQ(out.str().find('\n'), out.str().size() - 1);
}

TEST(Progress, UnknownTotalShowsCount) {
  std::ostringstream out;
  double t = 2;
  {
    Progress p("generate", 0, {}, out, true, [&t] { return t; });
    t = 3.25;
    p.update(1234);
  }
  EXPECT_EQ(out.str(), "\rgenerate: 1234  1.2 s\rgenerate: 1234  1.2 s\n");
}

TEST(StageProgress, TickerDrawsTheCurrentStageWhileItRuns) {
  std::ostringstream out;
  {
    meshsmooth::cli::StageProgress p("convert", {"reading a.obj", "writing b.vtk"}, {0.0, 0.01},
                                     out, true);
    p.begin(1);
    // No update call while the stage runs: only the ticker can draw it.
    for (int i = 0; i < 200 && out.str().find("writing b.vtk") == std::string::npos; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const std::string s = out.str();
  EXPECT_NE(s.find("convert: "), std::string::npos);
  EXPECT_NE(s.find("writing b.vtk"), std::string::npos);
  EXPECT_EQ(s.back(), '\n');  // the line is ended when the work is done
}

TEST(StageProgress, SilentWhenDisabled) {
  std::ostringstream out;
  {
    meshsmooth::cli::StageProgress p("convert", {"reading", "writing"}, {0.0, 0.01}, out, false);
    p.begin(1);
  }
  EXPECT_TRUE(out.str().empty());
}
