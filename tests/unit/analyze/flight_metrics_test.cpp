// analyze_flight on synthetic flights with known kinematics.
#include <papilio/analyze/flight_metrics.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include "support/flights.hpp"

namespace papilio::analyze {
namespace {

FlightMetrics analyze(const test::SyntheticFlight& flight, const std::string& file = "synthetic.txt") {
  auto result = analyze_flight(flight.build(), file);
  if (!result) throw std::runtime_error(result.error().message);
  return result->metrics;
}

bool says(const FlightMetrics& m, const std::string& text) {
  for (const auto& message : m.messages)
    if (message.find(text) != std::string::npos) return true;
  return false;
}

TEST(AnalyzeFlight, FrequencyBetweenBinsIsRecoveredByTheRefinedEstimate) {
  test::SyntheticFlight flight;  // 240 frames: bins every 2.083 Hz
  flight.flapping_hz = flight.undulation_hz = 10.9;
  const FlightMetrics m = analyze(flight);
  EXPECT_NEAR(*m.flapping_frequency_hz, 10.4167, 1e-3);  // the raw bin (paper-compatible)
  EXPECT_NEAR(*m.flapping_frequency_refined_hz, 10.9, 0.02);
  EXPECT_NEAR(*m.undulation_frequency_hz, 10.4167, 1e-3);
  EXPECT_NEAR(*m.undulation_frequency_refined_hz, 10.9, 0.02);
  EXPECT_NEAR(m.frequency_resolution_hz, 500.0 / 240, 1e-12);
}

TEST(AnalyzeFlight, FixedPlaneAmplitudeIsTheTimeMeanOfTheInterWingAngle) {
  test::SyntheticFlight flight;
  flight.n_frames = 250;  // 5 whole wingbeats
  flight.undulation_mm = 0.0;
  const FlightMetrics m = analyze(flight);
  EXPECT_NEAR(*m.flapping_amplitude_deg, 180.0 - 2 * flight.mean_elevation_deg, 1e-6);
}

TEST(AnalyzeFlight, RefinedAmplitudeIsThePeakToTroughOfBeta) {
  test::SyntheticFlight flight;
  flight.undulation_mm = 0.0;
  const FlightMetrics m = analyze(flight);
  EXPECT_NEAR(*m.flapping_amplitude_refined_deg, 2 * (70.0 + 70.0), 0.2);
  EXPECT_EQ(m.wingbeats.size(), 3u);  // minima at 0.1, 0.2, 0.3, 0.4 s (the one at 0 is an edge)
}

TEST(AnalyzeFlight, UndulationAmplitudeAboutAClimbingTrend) {
  test::SyntheticFlight flight;
  flight.n_frames = 250;
  flight.climb_m_s = 0.2;
  const FlightMetrics m = analyze(flight);
  // Paper-compatible: mean |sine| = 2A / pi, less the part a degree-5 trend fitted alone absorbs
  // from 5 cycles (6 % here); the refined values fit trend and sine together.
  EXPECT_NEAR(*m.undulation_amplitude_mm, 2 * 3.0 / M_PI, 0.13);
  EXPECT_NEAR(*m.undulation_amplitude_refined_mm, 3.0, 0.05);
  EXPECT_NEAR(*m.undulation_frequency_refined_hz, 10.0, 0.02);
}

TEST(AnalyzeFlight, VelocityIsTheMeanThoraxSpeed) {
  test::SyntheticFlight flight;
  flight.undulation_mm = 0.0;
  flight.climb_m_s = 0.3;
  const FlightMetrics m = analyze(flight);
  EXPECT_NEAR(*m.velocity_m_s, std::hypot(1.2, 0.3), 1e-9);
}

TEST(AnalyzeFlight, BodyAnglesOfASteadyClimb) {
  test::SyntheticFlight flight;
  flight.undulation_mm = 0.0;
  flight.climb_m_s = 0.3;
  flight.heading_deg = 200.0;
  const FlightMetrics m = analyze(flight);
  const double pitch = std::atan2(0.3, 1.2) * 180 / M_PI;
  EXPECT_NEAR(m.pitch_range_deg->first, pitch, 1e-9);
  EXPECT_NEAR(m.pitch_range_deg->second, pitch, 1e-9);
  EXPECT_NEAR(m.yaw_range_deg->first, -160.0, 1e-9);
  EXPECT_NEAR(m.yaw_range_deg->second, -160.0, 1e-9);
}

TEST(AnalyzeFlight, RollOfABodyRolledAboutItsAxis) {
  test::SyntheticFlight flight;
  flight.undulation_mm = 0.0;
  flight.roll_deg = 12.0;
  const FlightMetrics m = analyze(flight);
  EXPECT_NEAR(m.roll_range_deg->first, 12.0, 1e-6);
  EXPECT_NEAR(m.roll_range_deg->second, 12.0, 1e-6);
  flight.roll_deg = -20.0;
  EXPECT_NEAR(analyze(flight).roll_range_deg->first, -20.0, 1e-6);
}

TEST(AnalyzeFlight, ShortCaptureSaysTheFrequencyIsNotResolvable) {
  test::SyntheticFlight flight;
  flight.n_frames = 60;  // 0.12 s = 1.2 wingbeats
  const FlightMetrics m = analyze(flight, "short.txt");
  EXPECT_NEAR(m.length_s, 0.12, 1e-12);
  EXPECT_FALSE(m.flapping_frequency_hz);
  EXPECT_FALSE(m.flapping_frequency_refined_hz);
  EXPECT_FALSE(m.undulation_frequency_hz);
  EXPECT_FALSE(m.dominant_frequency_hz.pitch);
  EXPECT_TRUE(m.wingbeats.empty());
  EXPECT_TRUE(says(m, "short.txt: flapping frequency not resolvable"));
  EXPECT_TRUE(m.velocity_m_s);
}

TEST(AnalyzeFlight, TooFewFramesIsAnErrorNamingTheFile) {
  test::SyntheticFlight flight;
  flight.n_frames = 9;
  const auto result = analyze_flight(flight.build(), "tiny.txt");
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::bad_data);
  EXPECT_EQ(result.error().message.rfind("tiny.txt: 9 frames", 0), 0u) << result.error().message;
}

TEST(AnalyzeFlight, GapsAreSkippedAndCounted) {
  test::SyntheticFlight flight;
  Capture capture = flight.build();
  for (std::size_t i = 230; i < 240; ++i) capture.clear(i, 1);  // right wing lost at the end
  auto result = analyze_flight(capture, "gappy.txt");
  ASSERT_TRUE(result);
  const FlightMetrics& m = result->metrics;
  EXPECT_EQ(m.frames_used.at("beta"), 230u);
  EXPECT_TRUE(says(m, "gappy.txt: beta: 230 of 240 frames used"));
  EXPECT_NEAR(*m.flapping_frequency_refined_hz, 10.0, 0.05);
}

TEST(AnalyzeFlight, FlatUndulationIsNotResolvable) {
  test::SyntheticFlight flight;
  flight.undulation_mm = 0.0;
  const FlightMetrics m = analyze(flight, "flat.txt");
  EXPECT_FALSE(m.undulation_frequency_hz);
  EXPECT_TRUE(says(m, "flat.txt: undulation frequency not resolvable: the series does not oscillate"));
  EXPECT_TRUE(m.flapping_frequency_hz);
}

TEST(AnalyzeFlight, ResolutionIsAlwaysStated) {
  const FlightMetrics m = analyze(test::SyntheticFlight{});
  EXPECT_TRUE(says(m, "spectrum resolution 2.08 Hz"));
}

TEST(AnalyzeFlight, FlightNumberComesFromTheFileName) {
  EXPECT_EQ(flight_number_from_path("a/b/flight05.txt"), 5);
  EXPECT_EQ(flight_number_from_path("Flight12_filled.c3d"), 12);
  EXPECT_FALSE(flight_number_from_path("capture.txt"));
  EXPECT_FALSE(flight_number_from_path("flight.txt"));
}

}  // namespace
}  // namespace papilio::analyze
