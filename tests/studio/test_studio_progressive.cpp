// The progressive full redraw's budgeting (render/progressive_schedule.h), GL-free: every chunk
// of a pass is handed out exactly once and in drawing order whatever the per-frame budgets, a
// restart begins a new complete pass, and the budget converges on the frame target from
// measured times, drops at once after a slow frame and grows at most twofold a frame.
#include <gtest/gtest.h>

#include <random>

#include "app/studio/commands.h"
#include "app/studio/script.h"
#include "render/progressive_schedule.h"

namespace meshsmooth::render {
namespace {

// Random parts: runs of primitives (some empty, some parts empty), increasing within a part as
// culled runs are, the chunk size a few primitives so runs span several chunks.
std::vector<PrimitiveRuns> random_parts(std::mt19937& rng) {
  std::vector<PrimitiveRuns> parts(1 + rng() % 5);
  for (PrimitiveRuns& p : parts) {
    uint32_t at = rng() % 7;
    const size_t runs = rng() % 4;
    for (size_t r = 0; r < runs; ++r) {
      const uint32_t count = rng() % 30;  // 0 allowed: an empty run is skipped
      p.push_back({at, count});
      at += count + rng() % 9;
    }
  }
  return parts;
}

// Primitives of each part, expanded in order.
std::vector<std::vector<uint32_t>> primitives(const std::vector<PrimitiveRuns>& parts) {
  std::vector<std::vector<uint32_t>> out(parts.size());
  for (size_t i = 0; i < parts.size(); ++i)
    for (const auto& r : parts[i])
      for (uint32_t k = 0; k < r[1]; ++k) out[i].push_back(r[0] + k);
  return out;
}

TEST(StudioProgressive, EveryPrimitiveOnceInDrawingOrderForAnyBudgets) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<PrimitiveRuns> parts = random_parts(rng);
    const size_t chunk = 1 + rng() % 6;
    size_t expected_chunks = 0;
    for (const auto& p : parts)
      for (const auto& r : p) expected_chunks += (r[1] + chunk - 1) / chunk;
    ProgressiveSchedule s;
    s.restart(parts, chunk);
    EXPECT_EQ(s.total_chunks(), expected_chunks);
    // Drawn order: (part, primitive) as handed out over the frames.
    std::vector<std::vector<uint32_t>> drawn(parts.size());
    size_t last_part = 0, frames = 0;
    while (!s.done()) {
      const size_t budget = rng() % 4;  // 0 still hands out one chunk
      const size_t before = s.chunks_handed_out();
      const std::vector<DrawPiece> pieces = s.next(budget);
      ASSERT_FALSE(pieces.empty());
      const size_t handed = s.chunks_handed_out() - before;
      EXPECT_GE(handed, 1u);
      EXPECT_LE(handed, std::max<size_t>(1, budget));
      for (const DrawPiece& d : pieces) {
        ASSERT_LT(d.part, parts.size());
        EXPECT_GE(d.part, last_part);  // parts in order, never back
        EXPECT_GT(d.count, 0u);
        last_part = d.part;
        for (uint32_t k = 0; k < d.count; ++k) drawn[d.part].push_back(d.first + k);
      }
      ASSERT_LT(++frames, 10000u);
    }
    EXPECT_TRUE(s.complete());
    EXPECT_EQ(s.chunks_handed_out(), expected_chunks);
    EXPECT_TRUE(s.next(5).empty());
    EXPECT_EQ(drawn, primitives(parts));  // each exactly once, in the one-frame order
  }
}

TEST(StudioProgressive, PiecesAreCutAtChunkBoundariesOfTheirRun) {
  // One run of 10 primitives from 100, chunks of 4: [100, 104), [104, 108), [108, 110).
  ProgressiveSchedule s;
  s.restart({{{100, 10}}, {{7, 3}}}, 4);
  EXPECT_EQ(s.total_chunks(), 4u);
  std::vector<DrawPiece> p = s.next(1);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].first, 100u);
  EXPECT_EQ(p[0].count, 4u);
  // Two chunks: the rest of the run (6 primitives: merged into one draw call) - then the budget
  // is spent before the second part.
  p = s.next(2);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].first, 104u);
  EXPECT_EQ(p[0].count, 6u);
  p = s.next(8);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].part, 1u);
  EXPECT_EQ(p[0].first, 7u);
  EXPECT_EQ(p[0].count, 3u);
  EXPECT_TRUE(s.complete());
}

TEST(StudioProgressive, RestartBeginsANewCompletePassAndCancelIsNotComplete) {
  ProgressiveSchedule s;
  EXPECT_FALSE(s.complete());  // no pass yet
  const std::vector<PrimitiveRuns> parts{{{0, 40}}, {{0, 12}, {20, 8}}};
  s.restart(parts, 4);
  s.next(3);
  EXPECT_FALSE(s.done());
  // A change mid-pass: the new pass hands out everything again from the start.
  s.restart(parts, 4);
  EXPECT_EQ(s.chunks_handed_out(), 0u);
  std::vector<std::vector<uint32_t>> drawn(parts.size());
  while (!s.done())
    for (const DrawPiece& d : s.next(2))
      for (uint32_t k = 0; k < d.count; ++k) drawn[d.part].push_back(d.first + k);
  EXPECT_EQ(drawn, primitives(parts));
  EXPECT_EQ(s.chunks_handed_out(), 10u + 3u + 2u);
  s.restart(parts, 4);
  s.next(1);
  s.cancel();
  EXPECT_TRUE(s.done());
  EXPECT_FALSE(s.complete());
  // Nothing to draw (everything culled) is complete at once.
  s.restart({{}, {{5, 0}}}, 4);
  EXPECT_TRUE(s.complete());
  EXPECT_TRUE(s.next(1).empty());
}

