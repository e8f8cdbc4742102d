// The kinematic series on hand-built captures.
#include <papilio/analyze/kinematics.hpp>

#include <gtest/gtest.h>

#include "support/flights.hpp"

namespace papilio::analyze {
namespace {

Capture still_butterfly(std::size_t n_frames, const Eigen::Vector3d& w_right, const Eigen::Vector3d& w_left) {
  Capture c(n_frames, {{"t", Role::thorax}, {"r", Role::right_wing}, {"l", Role::left_wing}}, 500.0);
  for (std::size_t i = 0; i < n_frames; ++i) {
    const Eigen::Vector3d thorax(double(i), 0.0, 0.0);  // 1 mm per frame along +x = 0.5 m/s
    c.set_position(i, 0, thorax, FillMethod::measured);
    c.set_position(i, 1, thorax + w_right, FillMethod::measured);
    c.set_position(i, 2, thorax + w_left, FillMethod::measured);
  }
  return c;
}

TEST(AnalyzeKinematics, BetaIs180MinusBothElevations) {
  // Flying along +x, the right side is -y. Right wing 30 deg up, left wing 10 deg down.
  const double r30 = 30 * M_PI / 180, r10 = 10 * M_PI / 180;
  const auto k = compute_kinematics(still_butterfly(20, {0, -std::cos(r30), std::sin(r30)},
                                                    {0, std::cos(r10), -std::sin(r10)}));
  ASSERT_TRUE(k);
  EXPECT_EQ(k->beta_deg.size(), 20u);
  EXPECT_EQ(k->pitch_deg.size(), 12u);  // N - 8
  EXPECT_NEAR(k->right_elevation_deg[19], 30.0, 1e-9);
  EXPECT_NEAR(k->left_elevation_deg[19], -10.0, 1e-9);
  EXPECT_NEAR(k->beta_deg[19], 160.0, 1e-9);  // the clamped body axis covers the last 8 frames
  EXPECT_NEAR(k->beta_fixed_plane_deg[0], 160.0, 1e-9);
  EXPECT_NEAR(k->speed_m_s[0], 0.5, 1e-12);
  EXPECT_NEAR(k->yaw_deg[0], 0.0, 1e-12);
}

TEST(AnalyzeKinematics, MissingThoraxFrameLeavesNaNOnlyWhereItIsNeeded) {
  Capture c = still_butterfly(30, {0, -40, 0}, {0, 40, 0});
  c.clear(10, 0);
  const auto k = compute_kinematics(c);
  ASSERT_TRUE(k);
  EXPECT_TRUE(std::isnan(k->beta_deg[10]));
  EXPECT_TRUE(std::isnan(k->pitch_deg[2]));  // its body axis ends at frame 10
  EXPECT_FALSE(std::isnan(k->pitch_deg[3]));
  EXPECT_NEAR(k->speed_m_s[9], 0.5, 1e-12);  // one-sided difference beside the gap
  EXPECT_NEAR(k->speed_m_s[11], 0.5, 1e-12);
}

TEST(AnalyzeKinematics, YawIsUnwrappedAcrossTheDateLine) {
  test::SyntheticFlight flight;
  flight.heading_deg = 180.0;
  Capture c = flight.build();
  const auto k = compute_kinematics(c);
  ASSERT_TRUE(k);
  double lo = 1e9, hi = -1e9;
  for (double y : k->yaw_deg) { lo = std::min(lo, y); hi = std::max(hi, y); }
  EXPECT_LT(hi - lo, 20.0);  // no 360 deg jumps
}

TEST(AnalyzeKinematics, NeedsTheThreeRoles) {
  Capture c(20, {{"t", Role::thorax}, {"x", Role::other}}, 500.0);
  const auto k = compute_kinematics(c);
  ASSERT_FALSE(k);
  EXPECT_NE(k.error().message.find("right_wing"), std::string::npos) << k.error().message;
}

}  // namespace
}  // namespace papilio::analyze
