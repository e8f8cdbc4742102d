// analyze on the synth stage's flights: known frequency (between bins), speed and undulation.
#include <papilio/analyze/flight_metrics.hpp>
#include <papilio/synth/synth.hpp>

#include <gtest/gtest.h>

namespace papilio::analyze {
namespace {

synth::SynthResult make(double flap_hz) {
  synth::SynthOptions options;  // seed 1
  options.flap_frequency_hz = flap_hz;
  auto result = synth::generate(options);
  if (!result) throw std::runtime_error(result.error().message);
  return std::move(*result);
}

TEST(AnalyzeSynth, TruthRecoversFrequencySpeedAndUndulation) {
  const synth::SynthResult s = make(10.9);  // 250 frames: bins every 2 Hz, 10.9 between 10 and 12
  auto result = analyze_flight(s.truth, "synth.txt");
  ASSERT_TRUE(result) << result.error().message;
  const FlightMetrics& m = result->metrics;
  EXPECT_NEAR(*m.flapping_frequency_refined_hz, 10.9, 0.05);
  EXPECT_NEAR(*m.undulation_frequency_refined_hz, 10.9, 0.1);
  EXPECT_NEAR(*m.velocity_m_s, s.mean_speed_m_s, 0.005);
  EXPECT_NEAR(*m.undulation_amplitude_refined_mm, s.undulation_amplitude_mm, 0.3);
  EXPECT_NEAR(m.wingbeat_spread.at("frequency_hz").mean, 10.9, 0.2);
}

TEST(AnalyzeSynth, ObservedCaptureWithGapsSaysWhatItUsed) {
  const synth::SynthResult s = make(10.0);
  auto result = analyze_flight(s.observed, "observed.txt");
  ASSERT_TRUE(result) << result.error().message;
  const FlightMetrics& m = result->metrics;
  EXPECT_LT(m.frames_used.at("beta"), m.n_frames);
  bool said = false;
  for (const auto& text : m.messages) said |= text.find("observed.txt: beta: ") != std::string::npos;
  EXPECT_TRUE(said);
  EXPECT_TRUE(m.velocity_m_s);
}

}  // namespace
}  // namespace papilio::analyze
