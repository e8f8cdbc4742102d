#include <papilio/fill/gap_select.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace papilio::fill {
namespace {

// Frames between a hidden window and the real gap (so the window is a gap of its own).
constexpr std::size_t k_window_margin_frames = 3;
// Weight of a predictor = rms^-k_weight_power (renormalised): 2 is inverse-variance weighting,
// larger values approach picking the best. Chosen on the random30 benchmark (docs/algorithms.md:
// 2 cost 10% on the mirrored shared flights, 8 lost most of the gain on flight 9).
constexpr double k_weight_power = 4.0;
// The mirror residual is the default; another predictor's RMS counts as rms (1 + rel) + abs, so it
// must beat the default clearly, not by the cross-check's noise (on an exact mirror the periodic
// residual ties the interpolated one at ~0 mm but copies residuals from far away into the gap).
constexpr double k_penalty_rel = 0.2;
constexpr double k_penalty_mm = 1.0;
// Added to both mean squares of the phase factor (mm^2): an exact interpolation does not make it 0 or
// infinite.
constexpr double k_phase_floor_mm2 = 0.01;
// The factor is kept within [1/this, this]: the other wing tells how the phase changes the
// interpolation, not by how much on this wing (unbounded: shared phase flight 4 went from 0.08 to
// 1.14 x its best baseline; [1/4, 4]: 0.58 x; [1/2, 2]: 0.20 x, flight 9's random30 gain kept).
constexpr double k_phase_factor_max = 2.0;
// No rms below this (mm): an exact predictor does not get an infinite weight.
constexpr double k_rms_floor_mm = 0.01;

struct Sums {
  std::array<double, k_n_predictors> squared_mm2{};
  std::size_t scored = 0;
  // Every scored frame's predictions, when the caller wants the weighted ones (CrossCheck::hidden).
  std::vector<std::pair<HiddenSample, std::array<Eigen::Vector3d, k_n_predictors>>>* kept = nullptr;

  Sums& operator+=(const Sums& o) {
    for (std::size_t k = 0; k < k_n_predictors; ++k) squared_mm2[k] += o.squared_mm2[k];
    scored += o.scored;
    return *this;
  }
  Sums without(const Sums& o) const {
    Sums out = *this;
    for (std::size_t k = 0; k < k_n_predictors; ++k) out.squared_mm2[k] -= o.squared_mm2[k];
    out.scored -= o.scored;
    out.kept = nullptr;
    return out;
  }
};

// The flags a hidden frame needs to be scored.
std::uint8_t scored_flags(const CrossCheckSpec& spec) {
  return spec.needs_other_wing ? WingContext::k_wing_measured | WingContext::k_other_measured
                               : WingContext::k_wing_measured;
}

// The frames of the windows that could be scored (an upper bound on the scored ones: every
// predictor must also be finite there), counted up to k_min_scored_frames.
std::size_t scorable_frames(const WingContext& c, const CrossCheckSpec& spec, std::size_t first, std::size_t last,
                            std::size_t n_windows) {
  const long n = long(c.capture.n_frames());
  const std::array<long, k_n_windows> shifts = window_shifts(first, last);
  const std::uint8_t needed = scored_flags(spec);
  std::size_t count = 0;
  for (std::size_t w = 0; w < n_windows; ++w)
    for (long f = std::max(0L, long(first) + shifts[w]); f <= std::min(n - 1, long(last) + shifts[w]); ++f)
      if (c.has(std::size_t(f), needed) && ++count >= k_min_scored_frames) return count;
  return count;
}

// Hides [w_first, w_last] (clipped to the capture) and scores every predictor on its measured frames.
void score_window(const WingContext& c, const CrossCheckSpec& spec, std::size_t g_first, std::size_t g_last,
                  long w_first, long w_last, std::uint8_t window, Sums& sums) {
  const long n = long(c.capture.n_frames());
  w_first = std::max(w_first, 0L), w_last = std::min(w_last, n - 1);
  if (w_first > w_last) return;
  const long length = long(g_last - g_first + 1);
  const long reach = 2 * std::max(length, std::isfinite(c.period_frames) ? long(c.period_frames) : 50L);
  FrameSpan span;
  span.first = std::size_t(std::max(0L, std::min(w_first, long(g_first)) - reach));
  span.last = std::size_t(std::min(n - 1, std::max(w_last, long(g_last)) + reach));
  std::vector<std::size_t> at;
  at.reserve(std::size_t(w_last - w_first + 1));
  span.known.reserve(span.last - span.first + 1);
  const std::uint8_t needed = scored_flags(spec);
  for (std::size_t f = span.first; f <= span.last; ++f) {
    const bool hidden = long(f) >= w_first && long(f) <= w_last;
    const bool measured = c.has(f, WingContext::k_wing_measured);
    span.known.push_back(measured && !hidden);
    if (hidden && c.has(f, needed)) at.push_back(f);
  }
  if (at.empty()) return;
  const WingPredictions p = predict_wing(c, span, at, Purpose::predict, spec.predictors);
  // Only frames every predictor can predict, so all are compared on the same frames.
  for (std::size_t i = 0; i < at.size(); ++i) {
    bool all_finite = true;
    for (std::size_t k = 0; k < k_n_predictors; ++k)
      all_finite = all_finite && (!contains(spec.predictors, WingPredictor(k)) || p.value[k][i].allFinite());
    if (!all_finite) continue;
    ++sums.scored;
    for (std::size_t k = 0; k < k_n_predictors; ++k)
      if (contains(spec.predictors, WingPredictor(k)))
        sums.squared_mm2[k] += (p.value[k][i] - c.capture.position(at[i], c.wing)).squaredNorm();
    if (!sums.kept) continue;
    std::array<Eigen::Vector3d, k_n_predictors> values;
    for (std::size_t k = 0; k < k_n_predictors; ++k) values[k] = p.value[k][i];
    HiddenSample sample;
    sample.frame = at[i], sample.window = window;
    sums.kept->push_back({sample, values});
  }
}

// The other wing's scores for the phase factor: hidden over the gap's frames, and over the windows.
struct PhaseSums {
  Sums at_gap, at_windows;
  // The factor of predictor k; 1 when either side scored too few frames.
  double factor(std::size_t k) const {
    if (at_gap.scored < k_min_scored_frames || at_windows.scored < k_min_scored_frames) return 1.0;
    return std::clamp((at_gap.squared_mm2[k] / double(at_gap.scored) + k_phase_floor_mm2) /
                          (at_windows.squared_mm2[k] / double(at_windows.scored) + k_phase_floor_mm2),
                      1.0 / k_phase_factor_max, k_phase_factor_max);
  }
};

// rms^-power of each predictor (the default's unpenalised), renormalised; the default alone when
// too few frames were scored. The predictors of k_phase_factor_predictors have their mean square
// error multiplied by the phase factor.
GapWeights weights_from(const Sums& sums, const CrossCheckSpec& spec, const PhaseSums& phase) {
  GapWeights w;
  w.n_scored = sums.scored;
  w.rms_mm.fill(k_nan);
  w.weight.fill(0.0);
  const auto fallback = std::size_t(spec.default_predictor);
  if (sums.scored < k_min_scored_frames) return w.weight[fallback] = 1.0, w;
  double total = 0.0;
  for (std::size_t k = 0; k < k_n_predictors; ++k) {
    if (!contains(spec.predictors, WingPredictor(k))) continue;
    const double factor = contains(k_phase_factor_predictors, WingPredictor(k)) ? phase.factor(k) : 1.0;
    w.rms_mm[k] = std::sqrt(sums.squared_mm2[k] / double(sums.scored) * factor);
    const double rms = k == fallback ? w.rms_mm[k] : w.rms_mm[k] * (1.0 + k_penalty_rel) + k_penalty_mm;
    total += w.weight[k] = std::pow(std::max(rms, k_rms_floor_mm), -k_weight_power);
  }
  for (double& x : w.weight) x /= total;
  return w;
}

}  // namespace

