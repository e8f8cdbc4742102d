#include <papilio/io/txt_format.hpp>

#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>

#include "support/io_fixtures.hpp"
#include "support/paths.hpp"

namespace papilio::io {
namespace {

using test::shared_path;

TEST(TxtFormat, ParsesNineColumnsWithRolesAndDefaultRate) {
  const auto c = parse_txt("1 2 3 4 5 6 7 8 9\n10\t11 12 13 14 15 16 17 18", "a.txt");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_frames(), 2u);
  EXPECT_EQ(c->rate_hz(), 500.0);
  EXPECT_EQ(c->marker(0).role, Role::thorax);
  EXPECT_EQ(c->marker(1).role, Role::right_wing);
  EXPECT_EQ(c->marker(2).role, Role::left_wing);
  EXPECT_EQ(c->position(1, 2), Eigen::Vector3d(16, 17, 18));
}

TEST(TxtFormat, NanSpellingsAndCommentsAndCrlf) {
  const auto c = parse_txt("# comment\r\n1 2 3 NaN NaN NaN 7 8 9\r\n\r\n1 2 3 4 5 6 nan NAN nan\r\n", "a.txt");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_frames(), 2u);
  EXPECT_TRUE(c->is_missing(0, 1));
  EXPECT_EQ(c->fill(0, 1), FillMethod::missing);
  EXPECT_EQ(c->fill(0, 0), FillMethod::measured);
  EXPECT_TRUE(c->is_missing(1, 2));
}

TEST(TxtFormat, RateOptionBeatsCommentBeatsDefault) {
  EXPECT_EQ(parse_txt("# rate_hz: 250\n1 2 3 4 5 6 7 8 9\n", "a.txt")->rate_hz(), 250.0);
  EXPECT_EQ(parse_txt("# rate_hz: 250\n1 2 3 4 5 6 7 8 9\n", "a.txt", 100.0)->rate_hz(), 100.0);
}

TEST(TxtFormat, WrongColumnCountNamesFileAndLine) {
  const auto c = parse_txt("1 2 3 4 5 6 7 8 9\n1 2 3 4 5 6 7 8\n", "flight.txt");
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::bad_data);
  EXPECT_NE(c.error().message.find("flight.txt: line 2: expected 9 columns"), std::string::npos) << c.error().message;
  EXPECT_NE(c.error().message.find("found 8"), std::string::npos);
}

TEST(TxtFormat, NonNumericFieldNamesLineAndColumn) {
  const auto c = parse_txt("1 2 3 4 5 6 7 8 9\n1 2 3 4 x5 6 7 8 9\n", "flight.txt");
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().message, "flight.txt: line 2: column 5: not a number: 'x5'");
}

TEST(TxtFormat, InfinityAndEmptyAreErrors) {
  EXPECT_FALSE(parse_txt("1 2 3 4 5 6 7 8 inf\n", "a.txt"));
  EXPECT_FALSE(parse_txt("# only a comment\n\n", "a.txt"));
}

TEST(TxtFormat, BadRateIsRejected) {
  EXPECT_FALSE(parse_txt("1 2 3 4 5 6 7 8 9\n", "a.txt", 0.0));
  EXPECT_FALSE(parse_txt("1 2 3 4 5 6 7 8 9\n", "a.txt", std::nan("")));
}

TEST(TxtFormat, FormatRoundTripsExactly) {
  Capture c = test::flapping_capture(40, 250.0);
  c.clear(3, 1);
  const auto text = format_txt(c, k_exact_numbers);
  ASSERT_TRUE(text) << text.error().message;
  const auto back = parse_txt(*text, "x.txt");
  ASSERT_TRUE(back);
  EXPECT_EQ(test::max_abs_difference(c, *back), 0.0);
  EXPECT_TRUE(test::same_missing_and_fill(c, *back));
  EXPECT_EQ(back->rate_hz(), 250.0);
  EXPECT_EQ(back->marker(1).name, "RW");
}

TEST(TxtFormat, WriterRefusesCapturesWithoutThreeRoles) {
  Capture five = test::five_marker_capture(10);
  EXPECT_FALSE(format_txt(five));
  Capture c = test::flapping_capture(10);
  c.marker(2).role = Role::other;
  const auto text = format_txt(c);
  ASSERT_FALSE(text);
  EXPECT_NE(text.error().message.find("left_wing"), std::string::npos);
}

TEST(TxtFormat, AllTwelveSharedFlightsLoadWithTheirFrameCounts) {
  const std::size_t expected[] = {140, 244, 185, 188, 233, 179, 241, 160, 124, 97, 317, 225};
  for (int i = 0; i < 12; ++i) {
    const auto path = shared_path(fmt::format("data/butterfly-flights/flight{:02}.txt", i + 1));
    const auto c = read_capture(path);
    ASSERT_TRUE(c) << c.error().message;
    EXPECT_EQ(c->n_frames(), expected[i]) << path;
    EXPECT_EQ(c->rate_hz(), 500.0);
    EXPECT_EQ(c->metadata.at("format"), "txt");
  }
}

TEST(TxtFormat, Flight06RightWingMissingInItsLastElevenFrames) {
  const auto c = read_capture(shared_path("data/butterfly-flights/flight06.txt"));
  ASSERT_TRUE(c);
  const std::size_t right = *c->find_role(Role::right_wing);
  EXPECT_EQ(c->missing_count(right), 11u);
  for (std::size_t f = 168; f < 179; ++f) EXPECT_TRUE(c->is_missing(f, right)) << f;
  EXPECT_EQ(c->missing_count(*c->find_role(Role::thorax)), 0u);
}

}  // namespace
}  // namespace papilio::io

namespace papilio::io {
namespace {

TEST(TxtFormat, BadRateInTheFileIsBadData) {
  const auto c = parse_txt("# rate_hz: -1\n1 2 3 4 5 6 7 8 9\n", "a.txt");
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::bad_data);
  EXPECT_NE(c.error().message.find("a.txt: rate must be"), std::string::npos);
}

}  // namespace
}  // namespace papilio::io
