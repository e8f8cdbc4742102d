#pragma once
// The capture the report, export and plot commands draw: IN as read, or (with --process) IN
// filled and smoothed with the paper's defaults, IN then being the raw capture; --raw RAW names
// the capture before the fill explicitly.
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include <papilio/core/capture.hpp>

#include "clean_options.hpp"
#include "input_options.hpp"

namespace papilio::cli {

struct ReportInput {
  std::string input;
  std::optional<std::string> raw_path;
  bool process = false;
  CleanArgs clean;  // with --process: the clean stage runs first unless --no-clean
  InputOptions input_options;
};

// Adds IN (positional), --process, and the input options; with_raw adds --raw RAW too.
void add_report_input(CLI::App* sub, ReportInput& options, bool with_raw);

struct LoadedCaptures {
  Capture processed;
  std::optional<Capture> raw;  // the capture before the fill, when known
};

// Reads IN (and RAW), runs the fill + smoothing when --process. Prints the captures' warnings.
Expected<LoadedCaptures> load_report_input(const ReportInput& options);

}  // namespace papilio::cli
