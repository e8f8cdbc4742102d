// Summary over flights, JSON/CSV shapes, paper reference table, series CSV.
#include <papilio/analyze/flight_set.hpp>
#include <papilio/analyze/paper_table2.hpp>
#include <papilio/analyze/series_csv.hpp>

#include <gtest/gtest.h>

#include "support/flights.hpp"

namespace papilio::analyze {
namespace {

FlightAnalysis analyze(const test::SyntheticFlight& flight, const std::string& file) {
  auto result = analyze_flight(flight.build(), file);
  if (!result) throw std::runtime_error(result.error().message);
  return std::move(*result);
}

std::vector<FlightMetrics> two_flights() {
  test::SyntheticFlight a, b;
  a.undulation_mm = b.undulation_mm = 0.0;
  a.speed_m_s = 1.0;
  b.speed_m_s = 1.4;
  return {analyze(a, "flight02.txt").metrics, analyze(b, "b.txt").metrics};
}

const Spread& find(const std::vector<std::pair<std::string, Spread>>& summary, const std::string& key) {
  for (const auto& [k, s] : summary)
    if (k == key) return s;
  throw std::runtime_error("no column " + key);
}

TEST(AnalyzeFlightSet, SummaryIsMeanAndSampleSd) {
  const auto summary = summarize(two_flights());
  const Spread& v = find(summary, "velocity_m_s");
  EXPECT_NEAR(v.mean, 1.2, 1e-9);
  EXPECT_NEAR(v.sd, std::sqrt(0.08), 1e-9);  // sample sd of {1.0, 1.4}
  EXPECT_EQ(v.n, 2u);
  EXPECT_EQ(find(summary, "pitch_range_deg.min").n, 2u);
}

TEST(AnalyzeFlightSet, JsonHasTheIssueShape) {
  const auto j = nlohmann::json::parse(flights_json(two_flights()));
  ASSERT_EQ(j["flights"].size(), 2u);
  EXPECT_EQ(j["flights"][0]["file"], "flight02.txt");
  for (const char* key : {"length_s", "flapping_frequency_hz", "flapping_amplitude_deg",
                          "undulation_amplitude_mm", "velocity_m_s", "flapping_amplitude_refined_deg"})
    EXPECT_TRUE(j["flights"][0][key].is_number()) << key;
  EXPECT_TRUE(j["flights"][0]["undulation_frequency_hz"].is_null());  // no undulation: not resolvable
  EXPECT_TRUE(j["flights"][0]["dominant_frequency_hz"].contains("roll"));
  EXPECT_EQ(j["flights"][0]["paper_table2"]["flight"], 2);  // matched by the file name
  EXPECT_TRUE(j["flights"][1]["paper_table2"].is_null());
  EXPECT_EQ(j["summary"]["velocity_m_s"]["n"], 2);
  EXPECT_TRUE(j["summary"]["velocity_m_s"].contains("sd"));
}

TEST(AnalyzeFlightSet, CsvHasOneRowPerFlightThenMeanSdN) {
  const std::string csv = flights_csv(two_flights());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_NE(csv.find("\nflight02.txt,0.48,"), std::string::npos) << csv.substr(0, 300);
  EXPECT_NE(csv.find("\nn,2,"), std::string::npos);
}

TEST(AnalyzePaperTable2, HoldsThePublishedRows) {
  ASSERT_EQ(paper_table2().size(), 6u);
  const auto row = paper_table2_row(11);
  ASSERT_TRUE(row);
  EXPECT_DOUBLE_EQ(row->flapping_amplitude_deg, 134.25);
  EXPECT_DOUBLE_EQ(row->undulation_amplitude_mm, 2.59);
  EXPECT_FALSE(paper_table2_row(3));
  EXPECT_DOUBLE_EQ(paper_table2_mean().velocity_m_s, 1.20);
}

TEST(AnalyzeSeriesCsv, EulerCellsAreEmptyForTheLastStepFrames) {
  const FlightAnalysis a = analyze(test::SyntheticFlight{}, "s.txt");
  const std::string csv = series_csv(a);
  const std::size_t last_line = csv.rfind('\n', csv.size() - 2) + 1;
  const std::string last = csv.substr(last_line);
  EXPECT_EQ(last.rfind("239,0.478,", 0), 0u) << last;
  EXPECT_NE(last.find(",,,\n"), std::string::npos) << last;  // yaw, pitch, roll empty
}

TEST(AnalyzeSeriesCsv, SpectrumHasOneRowPerBin) {
  const FlightAnalysis a = analyze(test::SyntheticFlight{}, "s.txt");
  const std::string csv = spectrum_csv(a.spectra.beta, "deg");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 121);  // 240 frames: bins 0..120
}

}  // namespace
}  // namespace papilio::analyze
