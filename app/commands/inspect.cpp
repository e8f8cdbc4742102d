// papilio inspect FILE [--json OUT]: what a capture file holds.
#include <iostream>
#include <memory>

#include <fmt/core.h>

#include <papilio/clean/clean.hpp>
#include <papilio/core/atomic_file.hpp>
#include <papilio/core/json_text.hpp>
#include <papilio/fill/mirror_check.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/io/inspect.hpp>

#include "command.hpp"
#include "input_options.hpp"

namespace papilio::cli {
namespace {

struct InspectArgs {
  std::string input;
  std::optional<std::string> json_out;
  InputOptions input_options;
};

// The mirror section: whether the left wing is an exact mirror of the right (only when the capture
// has thorax and both wings; see fill/mirror_check.hpp).
std::optional<fill::MirrorReport> mirror_of(const Capture& capture) {
  auto report = fill::check_mirror(capture);
  if (!report) return std::nullopt;
  return *report;
}

// Every line of `lines` indented by two spaces.
std::string indented(const std::string& lines) {
  std::string text;
  for (std::size_t at = 0; at < lines.size();) {
    const std::size_t end = lines.find('\n', at);
    text += "  " + lines.substr(at, end == std::string::npos ? std::string::npos : end - at + 1);
    at = end == std::string::npos ? lines.size() : end + 1;
  }
  return text;
}

std::string mirror_text(const fill::MirrorReport& r) {
  std::string text = "mirror (left wing = right wing reflected through the body plane, to 1e-6 mm):\n";
  text += indented(fill::describe(r));
  return text + (r.is_mirrored ? "  => mirrored flight" : "  => not a mirrored flight") +
         fmt::format(" ({:.0f}% of frames)\n", 100.0 * r.mirrored_share());
}

// What the clean stage would change (it runs on a copy; the file is not touched).
Expected<clean::CleanReport> clean_preview(const Capture& capture) {
  Capture copy = capture;
  return clean::clean_capture(copy);
}

std::string clean_text(const clean::CleanReport& report) {
  std::string text = "clean (what `papilio process` would change first; --no-clean skips it):\n";
  text += indented(clean::format_report(report, 10));
  for (const std::string& w : report.warnings) text += "  warning: " + w + "\n";
  return text;
}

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
  const io::CaptureSummary summary = io::summarize(capture);
  const auto mirror = mirror_of(capture);
  print_warnings(summary.warnings);
  PAPILIO_TRY(const clean::CleanReport cleaned, clean_preview(capture));
  const std::string text = io::to_text(summary) + (mirror ? mirror_text(*mirror) : "") + clean_text(cleaned);
  if (!args.json_out) {
    std::cout << text;
    return {};
  }
  (*args.json_out == "-" ? std::cerr : std::cout) << text;
  nlohmann::json json = io::to_json(summary);
  json["mirror"] = mirror ? fill::mirror_to_json(*mirror) : nlohmann::json(nullptr);
  json["clean"] = clean::report_json(cleaned, clean::CleanOptions{});
  // Marker names and metadata come from the file and need not be UTF-8: bad bytes become U+FFFD.
  return write_file_atomic(*args.json_out, json_text(json, 2) + "\n");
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
