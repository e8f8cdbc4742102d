#include <papilio/fill/denoise.hpp>

#include <cmath>
#include <random>

#include <optional>

#include <gtest/gtest.h>

#include <papilio/fill/model_fill.hpp>

#include <papilio/synth/synth.hpp>

#include "support/fill_eval.hpp"

namespace papilio::fill {
namespace {

using test::GapKind;

TEST(DenoiseWindow, IsAThirdOfAWingbeatWithinItsBounds) {
  EXPECT_EQ(denoise_window_frames(50.0), 15u);
  EXPECT_EQ(denoise_window_frames(37.0), 11u);
  EXPECT_EQ(denoise_window_frames(10.0), 9u);
  EXPECT_EQ(denoise_window_frames(400.0), 31u);
  EXPECT_EQ(denoise_window_frames(k_nan), 15u);
}

// One marker on a quartic path with a gap: the view reproduces it (order 4) on both runs, keeps the
// fill record, leaves the gap missing and a run shorter than the window as it is.
TEST(DenoisedCopy, ReproducesAQuarticAndKeepsGapsAndRecord) {
  Capture c(120, {Marker{"T", Role::thorax}}, 500.0);
  auto path = [](double t) {
    return Eigen::Vector3d(1e-5 * t * t * t * t - 2e-3 * t * t * t + 0.1 * t, 3.0 - 0.5 * t, 1e-4 * t * t * t * t);
  };
  for (std::size_t f = 0; f < 120; ++f) c.set_position(f, 0, path(double(f)), FillMethod::measured);
  for (std::size_t f = 50; f < 60; ++f) c.clear(f, 0);
  for (std::size_t f = 100; f < 105; ++f) c.clear(f, 0);  // frames 105..119 a run of 15 = the window
  c.set_fill(10, 0, FillMethod::spline);
  const std::size_t markers[] = {0};
  const Capture v = denoised_copy(c, markers, 15);
  for (std::size_t f = 0; f < 120; ++f) {
    EXPECT_EQ(v.fill(f, 0), c.fill(f, 0)) << f;
    if (c.is_missing(f, 0)) {
      EXPECT_TRUE(v.is_missing(f, 0)) << f;
      continue;
    }
    EXPECT_LT((v.position(f, 0) - path(double(f))).norm(), 1e-6 * (1.0 + path(double(f)).norm())) << f;
  }
  Capture shorter(20, {Marker{"T", Role::thorax}}, 500.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (std::size_t f = 0; f < 20; ++f)
    shorter.set_position(f, 0, Eigen::Vector3d(noise(rng), noise(rng), noise(rng)), FillMethod::measured);
  for (std::size_t f = 8; f < 12; ++f) shorter.clear(f, 0);  // two runs of 8 frames, shorter than 15
  const Capture kept = denoised_copy(shorter, markers, 15);
  for (std::size_t f = 0; f < 20; ++f) {
    if (!shorter.is_missing(f, 0)) {
      EXPECT_EQ(kept.position(f, 0), shorter.position(f, 0)) << f;
    }
  }
}

// On a noisy sinusoid (a 50-frame wingbeat, 40 mm, 0.3 mm of noise) the view is nearer the truth
// than the samples, also at the edges of a gap.
TEST(DenoisedCopy, HalvesTheNoiseOfAWingbeat) {
  Capture c(400, {Marker{"W", Role::left_wing}}, 500.0), truth = c;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (std::size_t f = 0; f < 400; ++f) {
    const double a = 2.0 * M_PI * double(f) / 50.0;
    const Eigen::Vector3d p(40.0 * std::cos(a), 10.0 * std::sin(a), 30.0 * std::sin(a + 0.4));
    truth.set_position(f, 0, p, FillMethod::measured);
    c.set_position(f, 0, p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)), FillMethod::measured);
  }
  for (std::size_t f = 200; f < 220; ++f) c.clear(f, 0);
  const std::size_t markers[] = {0};
  const Capture v = denoised_copy(c, markers, denoise_window_frames(50.0));
  double raw = 0, view = 0, raw_edge = 0, view_edge = 0;
  for (std::size_t f = 0; f < 400; ++f) {
    if (c.is_missing(f, 0)) continue;
    const double r = (c.position(f, 0) - truth.position(f, 0)).squaredNorm();
    const double d = (v.position(f, 0) - truth.position(f, 0)).squaredNorm();
    raw += r, view += d;
    if (f == 199 || f == 220) raw_edge += r, view_edge += d;
  }
  EXPECT_LT(view, 0.25 * raw);
  EXPECT_LT(marker_noise_mm(c, 0), 0.33);
  EXPECT_GT(marker_noise_mm(c, 0), 0.27);
  RecordProperty("edge", std::to_string(view_edge / raw_edge));
}

// White noise reads the same at the fifth differences as at the third; a rough but correlated path
// (white noise summed three times: its third differences are white, its fifth 0.69 of them) reads
// less there: only the first is denoised.
TEST(MarkerNoise, ReadsWhiteNoiseAlikeAtEveryDifferenceOrder) {
  Capture white(600, {Marker{"T", Role::thorax}, Marker{"R", Role::right_wing}, Marker{"L", Role::left_wing}}, 500.0);
  Capture rough = white;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::vector<Eigen::Vector3d> n(600), summed(600);
  for (auto& v : n) v = Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero(), s2 = s1, s3 = s1;
  for (std::size_t f = 0; f < 600; ++f) s1 += n[f], s2 += s1, s3 += s2, summed[f] = s3 * (0.8 / 0.3);
  for (std::size_t f = 0; f < 600; ++f) {
    const double a = 2.0 * M_PI * double(f) / 50.0;
    const Eigen::Vector3d thorax(2.5 * double(f), 0, 300), wing(40 * std::cos(a), 40, 30 * std::sin(a));
    for (std::size_t m = 0; m < 3; ++m) {
      const Eigen::Vector3d p = m == 0 ? thorax : thorax + (m == 1 ? wing : Eigen::Vector3d(wing.x(), -wing.y(), wing.z()));
      white.set_position(f, m, p + n[f], FillMethod::measured);
      rough.set_position(f, m, p + (m == 2 ? summed[f] : Eigen::Vector3d::Zero()), FillMethod::measured);
    }
  }
  EXPECT_NEAR(marker_noise_mm(white, 2, 5) / marker_noise_mm(white, 2), 1.0, 0.1);
  EXPECT_GT(marker_noise_mm(rough, 2), k_denoise_min_noise_mm);
  EXPECT_LT(marker_noise_mm(rough, 2, 5) / marker_noise_mm(rough, 2), k_denoise_min_whiteness);
  const WingSet ws{0, 1, 2};
  DenoiseChoice choice;
  EXPECT_TRUE(denoised_view(white, ws, 50.0, std::nullopt, true, choice).has_value());
  EXPECT_TRUE(choice.used);
  EXPECT_EQ(choice.window_frames, 15u);
  EXPECT_FALSE(denoised_view(rough, ws, 50.0, std::nullopt, true, choice).has_value());
  EXPECT_FALSE(choice.used);
  EXPECT_TRUE(denoised_view(rough, ws, 50.0, true, true, choice).has_value());
  EXPECT_FALSE(denoised_view(white, ws, 50.0, false, true, choice).has_value());
  // Not allowed (the fill's cost regime): noisy, but no view.
  EXPECT_FALSE(denoised_view(white, ws, 50.0, std::nullopt, false, choice).has_value());
  EXPECT_TRUE(choice.noisy);
  EXPECT_FALSE(choice.used);
  // A wingbeat under 30 frames (a 100 or 200 Hz capture): noisy, but no view; a period not found
  // does not stop it.
  EXPECT_FALSE(denoised_view(white, ws, 20.0, std::nullopt, true, choice).has_value());
  EXPECT_TRUE(choice.noisy && choice.short_wingbeat);
  EXPECT_FALSE(choice.used);
  EXPECT_TRUE(denoised_view(white, ws, k_nan, std::nullopt, true, choice).has_value());
  EXPECT_FALSE(choice.short_wingbeat);
}

// At 100 Hz (10 frames a wingbeat) the view would flatten the stroke: the fill leaves it out and
// says why (20 strong flights, seeds 381-400, `phase`: 3.91 mm without it, 5.18 with it).
TEST(ModelFill, LeavesTheDenoisedViewOutWhereTheWingbeatIsShort) {
  synth::SynthOptions o;
  o.seed = 381;
  o.rate_hz = 100;
  o.missing_fraction = 0.0;
  o.asymmetry = synth::Asymmetry::strong;
  Capture c = synth::generate(o).value().observed;
  for (std::size_t f = 10; f < 14; ++f) c.clear(f, 2);
  ASSERT_TRUE(model_fill(c, FillOptions{}, ModelFillConfig{}).has_value());
  ASSERT_EQ(c.metadata.count("fill.denoise"), 1u);
  EXPECT_EQ(c.metadata.at("fill.denoise").rfind("not used: a wingbeat of", 0), 0u) << c.metadata.at("fill.denoise");
}

// The view on the noisy synthetic flights: the fill takes it (metadata), and its `phase` error over
// flights 301..304 (strong, 0.3 mm) is below that of the fill without it (measured over 20 flights
// 301..320: 1.72 against 2.51 mm; the spline 2.82).
TEST(ModelFill, ReadsADenoisedViewOfANoisyCapture) {
  double decided = 0, off = 0;
  std::size_t used = 0;
  for (std::uint64_t flight = 301; flight <= 304; ++flight) {
    const Capture observed = test::synthetic_pair(flight, "strong").first;
    decided += test::score_fill_with(observed, observed, GapKind::phase, 1, [&](Capture& c) {
      const auto r = model_fill(c, FillOptions{}, ModelFillConfig{});
      used += c.metadata.count("fill.denoise") && c.metadata.at("fill.denoise").rfind("Savitzky", 0) == 0;
      return r.has_value();
    }).error_sum_mm;
    ModelFillConfig no_view;
    no_view.denoise = false;
    off += test::score_fill_with(observed, observed, GapKind::phase, 1, [&](Capture& c) {
      return model_fill(c, FillOptions{}, no_view).has_value();
    }).error_sum_mm;
  }
  RecordProperty("ratio", std::to_string(decided / off));
  EXPECT_EQ(used, 4u);
  EXPECT_LT(decided, 0.9 * off) << decided << " against " << off;
  // A noise-free flight is not considered at all.
  Capture truth = test::synthetic_pair(301, "strong").second;
  for (std::size_t f = 100; f < 120; ++f) truth.clear(f, 2);
  ASSERT_TRUE(model_fill(truth, FillOptions{}, ModelFillConfig{}).has_value());
  EXPECT_EQ(truth.metadata.count("fill.denoise"), 0u);
}

// The four strong flights of 321..340 whose period the autocorrelation alone read as two
// wingbeats: with a 31-frame view the fill was 1.5-2.6 x worse than without it (seed 327: 6.78
// against 2.58 mm). With the period from a fitted sinusoid the view helps each of them.
TEST(ModelFill, TheDenoisedViewHelpsWhereTheRollRepeatsEveryTwoWingbeats) {
  for (std::uint64_t flight : {323u, 327u, 338u, 340u}) {
    const auto [observed, truth] = test::synthetic_pair(flight, "strong");
    auto score = [&](std::optional<bool> view) {
      ModelFillConfig config;
      config.denoise = view;
      return test::score_fill_with(observed, truth, GapKind::phase, 1, [&](Capture& c) {
        return model_fill(c, FillOptions{}, config).has_value();
      }).mean_mm();
    };
    const double with_view = score(std::nullopt), without = score(false);
    EXPECT_LT(with_view, without) << "seed " << flight << ": " << with_view << " against " << without << " mm";
  }
}

}  // namespace
}  // namespace papilio::fill
