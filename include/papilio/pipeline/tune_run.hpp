#pragma once
// File-level orchestration of `papilio tune`: read the flights (cut to their complete stretches),
// take cross-validation groups from a file or leave one flight out, evaluate and search.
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

// Fails as load_truth_flights, tune::parse_groups / assign_groups (naming the groups file) and
// tune::tune do. `elapsed_s` covers reading, evaluation and search.
Expected<TuneRun> tune_files(const std::vector<std::filesystem::path>& paths, const io::ReadOptions& read,
                             const std::optional<std::filesystem::path>& groups_file,
                             const tune::TuneOptions& options, std::vector<std::string>& warnings);

}  // namespace papilio::pipeline
