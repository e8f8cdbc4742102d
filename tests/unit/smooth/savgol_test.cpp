#include <papilio/smooth/savgol.hpp>

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace papilio::smooth {
namespace {

std::vector<double> polynomial_series(std::size_t n, std::size_t degree, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coef(-1.0, 1.0);
  std::vector<double> c(degree + 1);
  for (double& v : c) v = coef(rng);
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = (double(i) - double(n) / 2) / double(n);  // keep values O(1)
    double acc = 0.0;
    for (std::size_t p = degree + 1; p-- > 0;) acc = acc * u + c[p];
    y[i] = 100.0 * acc;
  }
  return y;
}

TEST(Savgol, ReproducesPolynomialsUpToItsOrderIncludingEdges) {
  const std::vector<SavgolOptions> cases = {{5, 2}, {7, 3}, {19, 13}, {21, 4}, {31, 15}, {61, 15}, {3, 0}};
  for (const SavgolOptions& o : cases) {
    const SavgolFilter filter(o);
    for (std::size_t degree = 0; degree <= o.order; ++degree) {
      const std::vector<double> y = polynomial_series(90, degree, 7 + degree);
      std::vector<double> out(y.size());
      filter.apply(y, out);
      for (std::size_t i = 0; i < y.size(); ++i)
        ASSERT_NEAR(out[i], y[i], 1e-7) << "n=" << o.window_frames << " k=" << o.order << " degree=" << degree
                                        << " frame " << i;
    }
  }
}

TEST(Savgol, ValueAtMatchesApplyEverywhere) {
  const SavgolFilter filter(SavgolOptions{9, 4});
  std::vector<double> y(30);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::sin(0.7 * double(i)) + 0.01 * double(i * i);
  std::vector<double> out(y.size());
  filter.apply(y, out);
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(filter.value_at(y, i), out[i], 1e-12) << i;
}

// apply_in_place works through a chunk buffer of 2048 outputs: lengths on both sides of one and
// several chunks, windows from 1 to longer than a chunk, must all give apply()'s result exactly.
TEST(Savgol, InPlaceMatchesApplyAcrossChunkBoundaries) {
  std::vector<double> scratch;
  for (SavgolOptions o : {SavgolOptions{1, 0}, SavgolOptions{5, 2}, SavgolOptions{19, 13}, SavgolOptions{2101, 3}}) {
    const SavgolFilter filter(o);
    for (std::size_t size : {o.window_frames, o.window_frames + 1, std::size_t(2066), std::size_t(2067),
                             std::size_t(4100), std::size_t(10001)}) {
      if (size < o.window_frames) continue;
      std::vector<double> y(size);
      for (std::size_t i = 0; i < size; ++i) y[i] = std::sin(0.05 * double(i)) + 1e-3 * double(i % 7);
      std::vector<double> expected(size);
      filter.apply(y, expected);
      filter.apply_in_place(y, scratch);
      for (std::size_t i = 0; i < size; ++i)
        ASSERT_EQ(y[i], expected[i]) << "n " << o.window_frames << " size " << size << " frame " << i;
    }
  }
}

TEST(Savgol, KernelSumsToOne) {
  for (SavgolOptions o : {SavgolOptions{5, 2}, SavgolOptions{19, 13}, SavgolOptions{61, 1}}) {
    const SavgolFilter filter(o);
    double sum = 0.0;
    for (double w : filter.kernel()) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-12) << o.window_frames;
  }
}

TEST(Savgol, MatchesTextbookFivePointQuadraticWeights) {
  const SavgolFilter filter(SavgolOptions{5, 2});
  const double expected[] = {-3, 12, 17, 12, -3};
  ASSERT_EQ(filter.kernel().size(), 5u);
  for (std::size_t j = 0; j < 5; ++j) EXPECT_NEAR(filter.kernel()[j], expected[j] / 35.0, 1e-14);
}

TEST(Savgol, SmoothsEachFiniteRunSeparatelyAndReportsShortRuns) {
  const double nan = std::nan("");
  std::vector<double> y = {0, 1, 0, 1, 0, 1, nan, 5, 5.5, nan};  // runs of 6 and 2 frames
  const std::vector<double> before = y;
  const std::vector<ShortRun> short_runs = smooth_series(y, SavgolFilter(SavgolOptions{5, 2}));
  ASSERT_EQ(short_runs.size(), 1u);
  EXPECT_EQ(short_runs[0].first_frame, 7u);
  EXPECT_EQ(short_runs[0].n_frames, 2u);
  EXPECT_TRUE(std::isnan(y[6]) && std::isnan(y[9]));
  EXPECT_EQ(y[7], 5.0);
  EXPECT_NE(y[2], before[2]);  // the first run was smoothed
  EXPECT_NEAR(y[2], (-3 * 0 + 12 * 1 + 17 * 0 + 12 * 1 - 3 * 0) / 35.0, 1e-12);
}

TEST(Savgol, ValidationNamesTheOption) {
  const Status even = SavgolOptions{18, 3}.validate();
  ASSERT_FALSE(even);
  EXPECT_NE(even.error().message.find("--sg-window"), std::string::npos);
  const Status order = SavgolOptions{19, 19}.validate();
  ASSERT_FALSE(order);
  EXPECT_NE(order.error().message.find("--sg-order"), std::string::npos);
  EXPECT_EQ(order.error().code, ErrorCode::usage);
  EXPECT_FALSE((SavgolOptions{0, 0}.validate()));
  EXPECT_TRUE(SavgolOptions{}.validate());
}

TEST(Savgol, WindowLongerThanCaptureIsBadDataSuggestingSgWindow) {
  Capture c(10, {{"thorax", Role::thorax}}, 500.0);
  for (std::size_t f = 0; f < 10; ++f) c.set_position(f, 0, {double(f), 0, 0}, FillMethod::measured);
  std::vector<std::string> notes;
  const Status s = smooth_capture(c, SavgolOptions{19, 13}, notes);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().code, ErrorCode::bad_data);
  EXPECT_NE(s.error().message.find("--sg-window"), std::string::npos);
}

}  // namespace
}  // namespace papilio::smooth
