#include <papilio/pipeline/process.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include "support/mirror_flight.hpp"
#include "support/paths.hpp"

namespace papilio::pipeline {
namespace {

using test::cut;
using test::mirrored_flight;

Capture gappy_flight() {
  Capture c = mirrored_flight();
  cut(c, 2, 30, 40);
  cut(c, 1, 120, 25);
  cut(c, 1, 200, 5);
  cut(c, 2, 200, 5);
  cut(c, 0, 250, 3);
  cut(c, 2, 295, 5);  // left wing lost at the end, right measured: mirrored
  return c;
}

ProcessOptions paper_options() {
  ProcessOptions options;
  options.fill.method = "paper";
  return options;
}

TEST(Process, LeavesNoInteriorNaN) {
  const auto result = process(gappy_flight(), paper_options());
  ASSERT_TRUE(result) << result.error().message;
  for (std::size_t m = 0; m < 3; ++m) EXPECT_EQ(result->capture.missing_count(m), 0u) << m;
  EXPECT_EQ(result->markers[2].missing_before, 50u);
  EXPECT_EQ(result->markers[2].filled_by(FillMethod::symmetry), 45u);
  EXPECT_EQ(result->markers[2].filled_by(FillMethod::spline), 5u);
  EXPECT_EQ(result->markers[0].filled_by(FillMethod::spline), 3u);
  EXPECT_EQ(result->markers[2].still_missing, 0u);
}

TEST(Process, RecordsParametersInMetadata) {
  ProcessOptions options = paper_options();
  options.fill.step_m = 5;
  options.smooth = {21, 3};
  const auto result = process(gappy_flight(), options);
  ASSERT_TRUE(result);
  EXPECT_EQ(result->capture.metadata.at("method"), "paper");
  EXPECT_EQ(result->capture.metadata.at("step_m"), "5");
  EXPECT_EQ(result->capture.metadata.at("sg_window"), "21");
  EXPECT_EQ(result->capture.metadata.at("sg_order"), "3");
}

TEST(Process, SmoothingIsOffWithNoSmoothAndAWindowLongerThanTheCaptureIsBadData) {
  const Capture input = mirrored_flight({.n_frames = 15});
  ProcessOptions options;
  const auto too_long = process(input, options);
  ASSERT_FALSE(too_long);
  EXPECT_EQ(too_long.error().code, ErrorCode::bad_data);
  EXPECT_NE(too_long.error().message.find("--sg-window"), std::string::npos);
  options.smooth_enabled = false;
  const auto unsmoothed = process(input, options);
  ASSERT_TRUE(unsmoothed);
  EXPECT_EQ(unsmoothed->capture.position(7, 1), input.position(7, 1));
}

TEST(Process, InvalidSmoothingOptionsAreUsageErrors) {
  ProcessOptions options;
  options.smooth = {19, 19};
  const auto result = process(gappy_flight(), options);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::usage);
  options.smooth = {20, 3};
  EXPECT_NE(options.validate().error().message.find("--sg-window"), std::string::npos);
}

TEST(Process, NotesRunsTooShortToSmooth) {
  Capture c = mirrored_flight();
  cut(c, 0, 0, 290);  // thorax seen only in its last 10 frames -> everything else is an end gap
  const auto result = process(c, ProcessOptions{});
  ASSERT_TRUE(result);
  bool noted = false;
  for (const std::string& note : result->notes) noted |= note.find("left unsmoothed") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_EQ(result->markers[0].still_missing, 290u);
}

TEST(Process, SmoothingChangesANoisyMeasuredSeries) {
  Capture c = mirrored_flight();
  for (std::size_t f = 0; f < c.n_frames(); ++f)
    c.set_position(f, 0, c.position(f, 0) + Eigen::Vector3d(f % 2 ? 0.5 : -0.5, 0, 0), FillMethod::measured);
  const auto result = process(c, ProcessOptions{});
  ASSERT_TRUE(result);
  const Capture clean = mirrored_flight();
  EXPECT_LT(std::abs(result->capture.position(150, 0).x() - clean.position(150, 0).x()), 0.2);
  EXPECT_EQ(result->capture.fill(150, 0), FillMethod::measured);
}

TEST(Params, ReadsTheFourKeysOverDefaults) {
  const auto options = parse_params(R"({"method": "spline", "step_m": 4, "sg_window": 25, "sg_order": 5})", "p.json");
  ASSERT_TRUE(options) << options.error().message;
  EXPECT_EQ(options->fill.method, "spline");
  EXPECT_EQ(options->fill.step_m, 4u);
  EXPECT_EQ(options->smooth.window_frames, 25u);
  EXPECT_EQ(options->smooth.order, 5u);
  const auto partial = parse_params(R"({"step_m": 3})", "p.json");
  ASSERT_TRUE(partial);
  EXPECT_EQ(partial->smooth.window_frames, 19u);
}

TEST(Params, ReadsMaxGapFrames) {
  const auto options = parse_params(R"({"max_gap_frames": 40})", "p.json");
  ASSERT_TRUE(options) << options.error().message;
  EXPECT_EQ(options->fill.max_gap_frames, 40u);
  EXPECT_FALSE(parse_params(R"({"max_gap_frames": -1})", "p.json"));
  EXPECT_FALSE(parse_params(R"({"max_gap_frames": 2.5})", "p.json"));
}

TEST(Params, UnknownKeyIsAnErrorNamingIt) {
  const auto result = parse_params(R"({"step_m": 3, "window": 5})", "p.json");
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("p.json: unknown key 'window'"), std::string::npos);
}

TEST(Params, WrongTypesAndInvalidValuesAreErrors) {
  EXPECT_FALSE(parse_params(R"({"step_m": "8"})", "p.json"));
  EXPECT_FALSE(parse_params(R"({"sg_window": -3})", "p.json"));
  EXPECT_FALSE(parse_params("[1, 2]", "p.json"));
  EXPECT_FALSE(parse_params("{not json", "p.json"));
  const auto even = parse_params(R"({"sg_window": 18})", "p.json");
  ASSERT_FALSE(even);
  EXPECT_EQ(even.error().code, ErrorCode::usage);
  EXPECT_NE(even.error().message.find("p.json: --sg-window"), std::string::npos);
}

TEST(Params, LoadParamsNamesAMissingFile) {
  test::TempDir dir;
  const auto missing = load_params(dir / "none.json");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::io);
  test::write_text(dir / "p.json", R"({"sg_order": 3})");
  const auto ok = load_params(dir / "p.json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->smooth.order, 3u);
}

}  // namespace
}  // namespace papilio::pipeline
