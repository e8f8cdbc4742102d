#include <papilio/core/spline.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <random>
#include <span>
#include <vector>

#include <gtest/gtest.h>

namespace papilio {
namespace {

double cubic(double x) { return 0.5 * x * x * x - 2.0 * x * x + x - 3.0; }

TEST(Spline, NotAKnotReproducesACubicExactly) {
  const std::vector<double> x = {0.0, 0.7, 1.5, 3.0, 3.2, 5.0, 8.0};
  std::vector<double> y;
  for (double v : x) y.push_back(cubic(v));
  const PiecewiseCubic s = make_cubic_spline(x, y);
  for (double t = -1.0; t <= 9.0; t += 0.173) EXPECT_NEAR(s(t), cubic(t), 1e-9) << "t = " << t;
}

TEST(Spline, NaturalMatchesHandComputedCase) {
  // Knots (0,0), (1,1), (2,0), natural ends: M1 = -3, so on [0,1] S = 1.5 t - 0.5 t^3.
  const std::vector<double> x = {0, 1, 2}, y = {0, 1, 0};
  const PiecewiseCubic s = make_cubic_spline(x, y, SplineEnd::natural);
  EXPECT_NEAR(s(0.5), 0.6875, 1e-12);
  EXPECT_NEAR(s(1.5), 0.6875, 1e-12);
  EXPECT_NEAR(s(1.0), 1.0, 1e-12);
}

TEST(Spline, ThreeKnotsGiveTheParabola) {
  const std::vector<double> x = {0, 1, 2}, y = {0, 1, 0};  // y = 2x - x^2
  const PiecewiseCubic s = make_cubic_spline(x, y);
  EXPECT_NEAR(s(0.5), 0.75, 1e-12);
  EXPECT_NEAR(s(3.0), -3.0, 1e-12);
}

TEST(Spline, OneAndTwoKnotsGiveConstantAndLine) {
  const std::vector<double> x1 = {2.0}, y1 = {5.0};
  EXPECT_EQ(make_cubic_spline(x1, y1)(-10.0), 5.0);
  const std::vector<double> x2 = {1.0, 3.0}, y2 = {1.0, 5.0};
  const PiecewiseCubic line = make_cubic_spline(x2, y2);
  EXPECT_NEAR(line(2.0), 3.0, 1e-12);
  EXPECT_NEAR(line(4.0), 7.0, 1e-12);
}

// Not-a-knot means one cubic over the first two and the last two intervals: its third derivative,
// measured by a third difference inside each piece, is the same on both sides of knot 1.
TEST(Spline, NotAKnotHasContinuousThirdDerivativeAtSecondKnot) {
  const std::vector<double> x = {0, 1, 2.5, 3, 4.5, 6}, y = {0, 2, -1, 0.5, 3, 1};
  const PiecewiseCubic s = make_cubic_spline(x, y);
  auto third = [&](double a, double h) { return (s(a + 3 * h) - 3 * s(a + 2 * h) + 3 * s(a + h) - s(a)) / (h * h * h); };
  EXPECT_NEAR(third(0.1, 0.2), third(1.1, 0.3), 1e-6);
  EXPECT_NEAR(third(3.1, 0.3), third(4.6, 0.3), 1e-6);
  EXPECT_GT(std::abs(third(1.1, 0.3) - third(2.55, 0.1)), 1e-3);  // a genuine knot at x = 2.5
}

TEST(Spline, EvaluateSortedMatchesPointwise) {
  const std::vector<double> x = {0, 1, 2, 4, 5}, y = {1, 3, 2, 2, 0};
  const PiecewiseCubic s = make_cubic_spline(x, y);
  const std::vector<double> t = {-0.5, 0.0, 0.3, 1.0, 2.2, 3.9, 4.0, 5.5};
  std::vector<double> out(t.size());
  s.evaluate_sorted(t, out);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_DOUBLE_EQ(out[i], s(t[i]));
}

// make_cubic_splines solves several series through one elimination: each result must be bit for bit
// the single spline, for every knot count (the 1-3 knot special cases included), both end
// conditions, and more series than one batch holds.
TEST(Spline, SharedKnotsGiveBitIdenticalSplines) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(0.5, 3.0), value(-100.0, 100.0);
  for (const SplineEnd end : {SplineEnd::not_a_knot, SplineEnd::natural})
    for (std::size_t n = 0; n <= 40; ++n)
      for (std::size_t n_series : {1u, 3u, 9u}) {
        std::vector<double> x(n);
        for (std::size_t i = 0; i < n; ++i) x[i] = (i ? x[i - 1] : 0.0) + step(rng);
        std::vector<std::vector<double>> y(n_series, std::vector<double>(n));
        for (auto& series : y) std::generate(series.begin(), series.end(), [&] { return value(rng); });
        const std::vector<std::span<const double>> ys(y.begin(), y.end());
        const std::vector<PiecewiseCubic> shared = make_cubic_splines(x, ys, end);
        ASSERT_EQ(shared.size(), n_series);
        for (std::size_t s = 0; s < n_series; ++s) {
          const PiecewiseCubic alone = make_cubic_spline(x, y[s], end);
          ASSERT_EQ(shared[s].empty(), alone.empty());
          if (alone.empty()) continue;
          for (double t = x.front() - 1.0; t <= x.back() + 1.0; t += 0.37)
            ASSERT_EQ(std::bit_cast<std::uint64_t>(shared[s](t)), std::bit_cast<std::uint64_t>(alone(t)))
                << "n " << n << " series " << s << " t " << t;
        }
      }
}

TEST(Pchip, IsMonotoneOnMonotoneDataAndInterpolates) {
  const std::vector<double> x = {0, 1, 2, 3, 4, 5}, y = {0, 0.1, 0.2, 5, 5.1, 5.1};
  const PiecewiseCubic p = make_pchip(x, y);
  double previous = p(0.0);
  for (double t = 0.01; t <= 5.0; t += 0.01) {
    EXPECT_GE(p(t), previous - 1e-12) << "t = " << t;
    previous = p(t);
  }
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(p(x[i]), y[i], 1e-12);
}

TEST(FillGaps, FillsInteriorGapsOnlyUnlessExtrapolating) {
  const double nan = std::nan("");
  std::vector<double> y = {nan, 1, 2, nan, 4, 5, nan};
  EXPECT_EQ(fill_gaps(y, false), 1u);
  EXPECT_NEAR(y[3], 3.0, 1e-12);
  EXPECT_TRUE(std::isnan(y[0]) && std::isnan(y[6]));
  EXPECT_EQ(fill_gaps(y, true), 2u);
  EXPECT_NEAR(y[0], 0.0, 1e-12);
  EXPECT_NEAR(y[6], 6.0, 1e-12);
}

TEST(FillGaps, LeavesAnAllMissingSeriesAlone) {
  std::vector<double> y(4, std::nan(""));
  EXPECT_EQ(fill_gaps(y, true), 0u);
  EXPECT_TRUE(std::isnan(y[2]));
}

// fill_gaps interpolates each gap from a window of knots around it; on a long noisy series with
// many gaps it must give what the one spline through every knot gives (the scipy-equivalent).
class FillGapsWindow : public ::testing::TestWithParam<Interpolant> {};

TEST_P(FillGapsWindow, MatchesTheInterpolantThroughAllKnots) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 5.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> series(20000);
  for (std::size_t i = 0; i < series.size(); ++i) series[i] = 100.0 * std::sin(0.13 * double(i)) + noise(rng);
  std::vector<double> x, y;
  for (std::size_t i = 0; i < series.size();) {
    const bool gap = u(rng) < 0.05 && i > 3;
    const std::size_t length = gap ? 1 + std::size_t(u(rng) * 60) : 1;
    for (std::size_t k = i; k < std::min(series.size(), i + length); ++k) {
      if (gap) series[k] = std::nan("");
      else x.push_back(double(k)), y.push_back(series[k]);
    }
    i += length;
  }
  series.back() = std::nan("");  // a trailing gap, for extrapolation
  x.pop_back(), y.pop_back();
  const PiecewiseCubic all = GetParam() == Interpolant::pchip ? make_pchip(x, y)
                             : make_cubic_spline(x, y, GetParam() == Interpolant::cubic_natural ? SplineEnd::natural
                                                                                                : SplineEnd::not_a_knot);
  std::vector<double> filled = series;
  const std::size_t n_missing = series.size() - x.size();
  ASSERT_EQ(fill_gaps(filled, true, GetParam()), n_missing);
  double worst = 0.0;
  for (std::size_t i = 0; i < series.size(); ++i)
    if (std::isnan(series[i])) worst = std::max(worst, std::abs(filled[i] - all(double(i))));
  EXPECT_LT(worst, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Interpolants, FillGapsWindow,
                         ::testing::Values(Interpolant::cubic_not_a_knot, Interpolant::cubic_natural, Interpolant::pchip),
                         [](const auto& p) {
                           return p.param == Interpolant::pchip ? "pchip"
                                  : p.param == Interpolant::cubic_natural ? "natural" : "not_a_knot";
                         });

}  // namespace
}  // namespace papilio
