#include <papilio/tune/grid.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include "support/toy_flights.hpp"

namespace papilio::tune {
namespace {

const SearchSpace k_small{.max_step_m = 10, .min_window_frames = 5, .max_window_frames = 11, .max_order = 6};

std::vector<TruthFlight> toy_flights(int mirror_step_m) {
  return {{"a", test::toy_flight({.n_frames = 150, .mirror_step_m = mirror_step_m})},
          {"b", test::toy_flight({.n_frames = 97, .mirror_step_m = mirror_step_m, .roll_rad = -0.1})}};
}

void expect_matches_direct(Protocol protocol) {
  const auto flights = toy_flights(0);
  const GridOptions options{protocol, {3, 4}, k_small, 2};
  const auto table = evaluate_grid(flights, options);
  ASSERT_TRUE(table) << table.error().message;
  for (std::size_t c = 0; c < table->configs().size(); c += 7) {
    for (std::size_t f = 0; f < 2; ++f) {
      const auto mask = case_gaps(flights[f].truth, WingSet{0, 1, 2}, protocol, 4);
      const auto direct = evaluate_config_directly(flights[f].truth, *mask, table->configs()[c]);
      ASSERT_TRUE(direct) << direct.error().message;
      const FlightScore& fast = table->at(f, 1, c);
      EXPECT_NEAR(fast.eps_sum_mm, direct->eps_sum_mm, 1e-9 * direct->eps_sum_mm) << to_string(table->configs()[c]);
      EXPECT_NEAR(fast.gap_error_sum_mm, direct->gap_error_sum_mm, 1e-9 * direct->gap_error_sum_mm);
      EXPECT_EQ(fast.gap_frames, direct->gap_frames);
    }
  }
}

TEST(TuneGrid, FastPathEqualsFillThenSmoothRandom30) { expect_matches_direct(Protocol::random30); }
TEST(TuneGrid, FastPathEqualsFillThenSmoothBothWings) { expect_matches_direct(Protocol::both_wings); }
TEST(TuneGrid, FastPathEqualsFillThenSmoothPhase) { expect_matches_direct(Protocol::phase); }

TEST(TuneGrid, OptimumOfAMirroredFlightIsItsStep) {
  // Left = exact mirror with m = 6 and constant roll: the fill is exact for m = 6 only, and
  // smoothing is the identity only for k = n - 1 in the smallest window.
  const auto table = evaluate_grid(toy_flights(6), GridOptions{Protocol::random30, {1}, k_small, 2});
  ASSERT_TRUE(table);
  std::size_t best = 0;
  for (std::size_t c = 0; c < table->configs().size(); ++c)
    if (table->pooled(c, {0, 1}).eps_sum_mm < table->pooled(best, {0, 1}).eps_sum_mm) best = c;
  EXPECT_EQ(table->configs()[best], (TuneConfig{6, 5, 4}));
  EXPECT_LT(table->pooled(best, {0, 1}).eps_mm(), 1e-6);
}

TEST(TuneGrid, IncompleteFlightIsRejectedByName) {
  auto flights = toy_flights(0);
  flights[1].truth.clear(40, 1);
  const auto table = evaluate_grid(flights, GridOptions{Protocol::random30, {1}, k_small, 1});
  ASSERT_FALSE(table);
  EXPECT_NE(table.error().message.find("b: marker 'rwing' has 1 missing frames"), std::string::npos)
      << table.error().message;
}

TEST(TuneGrid, ThreadCountDoesNotChangeTheScores) {
  const auto flights = toy_flights(0);
  const auto one = evaluate_grid(flights, GridOptions{Protocol::random30, {2}, k_small, 1});
  const auto two = evaluate_grid(flights, GridOptions{Protocol::random30, {2}, k_small, 2});
  ASSERT_TRUE(one && two);
  for (std::size_t c = 0; c < one->configs().size(); ++c) EXPECT_EQ(one->at(0, 0, c).eps_sum_mm, two->at(0, 0, c).eps_sum_mm);
}

}  // namespace
}  // namespace papilio::tune
