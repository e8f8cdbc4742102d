#pragma once
// The capture that `papilio report`, `export` and `plot` (and Python's papilio.report / export)
// draw: the input as it is, or cleaned, filled and smoothed first (as `papilio process`), the
// input then being the raw capture drawn against it.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/pipeline/process.hpp>

namespace papilio::pipeline {

struct ReportCaptures {
  Capture processed;
  std::optional<Capture> raw;  // the capture before the fill, when known
};

// `input` unchanged, or with `process` pipeline::process(input, process_options) and `raw`
// defaulting to `input`. The processing's notes are appended to `notes`. Fails as
// pipeline::process does.
Expected<ReportCaptures> prepare_report_captures(Capture input, std::optional<Capture> raw, bool process,
                                                 const ProcessOptions& process_options,
                                                 std::vector<std::string>& notes);

// Reads `input` (and `raw_path`) with `read`, then prepare_report_captures. The captures' warnings,
// then the processing's notes, are appended to `warnings`. Fails as io::read_capture does.
Expected<ReportCaptures> load_report_captures(const std::filesystem::path& input,
                                              const std::optional<std::filesystem::path>& raw_path,
                                              const io::ReadOptions& read, bool process,
                                              const ProcessOptions& process_options,
                                              std::vector<std::string>& warnings);

}  // namespace papilio::pipeline
