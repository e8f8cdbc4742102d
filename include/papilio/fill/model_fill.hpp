#pragma once
// papilio's own fill (method "papilio", FillMethod::model; docs/algorithms.md, "The papilio fill").
// It keeps the paper's geometry (mirror through a plane containing the body axis) but
//   - takes the roll phi of that plane from the right-minus-left wing vector (the mirror normal of
//     an exact mirror pair) instead of the wing midpoint, blended cubic/PCHIP across gaps;
//   - fills each one-wing gap by several predictors (wing_predictors.hpp: mirror + interpolated
//     residual, mirror + residual from neighbouring wingbeats, spline, neighbouring-wingbeat
//     template) averaged with weights from how well each predicted measured frames hidden beside
//     the gap (gap_select.hpp);
//   - fills frames with both wings missing by spline;
//   - gives every filled sample a calibrated error estimate (Capture::error_mm).
// Measured samples are never changed.
#include <optional>

#include <Eigen/Core>

#include <papilio/core/capture.hpp>
#include <papilio/fill/registry.hpp>
#include <papilio/fill/wing_predictors.hpp>

namespace papilio::fill {

// Roll angle phi (rad, in (-pi/2, pi/2]) of the mirror plane through the thorax containing the body
// axis whose normal is the right-minus-left wing vector projected perpendicular to the axis; the
// signed angle from n_zero about the body axis (the convention of roll_angle). For an exact mirror
// pair this is the plane they mirror through. NaN when the wings coincide along the axis or any
// input is NaN.
double roll_from_wing_vector(const Eigen::Vector3d& axis, const Eigen::Vector3d& n_zero, const Eigen::Vector3d& r_r,
                             const Eigen::Vector3d& r_l);

// Wingbeat period (frames) of a capture, from the height of the better-measured wing above the
// thorax over flapping frequencies 5..25 Hz: the best-fitting sinusoid's period, refined by the
// autocorrelation's peak near it (residual_estimate.hpp). NaN when it cannot be found (too short,
// no peak, no rate).
double flap_period_frames(const Capture& capture, const WingSet& wings);

// Which predictors the one-wing fill uses (ablations for tests and bench/fill_eval.cpp).
struct ModelFillConfig {
  std::optional<WingPredictor> only;  // this predictor alone; nullopt = all, weighted per gap by the cross-check
                                      // (and the Hankel predictor, when FillOptions::hankel, not with `only`)
  // Whether the predictions read the denoised view (denoise.hpp); nullopt = as its hold-out test decides.
  std::optional<bool> denoise;
};

// The `papilio` method. Order: thorax by spline; one-wing frames (FillMethod::model) by the
// cross-check-weighted predictors; what is still missing of the wings (both missing, or no
// prediction) by spline (FillMethod::spline; beyond the wing's known frames only with
// --extrapolate); other markers by spline. Fails (bad_data) as paper_fill.
Expected<FillReport> model_fill(Capture& capture, const FillOptions& options);
Expected<FillReport> model_fill(Capture& capture, const FillOptions& options, const ModelFillConfig& config);

}  // namespace papilio::fill
