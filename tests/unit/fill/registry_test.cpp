#include <papilio/fill/registry.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include "support/mirror_flight.hpp"

namespace papilio::fill {
namespace {

using test::cut;
using test::mirrored_flight;

Capture gappy_flight() {
  Capture c = mirrored_flight();
  cut(c, 2, 0, 10);     // left wing: leading gap, right measured -> mirrored by `paper`
  cut(c, 1, 0, 4);      // both wings missing in frames 0-3: an end gap
  cut(c, 2, 60, 30);
  cut(c, 0, 120, 5);
  cut(c, 1, 150, 20);
  cut(c, 0, 290, 10);   // thorax: trailing gap
  return c;
}

TEST(FillRegistry, ListsPaperFirstAndFindsByName) {
  ASSERT_GE(fill_methods().size(), 2u);
  EXPECT_EQ(fill_methods()[0].name, "paper");
  EXPECT_NE(find_fill_method("spline"), nullptr);
  EXPECT_EQ(find_fill_method("nope"), nullptr);
}

TEST(FillRegistry, UnknownMethodIsAUsageErrorListingTheKnownOnes) {
  Capture c = gappy_flight();
  const auto result = run_fill(c, FillOptions{.method = "magic"});
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::usage);
  EXPECT_NE(result.error().message.find("--method 'magic'"), std::string::npos);
  EXPECT_NE(result.error().message.find("spline"), std::string::npos);
  EXPECT_FALSE((run_fill(c, FillOptions{.step_m = 0})));
}

TEST(FillRegistry, NoMethodChangesAMeasuredSample) {
  for (const FillMethodInfo& info : fill_methods()) {
    const Capture before = gappy_flight();
    Capture after = before;
    ASSERT_TRUE(run_fill(after, FillOptions{.method = std::string(info.name), .extrapolate = true}));
    for (std::size_t m = 0; m < before.n_markers(); ++m)
      for (std::size_t f = 0; f < before.n_frames(); ++f) {
        if (before.is_missing(f, m)) continue;
        ASSERT_EQ(after.fill(f, m), FillMethod::measured) << info.name;
        ASSERT_EQ(after.position(f, m), before.position(f, m)) << info.name << " frame " << f;
      }
  }
}

TEST(FillRegistry, EndGapsStayMissingWithoutExtrapolate) {
  for (const FillMethodInfo& info : fill_methods()) {
    Capture c = gappy_flight();
    const auto report = run_fill(c, FillOptions{.method = std::string(info.name)});
    ASSERT_TRUE(report);
    EXPECT_TRUE(c.is_missing(0, 1) && c.is_missing(3, 1)) << info.name;
    EXPECT_TRUE(c.is_missing(299, 0)) << info.name;
    EXPECT_FALSE(c.is_missing(150, 1)) << info.name;  // interior gaps are filled
    EXPECT_FALSE(c.is_missing(122, 0)) << info.name;
    bool noted = false;
    for (const std::string& note : report->notes) noted |= note.find("'thorax': frames 290-299") != std::string::npos;
    EXPECT_TRUE(noted) << info.name;
  }
}

TEST(FillRegistry, ExtrapolateFillsEndGapsMarkedExtrapolated) {
  Capture c = gappy_flight();
  ASSERT_TRUE(run_fill(c, FillOptions{.method = "spline", .extrapolate = true}));
  EXPECT_EQ(c.fill(0, 1), FillMethod::extrapolated);
  EXPECT_EQ(c.fill(299, 0), FillMethod::extrapolated);
  for (std::size_t m = 0; m < 3; ++m) EXPECT_EQ(c.missing_count(m), 0u);
}

TEST(FillRegistry, PaperMirrorsTheLeadingOneWingGap) {
  Capture c = gappy_flight();
  ASSERT_TRUE(run_fill(c, FillOptions{.method = "paper"}));
  EXPECT_EQ(c.fill(7, 2), FillMethod::symmetry);  // right wing measured there
  EXPECT_TRUE(c.is_missing(2, 2));                 // both wings missing at the start: end gap
}

TEST(FillRegistry, AWingMissingEverywhereIsBadData) {
  for (const FillMethodInfo& info : fill_methods()) {
    Capture c = mirrored_flight({.n_frames = 40});
    cut(c, 2, 0, 40);
    const auto result = run_fill(c, FillOptions{.method = std::string(info.name)});
    ASSERT_FALSE(result) << info.name;
    EXPECT_EQ(result.error().code, ErrorCode::bad_data);
    EXPECT_NE(result.error().message.find("'lwing' is missing in every frame"), std::string::npos);
  }
}

}  // namespace
}  // namespace papilio::fill
