#include <papilio/fill/mirror_check.hpp>

#include <gtest/gtest.h>

#include "support/toy_flights.hpp"

namespace papilio::fill {
namespace {

TEST(FillMirrorCheck, MirroredFlightReportsItsStep) {
  const auto report = check_mirror(test::toy_flight({.n_frames = 120, .mirror_step_m = 8}));
  ASSERT_TRUE(report) << report.error().message;
  EXPECT_TRUE(report->is_mirrored);
  EXPECT_EQ(report->mirrored_frames, 120u);
  EXPECT_EQ(report->dominant_step_m, 8);
  ASSERT_EQ(report->ranges.size(), 2u);  // frames 0-111 with m = 8, the last 8 with no forward step
  EXPECT_EQ(report->ranges[0].n_frames, 112u);
  EXPECT_EQ(report->ranges[0].steps_m, std::vector<int>{8});
  EXPECT_TRUE(report->ranges[1].steps_m.empty());
}

TEST(FillMirrorCheck, IndependentWingsAreNotMirrored) {
  const auto report = check_mirror(test::toy_flight({.n_frames = 120, .mirror_step_m = 0}));
  ASSERT_TRUE(report);
  EXPECT_FALSE(report->is_mirrored);
  EXPECT_EQ(report->dominant_step_m, 0);
}

TEST(FillMirrorCheck, MissingFramesAreNotChecked) {
  Capture c = test::toy_flight({.n_frames = 60, .mirror_step_m = 5});
  for (std::size_t f = 10; f < 20; ++f) c.clear(f, 2);
  const auto report = check_mirror(c);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->checked_frames, 50u);
  EXPECT_EQ(report->dominant_step_m, 5);
  EXPECT_NE(describe(*report).find("frames 10-19: markers missing"), std::string::npos) << describe(*report);
}

TEST(FillMirrorCheck, DescribeNamesRangesAndSteps) {
  const auto report = check_mirror(test::toy_flight({.n_frames = 40, .mirror_step_m = 3}));
  ASSERT_TRUE(report);
  EXPECT_EQ(describe(*report), "frames 0-36: mirror (m = 3)\nframes 37-39: mirror (no step m matches)\n");
}

}  // namespace
}  // namespace papilio::fill
