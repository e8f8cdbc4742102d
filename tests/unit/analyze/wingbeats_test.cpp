// Beyond the paper: per-wingbeat numbers, wing asymmetry and stroke plane on synthetic flights.
#include <papilio/analyze/flight_metrics.hpp>

#include <gtest/gtest.h>

#include "support/flights.hpp"

namespace papilio::analyze {
namespace {

FlightMetrics analyze(const test::SyntheticFlight& flight) {
  auto result = analyze_flight(flight.build(), "synthetic.txt");
  if (!result) throw std::runtime_error(result.error().message);
  return result->metrics;
}

test::SyntheticFlight level_flight() {
  test::SyntheticFlight flight;
  flight.undulation_mm = 0.0;
  flight.n_frames = 400;
  flight.flapping_hz = 9.3;
  return flight;
}

TEST(AnalyzeWingbeats, PeriodAmplitudeAndDownstrokeFractionOfEachBeat) {
  test::SyntheticFlight flight = level_flight();
  flight.downstroke_fraction = 0.4;
  const FlightMetrics m = analyze(flight);
  ASSERT_EQ(m.wingbeats.size(), 6u);  // 7.4 wingbeats in 0.8 s
  for (const Wingbeat& w : m.wingbeats) {
    EXPECT_NEAR(w.period_s, 1 / 9.3, 2e-4);
    EXPECT_NEAR(w.amplitude_deg, 280.0, 0.3);
    EXPECT_NEAR(w.downstroke_fraction, 0.4, 0.01);
  }
  EXPECT_NEAR(m.wingbeat_spread.at("frequency_hz").mean, 9.3, 0.02);
  EXPECT_LT(m.wingbeat_spread.at("frequency_hz").sd, 0.02);
  EXPECT_EQ(m.wingbeat_spread.at("frequency_hz").n, 6u);
}

TEST(AnalyzeWingbeats, SpreadOverBeatsIsTheSampleSd) {
  const Spread s = spread_of({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, 1.2909944487, 1e-9);
  EXPECT_EQ(s.n, 4u);
  EXPECT_TRUE(std::isnan(spread_of({1.0}).sd));
}

TEST(AnalyzeWingbeats, WingAmplitudeAsymmetry) {
  test::SyntheticFlight flight = level_flight();
  flight.right_amplitude_deg = 80.0;
  flight.left_amplitude_deg = 60.0;
  const FlightMetrics m = analyze(flight);
  EXPECT_NEAR(m.wingbeat_spread.at("right_amplitude_deg").mean, 160.0, 0.2);
  EXPECT_NEAR(m.wingbeat_spread.at("left_amplitude_deg").mean, 120.0, 0.2);
  EXPECT_NEAR(*m.amplitude_asymmetry_deg, 40.0, 0.3);
}

TEST(AnalyzeWingbeats, WingElevationAsymmetry) {
  test::SyntheticFlight flight = level_flight();
  flight.n_frames = 430;  // 8 whole beats at 9.3 Hz (to 0.1 %)
  flight.left_elevation_offset_deg = -6.0;
  const FlightMetrics m = analyze(flight);
  EXPECT_NEAR(*m.elevation_asymmetry_deg, 6.0, 0.2);
  EXPECT_NEAR(*m.right_elevation_mean_deg, 10.0, 0.2);
}

TEST(AnalyzeWingbeats, PhaseLagBetweenTheWings) {
  test::SyntheticFlight flight = level_flight();
  flight.left_phase_lag_deg = 20.0;
  const FlightMetrics m = analyze(flight);
  EXPECT_NEAR(*m.wing_phase_lag_deg, 20.0, 0.5);
}

TEST(AnalyzeWingbeats, StrokePlaneAngleForwardAndBackward) {
  for (double angle : {90.0, 60.0, 115.0}) {
    test::SyntheticFlight flight = level_flight();
    flight.stroke_plane_deg = angle;
    const FlightMetrics m = analyze(flight);
    ASSERT_TRUE(m.stroke_plane_angle_deg);
    EXPECT_NEAR(*m.stroke_plane_angle_deg, angle, 0.5) << "stroke plane " << angle;
  }
}

TEST(AnalyzeWingbeats, RollDoesNotChangeBeta) {
  test::SyntheticFlight flight = level_flight();
  const double level = *analyze(flight).flapping_amplitude_refined_deg;
  flight.roll_deg = 15.0;
  EXPECT_NEAR(*analyze(flight).flapping_amplitude_refined_deg, level, 1e-6);
}

}  // namespace
}  // namespace papilio::analyze
