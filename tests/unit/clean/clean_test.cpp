// The stage as a whole: released flights untouched, hostile inputs, the report.
#include <papilio/clean/clean.hpp>
#include <papilio/io/capture_io.hpp>

#include <gtest/gtest.h>

#include "support/paths.hpp"
#include "unit/clean/clean_support.hpp"

namespace papilio {
namespace {

TEST(Clean, ReleasedFlightsChangeAtMostATenthOfAPercent) {
  for (int n = 1; n <= 12; ++n) {
    const std::string name = n < 10 ? "flight0" + std::to_string(n) : "flight" + std::to_string(n);
    auto capture = io::read_capture(test::shared_path("data/butterfly-flights/" + name + ".txt"));
    ASSERT_TRUE(capture) << capture.error().message;
    auto report = clean::clean_capture(*capture);
    ASSERT_TRUE(report);
    EXPECT_LE(double(report->samples_changed()), 0.002 * double(capture->n_frames() * 3)) << name;
    EXPECT_EQ(report->changes.empty(), report->samples_changed() == 0) << name;
  }
}

TEST(Clean, HostileInputsWarnAndChangeNothing) {
  Capture one(1, {{"T", Role::thorax}, {"RW", Role::right_wing}, {"LW", Role::left_wing}}, 500);
  for (std::size_t m = 0; m < 3; ++m) one.set_position(0, m, {1, 2, 3}, FillMethod::measured);
  auto report = clean::clean_capture(one);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->samples_changed(), 0u);
  EXPECT_FALSE(report->warnings.empty());

  Capture same(200, {{"T", Role::thorax}, {"RW", Role::right_wing}, {"LW", Role::left_wing}}, 500);
  for (std::size_t f = 0; f < 200; ++f)
    for (std::size_t m = 0; m < 3; ++m) same.set_position(f, m, {5, 5, 5}, FillMethod::measured);
  report = clean::clean_capture(same);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->samples_changed(), 0u);
  ASSERT_FALSE(report->warnings.empty());
  EXPECT_NE(report->warnings.front().find("sit on the thorax"), std::string::npos) << report->warnings.front();

  test::FaultyFlight flight = test::faulty_flight(2, {}, 0.3);
  Capture no_left = flight.faulty;
  for (std::size_t f = 0; f < no_left.n_frames(); ++f) no_left.clear(f, 2);
  report = clean::clean_capture(no_left);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->samples[std::size_t(CleanKind::relabelled)], 0u);
  ASSERT_FALSE(report->warnings.empty());
  EXPECT_NE(report->warnings.front().find("'LW' has no samples"), std::string::npos) << report->warnings.front();
}

TEST(Clean, TheReportListsEveryChange) {
  synth::FaultOptions faults;
  faults.swaps = 1;
  faults.wing_spike_rate = 0.01;
  faults.fragments = 1;
  test::FaultyFlight flight = test::faulty_flight(4, faults, 0.5);
  Capture cleaned = flight.faulty;
  auto report = clean::clean_capture(cleaned);
  ASSERT_TRUE(report);
  std::size_t listed = 0;
  for (const auto& c : report->changes) listed += c.last_frame - c.first_frame + 1;
  EXPECT_EQ(listed, report->samples_changed());
  const nlohmann::json json = clean::report_json(*report, {});
  EXPECT_EQ(json["changes"].size(), report->changes.size());
  for (const auto& c : json["changes"]) {
    EXPECT_TRUE(c.contains("marker") && c.contains("first_frame") && c.contains("kind") && c.contains("evidence"));
    EXPECT_FALSE(c["evidence"].get<std::string>().empty());
  }
}

TEST(Clean, OptionsAreValidated) {
  clean::CleanOptions o;
  o.spike_floor_mm = -1;
  Capture c(10, {{"T", Role::thorax}}, 500);
  auto report = clean::clean_capture(c, o);
  ASSERT_FALSE(report);
  EXPECT_NE(report.error().message.find("--spike-floor-mm"), std::string::npos);
}

}  // namespace
}  // namespace papilio
