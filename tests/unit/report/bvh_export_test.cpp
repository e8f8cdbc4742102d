#include <papilio/report/animation_export.hpp>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <papilio/analyze/kinematics.hpp>
#include <papilio/io/capture_io.hpp>

#include "support/bvh_reader.hpp"
#include "support/flapping_flight.hpp"
#include "support/paths.hpp"

namespace papilio::report {
namespace {

test::Bvh exported(const Capture& c, const AnimationOptions& o = {}) {
  auto text = bvh_text(c, o);
  if (!text) throw std::runtime_error(text.error().message);
  return test::parse_bvh(*text);
}

TEST(ReportBvh, HasTheFrameCountAndFrameTimeOfTheCapture) {
  const test::Bvh bvh = exported(test::make_flapping_flight());
  EXPECT_EQ(bvh.n_frames, 250u);
  EXPECT_NEAR(bvh.frame_time_s, 0.002, 1e-9);
  ASSERT_EQ(bvh.joints.size(), 5u);
  EXPECT_EQ(bvh.joints[0].name, "thorax");
  EXPECT_EQ(bvh.joints[0].channels.size(), 6u);
}

TEST(ReportBvh, ForewingJointsReproduceTheFlappingAngle) {
  const Capture c = test::make_flapping_flight();
  const test::Bvh bvh = exported(c);
  const std::size_t frame = 83;
  const Eigen::Matrix3d body = bvh.rotation(0, frame);
  const Eigen::Vector3d right = body * bvh.rotation(bvh.find("forewing_right"), frame) * Eigen::Vector3d(-1, 0, 0);
  const Eigen::Vector3d left = body * bvh.rotation(bvh.find("forewing_left"), frame) * Eigen::Vector3d(1, 0, 0);
  const double beta_deg = std::acos(right.dot(left)) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(beta_deg, test::flapping_angle_deg(c, frame), 1e-3);  // 6-decimal degrees in the file
}

TEST(ReportBvh, JointAnglesOfARealFlightGiveAnalyzesFlappingAngle) {
  auto c = io::read_capture(test::shared_path("data/butterfly-flights/flight12.txt"));
  ASSERT_TRUE(c) << c.error().message;
  auto k = analyze::compute_kinematics(*c);
  ASSERT_TRUE(k);
  const test::Bvh bvh = exported(*c);
  ASSERT_EQ(bvh.n_frames, c->n_frames());
  const std::size_t frame = 150;
  const Eigen::Vector3d right = bvh.rotation(bvh.find("forewing_right"), frame) * Eigen::Vector3d(-1, 0, 0);
  const Eigen::Vector3d left = bvh.rotation(bvh.find("forewing_left"), frame) * Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR(test::beta_from_body_spans_deg(right, left), k->beta_deg[frame], 1e-3);
}

TEST(ReportBvh, RootTranslationIsTheThoraxInCentimetresYUp) {
  const Capture c = test::make_flapping_flight();
  const test::Bvh bvh = exported(c);
  const Eigen::Vector3d p = c.position(10, 0);
  EXPECT_NEAR(bvh.rows[10][0], p.x() / 10, 1e-5);
  EXPECT_NEAR(bvh.rows[10][1], p.z() / 10, 1e-5);
  EXPECT_NEAR(bvh.rows[10][2], -p.y() / 10, 1e-5);
}

TEST(ReportBvh, ResamplesTo60Fps) {
  const test::Bvh bvh = exported(test::make_flapping_flight({.n_frames = 251}), {.fps = 60.0});
  EXPECT_EQ(bvh.n_frames, 31u);  // 0 .. 0.5 s
  EXPECT_NEAR(bvh.frame_time_s, 1.0 / 60.0, 1e-9);
}

TEST(ReportBvh, ExportRejectsAnUnknownExtension) {
  test::TempDir dir;
  auto r = export_animation(test::make_flapping_flight(), dir / "flight.fbx");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::usage);
}

}  // namespace
}  // namespace papilio::report