std::array<long, k_n_windows> window_shifts(std::size_t first, std::size_t last) {
  const long step = long(last - first + 1) + long(k_window_margin_frames);
  return {-step, step, -2 * step, 2 * step};
}

CrossCheck cross_check(const WingContext& c, std::size_t first, std::size_t last, const CrossCheckSpec& spec,
                       bool keep_hidden) {
  const std::size_t n_windows = std::min(spec.n_windows, k_n_windows);
  if (spec.skip_unscorable && scorable_frames(c, spec, first, last, n_windows) < k_min_scored_frames)
    return {weights_from(Sums{}, spec, PhaseSums{}), {}};
  std::vector<std::pair<HiddenSample, std::array<Eigen::Vector3d, k_n_predictors>>> kept;
  std::array<Sums, k_n_windows> per_window;
  if (keep_hidden) kept.reserve(n_windows * (last - first + 1));
  const std::array<long, k_n_windows> shifts = window_shifts(first, last);
  Sums sums;
  for (std::size_t w = 0; w < n_windows; ++w) {
    per_window[w].kept = keep_hidden ? &kept : nullptr;
    score_window(c, spec, first, last, long(first) + shifts[w], long(last) + shifts[w], std::uint8_t(w), per_window[w]);
    sums += per_window[w];
  }
  PhaseSums phase;
  // A gap shorter than k_min_scored_frames could not score enough frames at its own: factor 1.
  if (spec.other_wing && spec.needs_other_wing && last - first + 1 >= k_min_scored_frames) {
    CrossCheckSpec own = spec;
    own.predictors = PredictorSet(spec.predictors & k_phase_factor_predictors), own.needs_other_wing = false;
    score_window(*spec.other_wing, own, first, last, long(first), long(last), 0, phase.at_gap);
    for (std::size_t w = 0; w < n_windows; ++w)
      score_window(*spec.other_wing, own, first, last, long(first) + shifts[w], long(last) + shifts[w], std::uint8_t(w),
                   phase.at_windows);
  }
  CrossCheck out{weights_from(sums, spec, phase), {}};
  if (kept.empty()) return out;
  // Each window's samples weighted also as the other windows alone would weigh the predictors:
  // what the error estimate learns from, free of the weights' fit to the window itself.
  std::array<GapWeights, k_n_windows> held_out;
  for (std::size_t w = 0; w < n_windows; ++w) held_out[w] = weights_from(sums.without(per_window[w]), spec, phase);
  out.hidden.reserve(kept.size());
  for (auto& [sample, values] : kept) {
    sample.prediction = weighted_prediction(out.weights, values);
    sample.held_out_prediction = weighted_prediction(held_out[sample.window], values);
    out.hidden.push_back(sample);
  }
  return out;
}

GapWeights cross_check_weights(const WingContext& c, std::size_t first, std::size_t last, const CrossCheckSpec& spec) {
  return cross_check(c, first, last, spec, false).weights;
}

Eigen::Vector3d weighted_prediction(const GapWeights& weights,
                                    const std::array<Eigen::Vector3d, k_n_predictors>& values) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (std::size_t k = 0; k < k_n_predictors; ++k) {
    if (!(weights.weight[k] > 0.0) || !values[k].allFinite()) continue;
    sum += weights.weight[k] * values[k];
    total += weights.weight[k];
  }
  return total > 0.0 ? Eigen::Vector3d(sum / total) : Eigen::Vector3d::Constant(k_nan);
}

}  // namespace papilio::fill
