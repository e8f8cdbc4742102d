// The C3D reader on vendor files: Motion Analysis, Vicon, BKIN, OptiTrack (../shared/data/c3d).
#include <papilio/io/c3d.hpp>

#include <gtest/gtest.h>

#include "support/c3d_samples.hpp"

namespace papilio {
namespace {

using test::load_c3d;
using test::total_missing;

bool has_warning(const Capture& c, const std::string& text) {
  for (const std::string& w : c.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(C3dVendor, MotionAnalysisSample06) {
  io::C3dInfo info;
  const Capture c = load_c3d("c3d.org/sample06/MACsample.c3d", &info);
  EXPECT_EQ(info.processor, "mips");
  EXPECT_EQ(info.storage, "integer");
  EXPECT_EQ(c.n_markers(), 33u);
  EXPECT_EQ(c.n_frames(), 180u);
  EXPECT_DOUBLE_EQ(c.rate_hz(), 60.0);
  EXPECT_EQ(total_missing(c), 3565u);
  for (std::size_t m = 0; m < c.n_markers(); ++m) EXPECT_GT(c.missing_count(m), 0u) << c.marker(m).name;
  // Header scale 0.0551 and POINT:SCALE 0.0215 disagree; the header's gives an adult's shoulders.
  EXPECT_TRUE(has_warning(c, "header scale 0.0551136 differs from POINT:SCALE 0.0215412"));
  const auto rsho = *c.find_name("RSHO"), lsho = *c.find_name("LSHO");
  EXPECT_NEAR((c.position(30, rsho) - c.position(30, lsho)).norm(), 402.6, 1.0);
  // RTHI is repeated three times in POINT:LABELS.
  EXPECT_TRUE(c.find_name("RTHI_2").has_value());
  EXPECT_TRUE(c.find_name("RTHI_3").has_value());
}

TEST(C3dVendor, ForcePlateSample10) {
  io::C3dInfo info;
  const Capture c = load_c3d("c3d.org/sample10/TYPE-2.C3D", &info);
  EXPECT_EQ(info.processor, "dec");
  EXPECT_EQ(c.n_markers(), 13u);
  EXPECT_EQ(c.n_frames(), 199u);
  EXPECT_DOUBLE_EQ(c.rate_hz(), 60.0);
  EXPECT_EQ(total_missing(c), 653u);
  EXPECT_EQ(info.analog_channels, 6u);
  EXPECT_DOUBLE_EQ(info.analog_rate_hz, 1200.0);
}

TEST(C3dVendor, WrongRatesSample21ReadAsStored) {
  const Capture c = load_c3d("c3d.org/sample21/sample21.c3d");
  EXPECT_EQ(c.n_markers(), 14u);
  EXPECT_EQ(c.n_frames(), 574u);
  EXPECT_DOUBLE_EQ(c.rate_hz(), 60.0);  // the file claims 60 Hz (really 200): nothing says otherwise
  EXPECT_EQ(total_missing(c), 0u);
}

TEST(C3dVendor, ViconPluginGaitFrameRangeFromTrial) {
  io::C3dInfo info;
  const Capture c = load_c3d("PiG/PiG_Calibration-FlatFoot-One.c3d", &info);
  EXPECT_EQ(c.n_markers(), 138u);
  EXPECT_EQ(c.n_frames(), 1u);
  EXPECT_EQ(info.first_frame, 140u);
  EXPECT_EQ(info.last_frame, 140u);
  EXPECT_DOUBLE_EQ(c.rate_hz(), 100.0);
  EXPECT_EQ(info.analog_channels, 38u);
  EXPECT_TRUE(c.warnings.empty());
}

TEST(C3dVendor, RobotSample22MetresToMillimetres) {
  io::C3dInfo info;
  const Capture c = load_c3d("c3d.org/sample22/BKINtechnologies.c3d", &info);
  EXPECT_EQ(info.units, "m");
  EXPECT_EQ(c.metadata.at("units"), "m");
  EXPECT_EQ(c.n_markers(), 2u);
  EXPECT_EQ(c.n_frames(), 5065u);
  EXPECT_DOUBLE_EQ(c.rate_hz(), 1000.0);
  EXPECT_EQ(c.marker(0).name, "Right_Hand");
  // Stored in metres (0.18497...), read in millimetres.
  EXPECT_NEAR(c.position(0, 0).x(), 184.97, 0.01);
}

TEST(C3dVendor, TinyValidMyCube) {
  const Capture c = load_c3d("others/MyCube.c3d");
  EXPECT_EQ(c.n_markers(), 14u);
  EXPECT_EQ(c.n_frames(), 1u);
  EXPECT_EQ(total_missing(c), 0u);
  EXPECT_TRUE(c.warnings.empty());
}

TEST(C3dVendor, OptiTrackMocap36AllPointsHaveGaps) {
  const Capture c = load_c3d("others/mocap36.c3d");
  EXPECT_EQ(c.n_markers(), 36u);
  EXPECT_EQ(c.n_frames(), 1380u);
  EXPECT_DOUBLE_EQ(c.rate_hz(), 100.0);
  EXPECT_EQ(c.marker(0).name, "Skeleton_Hip2");
  EXPECT_EQ(total_missing(c), 8244u);
  for (std::size_t m = 0; m < c.n_markers(); ++m) EXPECT_EQ(c.missing_count(m), 229u);
}

}  // namespace
}  // namespace papilio
