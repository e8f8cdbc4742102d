// papilio batch INPUTS... -o OUTDIR: every capture filled, smoothed, measured (and reported) in
// parallel; a progress bar on a terminal, plain lines otherwise; the summary table at the end.
// Exit 1 when any file failed (they are listed).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fmt/core.h>

#include <papilio/pipeline/batch.hpp>

#include "command.hpp"
#include "clean_options.hpp"
#include "input_options.hpp"

namespace papilio::cli {
namespace {

struct BatchArgs {
  std::vector<std::string> inputs;
  std::string out_dir;
  std::size_t jobs = 0;
  std::optional<std::string> params;
  bool report = false, force = false;
  CleanArgs clean;
  InputOptions input_options;
};

std::string format_eta(double s) {
  const long t = long(s + 0.5);
  return t >= 60 ? fmt::format("{}m{:02d}s", t / 60, int(t % 60)) : fmt::format("{}s", t);
}

// The progress bar ("\r" redraw) on a terminal, one line per file otherwise; on stderr.
pipeline::BatchProgressFn progress_printer(bool tty) {
  return [tty](const pipeline::BatchProgress& p, const pipeline::BatchFileResult& f) {
    if (!tty) {
      std::cerr << fmt::format("papilio: [{}/{}] {} {}{}\n", p.done, p.total, f.input.string(),
                               pipeline::to_string(f.status), f.message.empty() ? "" : ": " + f.message);
      return;
    }
    constexpr std::size_t width = 30;
    const std::size_t filled = p.total ? width * p.done / p.total : width;
    std::cerr << fmt::format("\r[{}{}] {}/{} {:.1f} files/s ETA {} {} failed  ", std::string(filled, '#'),
                             std::string(width - filled, '-'), p.done, p.total, p.rate_files_s(),
                             format_eta(p.eta_s()), p.failed);
    if (p.done == p.total) std::cerr << '\n';
    std::cerr.flush();
  };
}

Expected<pipeline::BatchOptions> batch_options(const BatchArgs& args) {
  pipeline::BatchOptions options;
  if (args.params) {
    PAPILIO_TRY(options.process, pipeline::load_params(*args.params));
    options.params = *args.params;
  }
  options.process.clean = to_clean_options(args.clean);
  if (args.clean.no_clean) options.process.clean_enabled = false;
  PAPILIO_TRY(options.read, to_read_options(args.input_options));
  options.out_dir = args.out_dir;
  options.jobs = args.jobs;
  options.report = args.report;
  options.force = args.force;
  PAPILIO_CHECK(options.validate());
  return options;
}

Status run_batch_command(const BatchArgs& args) {
  PAPILIO_TRY(const auto options, batch_options(args));
  PAPILIO_TRY(const auto inputs, pipeline::expand_inputs(args.inputs));
  PAPILIO_TRY(const auto result, pipeline::run_batch(inputs, options, progress_printer(isatty(2) != 0)));
  std::cout << pipeline::format_batch_table(result);
  std::cout << "summaries: " << result.summaries[0].string() << ", " << result.summaries[1].string() << '\n';
  if (result.n_failed == 0) return {};
  return bad_data(fmt::format("batch: {} of {} files failed (see above)", result.n_failed, result.files.size()));
}

}  // namespace

void add_batch(CLI::App& app, Action& action) {
  auto* sub = app.add_subcommand("batch", "process, measure (and report) many captures in parallel");
  auto args = std::make_shared<BatchArgs>();
  sub->add_option("inputs", args->inputs, "capture files, folders or globs")->required();
  sub->add_option("-o,--output", args->out_dir, "output folder (created when missing)")->required();
  sub->add_option("-j,--jobs", args->jobs, "threads (default: every core)")->type_name("N");
  sub->add_option("--params", args->params,
                  "JSON {\"method\", \"step_m\", \"max_gap_frames\", \"sg_window\", \"sg_order\", \"clean\", \"hankel\"}")
      ->type_name("FILE");
  sub->add_flag("--report", args->report, "also write an HTML report per flight");
  sub->add_flag("--force", args->force, "redo files whose outputs are newer than their inputs");
  add_clean_options(sub, args->clean, true);
  add_input_options(sub, args->input_options);
  on_select(sub, action, [args] { return run_batch_command(*args); });
}

}  // namespace papilio::cli
