#include <papilio/analyze/polynomial.hpp>
#include <papilio/analyze/spectrum.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

namespace papilio::analyze {
namespace {

std::vector<double> sine(std::size_t n, double rate_hz, double f_hz, double amplitude, double offset) {
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i)
    x[i] = offset + amplitude * std::sin(2 * std::numbers::pi * f_hz * double(i) / rate_hz + 0.3);
  return x;
}

TEST(AnalyzeSpectrum, SineOnABinPeaksThereWithItsAmplitude) {
  const auto x = sine(250, 500.0, 10.0, 3.0, 7.0);  // bin width 2 Hz, 10 Hz = bin 5
  const Spectrum s = amplitude_spectrum(x, 500.0);
  EXPECT_DOUBLE_EQ(s.bin_hz(), 2.0);
  ASSERT_EQ(s.amplitude.size(), 126u);
  const auto peak = find_peak(s, 3.0);
  ASSERT_TRUE(peak);
  EXPECT_EQ(peak->bin, 5u);
  EXPECT_NEAR(peak->amplitude, 3.0, 1e-9);
  EXPECT_NEAR(s.amplitude[0], 0.0, 1e-9);  // mean removed
}

TEST(AnalyzeSpectrum, PeakSearchIsStrictlyAboveTheFloor) {
  const auto x = sine(250, 500.0, 2.0, 5.0, 0.0);  // bin 1 = 2 Hz
  const Spectrum s = amplitude_spectrum(x, 500.0);
  EXPECT_EQ(find_peak(s, 1.0)->bin, 1u);
  EXPECT_GE(find_peak(s, 2.0)->bin, 2u);
  EXPECT_FALSE(find_peak(s, 1000.0));
}

TEST(AnalyzeSpectrum, RefinedFrequencyBetweenBinsIsRecovered) {
  // 240 frames at 500 Hz: bins every 2.083 Hz; 10.9 Hz falls between bin 5 and 6.
  const auto x = sine(240, 500.0, 10.9, 60.0, 150.0);
  const Spectrum s = amplitude_spectrum(x, 500.0);
  const auto peak = find_peak(s, 3.0);
  ASSERT_TRUE(peak);
  EXPECT_NEAR(peak->frequency_hz, 10.4167, 1e-3);  // the raw bin is off by 0.48 Hz
  const SineFit fit = refine_peak(x, 500.0, *peak);
  EXPECT_NEAR(fit.frequency_hz, 10.9, 1e-6);
  EXPECT_NEAR(fit.amplitude, 60.0, 1e-6);
  EXPECT_NEAR(fit.offset, 150.0, 1e-6);
}

TEST(AnalyzeSpectrum, RefinedFrequencyToleratesNoiseAndHarmonics) {
  auto x = sine(233, 500.0, 10.73, 70.0, 0.0);
  const auto harmonic = sine(233, 500.0, 2 * 10.73, 10.0, 0.0);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += harmonic[i] + 0.5 * std::sin(double(i * i));
  const auto peak = find_peak(amplitude_spectrum(x, 500.0), 3.0);
  ASSERT_TRUE(peak);
  EXPECT_NEAR(refine_peak(x, 500.0, *peak).frequency_hz, 10.73, 0.01);
}

TEST(AnalyzeSpectrum, OddLengthSpectrumHasNoNyquistBin) {
  const auto x = sine(225, 500.0, 11.11, 1.0, 0.0);
  const Spectrum s = amplitude_spectrum(x, 500.0);
  EXPECT_EQ(s.amplitude.size(), 113u);
  EXPECT_NEAR(find_peak(s, 0.5)->frequency_hz, 5 * 500.0 / 225, 1e-9);
}

TEST(AnalyzePolynomial, TrendReproducesAQuinticExactly) {
  std::vector<double> x(100);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = double(i) / 99.0;
    x[i] = 3 - 2 * t + 5 * std::pow(t, 3) - 7 * std::pow(t, 5);
  }
  const auto trend = polynomial_trend(x, 5);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(trend[i], x[i], 1e-9);
}

TEST(AnalyzePolynomial, TrendSkipsNaNAndLowersTheDegreeForFewSamples) {
  std::vector<double> x = {1.0, std::nan(""), 3.0, std::nan("")};
  const auto trend = polynomial_trend(x, 5);  // 2 finite samples: a line through them
  EXPECT_NEAR(trend[0], 1.0, 1e-12);
  EXPECT_NEAR(trend[1], 2.0, 1e-12);
  EXPECT_NEAR(trend[3], 4.0, 1e-12);
}

}  // namespace
}  // namespace papilio::analyze