TEST(StudioProgressive, BudgetConvergesOnTheTargetFromMeasuredTimes) {
  FrameBudgetOptions o;
  o.target_ms = 50;
  o.initial_chunks = 4;
  FrameBudget b(o);
  EXPECT_EQ(b.chunks(), 4u);
  // 0.8 ms a chunk: 50 / 0.8 = 62.5 -> 62 chunks, reached by doubling 4, 8, 16, 32, 62.
  std::vector<size_t> seen;
  for (int f = 0; f < 8; ++f) {
    const size_t n = b.chunks();
    seen.push_back(n);
    b.record(n, 0.8 * double(n));
  }
  EXPECT_EQ(seen, (std::vector<size_t>{4, 8, 16, 32, 62, 62, 62, 62}));
  EXPECT_DOUBLE_EQ(b.ms_per_chunk(), 0.8);
  // The machine gets four times slower (another process takes the cores): the next frame's
  // budget fits the target at the new cost at once: 50 / 3.2 = 15.6 -> 15.
  b.record(b.chunks(), 3.2 * double(b.chunks()));
  EXPECT_EQ(b.chunks(), 15u);
  // Faster again: the estimate halves the gap each frame (3.2 -> 2.0 -> 1.4 ms), and the budget
  // follows within the twofold growth: 50 / 2.0 = 25, 50 / 1.4 = 35.7.
  b.record(b.chunks(), 0.8 * double(b.chunks()));
  EXPECT_DOUBLE_EQ(b.ms_per_chunk(), 2.0);
  EXPECT_EQ(b.chunks(), 25u);
  b.record(b.chunks(), 0.8 * double(b.chunks()));
  EXPECT_EQ(b.chunks(), 35u);
  for (int f = 0; f < 40; ++f) b.record(b.chunks(), 0.8 * double(b.chunks()));
  EXPECT_NEAR(double(b.chunks()), 62.0, 1.0);
  // Every frame's predicted time stays within the target once converged.
  EXPECT_LE(double(b.chunks()) * 0.8, 50.0);
}

TEST(StudioProgressive, BudgetLeavesOutWhatTheFrameSpentElsewhere) {
  FrameBudgetOptions o;
  o.target_ms = 50;
  o.initial_chunks = 64;
  FrameBudget b(o);
  EXPECT_EQ(b.chunks(30), 64u);  // no measurement yet: nothing to convert the time with
  b.record(40, 40);              // 1 ms a chunk: 50 fit
  EXPECT_EQ(b.chunks(), 50u);
  EXPECT_EQ(b.chunks(0), 50u);
  EXPECT_EQ(b.chunks(30), 20u);  // a 30 ms re-upload leaves 20 ms
  EXPECT_EQ(b.chunks(90), 1u);   // over the target already: still one chunk, so it progresses
  EXPECT_EQ(b.chunks(), 50u);    // the next frame has the whole budget again
}

TEST(StudioProgressive, BudgetNeverBelowOneChunkAndIgnoresEmptyFrames) {
  FrameBudget b;
  b.record(0, 1000);  // nothing drawn: no information
  EXPECT_LT(b.ms_per_chunk(), 0);
  EXPECT_EQ(b.chunks(), b.options().initial_chunks);
  b.record(2, 900);  // one chunk alone is over the target: still one a frame, never zero
  EXPECT_EQ(b.chunks(), 1u);
  b.record(1, 0);  // a faster frame halves the estimate: 225 ms, still one chunk
  EXPECT_DOUBLE_EQ(b.ms_per_chunk(), 225.0);
  EXPECT_EQ(b.chunks(), 1u);
}

TEST(StudioProgressive, ScriptLineAndCommandSetTheChunksPerFrame) {
  using studio::CommandKind;
  using studio::parse_script_line;
  EXPECT_EQ(parse_script_line("progressive on")->n, 0);
  EXPECT_EQ(parse_script_line("progressive off")->n, -1);
  EXPECT_EQ(parse_script_line("progressive 3")->n, 3);
  EXPECT_EQ(parse_script_line("progressive 3")->kind, CommandKind::SetProgressive);
  EXPECT_THROW(parse_script_line("progressive 0"), std::invalid_argument);
  EXPECT_THROW(parse_script_line("progressive fast"), std::invalid_argument);
  EXPECT_THROW(parse_script_line("progressive"), std::invalid_argument);
  studio::Document doc;
  EXPECT_EQ(doc.view.progressive_chunks, 0);  // on, from the frame budget, by default
  studio::Command c;
  c.kind = CommandKind::SetProgressive;
  c.n = 5;
  EXPECT_TRUE(studio::apply(doc, c).ok);
  EXPECT_EQ(doc.view.progressive_chunks, 5);
  c.n = -2;
  EXPECT_FALSE(studio::apply(doc, c).ok);
  EXPECT_EQ(doc.view.progressive_chunks, 5);
}

}  // namespace
}  // namespace meshsmooth::render
