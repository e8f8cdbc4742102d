// The Hankel predictor inside papilio's fill (fill/hankel_predictor.hpp): it completes a flight
// whose wings are sums of harmonics, one-wing and both-wing gaps alike; it stays out where the
// local predictors are better; it falls back, with a note, on a capture shorter than two wingbeats
// or with less than half of its wings' samples measured.
#include <papilio/fill/hankel_predictor.hpp>

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <papilio/fill/model_fill.hpp>
#include <papilio/fill/registry.hpp>

#include "support/mirror_flight.hpp"

namespace papilio::fill {
namespace {

// Thorax flying straight along +x (the heading frame is the world's); each wing's offset from it
// a sum of the 10 Hz flap and its second harmonic at 500 Hz: a 50-frame period.
Capture harmonic_flight(std::size_t n_frames) {
  Capture c(n_frames, {{"T", Role::thorax}, {"RW", Role::right_wing}, {"LW", Role::left_wing}}, 500.0);
  const double w = 2 * std::numbers::pi / 50.0;
  for (std::size_t f = 0; f < n_frames; ++f) {
    const double t = double(f);
    const Eigen::Vector3d thorax(2.0 * t, 0.0, 100.0);
    const Eigen::Vector3d right(5 + 8 * std::sin(w * t), -40 + 5 * std::cos(2 * w * t), 30 * std::sin(w * t + 0.3));
    const Eigen::Vector3d left(4 + 7 * std::sin(w * t + 0.5), 38 - 4 * std::cos(2 * w * t + 0.2),
                               27 * std::sin(w * t + 0.1) + 3 * std::cos(2 * w * t));
    c.set_position(f, 0, thorax, FillMethod::measured);
    c.set_position(f, 1, thorax + right, FillMethod::measured);
    c.set_position(f, 2, thorax + left, FillMethod::measured);
  }
  return c;
}

// Left wing frames 100-139 (a one-wing gap), both wings 220-239, the right wing 300-329.
Capture with_gaps(Capture c) {
  test::cut(c, 2, 100, 40);
  test::cut(c, 1, 220, 20);
  test::cut(c, 2, 220, 20);
  test::cut(c, 1, 300, 30);
  return c;
}

double mean_gap_error_mm(const Capture& filled, const Capture& truth, const Capture& gapped) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t m : {1, 2})
    for (std::size_t f = 0; f < truth.n_frames(); ++f)
      if (gapped.is_missing(f, m)) sum += (filled.position(f, m) - truth.position(f, m)).norm(), ++n;
  return sum / double(n);
}

TEST(HankelPredictor, CompletesAHarmonicFlightIncludingBothWingFrames) {
  const Capture truth = harmonic_flight(400), gapped = with_gaps(truth);
  Capture local = gapped, blended = gapped;
  FillOptions no_hankel;
  no_hankel.hankel = false;
  ASSERT_TRUE(model_fill(local, no_hankel));
  ASSERT_TRUE(model_fill(blended, FillOptions{}));
  ASSERT_TRUE(blended.metadata.count("fill.hankel")) << "the Hankel predictor was not used";
  const double e_local = mean_gap_error_mm(local, truth, gapped), e_blended = mean_gap_error_mm(blended, truth, gapped);
  EXPECT_LT(e_blended, 0.05) << "local " << e_local;  // measured 0.010 mm against the local fill's 0.96
  EXPECT_LT(e_blended, 0.1 * e_local);
  for (std::size_t f = 220; f < 240; ++f) EXPECT_EQ(blended.fill(f, 1), FillMethod::model);
}

TEST(HankelPredictor, StaysOutWhereTheMirrorIsExact) {
  Capture c = test::mirrored_flight();
  const Capture truth = c;
  test::cut(c, 2, 100, 40);
  test::cut(c, 2, 200, 30);
  const Capture gapped = c;
  ASSERT_TRUE(model_fill(c, FillOptions{}));
  EXPECT_FALSE(c.metadata.count("fill.hankel"));
  EXPECT_LT(test::mean_error_mm(c, truth, 2, gapped), 0.05);
}

// Fills `c` and expects the fill to note `note`, not to use the Hankel predictor, and the local
// predictors to fill the left wing's frames [first, last).
void expect_fallback(Capture c, const std::string& note, std::size_t first, std::size_t last) {
  const auto report = model_fill(c, FillOptions{});
  ASSERT_TRUE(report);
  bool noted = false;
  for (const std::string& n : report->notes) noted = noted || n.find(note) != std::string::npos;
  EXPECT_TRUE(noted) << note;
  EXPECT_FALSE(c.metadata.count("fill.hankel"));
  for (std::size_t f = first; f < last; ++f) EXPECT_FALSE(c.is_missing(f, 2)) << f;
}

TEST(HankelPredictor, ACaptureShorterThanTwoWingbeatsFallsBackWithANote) {
  Capture c = harmonic_flight(90);  // 1.8 wingbeats
  test::cut(c, 2, 30, 20);
  expect_fallback(c, "shorter than two wingbeats", 30, 50);
}

TEST(HankelPredictor, AMostlyUnmeasuredCaptureFallsBackWithANote) {
  Capture c = harmonic_flight(400);
  test::cut(c, 1, 0, 380);    // the right wing 5% measured
  test::cut(c, 2, 100, 120);  // the left wing 70%: 37.5% of the wings' samples in all
  expect_fallback(c, "only 38% of the wings' samples", 100, 220);
}

TEST(HankelPredictor, AppliesToCapturesOfTwoWingbeatsUpToFiftyThousandFrames) {
  EXPECT_FALSE(hankel_applicable(99, 50.0));
  EXPECT_TRUE(hankel_applicable(100, 50.0));
  EXPECT_TRUE(hankel_applicable(50000, 50.0));
  EXPECT_FALSE(hankel_applicable(50001, 50.0));
  EXPECT_FALSE(hankel_applicable(1000, k_nan));
}

}  // namespace
}  // namespace papilio::fill
