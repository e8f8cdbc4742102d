#include <papilio/tune/tuner.hpp>

#include <gtest/gtest.h>

#include "support/toy_flights.hpp"

namespace papilio::tune {
namespace {

const SearchSpace k_small{.max_step_m = 8, .min_window_frames = 5, .max_window_frames = 9, .max_order = 4};

TuneOptions small_options() {
  TuneOptions o;
  o.grid = GridOptions{Protocol::random30, {1, 2}, k_small, 2};
  o.ga.generations = 10;
  return o;
}

// Three mirrored flights (m = 4) and one whose mirror step is 7.
std::vector<TruthFlight> flights() {
  return {{"a", test::toy_flight({.n_frames = 120, .mirror_step_m = 4})},
          {"b", test::toy_flight({.n_frames = 100, .mirror_step_m = 4, .roll_rad = 0.1})},
          {"c", test::toy_flight({.n_frames = 110, .mirror_step_m = 4, .roll_rad = -0.2})},
          {"d", test::toy_flight({.n_frames = 130, .mirror_step_m = 7})}};
}

TEST(TuneTuner, GridOptimumIsTheMajorityStep) {
  const auto r = tune(flights(), {"a", "b", "c", "d"}, small_options());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->all.grid_best.config, (TuneConfig{4, 5, 4}));
  EXPECT_EQ(r->all.grid_best.rank, 1u);
  EXPECT_EQ(r->all.chosen.config, r->all.grid_best.config);
  EXPECT_EQ(r->n_configs, 8u * (4 + 4 + 4));
}

TEST(TuneTuner, CrossValidationHoldsOutEachGroup) {
  const auto r = tune(flights(), {"g1", "g1", "g2", "g3"}, small_options());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->folds.size(), 3u);
  EXPECT_EQ(r->folds[0].group, "g1");
  EXPECT_EQ(r->folds[0].test_flights, (std::vector<std::size_t>{0, 1}));
  // Holding out g3 (flight d) leaves only m = 4 flights to tune on: d is scored with m = 4.
  EXPECT_EQ(r->folds[2].chosen.step_m, 4u);
  EXPECT_GT(r->folds[2].test.eps_mm(), r->folds[0].test.eps_mm());
  EXPECT_EQ(r->cross_validated.n_frames, 2u * (120 + 100 + 110 + 130));
}

TEST(TuneTuner, OneGroupSkipsCrossValidation) {
  const auto r = tune(flights(), {"x", "x", "x", "x"}, small_options());
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->folds.empty());
}

TEST(TuneTuner, GaAnswerIsRankedInTheGrid) {
  TuneOptions o = small_options();
  o.search = SearchMethod::ga;
  const auto r = tune(flights(), {"a", "b", "c", "d"}, o);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->all.ga_runs.size(), 2u);
  for (const GaRun& run : r->all.ga_runs) {
    EXPECT_GE(run.answer.rank, 1u);
    EXPECT_EQ(run.answer.rank == 1, run.answer.score.eps_sum_mm == r->all.grid_best.score.eps_sum_mm);
  }
  EXPECT_LE(r->all.chosen.score.eps_sum_mm, r->all.ga_runs[1].answer.score.eps_sum_mm);
}

}  // namespace
}  // namespace papilio::tune
