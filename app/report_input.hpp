#pragma once
// The capture the report, export and plot commands draw: IN as read, or (with --process) IN
// filled and smoothed with the paper's defaults, IN then being the raw capture; --raw RAW names
// the capture before the fill explicitly (pipeline/report_input.hpp does the work).
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include <papilio/pipeline/report_input.hpp>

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

// pipeline::load_report_captures with the parsed options; prints the warnings.
Expected<pipeline::ReportCaptures> load_report_input(const ReportInput& options);

}  // namespace papilio::cli
