#pragma once
// A denoised view of a noisy capture for papilio's fill (docs/algorithms.md, "Denoised view").
// Every predictor reads the samples at a gap's edges: the spline its value and slope there, the
// mirror its residual there. On a raw capture (0.05-0.5 mm of noise per coordinate at 500 Hz) one
// noisy edge sample tilts the whole interpolation: with papilio synth's 0.3 mm the fill's `phase`
// error on strong synthetic flights was 2.62 mm, 0.93 x the spline's, of which the noise-free
// flights show half. The view replaces the measured samples of the thorax and both wings by a
// Savitzky-Golay fit of their own measured run (order 4 over about 0.3 wingbeat); the fill's
// predictions and cross-check read the view, its output keeps every measured sample as measured.
// It is used only above a noise bound (below): the processed shared flights are worse with it.
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <papilio/core/capture.hpp>

namespace papilio::fill {

// Above this noise (mm, any of thorax and wings; marker_noise_mm) the fill reads the view. The
// view helps papilio synth's flights from 0.05 mm (strong asymmetry, `phase`, 20 flights: 0.05 /
// 0.1 / 0.2 / 0.5 mm: 1.48 / 1.61 / 1.93 / 3.19 -> 1.38 / 1.42 / 1.46 / 2.05 mm) but not the
// processed shared flights, whose wings read 0.02-0.12 mm (0.24 mm flight 6 whole) and whose
// mirrored left wings copy that roughness exactly: the view, taken where the one-wing cross-check
// preferred it above 0.05 mm, made their random30 worse (pooled 2.84 -> 3.10 mm). The cross-check
// cannot decide it: its windows' neighbours are smoothed with the hidden samples themselves, which
// the real gap's are not. The bound sits above every shared flight as bench-fill cuts them.
inline constexpr double k_denoise_min_noise_mm = 0.15;
// Savitzky-Golay order of the view: order 4 kept a 10 Hz wingbeat's edges at 0.3 wingbeat where
// order 3 needed 0.2 (synthetic strong, 0.3 mm: order 3 best 1.78 mm at 11 frames, order 4 1.76
// at 15, both flat within 13-19).
inline constexpr std::size_t k_denoise_order = 4;

// The view's window (odd, frames): 0.3 wingbeat, within [9, 31]; 15 without a period.
std::size_t denoise_window_frames(double period_frames);

// A copy of `capture` whose samples of `markers` that are present (measured or filled) are
// replaced, coordinate by coordinate, by the Savitzky-Golay fit of their run of present samples
// (scipy's mode 'interp' at the run's ends); runs shorter than the window are kept as they are.
// The fill record (measured / filled) is the capture's.
Capture denoised_copy(const Capture& capture, std::span<const std::size_t> markers, std::size_t window_frames);

// The hold-out test that decides whether a noisy capture's fill reads the view: windows of
// k_hold_out_window_frames measured frames of each wing (every k_hold_out_stride_frames, the wings
// staggered) are hidden in the capture's first k_hold_out_max_frames frames, that slice is filled
// without and with the view (the view made after hiding, so its edges see only what a real gap's
// do), in k_hold_out_rounds rounds of shifted windows, and the view is taken when its mean square
// error over all hidden samples is below k_denoise_min_gain x the other's (at least
// k_hold_out_min_samples samples).
inline constexpr std::size_t k_hold_out_window_frames = 15;
inline constexpr std::size_t k_hold_out_stride_frames = 60;
inline constexpr std::size_t k_hold_out_max_frames = 5000;
inline constexpr std::size_t k_hold_out_min_samples = 30;
inline constexpr std::size_t k_hold_out_rounds = 3;
inline constexpr double k_denoise_min_gain = 1.0;

// A slice of a capture with measured windows hidden: which samples were hidden, and their values.
struct HoldOut {
  Capture hidden;
  std::vector<std::pair<std::size_t, std::size_t>> samples;  // (frame, marker) in the slice
  std::vector<Eigen::Vector3d> truth_mm;                     // the measured sample of each
};
// The slice and windows above, in round 0 .. k_hold_out_rounds - 1 (each round's windows start
// stride / rounds frames later); `samples` empty when no window could be hidden.
HoldOut hold_out_windows(const Capture& capture, const WingSet& ws, std::size_t round);
// Mean square errors (mm^2) of two fills of hold_out.hidden over the hidden samples both filled.
struct HoldOutScore {
  double a_mm2 = 0.0, b_mm2 = 0.0;
  std::size_t count = 0;
};
HoldOutScore score_hold_out(const Capture& a, const Capture& b, const HoldOut& hold_out);

// What the fill decided, for its metadata and note.
struct DenoiseChoice {
  bool considered = false;  // some marker noisier than k_denoise_min_noise_mm
  bool used = false;
  std::size_t window_frames = 0;
  std::array<double, 3> noise_mm{k_nan, k_nan, k_nan};  // thorax, right, left (marker_noise_mm)
  double as_is_rms_mm = k_nan, view_rms_mm = k_nan;     // the hold-out test's
  std::size_t n_samples = 0;
};

// The noise of the capture's thorax and wings; `considered` when one is above the bound.
DenoiseChoice denoise_noise(const Capture& capture, const WingSet& ws);

}  // namespace papilio::fill
