// TRC header claims the rows do not back (found by scripts/fuzz under UBSan: NaN, negative and
// 1e30 counts were converted to integers, which is undefined behaviour).
#include <string>

#include <gtest/gtest.h>

#include <papilio/io/trc_format.hpp>

namespace papilio::io {
namespace {

// A one-marker, one-frame TRC whose NumFrames and NumMarkers fields are `frames` and `markers`.
std::string trc_claiming(const std::string& frames, const std::string& markers) {
  return "PathFileType\t4\t(X/Y/Z)\tx.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n100\t100\t" + frames +
         "\t" + markers + "\tmm\nFrame#\tTime\ta\t\t\n\t\tX1\tY1\tZ1\n1\t0\t1\t2\t3\n";
}

TEST(TrcClaims, HugeNumMarkersIsReadAsFarAsTheRowsGo) {
  const auto c = parse_trc(trc_claiming("1", "1e30"), "x.trc");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_markers(), 1u);
  ASSERT_FALSE(c->warnings.empty());
  EXPECT_EQ(c->warnings[0], "x.trc: NumMarkers says 1e+30 but the names and rows hold 1; read 1");
}

TEST(TrcClaims, NumMarkersBackedByTheRowsIsStillBelieved) {
  const std::string text = "PathFileType\t4\t(X/Y/Z)\tx.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
                           "100\t100\t1\t2\tmm\nFrame#\tTime\ta\t\t\n\t\tX1\tY1\tZ1\n1\t0\t1\t2\t3\t4\t5\t6\n";
  const auto c = parse_trc(text, "x.trc");
  ASSERT_TRUE(c) << c.error().message;
  ASSERT_EQ(c->n_markers(), 2u);
  EXPECT_EQ(c->marker(1).name, "M2");
  EXPECT_EQ(c->position(0, 1), Eigen::Vector3d(4, 5, 6));
}

TEST(TrcClaims, NanOrNegativeNumFramesIsAWarningNotACount) {
  for (const std::string frames : {"NaN", "-2359.9"}) {
    const auto c = parse_trc(trc_claiming(frames, "1"), "x.trc");
    ASSERT_TRUE(c) << c.error().message;
    EXPECT_EQ(c->n_frames(), 1u);
    ASSERT_EQ(c->warnings.size(), 1u) << frames;
    EXPECT_NE(c->warnings[0].find("x.trc: NumFrames says "), std::string::npos) << c->warnings[0];
  }
}

}  // namespace
}  // namespace papilio::io
