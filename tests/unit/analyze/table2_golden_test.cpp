// The paper's Table 2 reproduced from the public flights (issue 4 targets).
#include <papilio/analyze/flight_metrics.hpp>

#include <gtest/gtest.h>

#include "support/flights.hpp"

namespace papilio::analyze {
namespace {

struct PaperRow {
  int flight;
  double length_s, flapping_hz, flapping_deg, undulation_hz, undulation_mm, velocity_m_s;
};

// Chen et al. 2022, Table 2 (the flights of the released set).
constexpr PaperRow k_paper[] = {
    {2, 0.49, 10.24, 187.95, 10.15, 3.13, 1.16},  {5, 0.47, 10.74, 148.28, 10.74, 2.79, 1.13},
    {7, 0.48, 10.35, 151.01, 10.25, 2.79, 1.21},  {11, 0.63, 11.05, 134.25, 11.05, 2.59, 1.09},
    {12, 0.45, 11.12, 170.77, 11.16, 2.91, 1.41}};

FlightMetrics analyze_number(int n) {
  const auto path = test::flight_path(n);
  auto result = analyze_flight(test::load_flight_txt(path), path.string());
  if (!result) throw std::runtime_error(result.error().message);
  return result->metrics;
}

class AnalyzeTable2 : public testing::TestWithParam<PaperRow> {};

TEST_P(AnalyzeTable2, RowMeetsItsTargets) {
  const PaperRow& paper = GetParam();
  const FlightMetrics m = analyze_number(paper.flight);
  EXPECT_EQ(m.flight_number, paper.flight);
  EXPECT_NEAR(m.length_s, paper.length_s, 0.01);
  ASSERT_TRUE(m.flapping_frequency_hz && m.undulation_frequency_hz);
  EXPECT_NEAR(*m.flapping_frequency_hz, paper.flapping_hz, 0.15);
  EXPECT_NEAR(*m.undulation_frequency_hz, paper.undulation_hz, 0.15);
  EXPECT_NEAR(*m.velocity_m_s, paper.velocity_m_s, 0.01);
  EXPECT_NEAR(*m.undulation_amplitude_mm, paper.undulation_mm, 0.3);
  EXPECT_NEAR(*m.flapping_amplitude_deg, paper.flapping_deg, 5.0);
}

INSTANTIATE_TEST_SUITE_P(AnalyzePaper, AnalyzeTable2, testing::ValuesIn(k_paper),
                         [](const testing::TestParamInfo<PaperRow>& row) { return "flight" + std::to_string(row.param.flight); });

TEST(AnalyzeFigure10, Flight5PitchRangeAndBodyFrequencies) {
  const FlightMetrics m = analyze_number(5);
  ASSERT_TRUE(m.pitch_range_deg);
  EXPECT_NEAR(m.pitch_range_deg->first, -19.1, 2.0);
  EXPECT_NEAR(m.pitch_range_deg->second, 32.7, 2.0);
  ASSERT_TRUE(m.dominant_frequency_hz.pitch && m.dominant_frequency_hz.yaw);
  EXPECT_NEAR(*m.dominant_frequency_hz.pitch, 11.10, 0.3);
  EXPECT_NEAR(*m.dominant_frequency_hz.yaw, 2.22, 0.3);
}

TEST(AnalyzeFigure10, Flight12BetaCoversAllFramesSoItsPeakStaysAtTheWingbeat) {
  const FlightMetrics m = analyze_number(12);
  EXPECT_NEAR(*m.flapping_frequency_hz, 11.11, 0.01);  // 6.91 Hz if beta were cut to N - 8
}

TEST(AnalyzeGaps, Flight6SkipsTheMissingRightWingFrames) {
  const FlightMetrics m = analyze_number(6);
  EXPECT_EQ(m.n_frames, 179u);
  EXPECT_EQ(m.frames_used.at("beta"), 168u);
  EXPECT_EQ(m.frames_used.at("thorax"), 179u);
  ASSERT_TRUE(m.flapping_frequency_hz);
  bool said = false;
  for (const auto& text : m.messages) said |= text.find("beta: 168 of 179 frames used") != std::string::npos;
  EXPECT_TRUE(said);
}

}  // namespace
}  // namespace papilio::analyze
