#pragma once
// Per-gap model averaging by a leave-window-out cross-check, for papilio's fill (docs/algorithms.md,
// "The papilio fill"). For a one-wing gap of L frames, windows of L measured frames beside it (one
// and two gap lengths plus a few frames away, both sides) are hidden in turn, with the real gap
// still missing; every predictor of wing_predictors.hpp predicts the hidden frames from what is
// left, and its RMS error there decides its weight in the fill of the real gap. Only measured
// samples are used: never the truth of the gap.
#include <array>
#include <cstddef>

#include <papilio/fill/wing_predictors.hpp>

namespace papilio::fill {

struct GapWeights {
  std::array<double, k_n_predictors> weight{};  // sum 1; the mirror residual alone when nothing was scored
  std::array<double, k_n_predictors> rms_mm{};  // cross-check RMS error (mm), NaN when not scored
  std::size_t n_scored = 0;                     // hidden frames scored
};

// Weights for the gap [first, last] of context.wing (frames missing while the other wing is
// measured). A predictor that cannot predict most of the scored frames gets weight 0.
GapWeights cross_check_weights(const WingContext& context, std::size_t first, std::size_t last);

// The weighted mean of the finite predictions values[p] (weights renormalised over them); NaN
// when none is finite.
Eigen::Vector3d weighted_prediction(const GapWeights& weights,
                                    const std::array<Eigen::Vector3d, k_n_predictors>& values);

}  // namespace papilio::fill
