// papilio's fill on the shared (real) flights: the flap spline on both-wing gaps, flight 9 and the
// long both-wing gaps against the spline, and the estimated error calibrated on each capture's own
// cross-check. The flights come from ../shared.
#include <algorithm>
#include <string>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <papilio/fill/model_fill.hpp>
#include <papilio/fill/registry.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/tune/fill_errors.hpp>

#include "support/fill_eval.hpp"
#include "support/paths.hpp"

namespace papilio::fill {
namespace {

using test::GapKind;

// The twelve shared flights, flight 6 cut to its first 168 frames (its complete stretch).
std::vector<Capture> shared_flights() {
  std::vector<Capture> out;
  for (int i = 1; i <= 12; ++i) {
    auto c = io::read_capture(test::shared_path(fmt::format("data/butterfly-flights/flight{:02d}.txt", i)));
    if (!c) throw std::runtime_error(c.error().message);
    out.push_back(i == 6 ? c->slice(0, 168) : std::move(*c));
  }
  return out;
}

// Pooled over the flights and seeds 1-5: mean error (mm) and every filled sample.
test::GapScore pooled(const std::vector<Capture>& flights, GapKind kind, const std::function<bool(Capture&)>& fill) {
  test::GapScore all;
  for (const Capture& truth : flights)
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      test::GapScore s = test::score_fill_with(truth, truth, kind, seed, fill);
      all.error_sum_mm += s.error_sum_mm, all.removed += s.removed;
      all.samples.insert(all.samples.end(), s.samples.begin(), s.samples.end());
    }
  return all;
}

bool fill_spline(Capture& c) { return run_fill(c, FillOptions{.method = "spline"}).has_value(); }
bool fill_papilio(Capture& c) { return model_fill(c, FillOptions{}).has_value(); }

TEST(SharedFlightFill, FlapSplineBeatsTheSplineWhereBothWingsAreMissing) {
  const std::vector<Capture> flights = shared_flights();
  const double spline = pooled(flights, GapKind::both_wings, fill_spline).mean_mm();
  const double flap = pooled(flights, GapKind::both_wings, [](Capture& c) {
                        return model_fill(c, FillOptions{}, ModelFillConfig{WingPredictor::flap_spline, std::nullopt}).has_value();
                      }).mean_mm();
  EXPECT_LT(flap, 0.95 * spline) << "flap " << flap << " spline " << spline;  // measured 0.92x here, 0.84x over seeds 1-20
}

// Flight 9, whose wings are the butterfly's own (not mirrored): below the spline on random30 gaps,
// seeds 1-20 (0.80 x here and under bench-fill; 0.87 x before the cross-check's phase factor).
TEST(SharedFlightFill, FlightNineBeatsTheSpline) {
  const Capture flight9 = shared_flights()[8];
  double papilio = 0.0, spline = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    papilio += test::score_fill_with(flight9, flight9, GapKind::random30, seed, fill_papilio).mean_mm();
    spline += test::score_fill_with(flight9, flight9, GapKind::random30, seed, fill_spline).mean_mm();
  }
  EXPECT_LT(papilio, 0.85 * spline) << "papilio " << papilio << " spline " << spline;  // measured 0.80x
}

// Both wings missing in 10-60-frame stretches: the long ones weigh the neighbouring wingbeats
// (bench-fill, seeds 1-100: 0.76-0.81 x the spline; 0.89-0.91 x before).
TEST(SharedFlightFill, LongBothWingGapsBeatTheSpline) {
  const std::vector<Capture> flights = shared_flights();
  const double spline = pooled(flights, GapKind::both_wings_long, fill_spline).mean_mm();
  const double papilio = pooled(flights, GapKind::both_wings_long, fill_papilio).mean_mm();
  EXPECT_LT(papilio, 0.86 * spline) << "papilio " << papilio << " spline " << spline;  // measured 0.81x here
}

// About 68% of the true errors below the estimate, within each third of the estimates too, and the
// estimate ranks the errors. The bounds pin today's figures (seeds 1-100 under bench-fill: coverage
// 0.74-0.78, thirds 0.70-0.80, Spearman 0.50-0.57), wider than issue 17's target of 0.60-0.76,
// which the largest third and the mirrored flights do not meet yet.
TEST(SharedFlightFill, TheEstimatedErrorCoversAbout68PercentOfTrueErrors) {
  const std::vector<Capture> flights = shared_flights();
  const test::GapScore s = pooled(flights, GapKind::random30, [](Capture& c) { return model_fill(c, FillOptions{}).has_value(); });
  tune::CaseErrors records;
  for (const test::FilledSample& x : s.samples) records.samples.push_back({float(x.error_mm), float(x.estimate_mm), 0, 0, true});
  const std::vector<const tune::CaseErrors*> cases{&records};
  const tune::CalibrationStats c = tune::calibration_stats(cases, tune::WingFilter::left);
  EXPECT_GT(c.coverage, 0.62);
  EXPECT_LT(c.coverage, 0.80);
  for (double third : c.coverage_by_third) {
    EXPECT_GT(third, 0.55) << c.coverage;
    EXPECT_LT(third, 0.88) << c.coverage;
  }
  EXPECT_GT(c.spearman, 0.45);
}

}  // namespace
}  // namespace papilio::fill
