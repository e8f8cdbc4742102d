// papilio analyze against the built binary.
#include <algorithm>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <papilio/io/capture_io.hpp>

#include "support/cli.hpp"
#include "support/flights.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

std::vector<std::string> all_flights() {
  std::vector<std::string> paths;
  for (int n = 1; n <= 12; ++n) paths.push_back(flight_path(n).string());
  return paths;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CliAnalyze, PrintsTable2BesideThePaperWithTheDifference) {
  const CliResult r = run_papilio({"analyze", flight_path(5).string(), flight_path(9).string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "flight05.txt                   0.466         10.73        151.71         10.73")) << r.out;
  EXPECT_TRUE(has(r.out, "  paper #5                     0.470         10.74        148.28"));
  EXPECT_TRUE(has(r.out, "  difference                  -0.004         -0.01         +3.43"));
  EXPECT_FALSE(has(r.out, "paper #9"));  // flight 9 is not in Table 2
  EXPECT_TRUE(has(r.out, "flight09.txt: flapping frequency not resolvable"));
}

TEST(CliAnalyze, JsonOnStdoutHasFlightsAndSummary) {
  std::vector<std::string> args = {"analyze", "--json", "-"};
  for (const auto& p : all_flights()) args.push_back(p);
  const CliResult r = run_papilio(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["flights"].size(), 12u);
  const auto& f5 = j["flights"][4];
  EXPECT_EQ(f5["flight_number"], 5);
  EXPECT_NEAR(f5["flapping_frequency_hz"].get<double>(), 10.73, 0.01);
  EXPECT_NEAR(f5["dominant_frequency_hz"]["yaw"].get<double>(), 2.22, 0.01);
  EXPECT_EQ(f5["pitch_range_deg"].size(), 2u);
  EXPECT_TRUE(j["flights"][8]["flapping_frequency_hz"].is_null());  // flight 9: 1.5 wingbeats
  EXPECT_EQ(j["summary"]["length_s"]["n"], 12);
  EXPECT_EQ(j["summary"]["flapping_frequency_hz"]["n"], 10);
  EXPECT_GT(j["summary"]["velocity_m_s"]["sd"].get<double>(), 0.0);
  EXPECT_TRUE(has(r.err, "Table 2"));  // the table went to stderr
}

TEST(CliAnalyze, CsvAndSeriesFilesCarryUnits) {
  TempDir dir;
  const CliResult r = run_papilio({"analyze", flight_path(6).string(), "--csv", (dir / "t.csv").string(),
                                   "--series", (dir / "series").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read_text(dir / "t.csv");
  EXPECT_EQ(csv.rfind("file,length_s,flapping_frequency_hz,", 0), 0u);
  EXPECT_TRUE(has(csv, "\nmean,0.358,"));
  const std::string series = read_text(dir / "series" / "flight06.series.csv");
  EXPECT_EQ(series.rfind("frame,time_s,thorax_x_mm,", 0), 0u);
  EXPECT_TRUE(has(series, "beta_deg,beta_fixed_plane_deg,yaw_deg,pitch_deg,roll_deg\n"));
  EXPECT_EQ(std::count(series.begin(), series.end(), '\n'), 180);  // header + 179 frames
  const std::string spectrum = read_text(dir / "series" / "flight06.spectrum_beta.csv");
  EXPECT_EQ(spectrum.rfind("frequency_hz,amplitude_deg\n", 0), 0u);
  EXPECT_TRUE(has(r.err, "wrote"));
}

TEST(CliAnalyze, ShortCaptureSaysNotResolvableAndJsonNull) {
  TempDir dir;
  SyntheticFlight flight;
  flight.n_frames = 60;
  ASSERT_TRUE(io::write_capture(dir / "short.txt", flight.build()));
  const CliResult r = run_papilio({"analyze", (dir / "short.txt").string(), "--json", (dir / "a.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "short.txt: flapping frequency not resolvable: 0.120 s holds")) << r.out;
  const auto j = nlohmann::json::parse(read_text(dir / "a.json"));
  EXPECT_TRUE(j["flights"][0]["flapping_frequency_hz"].is_null());
  EXPECT_TRUE(j["flights"][0]["undulation_frequency_hz"].is_null());
  EXPECT_NEAR(j["flights"][0]["length_s"].get<double>(), 0.12, 1e-12);
}

TEST(CliAnalyze, MissingInputIsExit1NamingIt) {
  const CliResult r = run_papilio({"analyze", "/nonexistent/flight99.txt"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "/nonexistent/flight99.txt")) << r.err;
}

TEST(CliAnalyze, NoInputIsUsageError) { EXPECT_EQ(run_papilio({"analyze"}).exit_code, 2); }

TEST(CliAnalyze, JsonAndCsvCannotBothBeStdout) {
  const CliResult r = run_papilio({"analyze", flight_path(5).string(), "--json", "-", "--csv", "-"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "cannot both write to stdout"));
}

TEST(CliAnalyze, RefusesToOverwriteTheInput) {
  TempDir dir;
  ASSERT_TRUE(io::write_capture(dir / "f.txt", SyntheticFlight{}.build()));
  const CliResult r = run_papilio({"analyze", (dir / "f.txt").string(), "--json", (dir / "f.txt").string()});
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace papilio::test
