#include <papilio/fill/symmetric.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include <papilio/fill/registry.hpp>

#include "support/mirror_flight.hpp"

namespace papilio::fill {
namespace {

using test::cut;
using test::mean_error_mm;
using test::mirrored_flight;

constexpr std::size_t k_thorax = 0, k_right = 1, k_left = 2;

TEST(Symmetric, RollAngleIsTheRotationFromReferenceToActualPlane) {
  const Eigen::Vector3d axis(3, 0, 0), r_t(0, 0, 0);
  const Eigen::Vector3d n_zero = reference_normal(axis, 10.0);  // x cross z = -y
  EXPECT_NEAR((n_zero - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-15);
  // Wings symmetric about the plane rolled by 20 degrees about +x.
  const double phi = 20.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d n = actual_normal(axis, n_zero, phi);
  const Eigen::Vector3d r_r = Eigen::Vector3d(1, 0, 30) + 25.0 * n;
  const Eigen::Vector3d r_l = mirror_point(r_r, r_t, n);
  EXPECT_NEAR(roll_angle(axis, n_zero, r_t, r_r, r_l), phi, 1e-12);
  EXPECT_NEAR(roll_angle(axis, n_zero, r_t, r_l, r_r), phi, 1e-12);  // side-independent
}

TEST(Symmetric, RollAngleIsNaNWhenTheMidpointIsOnTheBodyAxis) {
  const Eigen::Vector3d axis(1, 0, 0), r_t(0, 0, 0);
  const Eigen::Vector3d n_zero = reference_normal(axis, 10.0);
  EXPECT_TRUE(std::isnan(roll_angle(axis, n_zero, r_t, {5, 10, 0}, {5, -10, 0})));
}

TEST(Symmetric, BodyAxisIsClampedOverTheLastMFrames) {
  const Capture c = mirrored_flight({.n_frames = 50, .step_m = 8});
  const auto axes = body_axes(c, k_thorax, 8);
  const Eigen::Vector3d end_axis = c.position(49, k_thorax) - c.position(41, k_thorax);
  EXPECT_NEAR((axes[45] - end_axis).norm(), 0.0, 1e-12);
  EXPECT_NEAR((axes[41] - end_axis).norm(), 0.0, 1e-12);
  EXPECT_NEAR((axes[10] - (c.position(18, k_thorax) - c.position(10, k_thorax))).norm(), 0.0, 1e-12);
}

TEST(Symmetric, RecoversAMirroredWingExactly) {
  const Capture truth = mirrored_flight();
  Capture gappy = truth;
  cut(gappy, k_left, 40, 35);
  cut(gappy, k_left, 150, 12);
  cut(gappy, k_right, 200, 30);
  const Capture mask = gappy;
  ASSERT_TRUE(paper_fill(gappy, FillOptions{}));
  EXPECT_LT(mean_error_mm(gappy, truth, k_left, mask), 1e-9);
  EXPECT_LT(mean_error_mm(gappy, truth, k_right, mask), 1e-9);
  for (std::size_t f = 40; f < 75; ++f) {
    ASSERT_EQ(gappy.fill(f, k_left), FillMethod::symmetry) << f;
    ASSERT_NEAR((gappy.position(f, k_left) - truth.position(f, k_left)).norm(), 0.0, 1e-9) << f;
  }
}

TEST(Symmetric, BeatsThePlainSplineOnTheSameGaps) {
  const Capture truth = mirrored_flight();
  Capture gappy = truth;
  cut(gappy, k_left, 40, 35);
  cut(gappy, k_left, 180, 40);
  const Capture mask = gappy;
  Capture by_spline = gappy;
  ASSERT_TRUE(paper_fill(gappy, FillOptions{}));
  ASSERT_TRUE(run_fill(by_spline, FillOptions{.method = "spline"}));
  const double spline_mm = mean_error_mm(by_spline, truth, k_left, mask);
  EXPECT_GT(spline_mm, 1.0);  // a 35-frame gap spans a third of a wingbeat
  EXPECT_LT(mean_error_mm(gappy, truth, k_left, mask), 1e-6 * spline_mm);
}

TEST(Symmetric, MirrorsAWingBeyondItsLastMeasuredFrameWithoutExtrapolating) {
  const Capture truth = mirrored_flight();
  Capture gappy = truth;
  cut(gappy, k_right, 280, 20);  // like flight06: right wing lost at the end
  ASSERT_TRUE(paper_fill(gappy, FillOptions{}));
  for (std::size_t f = 280; f < 300; ++f) {
    ASSERT_EQ(gappy.fill(f, k_right), FillMethod::symmetry);
    // phi is held at its last measured value (frame 279) while the true roll drifts by ~2.5 degrees
    // over these 20 frames: a few mm at 40 mm from the thorax, not the exact mirror.
    EXPECT_LT((gappy.position(f, k_right) - truth.position(f, k_right)).norm(), 4.0);
  }
}

TEST(Symmetric, BothWingsMissingAreFilledBySpline) {
  const Capture truth = mirrored_flight();
  Capture gappy = truth;
  cut(gappy, k_left, 100, 6);
  cut(gappy, k_right, 100, 6);
  cut(gappy, k_thorax, 30, 5);
  ASSERT_TRUE(paper_fill(gappy, FillOptions{}));
  for (std::size_t f = 100; f < 106; ++f) {
    EXPECT_EQ(gappy.fill(f, k_left), FillMethod::spline);
    EXPECT_EQ(gappy.fill(f, k_right), FillMethod::spline);
  }
  EXPECT_EQ(gappy.fill(32, k_thorax), FillMethod::spline);
  EXPECT_NEAR((gappy.position(32, k_thorax) - truth.position(32, k_thorax)).norm(), 0.0, 0.01);
}

// One-wing frames without a thorax cannot be mirrored: the report counts exactly those, per wing,
// and the frames the mirror did fill are not counted.
TEST(Symmetric, ReportsTheOneWingFramesItCouldNotMirror) {
  Capture gappy = mirrored_flight();
  cut(gappy, k_thorax, 0, 10);  // leading: not extrapolated, so no body axis there
  cut(gappy, k_left, 2, 6);     // 6 one-wing frames inside the thorax gap
  cut(gappy, k_left, 150, 12);  // mirrorable
  cut(gappy, k_right, 8, 2);    // 2 one-wing frames of the right wing, still without thorax
  const auto report = paper_fill(gappy, FillOptions{});
  ASSERT_TRUE(report);
  const std::string left = "marker '" + gappy.marker(k_left).name + "': 6 one-wing frames could not be mirrored";
  const std::string right = "marker '" + gappy.marker(k_right).name + "': 2 one-wing frames could not be mirrored";
  std::size_t found = 0;
  for (const std::string& note : report->notes)
    found += note.starts_with(left) || note.starts_with(right) ? 1 : 0;
  EXPECT_EQ(found, 2u) << ::testing::PrintToString(report->notes);
  EXPECT_EQ(gappy.fill(155, k_left), FillMethod::symmetry);
}

}  // namespace
}  // namespace papilio::fill
