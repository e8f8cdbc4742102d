#pragma once
// Per-gap model averaging by a leave-window-out cross-check, for papilio's fill (docs/algorithms.md,
// "The papilio fill"). For a one-wing gap of L frames, windows of L measured frames beside it (one
// and two gap lengths plus a few frames away, both sides) are hidden in turn, with the real gap
// still missing; every predictor of wing_predictors.hpp predicts the hidden frames from what is
// left, and its RMS error there decides its weight in the fill of the real gap. Only measured
// samples are used: never the truth of the gap.
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include <papilio/fill/wing_predictors.hpp>

namespace papilio::fill {

struct GapWeights {
  std::array<double, k_n_predictors> weight{};  // sum 1; the mirror residual alone when nothing was scored
  std::array<double, k_n_predictors> rms_mm{};  // cross-check RMS error (mm), NaN when not scored
  std::size_t n_scored = 0;                     // hidden frames scored
};

// Which predictors a gap's cross-check weighs, and what it scores.
struct CrossCheckSpec {
  PredictorSet predictors = k_all_predictors;
  // Its RMS is taken as it is; the others' count as rms (1 + 20%) + 1 mm, so they must beat it clearly.
  WingPredictor default_predictor = WingPredictor::mirror_residual;
  // Score only hidden frames where the other wing is measured (a one-wing gap); else every hidden
  // frame where the wing is (a gap where both wings are missing).
  bool needs_other_wing = true;
  // The windows hidden: the first n of window_shifts (2: the nearest pair, -s and +s).
  std::size_t n_windows = 4;
};

// The cross-check's windows: shifts (frames) of the gap [first, last] that are hidden in turn:
// -s, +s, -2s, +2s with s = length + 3 (clipped to the capture where they are used).
inline constexpr std::size_t k_n_windows = 4;
std::array<long, k_n_windows> window_shifts(std::size_t first, std::size_t last);

// One hidden, scored frame of a gap's cross-check: its window (index into window_shifts), the
// predictors weighted as the gap's fill is (the gap's final weights) and as the gap's other windows
// alone weigh them (its out-of-sample prediction, for the error estimate).
struct HiddenSample {
  std::size_t frame = 0;
  std::uint8_t window = 0;
  Eigen::Vector3d prediction = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d held_out_prediction = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};
struct CrossCheck {
  GapWeights weights;
  std::vector<HiddenSample> hidden;  // filled only when asked for (keep_hidden)
};
CrossCheck cross_check(const WingContext& context, std::size_t first, std::size_t last, const CrossCheckSpec& spec,
                       bool keep_hidden);

// Weights for the gap [first, last] of context.wing (frames missing while the other wing is
// measured, or both missing). A predictor that cannot predict most of the scored frames gets weight 0.
GapWeights cross_check_weights(const WingContext& context, std::size_t first, std::size_t last,
                               const CrossCheckSpec& spec);

// The weighted mean of the finite predictions values[p] (weights renormalised over them); NaN
// when none is finite.
Eigen::Vector3d weighted_prediction(const GapWeights& weights,
                                    const std::array<Eigen::Vector3d, k_n_predictors>& values);

}  // namespace papilio::fill
