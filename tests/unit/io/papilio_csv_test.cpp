#include <papilio/io/papilio_csv.hpp>

#include <gtest/gtest.h>

#include "support/io_fixtures.hpp"

namespace papilio::io {
namespace {

TEST(PapilioCsv, RoundTripKeepsFillRecordAndErrorInline) {
  Capture c = test::flapping_capture(40, 500.0);
  c.set_position(3, 1, c.position(3, 1), FillMethod::symmetry, 1.25);
  c.set_fill(4, 0, FillMethod::spline);
  c.clear(9, 2);
  const auto text = format_papilio_csv(c, k_exact_numbers);
  ASSERT_TRUE(text);
  EXPECT_EQ(text->rfind("frame,time,T_x,T_y,T_z,T_fill,T_error_mm,RW_x,RW_y,", 0), 0u);
  const auto back = parse_papilio_csv(*text, "x.csv");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(test::max_abs_difference(c, *back), 0.0);
  EXPECT_TRUE(test::same_missing_and_fill(c, *back));
  EXPECT_FLOAT_EQ(float(back->error_mm(3, 1)), 1.25f);
  EXPECT_TRUE(std::isnan(back->error_mm(4, 0)));
  EXPECT_EQ(back->rate_hz(), 500.0);
}

TEST(PapilioCsv, RateFromTimeColumnOrOption) {
  const std::string text = "frame,time,a_x,a_y,a_z,a_fill,a_error_mm\n0,0,1,2,3,measured,\n1,0.004,1,2,3,,\n";
  EXPECT_EQ(parse_papilio_csv(text, "a.csv")->rate_hz(), 250.0);
  EXPECT_EQ(parse_papilio_csv(text, "a.csv", 100.0)->rate_hz(), 100.0);
  const std::string one = "frame,time,a_x,a_y,a_z,a_fill,a_error_mm\n0,0,1,2,3,measured,\n";
  EXPECT_FALSE(parse_papilio_csv(one, "a.csv"));
}

TEST(PapilioCsv, BadHeaderAndRowsNameTheLine) {
  const auto header = parse_papilio_csv("frame,time,a_x,a_y,b_z,a_fill,a_error_mm\n", "a.csv");
  ASSERT_FALSE(header);
  EXPECT_EQ(header.error().message, "a.csv: line 1: column 5: expected 'a_z', found 'b_z'");
  const std::string h = "frame,time,a_x,a_y,a_z,a_fill,a_error_mm\n";
  const auto short_row = parse_papilio_csv(h + "0,0,1,2,3,measured\n", "a.csv");
  ASSERT_FALSE(short_row);
  EXPECT_EQ(short_row.error().message, "a.csv: line 2: expected 7 columns, found 6");
  const auto method = parse_papilio_csv(h + "0,0,1,2,3,magic,\n", "a.csv");
  ASSERT_FALSE(method);
  EXPECT_EQ(method.error().message, "a.csv: line 2: column 6: unknown fill method: 'magic'");
}

TEST(PapilioCsv, MarkerNameWithCommaIsRefused) {
  Capture c(2, {{"a,b", Role::other}}, 100);
  EXPECT_FALSE(format_papilio_csv(c));
}

}  // namespace
}  // namespace papilio::io
