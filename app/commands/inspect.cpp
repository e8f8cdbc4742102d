// papilio inspect FILE [--json OUT]: what a capture file holds.
#include <iostream>
#include <memory>

#include <papilio/core/atomic_file.hpp>
#include <papilio/core/json_text.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/io/inspect.hpp>
#include <papilio/pipeline/inspect.hpp>

#include "command.hpp"
#include "input_options.hpp"

namespace papilio::cli {
namespace {

struct InspectArgs {
  std::string input;
  std::optional<std::string> json_out;
  InputOptions input_options;
};

// A table no format reads: its guessed layout on stdout (or in the JSON), the reading error after.
Status print_guessed_layout(const InspectArgs& args, const io::TableLayout& layout, const Error& error) {
  const nlohmann::ordered_json guess = layout.to_json();
  if (!args.json_out) std::cout << guess.dump(2) << '\n';
  else {
    nlohmann::ordered_json json{{"format", nullptr}, {"source", args.input}, {"error", error.message},
                                {"guessed_layout", guess}};
    PAPILIO_CHECK(write_file_atomic(*args.json_out, json_text(json, 2) + "\n"));
  }
  const std::string where = args.json_out && *args.json_out != "-" ? "in " + *args.json_out : "on stdout";
  return Error{error.code, error.message + "; the layout " + where + " is a guess: save it, check it, then read the "
                                           "file with --layout FILE.json"};
}

Status run_inspect(const InspectArgs& args) {
  PAPILIO_TRY(const io::ReadOptions options, to_read_options(args.input_options));
  auto read = io::read_capture(args.input, options);
  if (!read) {
    if (const auto layout = io::guess_unknown_table(args.input, options))
      return print_guessed_layout(args, *layout, read.error());
    return read.error();
  }
  const Capture capture = std::move(*read);
  PAPILIO_TRY(const pipeline::InspectReport report, pipeline::inspect(capture));
  print_warnings(report.summary.warnings);
  const std::string text = pipeline::inspect_text(report);
  if (!args.json_out) {
    std::cout << text;
    return {};
  }
  (*args.json_out == "-" ? std::cerr : std::cout) << text;
  // Marker names and metadata come from the file and need not be UTF-8: bad bytes become U+FFFD.
  return write_file_atomic(*args.json_out, json_text(pipeline::inspect_json(report), 2) + "\n");
}

}  // namespace

void add_inspect(CLI::App& app, Action& action) {
  auto* sub = app.add_subcommand("inspect", "show what a capture file holds: format, rate, frames, markers, gaps");
  auto args = std::make_shared<InspectArgs>();
  sub->add_option("file", args->input, "capture file (txt, tsv, csv, trc, ...)")->required();
  sub->add_option("--json", args->json_out, "also write the summary as JSON to OUT ('-' = stdout only)")
      ->type_name("OUT");
  add_input_options(sub, args->input_options);
  on_select(sub, action, [args] { return run_inspect(*args); });
}

}  // namespace papilio::cli
