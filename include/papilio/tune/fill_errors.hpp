#pragma once
// Per-sample records of a fill benchmark case and the field's figures computed from them
// (docs/benchmark.md, "Metrics"): the error distribution (mean, median, p95, max), the error by gap
// length in frames and in wingbeats, the jump at the edges of every filled run, and how well the
// method's estimated error covers the true one. Independent of the gap protocol: any protocol
// that yields a GapMask (random30 ... both-wings-long, or a fault injection) reuses them.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/tune/protocol.hpp>

namespace papilio::tune {

// One removed sample of a wing.
struct RemovedSample {
  float error_mm = 0;                 // |truth - estimate| (NaN when the method left it missing)
  float estimate_mm = k_nan;          // the method's estimated error (Capture::error_mm), NaN if none
  std::uint32_t gap_frames = 0;       // length of the removed run it lies in
  float gap_wingbeats = k_nan;        // the same in wingbeats of the flight (NaN without a period)
  bool is_left = true;                // left wing (the headline figures), else right
};

// The jump at one edge of a filled run: the second difference across the edge,
// |p(e) - 2 p(e -+ 1) + p(e -+ 2)| with e the run's first (last) frame and e -+ 1, e -+ 2 outside it,
// for the estimate and for the truth at the same frames (smooth motion has a small one).
struct EdgeJump {
  float jump_mm = 0;
  float truth_mm = 0;
  bool is_left = true;
};

struct CaseErrors {
  std::vector<RemovedSample> samples;
  std::vector<EdgeJump> edges;
};

// The records of one filled case against its truth (same frames and markers); `period_frames` is
// the flight's wingbeat (NaN: no wingbeat figures).
CaseErrors case_errors(const Capture& truth, const Capture& estimate, const WingSet& wings, const GapMask& mask,
                       double period_frames);

// The distribution of a set of errors (mm); NaN entries (samples left missing) are counted apart.
struct ErrorStats {
  std::size_t n = 0, n_missing = 0;
  double mean_mm = k_nan, median_mm = k_nan, p95_mm = k_nan, max_mm = k_nan;
};
ErrorStats error_stats(std::vector<double> errors_mm);

// Gap-length bins: frames <= 10, 11-25, 26-50, 51-100, > 100; wingbeats <= 0.25, 0.25-0.5,
// 0.5-1, 1-2, > 2 (upper bounds inclusive).
inline constexpr std::size_t k_n_length_bins = 5;
std::array<std::string_view, k_n_length_bins> frame_bin_names();
std::array<std::string_view, k_n_length_bins> wingbeat_bin_names();
std::size_t frame_bin(std::uint32_t gap_frames);
std::size_t wingbeat_bin(float gap_wingbeats);  // k_n_length_bins for NaN

// Which samples a figure reads.
enum class WingFilter : std::uint8_t { left, right, both };
bool selected(bool is_left, WingFilter filter);

// Error distribution of the selected samples, overall and per gap-length bin.
ErrorStats sample_stats(std::span<const CaseErrors* const> cases, WingFilter filter);
std::array<ErrorStats, k_n_length_bins> stats_by_frames(std::span<const CaseErrors* const> cases, WingFilter filter);
std::array<ErrorStats, k_n_length_bins> stats_by_wingbeats(std::span<const CaseErrors* const> cases,
                                                          WingFilter filter);

struct EdgeStats {
  std::size_t n = 0;
  double mean_mm = k_nan, max_mm = k_nan;              // the estimate's jumps
  double truth_mean_mm = k_nan, truth_max_mm = k_nan;  // the truth's at the same edges
};
EdgeStats edge_stats(std::span<const CaseErrors* const> cases, WingFilter filter);

// How the estimated error covers the true one, over the selected samples that have an estimate:
// coverage = share with error < estimate; the same within each third of the samples sorted by
// estimate; Spearman rank correlation of estimate and error. NaN when none has an estimate.
struct CalibrationStats {
  std::size_t n = 0;
  double coverage = k_nan;
  std::array<double, 3> coverage_by_third{k_nan, k_nan, k_nan};
  double spearman = k_nan;
};
CalibrationStats calibration_stats(std::span<const CaseErrors* const> cases, WingFilter filter);

// Spearman rank correlation of two equally long series (ties share their mean rank); NaN for
// fewer than 3 pairs or a constant series.
double spearman(std::span<const double> a, std::span<const double> b);

}  // namespace papilio::tune
