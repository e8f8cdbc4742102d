#include <papilio/pipeline/analyze_files.hpp>

#include <set>

#include <fmt/core.h>

#include <papilio/analyze/flight_set.hpp>
#include <papilio/analyze/paper_table2.hpp>
#include <papilio/analyze/series_csv.hpp>
#include <papilio/core/atomic_file.hpp>
#include <papilio/io/roles.hpp>

#include "pipeline/detail/output_names.hpp"

namespace papilio::pipeline {
namespace {

std::vector<analyze::FlightMetrics> metrics_of(const std::vector<analyze::FlightAnalysis>& flights) {
  std::vector<analyze::FlightMetrics> out;
  for (const auto& f : flights) out.push_back(f.metrics);
  return out;
}

Status check_outputs(const std::vector<std::filesystem::path>& inputs, const AnalyzeFilesOptions& o) {
  for (const auto& input : inputs)
    for (const auto* out : {&o.json_path, &o.csv_path})
      if (*out && out->value() != "-") PAPILIO_CHECK(check_not_same_file(input, out->value()));
  return {};
}

Status write_outputs(const std::vector<std::filesystem::path>& inputs, const AnalyzeFilesOptions& o,
                     AnalyzeFilesResult& result) {
  const auto metrics = metrics_of(result.flights);
  if (o.json_path) PAPILIO_CHECK(write_file_atomic(*o.json_path, analyze::flights_json(metrics)));
  if (o.csv_path) PAPILIO_CHECK(write_file_atomic(*o.csv_path, analyze::flights_csv(metrics)));
  for (const auto* out : {&o.json_path, &o.csv_path})
    if (*out && out->value() != "-") result.written.push_back(out->value());
  if (!o.series_dir) return {};
  const auto stems = detail::unique_stems(inputs);
  for (std::size_t f = 0; f < result.flights.size(); ++f) {
    PAPILIO_TRY(auto paths, analyze::write_series(result.flights[f], *o.series_dir, stems[f]));
    result.written.insert(result.written.end(), paths.begin(), paths.end());
  }
  return {};
}

}  // namespace

Status AnalyzeFilesOptions::validate() const {
  PAPILIO_CHECK(read.validate());
  PAPILIO_CHECK(analyze.validate());
  if (json_path && csv_path && *json_path == "-" && *csv_path == "-")
    return usage_error("--json - and --csv - cannot both write to stdout");
  return {};
}

Expected<AnalyzeFilesResult> analyze_files(const std::vector<std::filesystem::path>& inputs,
                                           const AnalyzeFilesOptions& options) {
  PAPILIO_CHECK(options.validate());
  if (inputs.empty()) return usage_error("analyze: no input file given");
  PAPILIO_CHECK(check_outputs(inputs, options));
  AnalyzeFilesResult result;
  for (const auto& input : inputs) {
    PAPILIO_TRY(Capture capture, io::read_capture(input, options.read));
    if (const auto wings = require_wing_set(capture); !wings)  // a foreign capture: say how to name them
      return bad_data(input.string() + ": " + wings.error().message + " (analyze measures a thorax and two wings); " +
                      io::describe_roles(capture));
    PAPILIO_TRY(auto flight, analyze::analyze_flight(capture, input.string(), options.analyze));
    result.flights.push_back(std::move(flight));
  }
  result.table = analyze::format_table2(metrics_of(result.flights));
  PAPILIO_CHECK(write_outputs(inputs, options, result));
  return result;
}

}  // namespace papilio::pipeline
