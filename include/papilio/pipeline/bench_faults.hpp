#pragma once
// `papilio bench-fill --protocol faults` (docs/benchmark.md, "Faults"): on complete flights, gaps as
// random30 on both wings, then seeded tracker faults (synth/faults.hpp: swaps from a clap, spikes,
// fragments); the clean stage and the fill repair them, and the result is scored against the
// truth and against the same gaps without faults.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <papilio/clean/clean.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/fill/options.hpp>
#include <papilio/synth/faults.hpp>
#include <papilio/tune/grid.hpp>

namespace papilio::pipeline {

struct FaultBenchOptions {
  std::vector<std::uint64_t> seeds;  // one gap layout and fault draw per seed and flight
  synth::FaultOptions faults;        // per flight; its seed is set per run
  clean::CleanOptions clean;
  fill::FillOptions fill;            // default: papilio's fill
  std::size_t n_threads = 0;         // 0 = all cores
  FaultBenchOptions();               // seeds 1-20; 2 swaps, spikes 1% of wing / 0.3% of thorax samples, 2 fragments
  Status validate() const;
};

// Counts and sums of one or more runs; runs pool by adding.
struct FaultScore {
  std::size_t runs = 0;
  // Swaps: injected frames with both wings seen, how many came back right; frames relabelled
  // that were not swapped.
  std::size_t swap_frames = 0, swap_restored = 0, swap_false_frames = 0;
  // Spikes: injected samples, how many the stage rejected; every sample it rejected, how many
  // of those were injected.
  std::size_t spike_samples = 0, spike_detected = 0, rejected = 0, rejected_injected = 0;
  // Fragments: injected samples; placed back on their marker; placed on another marker.
  std::size_t fragment_samples = 0, fragment_right = 0, fragment_wrong = 0;
  // Wing error against the truth over the gaps and the faulty samples (mm sums), with faults
  // (clean + fill) and without (the same gaps, fill alone).
  double error_faults_sum_mm = 0.0, error_reference_sum_mm = 0.0;
  std::size_t error_samples = 0;
  // The same over the wing samples that were measured and not faulty.
  double untouched_faults_sum_mm = 0.0, untouched_reference_sum_mm = 0.0;
  std::size_t untouched_samples = 0;
  double clean_s = 0.0;  // wall time of the clean stage

  FaultScore& operator+=(const FaultScore& o);
  double swap_restored_share() const;
  double spike_recall() const;
  double spike_precision() const;
  double fragment_right_share() const;
  double error_faults_mm() const;
  double error_reference_mm() const;
  double untouched_faults_mm() const;
  double untouched_reference_mm() const;
};

struct FaultBenchResult {
  std::vector<std::string> flights;
  std::vector<std::uint64_t> seeds;
  std::vector<std::vector<FaultScore>> scores;  // [flight][seed]
  std::string description;
  FaultScore flight_total(std::size_t flight) const;
  FaultScore total() const;
};

// Runs every flight x seed (in parallel). Flights must be complete; fails (bad_data) naming the
// flight otherwise, or when the fill fails.
Expected<FaultBenchResult> run_fault_bench(const std::vector<tune::TruthFlight>& flights,
                                           const FaultBenchOptions& options);

// The readable table: pooled, then per flight; the targets beside the pooled figures.
std::string format_fault_bench(const FaultBenchResult& result);
// {"protocol": "faults", "seeds", "description", "pooled": {...}, "flights": {NAME: {...}},
//  "seed_spread": {...}}; every score with its counts and shares.
nlohmann::json fault_bench_json(const FaultBenchResult& result);

}  // namespace papilio::pipeline
