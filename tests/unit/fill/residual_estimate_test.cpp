#include <papilio/fill/residual_estimate.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace papilio::fill {
namespace {

constexpr double k_period_frames = 50.0;
constexpr std::size_t k_frames = 300;

// A residual known everywhere except [first, first + length), from d(f).
template <class D>
ResidualSeries series_with_gap(std::size_t first, std::size_t length, const D& d) {
  std::vector<bool> known(k_frames, true);
  for (std::size_t f = first; f < first + length; ++f) known[f] = false;
  return ResidualSeries(std::move(known), [d](std::size_t f) { return Eigen::Vector3d(d(double(f))); });
}

std::vector<std::size_t> run(std::size_t first, std::size_t length) {
  std::vector<std::size_t> out(length);
  for (std::size_t i = 0; i < length; ++i) out[i] = first + i;
  return out;
}

// A line plus the wingbeat's first two harmonics (mm): the swing of an asymmetric wing about the
// mirror of the other, peaking at frame 150 (cos = 1 there).
Eigen::Vector3d swing(double f) {
  const double w = 2 * std::numbers::pi / k_period_frames, t = f - 150.0;
  return {4.0 * std::cos(w * t) + 0.01 * t, 1.5 * std::sin(2 * w * t) - 2.0, 3.0 * std::cos(w * t) + std::cos(2 * w * t)};
}

double max_error_mm(const std::vector<ResidualEstimate>& e, const std::vector<std::size_t>& at) {
  double worst = 0;
  for (std::size_t i = 0; i < at.size(); ++i) worst = std::max(worst, (e[i].interpolated - swing(double(at[i]))).norm());
  return worst;
}

const ResidualOptions k_pchip{.period_frames = k_period_frames, .periodic = false, .harmonics = false};
const ResidualOptions k_harmonic{.period_frames = k_period_frames, .periodic = false, .harmonics = true};

TEST(HarmonicResidual, FollowsTheSwingAcrossAGapAtItsPeakWherePchipFlattensIt) {
  // 15 frames (0.3 wingbeats) centred on the peak, as the `phase` protocol removes them.
  const ResidualSeries s = series_with_gap(143, 15, swing);
  const std::vector<std::size_t> at = run(143, 15);
  const double pchip_mm = max_error_mm(estimate_residual(s, at, k_pchip), at);
  const double harmonic_mm = max_error_mm(estimate_residual(s, at, k_harmonic), at);
  // Measured: PCHIP 3.35 mm (monotone between its knots, it cuts the peak off), the harmonic fit
  // 0.007 mm (the ridge's bias, made exact at the edges by the PCHIP of what is left).
  EXPECT_GT(pchip_mm, 1.5);
  EXPECT_LT(harmonic_mm, 0.01);
}

TEST(HarmonicResidual, LeavesRunsLongerThanHalfAWingbeatToPchip) {
  const ResidualSeries s = series_with_gap(135, 26, swing);
  const std::vector<std::size_t> at = run(135, 26);
  const std::vector<ResidualEstimate> a = estimate_residual(s, at, k_pchip), b = estimate_residual(s, at, k_harmonic);
  for (std::size_t i = 0; i < at.size(); ++i) EXPECT_EQ(a[i].interpolated, b[i].interpolated) << at[i];
}

TEST(HarmonicResidual, LeavesRunsShorterThanFiveFramesToPchip) {
  const ResidualSeries s = series_with_gap(148, 4, swing);
  const std::vector<std::size_t> at = run(148, 4);
  const std::vector<ResidualEstimate> a = estimate_residual(s, at, k_pchip), b = estimate_residual(s, at, k_harmonic);
  for (std::size_t i = 0; i < at.size(); ++i) EXPECT_EQ(a[i].interpolated, b[i].interpolated) << at[i];
}

TEST(HarmonicResidual, LeavesAResidualTheHarmonicsDoNotExplainToPchip) {
  // A random walk (seeded): no wingbeat in it, far below 90% of its variance explained.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> step(0.0, 1.0);
  std::vector<Eigen::Vector3d> walk(k_frames, Eigen::Vector3d::Zero());
  for (std::size_t f = 1; f < k_frames; ++f) walk[f] = walk[f - 1] + Eigen::Vector3d(step(rng), step(rng), step(rng));
  const ResidualSeries s = series_with_gap(143, 15, [&](double f) { return walk[std::size_t(f)]; });
  const std::vector<std::size_t> at = run(143, 15);
  const std::vector<ResidualEstimate> a = estimate_residual(s, at, k_pchip), b = estimate_residual(s, at, k_harmonic);
  for (std::size_t i = 0; i < at.size(); ++i) EXPECT_EQ(a[i].interpolated, b[i].interpolated) << at[i];
}

TEST(HarmonicResidual, LeavesAConstantResidualAsItIs) {
  // An exact mirror's residual: nothing to follow, and no 0 / 0 in the share explained.
  const ResidualSeries s = series_with_gap(143, 15, [](double) { return Eigen::Vector3d(0.5, -1.0, 0.0); });
  const std::vector<std::size_t> at = run(143, 15);
  for (const ResidualEstimate& e : estimate_residual(s, at, k_harmonic))
    EXPECT_EQ(e.interpolated, Eigen::Vector3d(0.5, -1.0, 0.0));
}

TEST(HarmonicResidual, NeedsAPeriod) {
  const ResidualSeries s = series_with_gap(143, 15, swing);
  const std::vector<std::size_t> at = run(143, 15);
  ResidualOptions no_period = k_harmonic;
  no_period.period_frames = std::numeric_limits<double>::quiet_NaN();
  const std::vector<ResidualEstimate> a = estimate_residual(s, at, k_pchip), b = estimate_residual(s, at, no_period);
  for (std::size_t i = 0; i < at.size(); ++i) EXPECT_EQ(a[i].interpolated, b[i].interpolated) << at[i];
}


// A wingbeat of 50 frames whose every other beat is larger: the series repeats exactly every 100
// frames, and its correlation one wingbeat on is 0.6 against 1.0 two wingbeats on.
std::vector<double> alternating_beats(std::size_t n_frames) {
  std::vector<double> h(n_frames);
  for (std::size_t f = 0; f < n_frames; ++f)
    h[f] = std::sin(2 * std::numbers::pi * double(f) / 50.0) + 0.5 * std::sin(2 * std::numbers::pi * double(f) / 100.0);
  return h;
}

TEST(Period, SinusoidFitFindsThePeriodAcrossGaps) {
  std::vector<double> h(400);
  for (std::size_t f = 0; f < h.size(); ++f) h[f] = 3.0 * std::cos(2 * std::numbers::pi * double(f) / 47.3 + 0.4) + 1.0;
  for (std::size_t f = 60; f < 110; ++f) h[f] = std::numeric_limits<double>::quiet_NaN();  // a gap of a wingbeat
  for (std::size_t f = 250; f < 262; ++f) h[f] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NEAR(sinusoid_period(h, 20, 100), 47.3, 0.25);
  EXPECT_NEAR(autocorrelation_period(h, 20, 100, sinusoid_period(h, 20, 100)), 47.3, 0.2);
}

TEST(Period, TheSinusoidKeepsTheAutocorrelationOffTwoWingbeats) {
  const std::vector<double> h = alternating_beats(300);
  EXPECT_NEAR(autocorrelation_period(h, 20, 100), 100.0, 0.5);  // the highest peak, no guess
  EXPECT_NEAR(sinusoid_period(h, 20, 100), 50.0, 0.5);
  EXPECT_NEAR(autocorrelation_period(h, 20, 100, sinusoid_period(h, 20, 100)), 50.0, 1.0);
}

TEST(Period, AGuessWithNoPeakNearItIsKept) {
  const std::vector<double> h = alternating_beats(300);
  EXPECT_EQ(autocorrelation_period(h, 20, 100, 75.0), 75.0);  // peaks at 50 and 100: both > 25% off
}

TEST(Period, TooFewSamplesHaveNoPeriod) {
  std::vector<double> h = alternating_beats(300);
  for (std::size_t f = 19; f < h.size(); ++f) h[f] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(sinusoid_period(h, 20, 100)));
  EXPECT_TRUE(std::isnan(sinusoid_period(h, 20, 20)));
}

}  // namespace
}  // namespace papilio::fill
