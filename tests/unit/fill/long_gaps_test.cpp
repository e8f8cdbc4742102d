#include <papilio/fill/long_gaps.hpp>

#include <algorithm>

#include <gtest/gtest.h>

#include <papilio/fill/registry.hpp>

#include "support/mirror_flight.hpp"

namespace papilio::fill {
namespace {

bool any_note_contains(const FillReport& r, const std::string& text) {
  return std::any_of(r.notes.begin(), r.notes.end(), [&](const std::string& n) { return n.find(text) != n.npos; });
}

// Left wing cut at 40-59 (20 frames) and 100-179 (80 frames, longer than a 50-frame wingbeat);
// right wing at 200-229 (30 frames).
Capture gapped_flight() {
  Capture c = test::mirrored_flight();
  test::cut(c, 2, 40, 20);
  test::cut(c, 2, 100, 80);
  test::cut(c, 1, 200, 30);
  return c;
}

TEST(LongGaps, MissingRunsListsEveryRunOfEveryMarker) {
  const std::vector<GapRun> runs = missing_runs(gapped_flight());
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].marker, 1u);
  EXPECT_EQ(runs[0].first, 200u);
  EXPECT_EQ(runs[0].length(), 30u);
  EXPECT_EQ(runs[2].first, 100u);
  EXPECT_EQ(runs[2].last, 179u);
}

TEST(LongGaps, MaxGapFramesLeavesExactlyTheLongerGapsMissing) {
  for (const char* method : {"papilio", "paper", "spline"}) {
    Capture c = gapped_flight();
    FillOptions options;
    options.method = method;
    options.max_gap_frames = 25;
    const FillReport report = run_fill(c, options).value();
    for (std::size_t f = 0; f < c.n_frames(); ++f) {
      EXPECT_EQ(c.is_missing(f, 2), f >= 100 && f < 180) << method << " frame " << f;
      EXPECT_EQ(c.is_missing(f, 1), f >= 200 && f < 230) << method << " frame " << f;
    }
    EXPECT_TRUE(any_note_contains(report, "frames 100-179 (80 frames) left missing")) << method;
    EXPECT_TRUE(any_note_contains(report, "frames 200-229 (30 frames) left missing")) << method;
  }
}

TEST(LongGaps, ByDefaultEveryGapIsFilledAndThoseLongerThanAWingbeatAreFlagged) {
  Capture c = gapped_flight();
  const FillReport report = run_fill(c, FillOptions{}).value();
  for (std::size_t m = 0; m < c.n_markers(); ++m) EXPECT_EQ(c.missing_count(m), 0u);
  EXPECT_TRUE(any_note_contains(report, "long gap at frames 100-179 (80 frames"));
  EXPECT_FALSE(any_note_contains(report, "frames 40-59"));
  EXPECT_FALSE(any_note_contains(report, "frames 200-229"));
}

TEST(LongGaps, WingbeatIsRateOverFlapFrequency) {
  EXPECT_NEAR(wingbeat_frames(test::mirrored_flight()), 50.0, 1.0);  // 10 Hz at 500 Hz
}

}  // namespace
}  // namespace papilio::fill
