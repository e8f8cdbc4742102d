#include <papilio/io/trc_format.hpp>

#include <filesystem>

#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>

#include "support/io_fixtures.hpp"
#include "support/paths.hpp"

namespace papilio::io {
namespace {

using test::shared_path;

Capture read_shared(const std::string& relative) {
  const auto c = read_capture(shared_path("data/trc/" + relative));
  if (!c) ADD_FAILURE() << c.error().message;
  return c ? *c : Capture();
}

std::size_t total_missing(const Capture& c) {
  std::size_t n = 0;
  for (std::size_t m = 0; m < c.n_markers(); ++m) n += c.missing_count(m);
  return n;
}

TEST(TrcFormat, BlanksForMissingExactHeaderValues) {
  const Capture c = read_shared("opensim-core/dataWithBlanksForMissingMarkers.trc");
  EXPECT_EQ(c.n_markers(), 40u);
  EXPECT_EQ(c.n_frames(), 464u);
  EXPECT_EQ(c.rate_hz(), 250.0);
  EXPECT_EQ(c.marker(0).name, "LTH3");
  EXPECT_EQ(total_missing(c), 15005u);
  EXPECT_EQ(c.metadata.at("format"), "trc");
  EXPECT_DOUBLE_EQ(c.series(0, 0)[462], 1560.29248);  // frame 463, first value
}

TEST(TrcFormat, MetresAndNanCasesAndBlanks) {
  const Capture c = read_shared("opensim-core/exampleFormat.trc");
  EXPECT_EQ(c.n_frames(), 5u);
  EXPECT_EQ(c.metadata.at("units"), "m");
  EXPECT_TRUE(c.is_missing(0, 0));  // blank
  EXPECT_TRUE(c.is_missing(2, 1));  // Nan nan NAN
  EXPECT_EQ(total_missing(c), 2u);
  EXPECT_DOUBLE_EQ(c.series(1, 0)[0], -152.0);  // -0.152 m
}

TEST(TrcFormat, ENotationAndNanCases) {
  const Capture e = read_shared("opensim-core/dataWithEformat.trc");
  EXPECT_EQ(e.n_markers(), 14u);
  EXPECT_DOUBLE_EQ(e.series(0, 0)[0], -273.0);  // -2.73E-01 m
  EXPECT_DOUBLE_EQ(e.rate_hz(), 119.88012);
  const Capture n = read_shared("opensim-core/dataWithNaNsOfDifferentCases.trc");
  EXPECT_EQ(n.n_frames(), 5u);
  EXPECT_EQ(total_missing(n), 5u);
}

TEST(TrcFormat, ExtraEmptyNameColumnAndCrlf) {
  const Capture s = read_shared("opensim-core/std_walking2_markers.trc");
  EXPECT_EQ(s.n_markers(), 44u);
  EXPECT_EQ(s.n_frames(), 126u);
  EXPECT_EQ(s.marker(0).name, "RTH1");
  EXPECT_EQ(total_missing(s), 2809u);
  const Capture g = read_shared("opensim-core/gait10dof18musc_walk_CRLF_line_ending.trc");
  EXPECT_EQ(g.n_markers(), 41u);
  EXPECT_EQ(g.n_frames(), 10u);
  EXPECT_EQ(g.rate_hz(), 60.0);
  EXPECT_EQ(total_missing(g), 0u);
  EXPECT_DOUBLE_EQ(g.series(0, 0)[0], 617.24762);
}

TEST(TrcFormat, BtkFilesReadOrFailClearly) {
  const Capture gait = read_shared("btk/Gait.trc");
  EXPECT_EQ(gait.n_markers(), 66u);
  EXPECT_EQ(gait.n_frames(), 487u);
  EXPECT_FALSE(gait.warnings.empty());
  const Capture motek = read_shared("btk/MOTEK/T.trc");
  EXPECT_EQ(motek.n_markers(), 41u);
  EXPECT_EQ(motek.n_frames(), 89u);
  EXPECT_EQ(motek.rate_hz(), 30.0);
  const Capture unnamed = read_shared("btk/10002-20130626160334-Unnamed.trc");
  EXPECT_EQ(unnamed.n_frames(), 882u);
  EXPECT_EQ(unnamed.n_markers(), 10u);
  ASSERT_FALSE(unnamed.warnings.empty());
  EXPECT_NE(unnamed.warnings[0].find("no markers declared or named"), std::string::npos);
}

TEST(TrcFormat, EmptyAndTruncatedGiveErrors) {
  const auto empty = read_capture(shared_path("data/trc/btk/Empty.trc"));
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().message.find("Empty.trc: empty file"), std::string::npos);
  const auto truncated = read_capture(shared_path("data/trc/btk/Truncated.trc"));
  ASSERT_FALSE(truncated);
  EXPECT_NE(truncated.error().message.find("Truncated.trc: line 3: header ends early"), std::string::npos)
      << truncated.error().message;
}

TEST(TrcFormat, EveryRowAfterASeparatorLineCounts) {
  const std::string text =
      "PathFileType,4,(X/Y/Z),x.trc\nDataRate,CameraRate,NumFrames,NumMarkers,Units\n100,100,2,1,mm\n"
      "Frame#,Time,a,,\n,,X1,Y1,Z1\n,,,,\n1,0,1,2,3\n2,0.01,4E+00,5,6,\n";
  const auto c = parse_trc(text, "x.trc");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_frames(), 2u);
  EXPECT_EQ(c->position(1, 0), Eigen::Vector3d(4, 5, 6));
  EXPECT_TRUE(c->warnings.empty());
}

TEST(TrcFormat, NumFramesMismatchWarnsAndNonNumberFails) {
  const std::string head = "PathFileType\t4\t(X/Y/Z)\tx.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
                           "100\t100\t5\t1\tmm\nFrame#\tTime\ta\t\t\n\t\tX1\tY1\tZ1\n";
  const auto c = parse_trc(head + "1\t0\t1\t2\t3\n", "x.trc");
  ASSERT_TRUE(c);
  ASSERT_EQ(c->warnings.size(), 1u);
  EXPECT_EQ(c->warnings[0], "x.trc: NumFrames says 5 but 1 frames are present; read 1");
  const auto bad = parse_trc(head + "1\t0\t1\tx\t3\n", "x.trc");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "x.trc: line 6: column 4: not a number: 'x'");
}

TEST(TrcFormat, RoundTripKeepsValuesAndMissing) {
  Capture c = test::flapping_capture(25, 120.0);
  c.clear(0, 1);
  c.clear(24, 2);
  const auto text = format_trc(c, k_exact_numbers);
  ASSERT_TRUE(text);
  const auto back = parse_trc(*text, "x.trc");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(test::max_abs_difference(c, *back), 0.0);
  EXPECT_TRUE(test::same_missing_and_fill(c, *back));
  EXPECT_EQ(back->rate_hz(), 120.0);
  EXPECT_EQ(back->marker(2).name, "LW");
  EXPECT_TRUE(back->warnings.empty());
}

}  // namespace
}  // namespace papilio::io
