#include <papilio/io/qtm_tsv.hpp>

#include <gtest/gtest.h>

#include "support/io_fixtures.hpp"

namespace papilio::io {
namespace {

const std::string k_header =
    "NO_OF_FRAMES\t3\nNO_OF_CAMERAS\t8\nNO_OF_MARKERS\t2\nFREQUENCY\t200\nNO_OF_ANALOG\t0\n"
    "ANALOG_FREQUENCY\t0\nDESCRIPTION\t--\nTIME_STAMP\t2022-05-01, 10:00:00\nDATA_INCLUDED\t3D\n"
    "MARKER_NAMES\tthorax\tRW\nTRAJECTORY_TYPES\tMeasured\tMeasured\n";

TEST(QtmTsv, ReadsColumnLineForm) {
  const std::string text = k_header + "Frame\tTime\tthorax X\tthorax Y\tthorax Z\tRW X\tRW Y\tRW Z\n"
                                      "1\t0.000\t1.5\t2\t3\t4\t5\t6\n2\t0.005\t1\t2\t3\t\t\t\n"
                                      "3\t0.010\t1\t2\t3\t0.000\t0.000\t0.000\n";
  const auto c = parse_qtm_tsv(text, "a.tsv");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_frames(), 3u);
  EXPECT_EQ(c->n_markers(), 2u);
  EXPECT_EQ(c->rate_hz(), 200.0);
  EXPECT_EQ(c->marker(1).name, "RW");
  EXPECT_EQ(c->position(0, 0), Eigen::Vector3d(1.5, 2, 3));
  EXPECT_TRUE(c->is_missing(1, 1));  // empty fields
  EXPECT_TRUE(c->is_missing(2, 1));  // the exact 0 0 0 triple
  EXPECT_FALSE(c->is_missing(2, 0));
  EXPECT_TRUE(c->warnings.empty());
}

TEST(QtmTsv, ReadsDataRowsDirectlyWithAndWithoutFrameTime) {
  const auto plain = parse_qtm_tsv(k_header + "1\t2\t3\t4\t5\t6\n1\t2\t3\t4\t5\t6\n1\t2\t3\t4\t5\t6\n", "a.tsv");
  ASSERT_TRUE(plain) << plain.error().message;
  EXPECT_EQ(plain->position(0, 1), Eigen::Vector3d(4, 5, 6));
  const auto timed = parse_qtm_tsv(k_header + "1\t0\t1\t2\t3\t4\t5\t6\n", "a.tsv");
  ASSERT_TRUE(timed) << timed.error().message;
  EXPECT_EQ(timed->position(0, 1), Eigen::Vector3d(4, 5, 6));
}

TEST(QtmTsv, FrameCountMismatchReadsRowsAndWarns) {
  const auto c = parse_qtm_tsv(k_header + "1\t2\t3\t4\t5\t6\n", "a.tsv");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->n_frames(), 1u);
  ASSERT_EQ(c->warnings.size(), 1u);
  EXPECT_EQ(c->warnings[0], "a.tsv: NO_OF_FRAMES says 3 but 1 frames are present; read 1");
}

TEST(QtmTsv, ErrorsNameTheLine) {
  const auto wide = parse_qtm_tsv(k_header + "1\t2\t3\t4\t5\n", "a.tsv");
  ASSERT_FALSE(wide);
  EXPECT_NE(wide.error().message.find("a.tsv: line 12: expected 6 columns"), std::string::npos) << wide.error().message;
  const auto word = parse_qtm_tsv(k_header + "1\t2\t3\t4\tfive\t6\n", "a.tsv");
  ASSERT_FALSE(word);
  EXPECT_EQ(word.error().message, "a.tsv: line 12: column 5: not a number: 'five'");
  const auto no_names = parse_qtm_tsv("NO_OF_FRAMES\t1\nFREQUENCY\t100\n1\t2\t3\n", "a.tsv");
  ASSERT_FALSE(no_names);
  EXPECT_NE(no_names.error().message.find("MARKER_NAMES"), std::string::npos);
}

TEST(QtmTsv, RoundTripKeepsValuesAndMissing) {
  Capture c = test::flapping_capture(30, 300.0);
  c.clear(2, 0);
  c.clear(7, 2);
  const auto text = format_qtm_tsv(c, k_exact_numbers);
  ASSERT_TRUE(text);
  const auto back = parse_qtm_tsv(*text, "x.tsv");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(test::max_abs_difference(c, *back), 0.0);
  EXPECT_TRUE(test::same_missing_and_fill(c, *back));
  EXPECT_EQ(back->rate_hz(), 300.0);
  EXPECT_TRUE(back->warnings.empty());
}

}  // namespace
}  // namespace papilio::io
