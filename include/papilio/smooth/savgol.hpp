#pragma once
// Savitzky-Golay smoothing (paper Section 4.2): each sample is replaced by the value at its frame of
// the least-squares polynomial of order k fitted over a centred window of n frames. Edges as scipy's
// savgol_filter(mode='interp'): the first and last n/2 samples take the values of the polynomial
// fitted to the first / last whole window. Weights are computed once per (n, k); applying them is a
// tight loop over the samples.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::smooth {

// Window n and order k; the paper's optimum is n = 19, k = 13 (Section 4.3).
struct SavgolOptions {
  std::size_t window_frames = 19;  // n: odd, >= 1 (CLI --sg-window)
  std::size_t order = 13;          // k: < n and <= k_max_order (CLI --sg-order)
  // Fails (usage) naming the CLI option: even or zero window, order >= window, order too high.
  Status validate() const;
};

// Highest supported order: beyond it the polynomial fit is too ill-conditioned to be useful.
inline constexpr std::size_t k_savgol_max_order = 20;

// Precomputed weights for one (n, k).
class SavgolFilter {
 public:
  // Precondition: options.validate() succeeded.
  explicit SavgolFilter(const SavgolOptions& options);

  std::size_t window_frames() const { return m_window; }
  // The n interior weights (symmetric, summing to 1); output i = sum_j kernel[j] * in[i - n/2 + j].
  std::span<const double> kernel() const { return m_kernel; }

  // Smooths `in` into `out` (same size, not overlapping). Precondition: in.size() >= window_frames()
  // and every sample finite (NaN would spread over a window).
  void apply(std::span<const double> in, std::span<double> out) const;
  // apply() with `run` as both input and output, through a buffer of a few thousand samples
  // (`scratch`, resized as needed) instead of a copy of the run: no run-length allocation.
  void apply_in_place(std::span<double> run, std::vector<double>& scratch) const;
  // The one output sample `frame` of apply(run, ...), in O(n): for scoring a few frames (the tuner)
  // without smoothing the whole run. Same preconditions; frame < run.size().
  double value_at(std::span<const double> run, std::size_t frame) const;

 private:
  // The first and last n/2 outputs of `out` from the first (`head`) and last (`tail`) n inputs.
  void apply_edges(std::span<const double> head, std::span<const double> tail, std::span<double> out) const;

  std::size_t m_window = 1;
  std::vector<double> m_kernel;  // n weights
  std::vector<double> m_edge;    // (n/2) x n: row r gives output r from the first window
};

// A run of finite samples [first_frame, first_frame + n_frames) too short for the window.
struct ShortRun {
  std::size_t first_frame = 0;
  std::size_t n_frames = 0;
};

// Smooths every maximal run of finite samples of `series` in place, each on its own (NaN stays
// NaN, no window reaches across a gap). Runs shorter than the window are left unchanged and
// returned.
std::vector<ShortRun> smooth_series(std::span<double> series, const SavgolFilter& filter);

// Smooths every coordinate of every marker of `capture` (the fill record is kept). Fails
// (bad_data) when the window is longer than the whole capture, suggesting --sg-window; validates
// `options` (usage). Runs left unsmoothed are described in `notes` ("marker 'lwing': frames
// 10-14 (5 frames) shorter than the 19-frame window, left unsmoothed").
Status smooth_capture(Capture& capture, const SavgolOptions& options, std::vector<std::string>& notes);

}  // namespace papilio::smooth
