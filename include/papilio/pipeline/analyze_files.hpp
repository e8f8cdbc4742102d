#pragma once
// What `papilio analyze` runs: read each capture (io), measure it (analyze), and write the
// requested outputs. The definitions of every number are in docs/kinematics.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <papilio/analyze/flight_metrics.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/capture_io.hpp>

namespace papilio::pipeline {

struct AnalyzeFilesOptions {
  io::ReadOptions read;
  analyze::AnalyzeOptions analyze;
  std::optional<std::filesystem::path> json_path;   // "-" = stdout
  std::optional<std::filesystem::path> csv_path;    // "-" = stdout
  std::optional<std::filesystem::path> series_dir;  // per-flight series and spectra CSVs
  Status validate() const;  // read and analyze options; json and csv not both stdout
};

struct AnalyzeFilesResult {
  std::vector<analyze::FlightAnalysis> flights;  // in input order
  std::string table;                             // analyze::format_table2 of the set
  std::vector<std::filesystem::path> written;    // every output file written (not stdout)
};

// Reads and analyses every input, then writes JSON / CSV / series when asked. An output never
// overwrites an input. Fails on the first input that cannot be read or analysed (its message
// names the file; nothing is written then), or on an output that cannot be written.
Expected<AnalyzeFilesResult> analyze_files(const std::vector<std::filesystem::path>& inputs,
                                           const AnalyzeFilesOptions& options);

}  // namespace papilio::pipeline
