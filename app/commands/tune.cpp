// papilio tune DATA... : choose m, n, k by exhaustive grid or the paper's GA, cross-validated
// (paper Section 4.3; docs/benchmark.md).
#include <iostream>
#include <memory>

#include <papilio/core/atomic_file.hpp>
#include <papilio/core/json_text.hpp>
#include <papilio/fill/registry.hpp>
#include <papilio/pipeline/tune_run.hpp>

#include "command.hpp"
#include "input_options.hpp"

namespace papilio::cli {
namespace {

struct TuneArgs {
  std::vector<std::string> inputs;
  pipeline::TuneSettings settings;
  std::optional<std::string> groups, json_out, params_out;
  InputOptions input_options;
};

Status run_tune(const TuneArgs& args) {
  PAPILIO_TRY(const tune::TuneOptions options, pipeline::make_tune_options(args.settings));
  PAPILIO_TRY(const io::ReadOptions read, to_read_options(args.input_options));
  for (const auto* out : {&args.json_out, &args.params_out})
    if (*out)
      for (const auto& in : args.inputs) PAPILIO_CHECK(check_not_same_file(in, **out));
  std::vector<std::string> warnings;
  const std::vector<std::filesystem::path> paths(args.inputs.begin(), args.inputs.end());
  std::optional<std::filesystem::path> groups;
  if (args.groups) groups = *args.groups;
  auto run = pipeline::tune_files(paths, read, groups, options, warnings);
  print_warnings(warnings);
  if (!run) return run.error();
  const bool quiet_stdout = args.json_out == "-" || args.params_out == "-";
  (quiet_stdout ? std::cerr : std::cout) << tune::format_tune_text(run->result, options, run->context);
  if (args.json_out)
    PAPILIO_CHECK(write_file_atomic(*args.json_out, json_text(tune::tune_to_json(run->result, options, run->context), 2) + "\n"));
  if (args.params_out)
    PAPILIO_CHECK(write_file_atomic(*args.params_out, json_text(tune::params_json(run->result.all.chosen.config, options.grid.method), 2) + "\n"));
  return {};
}

}  // namespace

void add_tune(CLI::App& app, Action& action) {
  auto* sub = app.add_subcommand("tune", "choose the fill step m and smoothing n, k on complete flights "
                                         "(exhaustive grid or the paper's GA), cross-validated");
  auto args = std::make_shared<TuneArgs>();
  sub->add_option("data", args->inputs, "complete flights (a flight with gaps is cut to its longest complete stretch)")
      ->required();
  sub->add_option("--search", args->settings.search, "grid (exhaustive optimum) or ga (the paper's genetic algorithm)")
      ->capture_default_str();
  sub->add_option("--method", args->settings.method, "fill method whose step m is tuned with n, k: " + fill::fill_method_names())
      ->capture_default_str();
  sub->add_option("--protocol", args->settings.protocol, "gap protocol: " + std::string(tune::protocol_names()))->capture_default_str();
  sub->add_option("--seeds", args->settings.n_seeds, "gap layouts per flight (also the GA runs)")->capture_default_str()->check(CLI::Range(1, 1000));
  sub->add_option("--first-seed", args->settings.first_seed, "first seed; the others follow")->capture_default_str();
  sub->add_option("--groups", args->groups, "cross-validation groups: lines 'FLIGHT GROUP' (default: leave one flight out)")
      ->type_name("FILE");
  sub->add_option("--threads", args->settings.n_threads, "worker threads (0 = all cores)")->capture_default_str();
  sub->add_option("--json", args->json_out, "write the full result as JSON to OUT ('-' = stdout only)")->type_name("OUT");
  sub->add_option("--params-out", args->params_out, "write the chosen parameters for `papilio process --params`")
      ->type_name("FILE");
  add_input_options(sub, args->input_options);
  on_select(sub, action, [args] { return run_tune(*args); });
}

}  // namespace papilio::cli
