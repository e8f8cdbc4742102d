// process() on synthetic flights from papilio::synth (known truth).
#include <papilio/pipeline/process.hpp>

#include <gtest/gtest.h>

#include <papilio/synth/synth.hpp>

#include "support/mirror_flight.hpp"

namespace papilio::pipeline {
namespace {

// Mean wing error (mm) over the samples missing in the observed capture, both wings.
double wing_gap_error_mm(const synth::SynthResult& flight, const std::string& method) {
  ProcessOptions options;
  options.fill.method = method;
  const auto result = process(flight.observed, options);
  EXPECT_TRUE(result) << result.error().message;
  if (!result) return 0.0;
  return (test::mean_error_mm(result->capture, flight.truth, 1, flight.observed) +
          test::mean_error_mm(result->capture, flight.truth, 2, flight.observed)) / 2.0;
}

TEST(ProcessSynth, LeavesNoInteriorNaNOnADefaultSyntheticCapture) {
  const auto flight = synth::generate(synth::SynthOptions{});
  ASSERT_TRUE(flight);
  const auto result = process(flight->observed, ProcessOptions{});
  ASSERT_TRUE(result) << result.error().message;
  for (std::size_t m = 0; m < result->capture.n_markers(); ++m)
    EXPECT_EQ(result->capture.missing_count(m), 0u) << result->capture.marker(m).name;  // ends are measured
}

// Noise-free: the paper's roll angle, measured from the wing midpoint, is ill-conditioned when the
// wings are near horizontal, and its cubic spline overshoots across long gaps once phi is noisy
// (0.3 mm noise: about 24 mm against the spline's 10 mm; see docs/algorithms.md).
TEST(ProcessSynth, MergesAFiveMarkerCaptureIntoOneMarkerPerWing) {
  synth::SynthOptions options;
  options.markers = 5;
  const auto flight = synth::generate(options);
  ASSERT_TRUE(flight);
  const auto result = process(flight->observed, ProcessOptions{});
  ASSERT_TRUE(result) << result.error().message;
  ASSERT_EQ(result->capture.n_markers(), 3u);
  EXPECT_TRUE(result->capture.find_role(Role::left_wing).has_value());
  for (std::size_t m = 0; m < 3; ++m) EXPECT_EQ(result->capture.missing_count(m), 0u) << m;
}

TEST(ProcessSynth, SymmetricFillBeatsSplineByAWideMarginOnAMirroredFlight) {
  synth::SynthOptions options;
  options.asymmetry = synth::Asymmetry::none;
  options.noise_mm = 0.0;
  options.seed = 3;
  const auto flight = synth::generate(options);
  ASSERT_TRUE(flight);
  const double paper_mm = wing_gap_error_mm(*flight, "paper");
  const double spline_mm = wing_gap_error_mm(*flight, "spline");
  EXPECT_LT(paper_mm, 0.1 * spline_mm) << "paper " << paper_mm << " mm, spline " << spline_mm << " mm";
}

}  // namespace
}  // namespace papilio::pipeline
