#include <papilio/tune/genetic.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace papilio::tune {
namespace {

// A smooth fitness with its maximum at m = 12, n = 21, k = 6.
double bowl(const TuneConfig& c) {
  const double dm = double(c.step_m) - 12, dn = (double(c.window_frames) - 21) / 2, dk = double(c.order) - 6;
  return 1.0 / (1.0 + dm * dm + dn * dn + dk * dk);
}

TEST(TuneGenetic, SameSeedReproduces) {
  const GaResult a = run_ga(SearchSpace{}, bowl, GaOptions{.seed = 42});
  const GaResult b = run_ga(SearchSpace{}, bowl, GaOptions{.seed = 42});
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.best_q_per_generation, b.best_q_per_generation);
  const GaResult c = run_ga(SearchSpace{}, bowl, GaOptions{.seed = 43});
  EXPECT_NE(a.best_q_per_generation, c.best_q_per_generation);
}

TEST(TuneGenetic, EvaluatesTwentyIndividualsForAHundredGenerations) {
  const GaResult r = run_ga(SearchSpace{}, bowl, GaOptions{});
  EXPECT_EQ(r.evaluations, 2000u);
  ASSERT_EQ(r.best_q_per_generation.size(), 100u);
  for (std::size_t g = 1; g < 100; ++g) EXPECT_GE(r.best_q_per_generation[g], r.best_q_per_generation[g - 1]);
}

TEST(TuneGenetic, FindsTheMaximumOfASmoothBowl) {
  int hits = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) hits += run_ga(SearchSpace{}, bowl, GaOptions{.seed = seed}).best == TuneConfig{12, 21, 6};
  EXPECT_GE(hits, 3);
}

TEST(TuneGenetic, EveryIndividualIsInsideTheSpace) {
  const SearchSpace space{.max_step_m = 5, .min_window_frames = 5, .max_window_frames = 9, .max_order = 6};
  bool all_inside = true;
  run_ga(space, [&](const TuneConfig& c) { all_inside = all_inside && space.contains(c); return bowl(c); },
         GaOptions{.mutation_probability = 0.5});
  EXPECT_TRUE(all_inside);
}

TEST(TuneSearchSpace, CountsTheIssuesConfigurations) {
  const SearchSpace space;
  const auto configs = space.configs();
  EXPECT_EQ(configs.size(), 11970u);
  const ConfigIndex index(space);
  for (std::size_t i = 0; i < configs.size(); i += 97) EXPECT_EQ(index(configs[i]), i);
  EXPECT_EQ(index(configs.back()), configs.size() - 1);
  EXPECT_FALSE(space.contains({8, 20, 3}));
  EXPECT_FALSE(space.contains({8, 7, 7}));
}

}  // namespace
}  // namespace papilio::tune
