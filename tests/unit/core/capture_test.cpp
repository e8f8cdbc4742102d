#include <papilio/core/capture.hpp>

#include <gtest/gtest.h>

namespace papilio {
namespace {

Capture three_marker_capture(std::size_t n_frames) {
  return Capture(n_frames, {{"thorax", Role::thorax}, {"rwing", Role::right_wing}, {"lwing", Role::left_wing}},
                 500.0);
}

TEST(Capture, StartsAllMissing) {
  Capture c = three_marker_capture(4);
  EXPECT_EQ(c.n_frames(), 4u);
  EXPECT_EQ(c.missing_count(1), 4u);
  EXPECT_EQ(c.fill(2, 1), FillMethod::missing);
  EXPECT_DOUBLE_EQ(c.duration_s(), 4.0 / 500.0);
}

TEST(Capture, SeriesAreContiguousPerCoordinate) {
  Capture c = three_marker_capture(3);
  c.set_position(1, 2, {1.0, 2.0, 3.0}, FillMethod::measured);
  EXPECT_EQ(c.series(2, 0)[1], 1.0);
  EXPECT_EQ(c.series(2, 1)[1], 2.0);
  EXPECT_EQ(c.series(2, 2)[1], 3.0);
  EXPECT_TRUE(std::isnan(c.series(2, 0)[0]));
  EXPECT_FALSE(c.is_missing(1, 2));
  EXPECT_EQ(c.missing_count(2), 2u);
}

TEST(Capture, SliceKeepsFillRecord) {
  Capture c = three_marker_capture(5);
  for (std::size_t f = 0; f < 5; ++f) c.set_position(f, 0, {double(f), 0, 0}, FillMethod::spline, 0.5);
  Capture s = c.slice(2, 2);
  ASSERT_EQ(s.n_frames(), 2u);
  EXPECT_EQ(s.position(0, 0).x(), 2.0);
  EXPECT_EQ(s.fill(1, 0), FillMethod::spline);
  EXPECT_FLOAT_EQ(float(s.error_mm(1, 0)), 0.5f);
}

TEST(Capture, RequireWingSetNamesMissingRole) {
  Capture c(2, {{"thorax", Role::thorax}, {"r", Role::right_wing}}, 500.0);
  auto set = require_wing_set(c);
  ASSERT_FALSE(set);
  EXPECT_NE(set.error().message.find("left_wing"), std::string::npos);
}

TEST(FillMethodNames, RoundTrip) {
  for (int i = 0; i < k_fill_method_count; ++i) {
    auto m = FillMethod(i);
    EXPECT_EQ(fill_method_from_string(to_string(m)), m);
  }
  EXPECT_EQ(fill_method_from_string("unfilled"), FillMethod::missing);
  EXPECT_FALSE(fill_method_from_string("bogus"));
}

TEST(RateValidation, RejectsNonPositiveAndNan) {
  EXPECT_TRUE(validate_rate(500.0, "x"));
  EXPECT_FALSE(validate_rate(0.0, "x"));
  EXPECT_FALSE(validate_rate(-1.0, "x"));
  EXPECT_FALSE(validate_rate(k_nan, "x"));
}

}  // namespace
}  // namespace papilio
