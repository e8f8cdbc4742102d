#pragma once
// A denoised view of a noisy capture for papilio's fill (docs/algorithms.md, "Denoised view").
// Every predictor reads the samples at a gap's edges: the spline their value and slope there, the
// mirror its residual there. On a raw capture (0.05-0.5 mm of noise per coordinate at 500 Hz) one
// noisy edge sample tilts the whole interpolation: with papilio synth's 0.3 mm the fill's `phase`
// error on strong synthetic flights was 2.62 mm, 0.93 x the spline's. The view replaces the
// present samples of the thorax and both wings by a Savitzky-Golay fit of their own run (order 4
// over about 0.3 wingbeat). The one-wing gaps' predictions read the view; their cross-check (the
// weights and the error estimate) reads the capture as measured, since in the view the samples
// beside a hidden window are smoothed with the hidden samples themselves, which a real gap's
// edges are not. The output keeps every measured sample as measured.
#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include <papilio/core/capture.hpp>

namespace papilio::fill {

// The view is read when the thorax or a wing carries white noise above this (mm; marker_noise_mm
// of third differences) -- white: its fifth differences read at least k_denoise_min_whiteness of
// it. The view helps papilio synth's flights at every noise measured (strong asymmetry, `phase`,
// 20 flights, the view on every flight: 0.05 / 0.1 / 0.2 / 0.5 mm: 1.48 / 1.61 / 1.93 / 3.19 ->
// 1.38 / 1.42 / 1.46 / 2.05 mm), but the processed shared flights, whose wings read 0.02-0.12 mm
// and whose mirrored left wings copy that roughness exactly, are worse with it (given to every
// flight above 0.05 mm: random30 pooled 2.84 -> 3.10 mm): the bound sits above them. Flight 6's
// left wing reads 0.26 mm but is not white (fifth differences 0.16 mm, 0.63 of it; synthetic
// noise 0.95-1.06): there the view cost random30 8.58 -> 10.21 mm and phase 6.09 -> 7.21 mm.
inline constexpr double k_denoise_min_noise_mm = 0.15;
inline constexpr double k_denoise_min_whiteness = 0.8;
// Savitzky-Golay order of the view: order 4 kept a 10 Hz wingbeat's edges at 0.3 wingbeat where
// order 3 needed 0.2 (synthetic strong, 0.3 mm: order 3 best 1.78 mm at 11 frames, order 4 1.76
// at 15, both flat within 13-19).
inline constexpr std::size_t k_denoise_order = 4;

// No view where the wingbeat is shorter than this (frames): its shortest window (9 frames) would
// span more than 0.3 wingbeat and flatten the stroke, as a doubled period's 31 frames did at 500 Hz.
// Measured (strong, 0.3 mm, `phase`, 20 flights, seeds 381-400): at 100 Hz (10 frames a wingbeat)
// the view took the fill 3.91 -> 5.18 mm, at 200 Hz 3.28 -> 3.49 (the spline 9.54 and 5.44).
inline constexpr double k_denoise_min_period_frames = 30.0;

// The view's window (odd, frames): 0.3 wingbeat, within [9, 31]; 15 without a period.
std::size_t denoise_window_frames(double period_frames);

// A copy of `capture` whose samples of `markers` that are present (measured or filled) are
// replaced, coordinate by coordinate, by the Savitzky-Golay fit of their run of present samples
// (scipy's mode 'interp' at the run's ends); runs shorter than the window are kept as they are.
// The fill record (measured / filled) and error estimates are the capture's.
Capture denoised_copy(const Capture& capture, std::span<const std::size_t> markers, std::size_t window_frames);

// What the fill decided, for its metadata and note.
struct DenoiseChoice {
  bool noisy = false;           // the bound above is passed (white noise)
  bool short_wingbeat = false;  // the period is below k_denoise_min_period_frames
  bool used = false;
  double period_frames = k_nan;
  std::size_t window_frames = 0;
  std::array<double, 3> noise_mm{k_nan, k_nan, k_nan};   // thorax, right, left: marker_noise_mm (3rd differences)
  std::array<double, 3> whiteness{k_nan, k_nan, k_nan};  // 5th-difference noise / 3rd-difference noise
};

// The view of `capture` (thorax filled) when `force` says so, or (nullopt) when one of its thorax
// and wings carries white noise above the bound, the wingbeat (if known) is long enough and
// `allowed`; else nothing. `choice` says which and why. (The fill disallows it in its cost
// regime, run_plan.hpp.)
std::optional<Capture> denoised_view(const Capture& capture, const WingSet& ws, double period_frames,
                                     std::optional<bool> force, bool allowed, DenoiseChoice& choice);

}  // namespace papilio::fill
