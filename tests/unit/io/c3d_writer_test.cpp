// The C3D writer: write -> read round trips, the PAPILIO fill record, and an independent
// inspector (../shared/tools/c3d_peek.py) reading what papilio writes.
#include <papilio/io/c3d.hpp>

#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "support/c3d_samples.hpp"
#include "support/paths.hpp"

namespace papilio {
namespace {

using test::byte_span;

// 3 markers x 40 frames: measured with quality, a spline gap with errors, a symmetry gap
// without error, a still-missing stretch, and two events.
Capture filled_capture() {
  Capture c(40, {{"thorax", Role::thorax}, {"rwing", Role::right_wing}, {"lwing", Role::left_wing}}, 500.0);
  for (std::size_t f = 0; f < 40; ++f)
    for (std::size_t m = 0; m < 3; ++m) {
      c.set_position(f, m, {100.0 * double(m) + 0.37 * double(f), -20.5 + double(f), 1000.0 / double(f + 1)},
                     FillMethod::measured);
      c.set_quality(f, m, 0.25f * float(m + 1), std::uint16_t(f % 128));
    }
  for (std::size_t f = 10; f < 15; ++f) c.set_position(f, 1, c.position(f, 1), FillMethod::spline, 0.1 * double(f));
  for (std::size_t f = 20; f < 23; ++f) c.set_position(f, 2, c.position(f, 2), FillMethod::symmetry);
  for (std::size_t f = 30; f < 34; ++f) c.clear(f, 0);
  c.events = {{"start", 0.01}, {"RightStroke", 0.05}};
  return c;
}

Capture round_trip(const Capture& c, io::C3dInfo* info = nullptr) {
  auto bytes = io::encode_c3d(c);
  if (!bytes) throw std::runtime_error(bytes.error().message);
  auto back = io::parse_c3d(byte_span(*bytes), "written.c3d", info);
  if (!back) throw std::runtime_error(back.error().message);
  return std::move(*back);
}

TEST(C3dWriter, RoundTripKeepsPositionsAndMissing) {
  const Capture c = filled_capture();
  io::C3dInfo info;
  const Capture back = round_trip(c, &info);
  EXPECT_EQ(info.processor, "intel");
  EXPECT_EQ(info.storage, "float");
  EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
  EXPECT_DOUBLE_EQ(back.rate_hz(), 500.0);
  EXPECT_LT(test::max_position_difference(c, back), 1e-4);  // float precision at ~1000 mm
  EXPECT_EQ(back.missing_count(0), 4u);
  EXPECT_EQ(back.fill(31, 0), FillMethod::missing);
}

TEST(C3dWriter, RoundTripRestoresTheFillRecordAndError) {
  const Capture c = filled_capture();
  io::C3dInfo info;
  const Capture back = round_trip(c, &info);
  EXPECT_TRUE(info.has_papilio_group);
  const double scale = std::abs(info.point_scale);
  for (std::size_t m = 0; m < 3; ++m)
    for (std::size_t f = 0; f < 40; ++f) {
      ASSERT_EQ(back.fill(f, m), c.fill(f, m)) << "frame " << f << " marker " << m;
      if (c.fill(f, m) == FillMethod::spline) {
        EXPECT_NEAR(back.error_mm(f, m), c.error_mm(f, m), scale / 2 + 1e-6);
      }
    }
  EXPECT_TRUE(std::isnan(back.error_mm(21, 2)));  // symmetry without an estimate: residual 0
  EXPECT_EQ(back.camera_mask(12, 1), 0u);         // filled samples have no cameras
}

TEST(C3dWriter, RoundTripKeepsResidualAndCameraMaskOfMeasuredSamples) {
  const Capture c = filled_capture();
  io::C3dInfo info;
  const Capture back = round_trip(c, &info);
  const double scale = std::abs(info.point_scale);
  for (std::size_t f = 0; f < 30; ++f) {
    EXPECT_EQ(back.camera_mask(f, 0), c.camera_mask(f, 0)) << f;
    EXPECT_NEAR(back.residual(f, 0), c.residual(f, 0), scale / 2 + 1e-6) << f;
  }
  EXPECT_FLOAT_EQ(back.residual(31, 0), -1.0f);
}

TEST(C3dWriter, RoundTripKeepsEvents) {
  const Capture back = round_trip(filled_capture());
  ASSERT_EQ(back.events.size(), 2u);
  EXPECT_EQ(back.events[1].label, "RightStroke");
  EXPECT_NEAR(back.events[1].time_s, 0.05, 1e-6);
}

TEST(C3dWriter, SampleFileRoundTripsWithinFloatPrecision) {
  const Capture c = test::load_c3d("c3d.org/sample02/DEC_INT.C3D");
  const Capture back = round_trip(c);
  EXPECT_LT(test::max_position_difference(c, back), 1e-3);
  EXPECT_EQ(test::total_missing(back), 228u);
  EXPECT_EQ(back.events.size(), c.events.size());
}

TEST(C3dWriter, CaptureWithoutQualityWritesResidualZero) {
  Capture c(3, {{"thorax", Role::thorax}}, 100.0);
  for (std::size_t f = 0; f < 3; ++f) c.set_position(f, 0, {1.0, 2.0, 3.0}, FillMethod::measured);
  const Capture back = round_trip(c);
  EXPECT_FLOAT_EQ(back.residual(1, 0), 0.0f);
  EXPECT_EQ(back.camera_mask(1, 0), 0u);
  EXPECT_EQ(back.fill(1, 0), FillMethod::measured);
}

TEST(C3dWriter, LongCaptureUsesTheTrialGroup) {
  Capture c(70000, {{"thorax", Role::thorax}}, 1000.0);
  for (std::size_t f = 0; f < c.n_frames(); ++f) c.set_position(f, 0, {double(f % 1000), 1.0, 2.0}, FillMethod::measured);
  io::C3dInfo info;
  const Capture back = round_trip(c, &info);
  EXPECT_EQ(back.n_frames(), 70000u);
  EXPECT_EQ(info.last_frame, 70000u);
  EXPECT_EQ(back.position(69999, 0).x(), 999.0);
  EXPECT_TRUE(back.warnings.empty()) << back.warnings[0];
}

TEST(C3dWriter, ManyRunsSpreadOverSeveralParameters) {
  Capture c(1200, {{"a", Role::other}, {"b", Role::other}}, 100.0);
  for (std::size_t f = 0; f < 1200; ++f)
    for (std::size_t m = 0; m < 2; ++m)
      c.set_position(f, m, {1.0, 2.0, 3.0}, f % 2 ? FillMethod::spline : FillMethod::measured, 0.5);
  const Capture back = round_trip(c);  // 1200 runs: FILL_RUNS .. FILL_RUNS5
  EXPECT_EQ(back.count_fill(0, FillMethod::spline), 600u);
  EXPECT_EQ(back.count_fill(1, FillMethod::spline), 600u);
  EXPECT_EQ(back.fill(1199, 1), FillMethod::spline);
}

TEST(C3dWriter, RejectsWhatC3dCannotHold) {
  Capture c(2, {{std::string(300, 'x'), Role::other}}, 100.0);
  auto bytes = io::encode_c3d(c);
  ASSERT_FALSE(bytes);
  EXPECT_NE(bytes.error().message.find("at most 255 characters"), std::string::npos);
}

TEST(C3dWriter, IndependentInspectorReadsTheFile) {
  test::TempDir dir;
  const auto path = dir / "filled.c3d";
  auto bytes = io::encode_c3d(filled_capture());
  ASSERT_TRUE(bytes);
  test::write_text(path, *bytes);
  const std::string peek = test::shared_path("tools/c3d_peek.py").string();
  const std::string out_path = (dir / "peek.txt").string();
  const std::string command = "python3 '" + peek + "' '" + path.string() + "' --scan > '" + out_path + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << test::read_text(dir / "peek.txt");
  const std::string out = test::read_text(dir / "peek.txt");
  EXPECT_NE(out.find("param.processor = 84 INTEL"), std::string::npos) << out;
  EXPECT_NE(out.find("header.frames = 40"), std::string::npos) << out;
  EXPECT_NE(out.find("param.POINT:FRAMES = [40]"), std::string::npos) << out;
  EXPECT_NE(out.find("['thorax', 'rwing', 'lwing'] count 3"), std::string::npos) << out;
  EXPECT_NE(out.find("param.groups = ANALOG,EVENT,FORCE_PLATFORM,MANUFACTURER,PAPILIO,POINT,TRIAL"), std::string::npos);
  EXPECT_NE(out.find("scan.invalid_points(word4<0) = 4"), std::string::npos) << out;
  EXPECT_EQ(out.find("parse_error"), std::string::npos) << out;
}

}  // namespace
}  // namespace papilio
