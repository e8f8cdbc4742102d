#pragma once
// Per-gap model averaging by a leave-window-out cross-check, for papilio's fill (docs/algorithms.md,
// "The papilio fill"). For a one-wing gap of L frames, windows of L measured frames beside it (one
// and two gap lengths plus a few frames away, both sides) are hidden in turn, with the real gap
// still missing; every predictor of wing_predictors.hpp predicts the hidden frames from what is
// left, and its RMS error there decides its weight in the fill of the real gap. The windows lie at
// other phases of the stroke than the gap; the wing's own interpolants (spline, flap_spline) have
// their error there scaled by how much harder the same interpolation is for the other wing at the
// gap's own frames than at those windows (its phase factor, CrossCheckSpec::other_wing). Only
// measured samples are used: never the truth of the gap.
#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include <papilio/fill/wing_predictors.hpp>

namespace papilio::fill {

struct GapWeights {
  std::array<double, k_n_predictors> weight{};  // sum 1; the default predictor alone when too little was scored
  std::array<double, k_n_predictors> rms_mm{};  // cross-check RMS error (mm), NaN when not scored
  std::size_t n_scored = 0;                     // hidden frames scored (0 when skipped: skip_unscorable)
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
  // The other wing's context (wing and other swapped), for a one-wing gap: the predictors of
  // k_phase_factor_predictors are also scored on the other wing, hidden over the gap's own frames
  // and over the same windows, and each one's mean square error beside the gap is multiplied by
  // (MSE_other at the gap + 0.01 mm^2) / (MSE_other at the windows + 0.01 mm^2), kept within
  // [1/2, 2]. nullptr: no factor.
  const WingContext* other_wing = nullptr;
  // When the windows hold fewer than k_min_scored_frames frames that could be scored (the wing,
  // and the other wing as needs_other_wing says, measured), predict nothing there: the default
  // alone, no hidden samples, n_scored 0. For a caller that has no use for the hidden samples of
  // such a gap: the error model cannot use them (no window reaches k_min_window_samples), the
  // Hankel predictor's cross-check does. Without it they are predicted and kept as any others.
  bool skip_unscorable = false;
};

// Fewer scored frames than this: no cross-check, the default predictor alone.
inline constexpr std::size_t k_min_scored_frames = 5;

// The predictors the phase factor applies to: they read the wing's own samples only, so what the
// gap's phase does to them on the other wing is what it does on this one. (The mirrors read the
// other wing itself; the neighbouring wingbeats read other beats, measured on the other wing but
// perhaps not on this one.) Measured on the shared flights (random30, seeds 1-100): flight 9
// 0.75-0.94 -> 0.76-0.86 x the spline (fresh seeds 101-200: 0.84-1.00 x), pooled 0.34-0.39 -> 0.33-0.39 x the paper; synthetic
// strong phase 0.99 -> 0.87 x the spline; flight 9 under phase 2.07 -> 2.61 x (docs/benchmark.md).
inline constexpr PredictorSet k_phase_factor_predictors = k_own_wing_predictors;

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
