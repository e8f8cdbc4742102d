#pragma once
// The fill benchmark of the paper's Section 5.1 on complete flights: wipe samples out by a seeded
// gap protocol, refill them with each fill method, and score against the truth (Eq. 5-6).
// Mirrored and non-mirrored flights (fill/mirror_check.hpp) are summarised separately.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <papilio/core/expected.hpp>
#include <papilio/fill/mirror_check.hpp>
#include <papilio/fill/options.hpp>
#include <papilio/smooth/savgol.hpp>
#include <papilio/tune/fill_errors.hpp>
#include <papilio/tune/grid.hpp>
#include <papilio/tune/metrics.hpp>
#include <papilio/tune/protocol.hpp>

namespace papilio::tune {

struct BenchOptions {
  Protocol protocol = Protocol::random30;
  std::vector<std::uint64_t> seeds{1, 2, 3, 4, 5};
  std::vector<std::string> methods;   // fill method names; empty = every registered method
  fill::FillOptions fill;             // step m etc.; `method` is set per run
  // The `paper` method is the paper's whole Section 4: its fill, then Savitzky-Golay smoothing of
  // every marker with these parameters (m = 8, n = 19, k = 13 by default). Other methods are
  // scored as filled, as the paper's comparison does.
  smooth::SavgolOptions paper_smoothing{19, 13};
  bool smooth_paper = true;
  fill::MirrorOptions mirror;
  std::size_t n_threads = 0;          // 0 = all cores
  // Fails (usage): no seed, unknown method (listing the known ones), bad fill or SG options.
  Status validate() const;
};

struct BenchFlightInfo {
  std::string name;
  std::size_t n_frames = 0;
  bool is_mirrored = false;
  double mirrored_share = 0.0;  // share of frames that are exact mirrors
  int mirror_step_m = 0;        // the m the mirror matches most (0 = none)
  double period_frames = k_nan;  // wingbeat of the truth (fill::flap_period_frames), NaN if none
};

struct MethodScores {
  std::string name;
  std::vector<std::vector<FlightScore>> scores;  // [flight][seed]
  std::vector<std::vector<CaseErrors>> errors;   // [flight][seed]: per removed sample and filled run
};

struct BenchResult {
  Protocol protocol = Protocol::random30;
  std::vector<std::uint64_t> seeds;
  std::vector<BenchFlightInfo> flights;
  std::vector<MethodScores> methods;
  std::string description;  // what was run: protocol, smoothing, XGBoost features
};

// Runs every method on every flight and seed. Flights must be complete (thorax and both wings in
// every frame); fails (bad_data) naming the flight otherwise, or when a fill fails.
Expected<BenchResult> run_bench(const std::vector<TruthFlight>& flights, const BenchOptions& options);

// Pooled over `flights` (indices) and all seeds, frame-weighted; spreads are the sample standard
// deviations over seeds of the per-seed pooled values (0 with one seed).
struct BenchSummary {
  FlightScore pooled;
  double gap_error_sd_mm = 0.0;
  double eps_sd_mm = 0.0;
  std::size_t n_flights = 0;
};
BenchSummary summarize(const MethodScores& method, const std::vector<std::size_t>& flights);

// Indices of the mirrored / non-mirrored / all flights.
std::vector<std::size_t> flight_subset(const BenchResult& result, int mirrored);  // 1, 0, or -1 = all

// The per-sample records of `method` on `flights` (indices), every seed: the input of the figures
// of fill_errors.hpp.
std::vector<const CaseErrors*> case_records(const MethodScores& method, const std::vector<std::size_t>& flights);

// The field's figures (fill_errors.hpp) of every method, left wing: distribution by subset,
// by gap length in frames and in wingbeats, edge jumps, the estimate's calibration by subset, and
// per flight (mean / median / p95 / max). Appended to format_bench_table.
std::string format_bench_figures(const BenchResult& result);
// The same as JSON, per method: {"distribution": {SUBSET: {...}}, "by_gap_frames": [...],
// "by_gap_wingbeats": [...], "edges": {...}, "calibration": {SUBSET: {...}}, "flights": {FILE: {...}}}.
nlohmann::json bench_figures_json(const MethodScores& method, const BenchResult& result);

// The readable table (per method: pooled, mirrored, non-mirrored; then per flight).
std::string format_bench_table(const BenchResult& result);
// {"protocol", "seeds", "methods": {NAME: {"gap_error_mm", "gap_error_sd_mm", "eps_mm", "q",
//  "removed_frames", "flights": {FILE: {"gap_error_mm", "eps_mm", "mirrored"}}, "mirrored": {...},
//  "non_mirrored": {...}}}, "flights": [...], "description"}; NaN is written as null.
nlohmann::json bench_to_json(const BenchResult& result);
// One row per method x flight x seed, plus pooled rows (flight "*pooled*", seed "all").
std::string bench_to_csv(const BenchResult& result);

}  // namespace papilio::tune
