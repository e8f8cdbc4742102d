#pragma once
// File-level orchestration of `papilio tune`: read the flights (cut to their complete stretches),
// take cross-validation groups from a file or leave one flight out, evaluate and search.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <papilio/core/expected.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/tune/tune_report.hpp>
#include <papilio/tune/tuner.hpp>

namespace papilio::pipeline {

struct TuneRun {
  tune::TuneResult result;
  tune::TuneContext context;
};

// What `papilio tune` (and Python's papilio.tune) is asked, as plain values.
struct TuneSettings {
  std::string search = "grid";        // "grid" or "ga" (the paper's genetic algorithm)
  std::string protocol = "random30";  // tune::protocol_from_string
  std::string method = "paper";       // fill method whose step m is tuned with n, k
  std::size_t n_seeds = 5;            // seeds first_seed, first_seed + 1, ...
  std::uint64_t first_seed = 1;
  std::size_t n_threads = 0;          // 0 = all cores
};
// Fails (usage) on an unknown protocol or search, or as TuneOptions::validate.
Expected<tune::TuneOptions> make_tune_options(const TuneSettings& settings);

// complete_flights (pipeline/bench_fill.hpp), cross-validation groups from `groups_file` or
// leave one flight out, then tune::tune. Fails as tune_files does.
Expected<TuneRun> tune_flights(std::vector<tune::TruthFlight> flights,
                               const std::optional<std::filesystem::path>& groups_file,
                               const tune::TuneOptions& options, std::vector<std::string>& warnings);

// Fails as load_truth_flights, tune::parse_groups / assign_groups (naming the groups file) and
// tune::tune do. `elapsed_s` covers reading, evaluation and search.
Expected<TuneRun> tune_files(const std::vector<std::filesystem::path>& paths, const io::ReadOptions& read,
                             const std::optional<std::filesystem::path>& groups_file,
                             const tune::TuneOptions& options, std::vector<std::string>& warnings);

}  // namespace papilio::pipeline
