// papilio clean IN -o OUT [--report FILE.json]: the clean stage alone (swapped labels, spikes,
// fragments), writing the capture with its clean record and, optionally, every change as JSON.
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <papilio/clean/clean.hpp>
#include <papilio/core/atomic_file.hpp>
#include <papilio/core/json_text.hpp>
#include <papilio/io/capture_io.hpp>

#include "clean_options.hpp"
#include "command.hpp"
#include "input_options.hpp"

namespace papilio::cli {
namespace {

struct CleanCommandArgs {
  std::string input, output;
  std::optional<std::string> report_out;
  CleanArgs clean;
  InputOptions input_options;
  io::NumberFormat numbers;
};

Status run_clean(const CleanCommandArgs& args) {
  PAPILIO_CHECK(check_not_same_file(args.input, args.output));
  if (args.report_out && *args.report_out != "-") PAPILIO_CHECK(check_not_same_file(args.input, *args.report_out));
  const clean::CleanOptions options = to_clean_options(args.clean);
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const io::ReadOptions read_options, to_read_options(args.input_options));
  PAPILIO_TRY(Capture capture, io::read_capture(args.input, read_options));
  print_warnings(capture.warnings);
  const std::size_t n_warnings = capture.warnings.size();
  PAPILIO_TRY(const clean::CleanReport report, clean::clean_capture(capture, options));
  print_warnings({capture.warnings.begin() + std::ptrdiff_t(n_warnings), capture.warnings.end()});
  PAPILIO_CHECK(io::write_capture(args.output, capture, io::WriteOptions{std::nullopt, args.numbers}));
  const bool report_to_stdout = args.report_out && *args.report_out == "-";
  (report_to_stdout ? std::cerr : std::cout) << clean::format_report(report);
  if (args.report_out)
    PAPILIO_CHECK(write_file_atomic(*args.report_out, json_text(clean::report_json(report, options), 2) + "\n"));
  return {};
}

}  // namespace

void add_clean(CLI::App& app, Action& action) {
  auto* sub = app.add_subcommand("clean", "repair swapped wing labels, ghost spikes and loose fragments (docs/clean.md)");
  auto args = std::make_shared<CleanCommandArgs>();
  sub->add_option("input", args->input, "capture file to clean")->required();
  sub->add_option("-o,--output", args->output, "cleaned capture (format by extension), with its clean record")
      ->required();
  sub->add_option("--report", args->report_out, "also write every change as JSON to FILE ('-' = stdout only)")
      ->type_name("FILE");
  add_clean_options(sub, args->clean, false);
  add_input_options(sub, args->input_options);
  add_number_options(sub, args->numbers);
  on_select(sub, action, [args] { return run_clean(*args); });
}

}  // namespace papilio::cli
