// process() summarises the fill's error estimates per marker (issue 7).
#include <papilio/pipeline/process.hpp>

#include <cmath>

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
