// The field's figures of a fill benchmark (tune/fill_errors.hpp).
#include <papilio/tune/fill_errors.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include "support/io_fixtures.hpp"

namespace papilio::tune {
namespace {

TEST(FillErrors, StatsAreMeanMedianP95AndMaxWithMissingCountedApart) {
  std::vector<double> e;
  for (int i = 1; i <= 100; ++i) e.push_back(double(i));
  e.push_back(k_nan);
  const ErrorStats s = error_stats(e);
  EXPECT_EQ(s.n, 100u);
  EXPECT_EQ(s.n_missing, 1u);
  EXPECT_DOUBLE_EQ(s.mean_mm, 50.5);
  EXPECT_DOUBLE_EQ(s.median_mm, 50.5);
  EXPECT_NEAR(s.p95_mm, 95.05, 1e-9);
  EXPECT_DOUBLE_EQ(s.max_mm, 100.0);
  EXPECT_TRUE(std::isnan(error_stats({}).mean_mm));
}

TEST(FillErrors, GapLengthBinsHaveInclusiveUpperBounds) {
  EXPECT_EQ(frame_bin(10), 0u);
  EXPECT_EQ(frame_bin(11), 1u);
  EXPECT_EQ(frame_bin(50), 2u);
  EXPECT_EQ(frame_bin(100), 3u);
  EXPECT_EQ(frame_bin(101), 4u);
  EXPECT_EQ(wingbeat_bin(0.25f), 0u);
  EXPECT_EQ(wingbeat_bin(1.5f), 3u);
  EXPECT_EQ(wingbeat_bin(float(k_nan)), k_n_length_bins);
}

TEST(FillErrors, CaseRecordsEverySampleWithItsGapAndEveryEdge) {
  const Capture truth = test::flapping_capture(60);
  Capture estimate = truth;
  GapMask mask{std::vector<bool>(60, false), std::vector<bool>(60, false)};
  for (std::size_t f = 20; f < 32; ++f) {
    mask.left[f] = true;
    estimate.set_position(f, 2, truth.position(f, 2) + Eigen::Vector3d(3, 4, 0), FillMethod::model, 4.0);
  }
  const CaseErrors c = case_errors(truth, estimate, {0, 1, 2}, mask, 24.0);
  ASSERT_EQ(c.samples.size(), 12u);
  EXPECT_FLOAT_EQ(c.samples[0].error_mm, 5.0f);
  EXPECT_EQ(c.samples[0].gap_frames, 12u);
  EXPECT_FLOAT_EQ(c.samples[0].gap_wingbeats, 0.5f);
  ASSERT_EQ(c.edges.size(), 2u);
  // A 5 mm offset over the whole run: each edge's second difference jumps by it.
  EXPECT_NEAR(c.edges[0].jump_mm, 5.0, c.edges[0].truth_mm + 1e-6);
  const std::vector<const CaseErrors*> cases{&c};
  const CalibrationStats cal = calibration_stats(cases, WingFilter::left);
  EXPECT_EQ(cal.n, 12u);
  EXPECT_DOUBLE_EQ(cal.coverage, 0.0);  // every error (5) above its estimate (4)
  EXPECT_EQ(edge_stats(cases, WingFilter::right).n, 0u);
}

TEST(FillErrors, SpearmanIsOneForAMonotoneRelationAndNaNForAConstant) {
  const std::vector<double> a{1, 2, 3, 4, 5}, b{10, 20, 25, 100, 1000}, c{3, 3, 3, 3, 3};
  EXPECT_DOUBLE_EQ(spearman(a, b), 1.0);
  EXPECT_TRUE(std::isnan(spearman(a, c)));
}

}  // namespace
}  // namespace papilio::tune
