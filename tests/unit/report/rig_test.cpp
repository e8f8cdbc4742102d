#include <papilio/report/rig.hpp>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "support/flapping_flight.hpp"

namespace papilio::report {
namespace {

constexpr double k_deg = 180.0 / std::numbers::pi;

Eigen::Vector3d world_span(const RigPose& p, Wing w) {
  return p.q_world_body * (p.q_body_wing[std::size_t(w)] * rest_span(w));
}

TEST(ReportRig, ForewingSpanPointsAtItsMarker) {
  const Capture c = test::make_flapping_flight();
  auto rig = compute_rig(c);
  ASSERT_TRUE(rig) << rig.error().message;
  for (std::size_t i : {0u, 37u, 120u, 249u}) {
    const Eigen::Vector3d want = to_y_up(c.position(i, 1) - c.position(i, 0)).normalized();
    EXPECT_LT((world_span(rig->poses[i], Wing::forewing_right) - want).norm(), 1e-9) << "frame " << i;
  }
}

TEST(ReportRig, AngleBetweenForewingsIsTheFlappingAngle) {
  const Capture c = test::make_flapping_flight();
  auto rig = compute_rig(c);
  ASSERT_TRUE(rig);
  const std::size_t i = 60;
  const double beta = std::acos(world_span(rig->poses[i], Wing::forewing_right)
                                    .dot(world_span(rig->poses[i], Wing::forewing_left))) * k_deg;
  EXPECT_NEAR(beta, test::flapping_angle_deg(c, i), 1e-6);
}

TEST(ReportRig, BodyFacesTheDirectionOfTravelWithYUp) {
  const Capture c = test::make_flapping_flight();  // flies along capture +X, level on average
  auto rig = compute_rig(c);
  ASSERT_TRUE(rig);
  const RigPose& p = rig->poses[100];
  const Eigen::Vector3d forward = p.q_world_body * Eigen::Vector3d(0, 0, 1);
  const Eigen::Vector3d up = p.q_world_body * Eigen::Vector3d(0, 1, 0);
  EXPECT_GT(forward.x(), 0.99);
  EXPECT_GT(up.y(), 0.99);
  EXPECT_NEAR(p.p_world_thorax_mm.y(), c.position(100, 0).z(), 1e-12);  // +Z up became +Y up
  EXPECT_NEAR(p.p_world_thorax_mm.z(), -c.position(100, 0).y(), 1e-12);
}

TEST(ReportRig, BridgesGapsAndCountsThem) {
  Capture c = test::make_flapping_flight();
  for (std::size_t f = 50; f < 60; ++f) c.clear(f, 1);
  auto rig = compute_rig(c);
  ASSERT_TRUE(rig);
  EXPECT_EQ(rig->bridged_samples, 10u);
  EXPECT_NEAR(rig->forewing_length_mm, test::FlappingFlight{}.wing_mm * std::hypot(1.0, 6.0 / 40.0), 0.5);
}

TEST(ReportRig, FailsOnAMarkerWithoutSamples) {
  Capture c = test::make_flapping_flight({.n_frames = 20});
  for (std::size_t f = 0; f < 20; ++f) c.clear(f, 2);
  auto rig = compute_rig(c);
  ASSERT_FALSE(rig);
  EXPECT_NE(rig.error().message.find("LWing"), std::string::npos);
}

}  // namespace
}  // namespace papilio::report
