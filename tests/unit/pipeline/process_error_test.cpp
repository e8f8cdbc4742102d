// process() summarises the fill's error estimates per marker (issue 7).
#include <papilio/pipeline/process.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "support/mirror_flight.hpp"

namespace papilio::pipeline {
namespace {

Capture left_wing_gap_flight() {
  Capture c = test::mirrored_flight();
  test::cut(c, 2, 100, 30);
  return c;
}

TEST(ProcessErrorSummary, DefaultMethodReportsMedianAndMaxEstimatedErrorOfFilledSamples) {
  const auto result = process(left_wing_gap_flight(), ProcessOptions{});
  ASSERT_TRUE(result) << result.error().message;
  const MarkerSummary& left = result->markers[2];
  EXPECT_EQ(left.filled_by(FillMethod::model), 30u);
  EXPECT_GT(left.error_median_mm, 0.0);
  EXPECT_GE(left.error_max_mm, left.error_median_mm);
  EXPECT_TRUE(std::isnan(result->markers[0].error_max_mm));  // thorax: nothing filled
  const std::string table = format_summary(*result);
  EXPECT_NE(table.find("est.err med mm"), std::string::npos) << table;
  const auto json = summary_json(*result, ProcessOptions{});
  EXPECT_TRUE(json["markers"][0]["error_max_mm"].is_null());
  EXPECT_DOUBLE_EQ(json["markers"][2]["error_max_mm"].get<double>(), left.error_max_mm);
}

// The median of an even count is the mean of the two middle estimates. 28 frames: the estimates
// come in pairs (the same distance from either edge), and the middle two are of different pairs.
TEST(ProcessErrorSummary, TheMedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  Capture c = test::mirrored_flight();
  // The left wing off its mirror image by a few mm, so that the estimates are above their floor.
  for (std::size_t f = 0; f < c.n_frames(); ++f)
    c.set_position(f, 2, c.position(f, 2) + Eigen::Vector3d(3.0 * std::sin(double(f) / 7.0), 0.0, 0.0),
                   FillMethod::measured);
  test::cut(c, 2, 100, 28);
  const auto result = process(std::move(c), ProcessOptions{});
  ASSERT_TRUE(result) << result.error().message;
  std::vector<double> estimates;
  for (std::size_t f = 100; f < 128; ++f) estimates.push_back(result->capture.error_mm(f, 2));
  std::sort(estimates.begin(), estimates.end());
  ASSERT_NE(estimates[13], estimates[14]);  // else the median below could not tell
  EXPECT_EQ(result->markers[2].error_median_mm, 0.5 * (estimates[13] + estimates[14]));
  EXPECT_EQ(result->markers[2].error_max_mm, estimates.back());
}

TEST(ProcessErrorSummary, PaperMethodHasNoEstimatesAndNoErrorColumns) {
  ProcessOptions options;
  options.fill.method = "paper";
  const auto result = process(left_wing_gap_flight(), options);
  ASSERT_TRUE(result);
  EXPECT_TRUE(std::isnan(result->markers[2].error_median_mm));
  EXPECT_EQ(format_summary(*result).find("est.err"), std::string::npos);
}

}  // namespace
}  // namespace papilio::pipeline
