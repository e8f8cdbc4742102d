#include <papilio/report/html_report.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/paths.hpp"
#include "support/report_fixture.hpp"

namespace papilio::report {
namespace {

nlohmann::json data_of(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"papilio-data\">";
  const std::size_t a = html.find(open) + open.size();
  return nlohmann::json::parse(html.substr(a, html.find("</script>", a) - a));
}

TEST(ReportHtml, IsSelfContained) {
  const auto f = test::make_report_fixture();
  const std::string html = render_html(f.processed, &f.raw, f.extras);
  EXPECT_EQ(html.find("<script src"), std::string::npos);  // no external script
  EXPECT_EQ(html.find("<link"), std::string::npos);        // no external stylesheet
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("url(http"), std::string::npos);
  EXPECT_NE(html.find("<style>"), std::string::npos);
  EXPECT_GT(html.size(), 300000u);  // three.js and uPlot are inlined
}

TEST(ReportHtml, EmbedsRawAndProcessedWithFillCodes) {
  const auto f = test::make_report_fixture();
  const auto data = data_of(render_html(f.processed, &f.raw, f.extras));
  ASSERT_EQ(data["markers"].size(), 3u);
  const auto& right = data["markers"][1];
  EXPECT_EQ(right["fill"][105], int(FillMethod::symmetry));
  EXPECT_TRUE(right["raw"][3 * 105].is_null());
  EXPECT_FALSE(right["processed"][3 * 105].is_null());
  EXPECT_EQ(right["fill_counts"][int(FillMethod::symmetry)], 20);
  EXPECT_EQ(data["rig"]["n_frames"], 250);
  EXPECT_EQ(data["figures"].size(), 6u);
}

TEST(ReportHtml, EmbedsTheEstimatedErrorOfFilledSamples) {
  const auto f = test::make_report_fixture();
  const auto data = data_of(render_html(f.processed, &f.raw, f.extras));
  const auto& right = data["markers"][1];
  EXPECT_NEAR(right["error_mm"][110].get<double>(), 1.5, 1e-9);
  EXPECT_TRUE(right["error_mm"][3].is_null());  // measured: no estimate
  const auto& summary = right["error_summary"];
  EXPECT_EQ(summary["n"], 20);
  EXPECT_NEAR(summary["median_mm"].get<double>(), 1.4, 1e-9);  // floor(0.5 * 19) = 9th of 0.5 .. 2.4
  EXPECT_NEAR(summary["p68_mm"].get<double>(), 1.7, 1e-9);     // floor(0.68 * 19) = 12th
  EXPECT_NEAR(summary["max_mm"].get<double>(), 2.4, 1e-9);
  EXPECT_EQ(data["markers"][0]["error_summary"]["n"], 0);     // thorax: spline fill without estimate
}

TEST(ReportHtml, PositionsAreYUp) {
  const auto f = test::make_report_fixture();
  const auto data = data_of(render_html(f.processed, nullptr, f.extras));
  const Eigen::Vector3d p = f.processed.position(7, 0);
  EXPECT_NEAR(data["markers"][0]["processed"][22].get<double>(), p.z(), 1e-3);
  EXPECT_TRUE(data["markers"][0]["raw"].is_null());
}

TEST(ReportHtml, WithoutAWingSetWarnsAndHasNoRig) {
  Capture c(10, {{"a", Role::other}}, 100.0);
  for (std::size_t i = 0; i < 10; ++i) c.set_position(i, 0, Eigen::Vector3d(double(i), 0, 0), FillMethod::measured);
  const auto data = data_of(render_html(c, nullptr, {}));
  EXPECT_TRUE(data["rig"].is_null());
  EXPECT_NE(data["warnings"][0].get<std::string>().find("thorax"), std::string::npos);
}

TEST(ReportHtml, WriteFailsOnAMissingFolder) {
  const auto f = test::make_report_fixture();
  test::TempDir dir;
  auto status = write_html(dir / "no/such/report.html", f.processed, nullptr, f.extras);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::io);
}

}  // namespace
}  // namespace papilio::report
