// The low-rank completion behind the Hankel predictor (fill/hankel_ssa.hpp).
#include <papilio/fill/hankel_ssa.hpp>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace papilio::fill {
namespace {

// Six channels (two "wings" x three axes), each a sum of two harmonics of a 50-frame period with
// its own amplitudes and phases, plus its own offset: the trajectory matrix has rank 2 x 2 + 1.
Eigen::MatrixXd harmonic_series(Eigen::Index n_frames) {
  Eigen::MatrixXd x(n_frames, 6);
  const double w = 2 * std::numbers::pi / 50.0;
  for (Eigen::Index c = 0; c < 6; ++c)
    for (Eigen::Index f = 0; f < n_frames; ++f) {
      const double t = double(f);
      x(f, c) = 10.0 * double(c) + (20.0 + 3.0 * double(c)) * std::sin(w * t + 0.4 * double(c)) +
                (4.0 - 0.5 * double(c)) * std::cos(2.0 * w * t - 0.9 * double(c));
    }
  return x;
}

// Frames 100-129 of the second wing missing (a one-wing gap) and 200-214 of both.
SsaMask gap_mask(Eigen::Index n_frames) {
  SsaMask known = SsaMask::Constant(n_frames, 6, true);
  known.block(100, 3, 30, 3).setConstant(false);
  known.block(200, 0, 15, 6).setConstant(false);
  return known;
}

// The unknown entries started at the straight line between their known neighbours.
Eigen::MatrixXd linear_start(const Eigen::MatrixXd& truth, const SsaMask& known) {
  Eigen::MatrixXd start = truth;
  for (Eigen::Index c = 0; c < truth.cols(); ++c)
    for (Eigen::Index f = 0; f < truth.rows(); ++f) {
      if (known(f, c)) continue;
      Eigen::Index a = f, b = f;
      while (!known(a, c)) --a;
      while (!known(b, c)) ++b;
      start(f, c) = truth(a, c) + (truth(b, c) - truth(a, c)) * double(f - a) / double(b - a);
    }
  return start;
}

double max_error_on_unknown(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const SsaMask& known) {
  return (known.select(Eigen::MatrixXd::Zero(a.rows(), a.cols()), a - b)).cwiseAbs().maxCoeff();
}

SsaOptions converging(std::size_t window, std::size_t rank) {
  SsaOptions o;
  o.window_frames = window, o.rank = rank;
  o.max_iterations = 400, o.solver_steps = 60, o.tolerance = 1e-13;
  return o;
}

TEST(HankelSsa, ExactOnASumOfHarmonicsWithOneWingAndBothWingGaps) {
  const Eigen::MatrixXd truth = harmonic_series(300);
  const SsaMask known = gap_mask(300);
  const SsaResult r = ssa_complete(linear_start(truth, known), known, converging(60, 5));
  EXPECT_TRUE(r.converged) << r.iterations;
  EXPECT_LT(max_error_on_unknown(r.series, truth, known), 1e-7);  // of a ~25 mm signal: rounding
}

TEST(HankelSsa, KnownEntriesAreReturnedAsGiven) {
  const Eigen::MatrixXd truth = harmonic_series(300);
  const SsaMask known = gap_mask(300);
  const Eigen::MatrixXd start = linear_start(truth, known);
  const SsaResult r = ssa_complete(start, known, SsaOptions{});
  for (Eigen::Index c = 0; c < 6; ++c)
    for (Eigen::Index f = 0; f < 300; ++f)
      if (known(f, c)) {
        ASSERT_EQ(r.series(f, c), start(f, c));
      }
}

TEST(HankelSsa, ALowerRankThanTheSignalsIsNotExact) {
  const Eigen::MatrixXd truth = harmonic_series(300);
  const SsaMask known = gap_mask(300);
  const SsaResult r = ssa_complete(linear_start(truth, known), known, converging(60, 2));
  EXPECT_GT(max_error_on_unknown(r.series, truth, known), 0.1);
}

TEST(HankelSsa, AWindowAsLongAsTheSeriesReturnsTheStartUnconverged) {
  const Eigen::MatrixXd truth = harmonic_series(40);
  SsaMask known = SsaMask::Constant(40, 6, true);
  known(10, 0) = false;
  const SsaResult r = ssa_complete(truth, known, converging(40, 4));
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 0u);
  EXPECT_EQ(r.series, truth);
}

TEST(HankelSsa, ColumnStrideStillCompletesHarmonics) {
  const Eigen::MatrixXd truth = harmonic_series(300);
  const SsaMask known = gap_mask(300);
  SsaOptions o = converging(60, 5);
  o.column_stride = 15;  // four windows per frame, as on long captures
  const SsaResult r = ssa_complete(linear_start(truth, known), known, o);
  EXPECT_LT(max_error_on_unknown(r.series, truth, known), 1e-6);
}

}  // namespace
}  // namespace papilio::fill
