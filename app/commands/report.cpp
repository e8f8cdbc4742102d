// papilio report IN -o report.html: the self-contained browser report of one flight.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include <papilio/core/atomic_file.hpp>
#include <papilio/report/flight_report.hpp>

#include "command.hpp"
#include "report_input.hpp"

namespace papilio::cli {
namespace {

struct ReportArgs {
  ReportInput input;
  std::string output;
};

Status run_report(const ReportArgs& args) {
  PAPILIO_CHECK(check_not_same_file(args.input.input, args.output));
  PAPILIO_TRY(const pipeline::ReportCaptures captures, load_report_input(args.input));
  const Capture* raw = captures.raw ? &*captures.raw : nullptr;
  PAPILIO_TRY(const report::ReportSummary summary,
              report::write_flight_report(args.output, captures.processed, raw, args.input.input));
  print_warnings(summary.warnings);
  std::cout << fmt::format("report: wrote {} ({:.0f} kB, {} plots{})\n", args.output, double(summary.bytes) / 1024.0,
                           summary.n_panels, raw ? ", raw against processed" : "");
  return {};
}

}  // namespace

void add_report(CLI::App& app, Action& action) {
  auto* sub = app.add_subcommand("report", "write a self-contained HTML report: 3D trajectories, an animated "
                                           "butterfly, the paper's Figures 8-11 and Table 2 row");
  auto args = std::make_shared<ReportArgs>();
  add_report_input(sub, args->input, true);
  sub->add_option("-o,--output", args->output, "the HTML file to write")->required()->type_name("REPORT.html");
  on_select(sub, action, [args] { return run_report(*args); });
}

}  // namespace papilio::cli
