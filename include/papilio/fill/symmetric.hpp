#pragma once
// The paper's fill (Chen et al. 2022, Section 4.1, Eq. 1-4): thorax gaps and frames with both wings
// missing by cubic spline; a single missing wing mirrored from the other through the butterfly's
// actual-posture plane. See docs/algorithms.md for the geometry and the reading of Eq. 4.
//
// Conventions: +Z is up in papilio's captures (the paper's Y); angles in radians; a NaN vector means
// "not defined at this frame".
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <papilio/core/capture.hpp>
#include <papilio/fill/registry.hpp>

namespace papilio::fill {

inline const Eigen::Vector3d k_up{0.0, 0.0, 1.0};

// Body axis at every frame: r_t(i+m) - r_t(i) (mm, not normalised). For the last m known thorax
// frames it is clamped to the end, r_t(L) - r_t(L-m) with L the last finite thorax frame; when the
// known thorax span is shorter than m, r_t(L) - r_t(F). NaN where the thorax is missing or the two
// thorax samples are missing or equal.
std::vector<Eigen::Vector3d> body_axes(const Capture& capture, std::size_t thorax, std::size_t step_m);

// Unit normal n_zero of the reference vertical plane through r_t, r_t + axis and r_o = r_t + h up
// (Eq. 1): normalise(axis x h up); h scales the cross product only, so the plane does not depend
// on it. NaN when the axis is vertical or NaN.
Eigen::Vector3d reference_normal(const Eigen::Vector3d& axis, double plane_height_mm);

// Roll angle phi (rad, in (-pi/2, pi/2)) of the actual-posture plane: the plane through the thorax
// containing the body axis and the wing midpoint r_mid = (r_r + r_l) / 2 (Figure 5b). Its normal
// n_actual = axis x (r_mid - r_t), taken on the side of n_zero (n_actual . n_zero > 0) so phi never
// jumps by pi; phi is the signed angle from n_zero to n_actual about the body axis. NaN when the
// midpoint lies on the body axis line (the plane is undefined) or any input is NaN.
double roll_angle(const Eigen::Vector3d& axis, const Eigen::Vector3d& n_zero, const Eigen::Vector3d& r_t,
                  const Eigen::Vector3d& r_r, const Eigen::Vector3d& r_l);

// n_actual from n_zero (Eq. 4, read as a rotation of n_zero by phi about the body axis).
Eigen::Vector3d actual_normal(const Eigen::Vector3d& axis, const Eigen::Vector3d& n_zero, double phi_rad);

// Mirror image of `p` through the plane through `r_t` with unit normal `n` (Eq. 2-3).
Eigen::Vector3d mirror_point(const Eigen::Vector3d& p, const Eigen::Vector3d& r_t, const Eigen::Vector3d& n);

// The `paper` method. Order: (1) thorax gaps by spline; (2) phi measured on frames where thorax and
// both wings were measured, not-a-knot spline of phi(frame) across the gaps, held at its nearest
// measured value before the first / after the last of them; (3) every frame with one wing measured
// and the other missing gets the mirror (FillMethod::symmetry), also beyond the missing wing's
// last measured frame (that is not extrapolation); (4) what is still missing of the wings (both
// missing, or no thorax there) by spline through the wing's known samples; other markers by spline.
// Fails (bad_data) when the thorax or a wing is missing in every frame.
Expected<FillReport> paper_fill(Capture& capture, const FillOptions& options);

}  // namespace papilio::fill
