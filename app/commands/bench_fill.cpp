// papilio bench-fill DATA... : the gap-fill benchmark of the paper's Section 5.1 (docs/benchmark.md).
#include <iostream>
#include <memory>
#include <numeric>

#include <papilio/core/atomic_file.hpp>
#include <papilio/core/json_text.hpp>
#include <papilio/fill/registry.hpp>
#include <papilio/pipeline/bench_faults.hpp>
#include <papilio/pipeline/bench_fill.hpp>

#include "command.hpp"
#include "input_options.hpp"

namespace papilio::cli {
namespace {

struct BenchArgs {
  std::vector<std::string> inputs;
  std::string protocol = "random30";
  std::size_t n_seeds = 5;
  std::uint64_t first_seed = 1;
  std::vector<std::string> methods;
  std::optional<std::string> json_out, csv_out;
  std::size_t step_m = 8, sg_window = 19, sg_order = 13, threads = 0;
  bool no_smooth = false;
  InputOptions input_options;
};

// Seeds first_seed, first_seed + 1, ... (n of them).
std::vector<std::uint64_t> seed_list(std::uint64_t first, std::size_t n) {
  std::vector<std::uint64_t> seeds(n);
  std::iota(seeds.begin(), seeds.end(), first);
  return seeds;
}

Expected<tune::BenchOptions> bench_options(const BenchArgs& a) {
  const auto protocol = tune::protocol_from_string(a.protocol);
  if (!protocol)
    return usage_error("--protocol '" + a.protocol + "' is not a protocol (known: " + std::string(tune::protocol_names()) + ")");
  tune::BenchOptions o;
  o.protocol = *protocol;
  o.seeds = seed_list(a.first_seed, a.n_seeds);
  o.methods = a.methods;
  o.fill.step_m = a.step_m;
  o.paper_smoothing = {a.sg_window, a.sg_order};
  o.smooth_paper = !a.no_smooth;
  o.n_threads = a.threads;
  PAPILIO_CHECK(o.validate());
  return o;
}

Status check_outputs(const BenchArgs& args) {
  for (const auto* out : {&args.json_out, &args.csv_out})
    if (*out)
      for (const auto& in : args.inputs) PAPILIO_CHECK(check_not_same_file(in, **out));
  return {};
}

// --protocol faults: the clean stage against injected tracker faults (docs/benchmark.md).
Status run_fault_bench(const BenchArgs& args) {
  pipeline::FaultBenchOptions options;
  options.seeds = seed_list(args.first_seed, args.n_seeds);
  options.fill.step_m = args.step_m;
  options.n_threads = args.threads;
  if (args.methods.size() > 1) return usage_error("--protocol faults scores one fill method (--methods NAME)");
  if (!args.methods.empty()) options.fill.method = args.methods.front();
  if (args.csv_out) return usage_error("--protocol faults writes --json, not --csv");
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const io::ReadOptions read, to_read_options(args.input_options));
  PAPILIO_CHECK(check_outputs(args));
  std::vector<std::string> warnings;
  auto flights = pipeline::load_truth_flights({args.inputs.begin(), args.inputs.end()}, read, warnings);
  print_warnings(warnings);
  if (!flights) return flights.error();
  PAPILIO_TRY(const pipeline::FaultBenchResult result, pipeline::run_fault_bench(*flights, options));
  (args.json_out == "-" ? std::cerr : std::cout) << pipeline::format_fault_bench(result);
  if (args.json_out)
    PAPILIO_CHECK(write_file_atomic(*args.json_out, json_text(pipeline::fault_bench_json(result), 2) + "\n"));
  return {};
}

Status run_bench_fill(const BenchArgs& args) {
  if (args.protocol == "faults") return run_fault_bench(args);
  PAPILIO_TRY(const tune::BenchOptions options, bench_options(args));
  PAPILIO_TRY(const io::ReadOptions read, to_read_options(args.input_options));
  PAPILIO_CHECK(check_outputs(args));
  std::vector<std::string> warnings;
  const std::vector<std::filesystem::path> paths(args.inputs.begin(), args.inputs.end());
  auto result = pipeline::bench_fill_files(paths, read, options, warnings);
  print_warnings(warnings);
  if (!result) return result.error();
  const bool quiet_stdout = args.json_out == "-" || args.csv_out == "-";
  (quiet_stdout ? std::cerr : std::cout) << tune::format_bench_table(*result);
  if (args.json_out) PAPILIO_CHECK(write_file_atomic(*args.json_out, json_text(tune::bench_to_json(*result), 2) + "\n"));
  if (args.csv_out) PAPILIO_CHECK(write_file_atomic(*args.csv_out, tune::bench_to_csv(*result)));
  return {};
}

}  // namespace

void add_bench_fill(CLI::App& app, Action& action) {
  auto* sub = app.add_subcommand("bench-fill", "gap-fill benchmark on complete flights: wipe the left wing by a "
                                               "seeded protocol, refill with every method, score (Eq. 5-6)");
  auto args = std::make_shared<BenchArgs>();
  sub->add_option("data", args->inputs, "complete flights (a flight with gaps is cut to its longest complete stretch)")
      ->required();
  sub->add_option("--protocol", args->protocol,
                  std::string(tune::protocol_names()) + ", faults (the clean stage; docs/benchmark.md)")
      ->capture_default_str();
  sub->add_option("--seeds", args->n_seeds, "number of seeds (gap layouts) per flight")->capture_default_str()->check(CLI::Range(1, 1000));
  sub->add_option("--first-seed", args->first_seed, "first seed; the others follow")->capture_default_str();
  sub->add_option("--methods", args->methods, "comma-separated fill methods (default: all: " + fill::fill_method_names() + ")")
      ->delimiter(',');
  sub->add_option("--step-m", args->step_m, "fill step m (paper's method)")->capture_default_str();
  sub->add_option("--sg-window", args->sg_window, "smoothing window n after the paper's fill")->capture_default_str();
  sub->add_option("--sg-order", args->sg_order, "smoothing order k after the paper's fill")->capture_default_str();
  sub->add_flag("--no-smooth", args->no_smooth, "score the paper's method as filled, without smoothing");
  sub->add_option("--threads", args->threads, "worker threads (0 = all cores)")->capture_default_str();
  sub->add_option("--json", args->json_out, "write the results as JSON to OUT ('-' = stdout only)")->type_name("OUT");
  sub->add_option("--csv", args->csv_out, "write one row per method, flight and seed to OUT")->type_name("OUT");
  add_input_options(sub, args->input_options);
  on_select(sub, action, [args] { return run_bench_fill(*args); });
}

}  // namespace papilio::cli
