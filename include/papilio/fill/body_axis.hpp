#pragma once
// The model fill's body axis: the paper's r_t(i+m) - r_t(i) (Eq. 1, symmetric.hpp's body_axes)
// where the thorax is smooth, a least-squares fit of the thorax over a longer window where its
// noise would tilt that axis. The axis orients every mirror and the flap coordinates, so a heading
// error of theta moves a wing ~50 mm from the thorax by 50 theta: at the 0.3 mm noise of raw
// 500 Hz captures (papilio synth's default), r_t(i+8) - r_t(i) wobbles by ~1.3 deg and the fill's
// `phase` error on strong synthetic flights is 1.24 x the spline's (docs/algorithms.md, "Body axis").
// The shared flights' thorax is 10-100 x smoother (0.002-0.04 mm), and there the paper's axis is
// best (a 25-frame fit costs 2.84 -> 4.72 mm under random30): the choice follows the capture's noise.
#include <cstddef>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include <papilio/core/capture.hpp>

namespace papilio::fill {

// Heading noise (rad) the paper's axis may carry before the fit replaces it; chosen on noisy
// synthetic flights (25-frame fit at 0.3 mm, 500 Hz) with every shared flight below it.
inline constexpr double k_max_heading_noise_rad = 0.25 * std::numbers::pi / 180.0;

// A marker's measurement noise (mm, standard deviation per coordinate): from the k-th differences
// (k = difference_order, 1-8; default 3) of k + 1 consecutive measured frames,
// sqrt(median(d_k^2) / (C(2k, k) * 0.4549)) over every coordinate (C(6, 3) = 20: a smooth flight's
// third difference at 500 Hz is ~0.002 x its undulation, far below; a 10 Hz wing's reads as
// 0.01-0.02 mm; 0.4549 is the median of chi-square with 1 degree of freedom, so the estimate
// resists spikes). White noise reads the same at every k; a rough but correlated path reads less
// at higher k (denoise.hpp). A capture longer than 50,000 frames reads every n-th frame's
// difference, about 50,000 of them. NaN when fewer than 10 such runs exist.
double marker_noise_mm(const Capture& capture, std::size_t marker, int difference_order = 3);

// Median thorax speed (mm per frame) over consecutive measured frames; NaN when there are none.
double thorax_speed_mm_per_frame(const Capture& capture, std::size_t thorax);

// How the axis is computed: halfwidth 0 is the paper's; h > 0 is m x the least-squares slope of the
// thorax over the 2h + 1 frames centred at i + m/2 (the paper's axis spans i..i+m).
struct AxisFit {
  double noise_mm = k_nan;                   // marker_noise_mm of the thorax
  double speed_mm_per_frame = k_nan;         // thorax_speed_mm_per_frame
  double paper_heading_noise_rad = k_nan;    // sqrt(2) noise / (m speed), the paper's axis
  std::size_t halfwidth_frames = 0;          // 0: the paper's axis
};

// The smallest window whose slope noise, noise * sqrt(12 / (N (N^2 - 1))) / speed with N = 2h + 1,
// is at most k_max_heading_noise_rad, when the paper's axis carries more; at most
// max(m + 1, period / 2) frames wide (so a 100 Hz capture is not averaged over its wingbeat; an
// unknown period allows 25 frames). Halfwidth 0 when the noise or speed is unknown.
AxisFit choose_axis_fit(const Capture& capture, std::size_t thorax, std::size_t step_m, double period_frames);

// The axis at every frame, as body_axes for halfwidth 0 (bit-identical); for h > 0 the fit reads
// the finite thorax samples in the window (clipped at the capture's ends, its centre at most the
// last frame), NaN where the thorax is missing or fewer than 3 samples are finite. Exact for a thorax path quadratic in time where the
// window is whole (the slope of a symmetric least-squares line fit is the derivative at its centre).
std::vector<Eigen::Vector3d> fitted_body_axes(const Capture& capture, std::size_t thorax, std::size_t step_m,
                                              std::size_t halfwidth_frames);

}  // namespace papilio::fill
