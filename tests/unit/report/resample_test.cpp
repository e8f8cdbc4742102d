#include <papilio/report/resample.hpp>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "support/flapping_flight.hpp"

namespace papilio::report {
namespace {

double amplitude_of(const std::vector<double>& x) {
  double lo = x[x.size() / 4], hi = lo;
  for (std::size_t i = x.size() / 4; i < 3 * x.size() / 4; ++i) lo = std::min(lo, x[i]), hi = std::max(hi, x[i]);
  return (hi - lo) / 2;
}

std::vector<double> sine(double f_hz, double rate_hz, std::size_t n) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(2 * std::numbers::pi * f_hz * double(i) / rate_hz);
  return x;
}

TEST(ReportResample, LowpassKeepsSlowAndRemovesFastSines) {
  auto slow = sine(2.0, 500.0, 1000), fast = sine(40.0, 500.0, 1000);
  lowpass_zero_phase(slow, 500.0, anti_alias_cutoff_hz(24.0));  // cutoff 9.6 Hz
  lowpass_zero_phase(fast, 500.0, anti_alias_cutoff_hz(24.0));
  EXPECT_NEAR(amplitude_of(slow), 1.0, 0.01);
  EXPECT_LT(amplitude_of(fast), 0.01);
}

TEST(ReportResample, KeepsTheDurationAndTheLinearMotion) {
  const Capture c = test::make_flapping_flight({.n_frames = 251});  // 0.5 s
  auto r = resample(c, 30.0);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->n_frames(), 16u);  // t = 0, 1/30, ..., 15/30 = 0.5 s
  EXPECT_DOUBLE_EQ(r->rate_hz(), 30.0);
  EXPECT_NEAR(r->position(15, 0).x(), c.position(250, 0).x(), 1e-3);  // a ramp passes the filter (mm)
  EXPECT_NEAR(r->position(6, 0).x(), 100.0 + 1200.0 * 0.2, 1e-3);
}

TEST(ReportResample, RejectsAZeroRate) {
  EXPECT_FALSE(resample(test::make_flapping_flight(), 0.0));
}

}  // namespace
}  // namespace papilio::report
