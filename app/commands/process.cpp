// papilio process IN -o OUT: the paper's processing (Section 4.1-4.2): fill the gaps, smooth, write,
// and print per marker what was missing, how it was filled and what is still missing.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <papilio/core/atomic_file.hpp>
#include <papilio/core/json_text.hpp>
#include <papilio/fill/registry.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/pipeline/process.hpp>

#include "clean_options.hpp"
#include "command.hpp"
#include "input_options.hpp"

namespace papilio::cli {
namespace {

struct ProcessArgs {
  std::string input;
  std::string output;
  std::optional<std::string> method, params, json_out;
  std::optional<std::size_t> step_m, sg_window, sg_order, max_gap_frames;
  bool no_smooth = false;
  bool no_fill = false;
  bool timings = false;
  bool extrapolate = false;
  bool no_hankel = false;
  CleanArgs clean;
  InputOptions input_options;
  io::NumberFormat numbers;
};

// Defaults, then --params FILE, then the explicit flags.
Expected<pipeline::ProcessOptions> process_options(const ProcessArgs& args) {
  pipeline::ProcessOverrides o{.method = args.method, .step_m = args.step_m, .max_gap_frames = args.max_gap_frames,
                               .sg_window = args.sg_window, .sg_order = args.sg_order, .n_threads = std::nullopt,
                               .smooth = !args.no_smooth, .extrapolate = args.extrapolate,
                               .fill = args.no_fill ? std::optional<bool>(false) : std::nullopt,
                               .clean = args.clean.no_clean ? std::optional<bool>(false) : std::nullopt,
                               .clean_options = to_clean_options(args.clean),
                               .hankel = args.no_hankel ? std::optional<bool>(false) : std::nullopt};
  std::optional<std::filesystem::path> params;
  if (args.params) params = *args.params;
  return pipeline::resolve_process_options(params, o);
}

Status run_process(const ProcessArgs& args) {
  PAPILIO_CHECK(check_not_same_file(args.input, args.output));
  if (args.json_out && *args.json_out != "-") PAPILIO_CHECK(check_not_same_file(args.input, *args.json_out));
  PAPILIO_TRY(const pipeline::ProcessOptions options, process_options(args));
  PAPILIO_TRY(const io::ReadOptions read_options, to_read_options(args.input_options));
  const auto read_start = std::chrono::steady_clock::now();
  PAPILIO_TRY(Capture capture, io::read_capture(args.input, read_options));
  const double read_s = pipeline::seconds_since(read_start);
  print_warnings(capture.warnings);
  const std::size_t n_warnings = capture.warnings.size();
  PAPILIO_TRY(const pipeline::ProcessResult result, pipeline::process(std::move(capture), options));
  print_warnings({result.capture.warnings.begin() + std::ptrdiff_t(std::min(n_warnings, result.capture.warnings.size())),
                  result.capture.warnings.end()});
  const auto write_start = std::chrono::steady_clock::now();
  PAPILIO_CHECK(io::write_capture(args.output, result.capture, io::WriteOptions{std::nullopt, args.numbers}));
  if (args.timings)
    std::cerr << nlohmann::json{{"read_s", read_s}, {"clean_s", result.seconds.clean_s}, {"fill_s", result.seconds.fill_s},
                                {"smooth_s", result.seconds.smooth_s}, {"write_s", pipeline::seconds_since(write_start)}}.dump()
              << "\n";
  const bool json_to_stdout = args.json_out && *args.json_out == "-";
  (json_to_stdout ? std::cerr : std::cout) << pipeline::format_summary(result);
  if (args.json_out)
    PAPILIO_CHECK(write_file_atomic(  // marker names need not be UTF-8: bad bytes become U+FFFD
        *args.json_out,
        json_text(pipeline::summary_json(result, options), 2) + "\n"));
  return {};
}

}  // namespace

void add_process(CLI::App& app, Action& action) {
  auto* sub = app.add_subcommand("process", "fill the gaps and smooth a capture (the paper's Section 4)");
  auto args = std::make_shared<ProcessArgs>();
  sub->add_option("input", args->input, "capture file to process")->required();
  sub->add_option("-o,--output", args->output, "processed capture (format by extension)")->required();
  sub->add_option("--method", args->method, "fill method: " + fill::fill_method_names() + " (default " + fill::FillOptions{}.method + ")")
      ->type_name("NAME");
  sub->add_option("--step-m", args->step_m, "m: body axis r_t(i+m) - r_t(i), frames (default 8)")->type_name("M");
  sub->add_option("--sg-window", args->sg_window, "n: Savitzky-Golay window, odd, frames (default 19)")
      ->type_name("N");
  sub->add_option("--sg-order", args->sg_order, "k: Savitzky-Golay polynomial order, < n (default 13)")
      ->type_name("K");
  sub->add_option("--max-gap-frames", args->max_gap_frames,
                  "leave gaps longer than N frames missing (default 0: fill all, flag gaps longer than a wingbeat)")
      ->type_name("N");
  sub->add_flag("--no-smooth", args->no_smooth, "skip the Savitzky-Golay smoothing");
  sub->add_flag("--no-fill", args->no_fill,
                "fill nothing (with --no-smooth --no-clean: read and write only, the I/O floor of bench/compare.sh)");
  sub->add_flag("--timings", args->timings, "print the stage times (read, fill, smooth, write; s) as JSON on stderr");
  sub->add_flag("--extrapolate", args->extrapolate, "also fill before the first / after the last known frame");
  sub->add_flag("--no-hankel", args->no_hankel,
                "method papilio: leave out the periodic low-rank predictor (most of the fill's time on a short capture)");
  sub->add_option("--params", args->params,
                  "JSON {\"method\", \"step_m\", \"max_gap_frames\", \"sg_window\", \"sg_order\", \"clean\", \"hankel\"}; flags "
                  "override it")
      ->type_name("FILE");
  sub->add_option("--json", args->json_out, "also write the summary as JSON to OUT ('-' = stdout only)")
      ->type_name("OUT");
  add_clean_options(sub, args->clean, true);
  add_input_options(sub, args->input_options);
  add_number_options(sub, args->numbers);
  on_select(sub, action, [args] { return run_process(*args); });
}

}  // namespace papilio::cli
