#include <papilio/fill/model_fill.hpp>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <papilio/fill/registry.hpp>
#include <papilio/fill/symmetric.hpp>

#include "support/fill_eval.hpp"
#include "support/mirror_flight.hpp"

namespace papilio::fill {
namespace {

using test::GapKind;

// Mean gap error over seeds 1..3 of synthetic flights 11..14 (none of them calibration data).
double synthetic_error_mm(const std::string& asymmetry, GapKind kind, const std::string& method) {
  double sum = 0;
  std::size_t n = 0;
  for (std::uint64_t flight = 11; flight <= 14; ++flight) {
    const auto [observed, truth] = test::synthetic_pair(flight, asymmetry);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const test::GapScore s = test::score_fill(observed, truth, kind, seed, method);
      sum += s.error_sum_mm, n += s.removed;
    }
  }
  return sum / double(n);
}

TEST(ModelFill, RollFromWingVectorRecoversTheMirrorPlane) {
  const Eigen::Vector3d axis(3, 1, 0.5), r_t(0, 0, 0);
  const Eigen::Vector3d n_zero = reference_normal(axis, 10.0);
  const double phi = 25.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d n = actual_normal(axis, n_zero, phi);
  const Eigen::Vector3d r_r = Eigen::Vector3d(4, -2, 30) + 20.0 * n;
  const Eigen::Vector3d r_l = mirror_point(r_r, r_t, n);
  EXPECT_NEAR(roll_from_wing_vector(axis, n_zero, r_r, r_l), phi, 1e-12);
  EXPECT_NEAR(roll_from_wing_vector(axis, n_zero, r_l, r_r), phi, 1e-12);
  EXPECT_TRUE(std::isnan(roll_from_wing_vector(axis, n_zero, r_r, r_r)));
}

TEST(ModelFill, FlapPeriodOfATenHertzFlightIsFiftyFrames) {
  const auto [observed, truth] = test::synthetic_pair(3, "mild");
  const WingSet ws = require_wing_set(observed).value();
  EXPECT_NEAR(flap_period_frames(observed, ws), 50.0, 1.0);
}

TEST(ModelFill, NeverChangesAMeasuredSampleAndEstimatesEveryFilledOne) {
  const auto [observed, truth] = test::synthetic_pair(5, "strong");
  const WingSet ws = require_wing_set(observed).value();
  const Capture gapped = test::apply_gap_layout(observed, ws, test::make_gap_layout(truth, ws, GapKind::random60, 2));
  Capture filled = gapped;
  ASSERT_TRUE(model_fill(filled, FillOptions{}));
  for (std::size_t m = 0; m < filled.n_markers(); ++m)
    for (std::size_t f = 0; f < filled.n_frames(); ++f) {
      ASSERT_FALSE(filled.is_missing(f, m));
      if (gapped.is_missing(f, m)) {
        EXPECT_EQ(filled.fill(f, m), FillMethod::model);
        EXPECT_GT(filled.error_mm(f, m), 0.0);
      } else {
        EXPECT_EQ(filled.position(f, m), gapped.position(f, m));
        EXPECT_EQ(filled.fill(f, m), FillMethod::measured);
      }
    }
}

TEST(ModelFill, ExactOnAMirroredFlightWithAOneWingGap) {
  Capture c = test::mirrored_flight();
  const Capture truth = c;
  test::cut(c, 2, 100, 40);
  FillOptions options;
  options.method = "papilio";
  ASSERT_TRUE(run_fill(c, options));
  EXPECT_LT(test::mean_error_mm(c, truth, 2, [&] { Capture m = truth; test::cut(m, 2, 100, 40); return m; }()), 0.05);
}

// Pinned margins: papilio's error is at most this fraction of the better of paper and spline.
struct MarginCase {
  const char* asymmetry;
  GapKind kind;
  double max_ratio;
};

class ModelFillMargin : public ::testing::TestWithParam<MarginCase> {};

TEST_P(ModelFillMargin, BeatsPaperAndSplineOnAsymmetricSyntheticFlights) {
  const MarginCase c = GetParam();
  const double paper = synthetic_error_mm(c.asymmetry, c.kind, "paper");
  const double spline = synthetic_error_mm(c.asymmetry, c.kind, "spline");
  const double model = synthetic_error_mm(c.asymmetry, c.kind, "papilio");
  EXPECT_LT(model, c.max_ratio * std::min(paper, spline)) << "paper " << paper << " spline " << spline;
}

INSTANTIATE_TEST_SUITE_P(Protocols, ModelFillMargin,
                         ::testing::Values(MarginCase{"mild", GapKind::random30, 0.5},
                                           MarginCase{"strong", GapKind::random30, 0.6},
                                           MarginCase{"mild", GapKind::random60, 0.5},
                                           MarginCase{"strong", GapKind::random60, 0.7}));

}  // namespace
}  // namespace papilio::fill
