// CrossCheckSpec::skip_unscorable: a gap whose windows cannot reach k_min_scored_frames scored
// frames predicts nothing there, and its weights are what the full cross-check gives it anyway.
#include <papilio/fill/gap_select.hpp>

#include <cstddef>
#include <initializer_list>
#include <vector>

#include <gtest/gtest.h>

#include <papilio/fill/model_fill.hpp>

#include "support/mirror_flight.hpp"

namespace papilio::fill {
namespace {

// The left wing cut at frames 130-169 (windows at shifts -43, +43, -86, +86); the right wing cut
// over every window except the frames `kept`, so only those can be scored.
Capture flight_with_scorable(const std::vector<std::size_t>& kept) {
  Capture c = test::mirrored_flight();
  test::cut(c, 2, 130, 40);
  for (std::size_t f = 40; f < 260; ++f) {
    if (f >= 130 && f < 170) continue;
    bool keep = false;
    for (std::size_t k : kept) keep = keep || k == f;
    if (!keep) c.clear(f, 1);
  }
  return c;
}

struct Checked {
  CrossCheck skipping, full;
};

Checked both_ways(const Capture& c) {
  const BodyPlanes planes = body_planes(c, 0, FillOptions{});
  const WingContext context{c, planes, 0, 2, 1, flap_period_frames(c, require_wing_set(c).value())};
  CrossCheckSpec spec{k_all_predictors, context.default_predictor(), true};
  const CrossCheck full = cross_check(context, 130, 169, spec, true);
  spec.skip_unscorable = true;
  return {cross_check(context, 130, 169, spec, true), full};
}

TEST(CrossCheckSkip, FourScorableFramesPredictNothingAndKeepTheDefaultAlone) {
  const Checked c = both_ways(flight_with_scorable({100, 101, 180, 181}));
  const auto fallback = std::size_t(WingPredictor::mirror_residual);
  EXPECT_EQ(c.skipping.weights.n_scored, 0u);
  EXPECT_TRUE(c.skipping.hidden.empty());
  EXPECT_EQ(c.skipping.weights.weight[fallback], 1.0);
  // The full cross-check scored those frames and still fell back to the default alone.
  EXPECT_GT(c.full.weights.n_scored, 0u);
  EXPECT_LT(c.full.weights.n_scored, k_min_scored_frames);
  EXPECT_FALSE(c.full.hidden.empty());
  EXPECT_EQ(c.full.weights.weight, c.skipping.weights.weight);
}

// The same as without it: hidden samples (and weights) identical.
void expect_same(const Checked& c) {
  EXPECT_EQ(c.skipping.weights.n_scored, c.full.weights.n_scored);
  EXPECT_EQ(c.skipping.weights.weight, c.full.weights.weight);
  ASSERT_EQ(c.skipping.hidden.size(), c.full.hidden.size());
  for (std::size_t i = 0; i < c.full.hidden.size(); ++i) {
    EXPECT_EQ(c.skipping.hidden[i].frame, c.full.hidden[i].frame);
    EXPECT_EQ(c.skipping.hidden[i].prediction, c.full.hidden[i].prediction);
  }
}

// Five frames could be scored (one of them is not: a predictor has no value there), so the
// windows are predicted.
TEST(CrossCheckSkip, FiveScorableFramesAreNotSkipped) {
  const Checked c = both_ways(flight_with_scorable({100, 101, 180, 181, 182}));
  EXPECT_FALSE(c.skipping.hidden.empty());
  expect_same(c);
}

TEST(CrossCheckSkip, AScoredGapIsCrossCheckedAsWithoutIt) {
  const Checked c = both_ways(flight_with_scorable({100, 101, 102, 103, 180, 181, 182, 183}));
  EXPECT_GE(c.full.weights.n_scored, k_min_scored_frames);
  EXPECT_LT(c.full.weights.weight[std::size_t(WingPredictor::mirror_residual)], 1.0);
  expect_same(c);
}

}  // namespace
}  // namespace papilio::fill
