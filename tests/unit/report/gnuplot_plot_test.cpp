#include <papilio/report/gnuplot_plot.hpp>

#include <gtest/gtest.h>

#include "support/paths.hpp"
#include "support/report_fixture.hpp"

namespace papilio::report {
namespace {

const Figure& velocity_figure() {
  static const auto f = test::make_report_fixture();
  return *find_figure(f.extras, "velocity");
}

TEST(ReportGnuplot, ScriptLabelsAxesAndLegends) {
  auto s = gnuplot_script(velocity_figure(), "/tmp/d.tsv", "fig.svg");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_NE(s->find("set terminal svg"), std::string::npos);
  EXPECT_NE(s->find("set ylabel \"velocity [m/s]\""), std::string::npos);
  EXPECT_NE(s->find("set xlabel \"time [s]\""), std::string::npos);
  EXPECT_NE(s->find("title \"mean v\""), std::string::npos);
  EXPECT_NE(s->find("dt 2"), std::string::npos);  // the mean is dashed
}

TEST(ReportGnuplot, RejectsAnotherExtension) {
  auto s = gnuplot_script(velocity_figure(), "d.tsv", "fig.jpg");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().code, ErrorCode::usage);
}

TEST(ReportGnuplot, DrawsAnSvgWithTheLegend) {
  test::TempDir dir;
  ASSERT_TRUE(plot_figure(velocity_figure(), dir / "v.svg"));
  const std::string svg = test::read_text(dir / "v.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("velocity [m/s]"), std::string::npos);
  EXPECT_NE(svg.find("v_x"), std::string::npos);
}

TEST(ReportGnuplot, DrawsAPng) {
  test::TempDir dir;
  ASSERT_TRUE(plot_figure(*find_figure(test::make_report_fixture().extras, "spectrum"), dir / "s.png"));
  const std::string png = test::read_text(dir / "s.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace papilio::report
