// The model fill's body axis (body_axis.hpp): the thorax noise estimate, the fitted axis against
// an analytic path, and the choice between the paper's axis and the fit.
#include <papilio/fill/body_axis.hpp>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <papilio/fill/symmetric.hpp>

namespace papilio::fill {
namespace {

constexpr double k_rate_hz = 500.0;
constexpr std::size_t k_frames = 2000;

// A thorax flying at 2.5 mm per frame along x, undulating 3 mm vertically at 10 Hz, with Gaussian
// noise of `noise_mm` per coordinate (seeded).
Capture flying_thorax(double noise_mm, std::uint64_t seed = 1) {
  Capture c(k_frames, {Marker{"T", Role::thorax}}, k_rate_hz);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_mm);
  for (std::size_t f = 0; f < k_frames; ++f) {
    const double t = double(f);
    const Eigen::Vector3d p(2.5 * t, 0.3 * t, 3.0 * std::sin(2.0 * std::numbers::pi * 10.0 * t / k_rate_hz));
    c.set_position(f, 0, p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)), FillMethod::measured);
  }
  return c;
}

TEST(ThoraxNoise, RecoversTheNoiseOfASmoothFlight) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    EXPECT_NEAR(marker_noise_mm(flying_thorax(0.3, seed), 0), 0.3, 0.03) << seed;
    EXPECT_NEAR(marker_noise_mm(flying_thorax(0.05, seed), 0), 0.05, 0.005) << seed;
  }
  // Noise-free: the undulation's third difference, 3 (2 pi 10 / 500)^3 ~ 0.006 mm, is all there is.
  EXPECT_LT(marker_noise_mm(flying_thorax(0.0), 0), 0.003);
}

TEST(ThoraxNoise, ReadsMeasuredRunsOnlyAndIsNaNWithoutEnough) {
  Capture c = flying_thorax(0.3);
  // Spline-filled samples are not measurements: with every third frame filled no run of four is left.
  for (std::size_t f = 0; f < k_frames; f += 3) c.set_fill(f, 0, FillMethod::spline);
  EXPECT_TRUE(std::isnan(marker_noise_mm(c, 0)));
  EXPECT_NEAR(thorax_speed_mm_per_frame(flying_thorax(0.0), 0), std::hypot(2.5, 0.3), 0.05);
}

TEST(FittedBodyAxes, HalfwidthZeroIsThePapersAxis) {
  const Capture c = flying_thorax(0.3);
  const auto paper = body_axes(c, 0, 8), fitted = fitted_body_axes(c, 0, 8, 0);
  ASSERT_EQ(paper.size(), fitted.size());
  for (std::size_t f = 0; f < paper.size(); ++f) EXPECT_EQ(paper[f], fitted[f]) << f;
}

TEST(FittedBodyAxes, IsTheDerivativeOfAQuadraticPathAtTheWindowsCentre) {
  Capture c(200, {Marker{"T", Role::thorax}}, k_rate_hz);
  const Eigen::Vector3d a(5, -3, 400), b(2.0, 0.5, -0.25), q(0.01, -0.002, 0.003);
  for (std::size_t f = 0; f < 200; ++f) c.set_position(f, 0, a + b * double(f) + q * double(f * f), FillMethod::measured);
  const std::size_t m = 8, h = 12;
  const auto axes = fitted_body_axes(c, 0, m, h);
  for (std::size_t f = h; f + m / 2 + h < 200; ++f) {
    const Eigen::Vector3d expected = double(m) * (b + 2.0 * q * double(f + m / 2));
    EXPECT_LT((axes[f] - expected).norm(), 1e-9 * expected.norm()) << f;
  }
  // The windows clipped at the ends still give an axis at every frame, also where the centre
  // i + m/2 lies beyond the last frame by more than h (a 5-frame window at m = 8), and there the
  // clipped window of a straight path gives its exact slope.
  for (const Eigen::Vector3d& axis : axes) EXPECT_TRUE(axis.allFinite());
  Capture line(40, {Marker{"T", Role::thorax}}, k_rate_hz);
  for (std::size_t f = 0; f < 40; ++f) line.set_position(f, 0, a + b * double(f), FillMethod::measured);
  for (const Eigen::Vector3d& axis : fitted_body_axes(line, 0, m, 2))
    EXPECT_LT((axis - double(m) * b).norm(), 1e-9 * b.norm());
  c.clear(50, 0);
  EXPECT_FALSE(fitted_body_axes(c, 0, m, h)[50].allFinite());
}

TEST(AxisFit, KeepsThePapersAxisOnASmoothThoraxAndFitsANoisyOne) {
  const AxisFit smooth = choose_axis_fit(flying_thorax(0.01), 0, 8, 50.0);
  EXPECT_EQ(smooth.halfwidth_frames, 0u);
  EXPECT_LT(smooth.paper_heading_noise_rad, k_max_heading_noise_rad);
  // 0.3 mm at 2.52 mm per frame: sqrt(2) 0.3 / (8 x 2.52) = 1.2 deg with the paper's axis; the
  // first window within 0.25 deg is about 21 frames (slope noise sqrt(12 / (N (N^2 - 1))) per unit).
  const AxisFit noisy = choose_axis_fit(flying_thorax(0.3), 0, 8, 50.0);
  EXPECT_NEAR(noisy.paper_heading_noise_rad * 180.0 / std::numbers::pi, 1.2, 0.15);
  const auto heading_noise_rad = [&](std::size_t h) {
    const double n = double(2 * h + 1);
    return noisy.noise_mm * std::sqrt(12.0 / (n * (n * n - 1.0))) / noisy.speed_mm_per_frame;
  };
  EXPECT_GE(noisy.halfwidth_frames, 9u);
  EXPECT_LE(noisy.halfwidth_frames, 12u);
  EXPECT_LE(heading_noise_rad(noisy.halfwidth_frames), k_max_heading_noise_rad);
  EXPECT_GT(heading_noise_rad(noisy.halfwidth_frames - 1), k_max_heading_noise_rad);
  // A 10-frame wingbeat (100 Hz) allows no window wider than m + 1 = 9 frames.
  EXPECT_EQ(choose_axis_fit(flying_thorax(0.3), 0, 8, 10.0).halfwidth_frames, 4u);
}

}  // namespace
}  // namespace papilio::fill
