#pragma once
// papilio's own fill (method "papilio", FillMethod::model; docs/algorithms.md, "The papilio fill").
// It keeps the paper's geometry (mirror through a plane containing the body axis) but
//   - takes the roll phi of that plane from the right-minus-left wing vector (the mirror normal of
//     an exact mirror pair) instead of the wing midpoint, interpolated by PCHIP across gaps;
//   - fills the residual wing - mirror(other wing) across each gap rather than assuming it is zero,
//     combining an interpolation of it with a phase-aligned copy from neighbouring wingbeats,
//     weighted by their expected errors;
//   - fills frames with both wings missing the same way on the residual wing - thorax;
//   - gives every filled sample a calibrated error estimate (Capture::error_mm).
// Measured samples are never changed.
#include <Eigen/Core>

#include <papilio/core/capture.hpp>
#include <papilio/fill/registry.hpp>

namespace papilio::fill {

// Roll angle phi (rad, in (-pi/2, pi/2]) of the mirror plane through the thorax containing the body
// axis whose normal is the right-minus-left wing vector projected perpendicular to the axis; the
// signed angle from n_zero about the body axis (the convention of roll_angle). For an exact mirror
// pair this is the plane they mirror through. NaN when the wings coincide along the axis or any
// input is NaN.
double roll_from_wing_vector(const Eigen::Vector3d& axis, const Eigen::Vector3d& n_zero, const Eigen::Vector3d& r_r,
                             const Eigen::Vector3d& r_l);

// Wingbeat period (frames) of a capture: autocorrelation of the height of the better-measured wing
// above the thorax, over flapping frequencies 5..25 Hz. NaN when it cannot be found (too short,
// no peak, no rate).
double flap_period_frames(const Capture& capture, const WingSet& wings);

// The `papilio` method. Order: thorax by spline; phi; one-wing frames: mirror + residual estimate
// (FillMethod::model); frames with both wings missing (or no mirror possible): thorax + residual
// estimate (FillMethod::model, FillMethod::extrapolated beyond the wing's known frames, only with
// --extrapolate); other markers by spline. Fails (bad_data) as paper_fill.
Expected<FillReport> model_fill(Capture& capture, const FillOptions& options);

}  // namespace papilio::fill
