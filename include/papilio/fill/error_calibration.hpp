#pragma once
// The estimated error of papilio's fill, calibrated from the capture's own cross-check
// (docs/algorithms.md, "Error estimate"). Every filled gap's cross-check hides measured windows of
// its length beside it (gap_select.hpp) and predicts them as the gap is filled; their errors are
// the capture's own evidence. The estimate of a filled sample at distance d (frames) from the
// nearest measured sample, in a gap of L frames whose windows' RMS error is rho, is
//     e = exp(c) * rho * ((d + 1) / (L + 1))^beta,
// with (c, beta) the 68% quantile regression of log(error / rho_other) on log((d + 1) / (L + 1))
// over every hidden sample of the capture, rho_other the RMS of the same gap's other windows (so
// the fit sees rho as a real gap does: from windows that are not the predicted one). About 68% of
// true errors should then lie below the estimate, as they do on the capture's own windows.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <papilio/fill/gap_select.hpp>

namespace papilio::fill {

// One hidden sample of a gap's cross-check: its window, distance (frames) to the nearest sample
// the prediction could use, and the fill's error there (mm).
struct CalibrationSample {
  std::uint8_t window = 0;
  std::uint16_t distance_frames = 0;
  float error_mm = 0;
};

// A gap's cross-check errors: per window the sum of squared errors and the count, and (possibly
// only for some gaps of a long capture) the samples themselves.
struct GapCalibration {
  std::array<double, k_n_windows> squared_mm2{};
  std::array<std::uint32_t, k_n_windows> count{};
  std::vector<CalibrationSample> samples;
  // RMS over every window (mm), or over every window but `except`; NaN with fewer than 5 samples.
  double rms_mm() const;
  double rms_without_mm(std::uint8_t except) const;
};

// The errors of the hidden samples of gap [first, last] of context.wing (their predictions
// against the measured samples); `keep_samples` false keeps the window sums only.
GapCalibration gap_calibration(const WingContext& context, std::size_t first, std::size_t last,
                               const std::vector<HiddenSample>& hidden, bool keep_samples);

// The fitted model; `fitted` false (fewer than 20 samples with a reference RMS) leaves the caller
// to its fallback.
struct ErrorModel {
  double log_scale = 0.0;
  double rho_exponent = 1.0;
  double shape_exponent = 0.0;
  std::size_t n_samples = 0;
  bool fitted = false;
};
ErrorModel fit_error_model(const std::vector<const GapCalibration*>& gaps, const std::vector<std::size_t>& lengths);

// The estimate (mm) of a sample at distance `distance_frames` from the nearest measured sample in a
// gap of `length_frames` frames whose windows' RMS is `rho_mm` (floored at 0.01 mm).
double calibrated_error_mm(const ErrorModel& model, double rho_mm, double distance_frames, double length_frames);

}  // namespace papilio::fill
