#pragma once
// The candidate predictors of one wing across a one-wing gap, for papilio's fill (docs/algorithms.md,
// "The papilio fill"). Each is a function of which of the wing's samples it may use, so the same
// code fills a real gap and predicts measured frames hidden on purpose (gap_select.hpp):
//   mirror_residual: mirror of the other wing through the wing-vector plane (roll phi blended
//                    cubic/PCHIP across the gap) plus the residual wing - mirror, PCHIP across;
//   mirror_periodic: the same mirror plus the residual one and two wingbeats away, corrected by
//                    its mismatch at the gap's edges (residual_estimate.hpp);
//   spline:          not-a-knot cubic spline of the wing itself (NaN beyond its known frames);
//   template_beat:   thorax + the wing-to-thorax vector one and two wingbeats away, corrected at
//                    the edges: the neighbouring wingbeats of the same wing;
//   mirror_two_line: mirror_residual with the roll continued by the two lines through the known
//                    samples either side of the gap, up to where they cross (a piecewise-linear
//                    roll with one kink in the gap is exact);
//   flap_spline:     not-a-knot spline of the wing about the thorax in the heading frame, in
//                    (radius, sweep, flap angle about the body axis): the arc the wing sweeps.
// Positions in mm, frames 0-based; NaN where a predictor cannot say anything.
#include <array>
#include <cstdint>
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include <papilio/core/capture.hpp>
#include <papilio/fill/body_axis.hpp>
#include <papilio/fill/options.hpp>
#include <papilio/fill/residual_estimate.hpp>

namespace papilio::fill {

enum class WingPredictor : std::uint8_t {
  mirror_residual,
  mirror_periodic,
  spline,
  template_beat,
  mirror_two_line,
  flap_spline,
};
inline constexpr std::size_t k_n_predictors = 6;

// A set of predictors: bit p for WingPredictor p.
using PredictorSet = std::uint8_t;
constexpr PredictorSet predictor_bit(WingPredictor p) { return PredictorSet(1u << unsigned(p)); }
constexpr bool contains(PredictorSet set, WingPredictor p) { return (set & predictor_bit(p)) != 0; }
inline constexpr PredictorSet k_all_predictors = PredictorSet((1u << k_n_predictors) - 1);
// The predictors of a gap where both wings are missing: those that read no sample of the other
// wing, less the neighbouring wingbeats (alone 2x the spline's error there, docs/algorithms.md).
inline constexpr PredictorSet k_own_wing_predictors =
    PredictorSet(predictor_bit(WingPredictor::spline) | predictor_bit(WingPredictor::flap_spline));

// Body axis (Eq. 1, step m; fitted over a longer window where the thorax is noisy, body_axis.hpp)
// and reference normal n_zero at every frame; they depend on the thorax only, so they are computed
// once per fill. period_frames (the wingbeat, NaN = unknown) bounds the fit's window.
struct BodyPlanes {
  std::vector<Eigen::Vector3d> axes;
  std::vector<Eigen::Vector3d> n_zero;
  AxisFit fit;
};
BodyPlanes body_planes(const Capture& capture, std::size_t thorax, const FillOptions& options,
                       double period_frames = k_nan);

// One wing to predict and the other to mirror. The capture's thorax must be filled already.
// The constructor reads, once per frame, what every span of every gap asks again (about sixty
// times per frame on a 500 Hz capture): which samples are measured, the roll angle of the
// wing vector and the wing's flap coordinates. Its measured samples and its thorax must not change while the context is in use
// (the fill writes filled samples only, so one context serves the whole fill).
struct WingContext {
  WingContext(const Capture& capture, const BodyPlanes& planes, std::size_t thorax, std::size_t wing,
              std::size_t other, double period_frames);

  const Capture& capture;
  const BodyPlanes& planes;
  std::size_t thorax = 0, wing = 0, other = 0;
  double period_frames = k_nan;  // wingbeat (frames); NaN disables the periodic predictors

  // Per-frame flags (bits below).
  enum : std::uint8_t {
    k_wing_measured = 1,    // is_measured_sample(wing)
    k_other_measured = 2,   // is_measured_sample(other)
    k_thorax_measured = 4,  // is_measured_sample(thorax)
    k_thorax_present = 8,   // the thorax is finite (measured or filled)
    k_plane = 16,           // the reference normal n_zero is finite
  };
  bool has(std::size_t frame, std::uint8_t flag) const { return (flags[frame] & flag) == flag; }
  std::vector<std::uint8_t> flags;
  // roll_from_wing_vector (model_fill.hpp) where thorax and both wings are measured, else NaN
  // (rad, not unwrapped).
  std::vector<double> raw_roll_rad;
  // The wing's flap coordinates about the thorax in the heading frame (radius mm, sweep and flap
  // rad, not unwrapped) where the wing is measured and the thorax present, else NaN (also where
  // the heading is undefined or the radius not positive): the knots of the flap spline, which every gap's predictions and
  // cross-check windows read again (an asin and an atan2 each).
  std::vector<Eigen::Vector3d> flap_q;
  // Most measured roll samples lie on a line with their neighbours (|second difference| < 1e-6
  // rad): the roll is piecewise linear, as in a capture whose wing was made by a mirror fill with
  // the roll interpolated linearly (the released mirrored flights). The cross-check then takes
  // mirror_two_line as its default predictor instead of mirror_residual.
  bool roll_is_piecewise_linear = false;
  WingPredictor default_predictor() const {
    return roll_is_piecewise_linear ? WingPredictor::mirror_two_line : WingPredictor::mirror_residual;
  }

};

// Frames [first, last] the predictors look at; known[f - first]: the wing's sample at f may be used
// (it must be measured there).
struct FrameSpan {
  std::size_t first = 0, last = 0;
  std::vector<bool> known;
};

// Every predictor at the frames `at` (ascending, inside the span, none known): value[p][i] for predictor p at
// at[i]; `mirror` holds the mirror residual's estimates at at[i] for the error model, whose local
// scale (which reads the whole span) is computed only for Purpose::error_estimate (NaN for predict:
// the fill and its cross-check need the values alone).
struct WingPredictions {
  std::array<std::vector<Eigen::Vector3d>, k_n_predictors> value;
  std::vector<ResidualEstimate> mirror;
};
enum class Purpose : bool { predict, error_estimate };
// Predictors not in `predictors` are NaN; the mirror estimates are computed when mirror_residual
// or mirror_periodic is asked for.
WingPredictions predict_wing(const WingContext& context, const FrameSpan& span, std::span<const std::size_t> at,
                             Purpose purpose, PredictorSet predictors = k_all_predictors);

// Residual estimates of wing - thorax at `at` (ascending, inside the span, none known), from the
// span's known frames where the thorax is present: the template predictor's residual, and the error
// estimate of the frames left to the spline (model_fill.cpp).
std::vector<ResidualEstimate> thorax_residual_at(const Capture& capture, std::size_t thorax, std::size_t wing,
                                                const FrameSpan& span, std::span<const std::size_t> at,
                                                double period_frames, LocalScale scale);

// The heading frame at a frame of body axis `axis`: columns x (the axis' horizontal direction), y =
// z x x (to the left), z (up). NaN when the axis is vertical or undefined.
Eigen::Matrix3d heading_frame(const Eigen::Vector3d& axis);

// A measured sample of a marker (finite and FillMethod::measured).
bool is_measured_sample(const Capture& capture, std::size_t frame, std::size_t marker);

}  // namespace papilio::fill
