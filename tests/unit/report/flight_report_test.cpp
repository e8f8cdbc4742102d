#include <papilio/report/flight_report.hpp>

#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>

#include "support/flapping_flight.hpp"
#include "support/paths.hpp"

namespace papilio::report {
namespace {

Capture flight(const std::string& name) {
  auto c = io::read_capture(test::shared_path("data/butterfly-flights/" + name));
  if (!c) throw std::runtime_error(c.error().message);
  return std::move(*c);
}

TEST(ReportFlight, HasEveryFigureWithData) {
  auto d = make_report_data(flight("flight05.txt"), "flight05.txt");
  ASSERT_TRUE(d) << d.error().message;
  for (const std::string& id : figure_ids()) {
    const Figure* f = find_figure(*d, id);
    ASSERT_NE(f, nullptr) << id;
    ASSERT_FALSE(f->panels.empty()) << id;
    for (const PlotPanel& p : f->panels) {
      ASSERT_FALSE(p.series.empty()) << id;
      EXPECT_EQ(p.series[0].values.size(), p.x.size()) << id;
    }
  }
}

TEST(ReportFlight, Table2RowOfFlight5MatchesThePaperWithinTolerance) {
  auto d = make_report_data(flight("flight05.txt"), "data/flight05.txt");
  ASSERT_TRUE(d);
  const TableRow& row = d->table2;
  ASSERT_EQ(row.values.size(), 7u);
  EXPECT_EQ(row.values[0], "5");
  EXPECT_NEAR(std::stod(row.values[1]), 0.47, 0.011);  // paper: 0.47 s
  EXPECT_NEAR(std::stod(row.values[2]), 10.74, 0.5);   // paper: 10.74 Hz
  EXPECT_NEAR(std::stod(row.values[6]), 1.13, 0.1);    // paper: 1.13 m/s
}

TEST(ReportFlight, SpectrumMarksTheFlappingPeak) {
  auto d = make_report_data(flight("flight05.txt"), "flight05.txt");
  ASSERT_TRUE(d);
  const PlotPanel& beta = find_figure(*d, "spectrum")->panels.at(0);
  ASSERT_EQ(beta.peaks.size(), 1u);
  EXPECT_GT(beta.peaks[0].x, 8.0);
  EXPECT_LT(beta.peaks[0].x, 13.0);
}

TEST(ReportFlight, WritesAPageEvenWithoutAWingSet) {
  Capture c(10, {{"a", Role::other}}, 100.0);
  for (std::size_t i = 0; i < 10; ++i) c.set_position(i, 0, Eigen::Vector3d(double(i), 0, 0), FillMethod::measured);
  test::TempDir dir;
  auto s = write_flight_report(dir / "r.html", c, nullptr);
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->n_panels, 0u);
  ASSERT_FALSE(s->warnings.empty());
  EXPECT_NE(s->warnings[0].find("no figures"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "r.html"));
}

}  // namespace
}  // namespace papilio::report
