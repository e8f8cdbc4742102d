// papilio analyze IN... [--json OUT] [--csv OUT] [--series DIR]: the flight's kinematics and the
// paper's Table 2 (docs/kinematics.md).
#include <iostream>

#include <papilio/pipeline/analyze_files.hpp>

#include "command.hpp"

namespace papilio::cli {
namespace {

struct AnalyzeArgs {
  std::vector<std::string> inputs;
  pipeline::AnalyzeFilesOptions options;
  std::string json, csv, series;
  double rate_hz = 0.0;
  std::string format;
};

Status run_analyze(AnalyzeArgs& args) {
  std::vector<std::filesystem::path> inputs(args.inputs.begin(), args.inputs.end());
  auto& o = args.options;
  if (!args.json.empty()) o.json_path = args.json;
  if (!args.csv.empty()) o.csv_path = args.csv;
  if (!args.series.empty()) o.series_dir = args.series;
  if (args.rate_hz != 0.0) o.read.rate_hz = args.rate_hz;
  if (!args.format.empty()) o.read.format = args.format;
  PAPILIO_TRY(auto result, pipeline::analyze_files(inputs, o));
  // With --json - or --csv - stdout carries only that; the table goes to stderr.
  const bool is_stdout_taken = args.json == "-" || args.csv == "-";
  (is_stdout_taken ? std::cerr : std::cout) << result.table;
  for (const auto& path : result.written) std::cerr << "wrote " << path.string() << '\n';
  return {};
}

}  // namespace

void add_analyze(CLI::App& app, Action& action) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* sub = app.add_subcommand(
      "analyze", "Measure flights: the paper's Table 2 (beside its published values), body angles, "
                 "spectra, wingbeats");
  sub->add_option("inputs", args->inputs, "Captures to analyse (any format papilio reads)")->required();
  sub->add_option("--json", args->json, "Write every number as JSON ('-' = stdout)");
  sub->add_option("--csv", args->csv, "Write one row per flight plus mean/sd/n rows ('-' = stdout)");
  sub->add_option("--series", args->series, "Write per-flight time series and spectra CSVs into DIR");
  sub->add_option("--rate", args->rate_hz, "Capture rate in Hz (overrides the file; txt default 500)");
  sub->add_option("--format", args->format, "Input format (txt, tsv, csv, vicon, trc, c3d)");
  auto& a = args->options.analyze;
  sub->add_option("--body-axis-step", a.kinematics.body_axis_step_frames,
                  "Body axis r_t(i+m) - r_t(i) step m in frames")->capture_default_str();
  sub->add_option("--trend-degree", a.kinematics.trend_degree,
                  "Degree of the vertical mean trend")->capture_default_str();
  sub->add_option("--min-wingbeats", a.min_wingbeats,
                  "Fewer cycles than this: frequency not resolvable")->capture_default_str();
  on_select(sub, action, [args] { return run_analyze(*args); });
}

}  // namespace papilio::cli
