#pragma once
// How model_fill cross-checks the runs of a capture (model_fill.cpp), apart so that the
// thresholds can be tested: the cross-check's cost follows the number of runs of missing wing
// samples, and so does what the error model keeps of it.
#include <cstddef>

#include <papilio/core/capture.hpp>
#include <papilio/fill/gap_select.hpp>

namespace papilio::fill {

// How the runs of a capture are cross-checked, and what the fill keeps of each run's cross-check:
// its errors (for the error estimate; the samples themselves for at most about
// k_calibration_runs runs of a capture) and, when the Hankel predictor will run, the hidden samples.
struct RunPlan {
  bool keep_hidden = false;
  std::size_t sample_every = 1;  // keep the calibration samples of every n-th run
  bool many_runs = false;        // more than k_many_runs runs: the cheaper cross-check below
  std::size_t n_windows() const { return many_runs ? 2 : k_n_windows; }
  // Whether the one-wing cross-checks scale the own-wing interpolants (gap_select.hpp).
  bool phase_factor() const { return !many_runs; }
  // Whether a run whose windows cannot be scored skips their predictions
  // (CrossCheckSpec::skip_unscorable): only the Hankel predictor would read their hidden samples.
  bool skip_unscorable() const { return !keep_hidden; }
};
inline constexpr std::size_t k_calibration_runs = 4000;
// Above this many gaps (both wings), each hides only its nearest pair of windows and the one-wing
// gaps leave out the phase factor: a long capture's cross-check then costs half, and its many gaps
// still give the error model plenty of samples (docs/performance.md; the phase factor alone cost a
// 1 M-frame capture 19% of its fill time, 0.45 s).
inline constexpr std::size_t k_many_runs = 1000;

// The plan for capture `c`, from its runs of missing samples of either wing (a run of the left
// wing and one of the right count twice, whether they overlap or not).
RunPlan plan_runs(const Capture& c, const WingSet& ws, bool keep_hidden);

}  // namespace papilio::fill
