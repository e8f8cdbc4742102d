#include "fill/run_plan.hpp"

#include <algorithm>
#include <cstddef>

#include <gtest/gtest.h>

namespace papilio::fill {
namespace {

// A capture whose wings each miss one frame in every four, `left_runs` and `right_runs` times
// (the thorax always measured), so that the runs are easy to count.
Capture with_runs(std::size_t left_runs, std::size_t right_runs) {
  const std::size_t n_frames = 4 * std::max(left_runs, right_runs) + 4;
  Capture c(n_frames, {{"T", Role::thorax}, {"RW", Role::right_wing}, {"LW", Role::left_wing}}, 500.0);
  for (std::size_t f = 0; f < n_frames; ++f)
    for (std::size_t m = 0; m < 3; ++m) c.set_position(f, m, Eigen::Vector3d(double(f), double(m), 1.0), FillMethod::measured);
  for (std::size_t r = 0; r < left_runs; ++r) c.clear(4 * r + 2, 2);
  for (std::size_t r = 0; r < right_runs; ++r) c.clear(4 * r + 1, 1);
  return c;
}

const WingSet k_wings{0, 1, 2};
static_assert(k_many_runs % 2 == 0 && k_calibration_runs % 2 == 0, "the captures below split the runs in halves");

TEST(RunPlan, UpToTheThresholdEveryRunGetsTheFullCrossCheck) {
  const RunPlan plan = plan_runs(with_runs(k_many_runs / 2, k_many_runs / 2), k_wings, false);
  EXPECT_FALSE(plan.many_runs);
  EXPECT_EQ(plan.n_windows(), k_n_windows);
  EXPECT_TRUE(plan.phase_factor());
  EXPECT_EQ(plan.sample_every, 1u);
}

TEST(RunPlan, AboveTheThresholdTheCrossCheckHidesTwoWindowsWithoutThePhaseFactor) {
  // One run more than k_many_runs, counted over both wings.
  const RunPlan plan = plan_runs(with_runs(k_many_runs / 2 + 1, k_many_runs / 2), k_wings, true);
  EXPECT_TRUE(plan.many_runs);
  EXPECT_EQ(plan.n_windows(), 2u);
  EXPECT_FALSE(plan.phase_factor());
  EXPECT_TRUE(plan.keep_hidden);
}

TEST(RunPlan, ALongCaptureKeepsTheCalibrationSamplesOfEveryNthRun) {
  EXPECT_EQ(plan_runs(with_runs(k_calibration_runs, k_calibration_runs - 1), k_wings, false).sample_every, 1u);
  EXPECT_EQ(plan_runs(with_runs(k_calibration_runs, k_calibration_runs), k_wings, false).sample_every, 2u);
  EXPECT_EQ(plan_runs(with_runs(3 * k_calibration_runs / 2, 3 * k_calibration_runs / 2), k_wings, false).sample_every,
            3u);
}

// A run whose windows cannot be scored skips their predictions unless the Hankel predictor, which
// reads every hidden sample, will run.
TEST(RunPlan, UnscorableWindowsAreSkippedOnlyWithoutTheHankelPredictor) {
  const Capture c = with_runs(4, 4);
  EXPECT_TRUE(plan_runs(c, k_wings, false).skip_unscorable());
  EXPECT_FALSE(plan_runs(c, k_wings, true).skip_unscorable());
}

TEST(RunPlan, AGapAtTheFirstFrameIsARun) {
  Capture many = with_runs(k_many_runs / 2, k_many_runs / 2);
  many.clear(0, 2);  // frame 0 of the left wing: one run more
  EXPECT_TRUE(plan_runs(many, k_wings, false).many_runs);
}

}  // namespace
}  // namespace papilio::fill
