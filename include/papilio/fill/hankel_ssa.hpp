#pragma once
// Low-rank completion of a multichannel series by iterative singular-spectrum analysis (SSA):
// Kondrashov & Ghil, "Spatio-temporal filling of missing points in geophysical data sets",
// Nonlinear Processes in Geophysics 13 (2006); Cadzow, "Signal enhancement: a composite property
// mapping algorithm", IEEE Trans. ASSP 36 (1988). docs/algorithms.md, "The Hankel predictor".
//
// The series x (frames x channels) is embedded in its block-Hankel (trajectory) matrix: one column
// per window of `window_frames` consecutive frames (every `column_stride`-th window; the last one
// always ends at the last frame), each column the window's channels stacked. A sum of R harmonics
// gives a matrix of rank <= 2R (plus one for a constant) whatever the window. Each iteration
// replaces that matrix by its best rank-r approximation (a subspace iteration warm-started from
// the previous one, then an exact SVD inside the subspace), averages it back along the
// anti-diagonals into a series, and copies that series into the unknown entries only; the known
// entries never change. Channels are centred on their mean first.
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

namespace papilio::fill {

struct SsaOptions {
  std::size_t window_frames = 50;   // embedding window W (frames), 2 <= W <= frames - 1
  std::size_t rank = 8;             // r >= 1 (at most the matrix's smaller side)
  std::size_t column_stride = 1;    // 1 = the full trajectory matrix; W = non-overlapping windows
  std::size_t max_iterations = 50;   // outer iterations (subspace, then the unknowns)
  std::size_t solver_steps = 50;     // conjugate-gradient steps per outer iteration
  int power_steps = 1;               // subspace steps per outer iteration (the first takes 4)
  double tolerance = 1e-6;          // stop when the largest change of an unknown entry is below
                                    // tolerance x the series' RMS (about its channel means)
  std::uint64_t seed = 1;           // the subspace iteration's random start
};

struct SsaResult {
  Eigen::MatrixXd series;           // frames x channels: the known entries as given, the rest completed
  std::size_t iterations = 0;
  bool converged = false;
};

using SsaMask = Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic>;

// Completes `start` (frames x channels, finite everywhere: the unknown entries hold the starting
// guess) where known(f, c) is false. Needs frames > window_frames >= 2 and rank >= 1; otherwise
// (or when nothing is unknown) returns `start` unchanged with converged = false / true.
SsaResult ssa_complete(const Eigen::MatrixXd& start, const SsaMask& known, const SsaOptions& options);

}  // namespace papilio::fill
