// papilio plot IN --figure ID -o FIG.svg|.png: one of the paper's figures, drawn by gnuplot.
#include <iostream>
#include <memory>

#include <papilio/core/atomic_file.hpp>
#include <papilio/report/gnuplot_plot.hpp>

#include "command.hpp"
#include "report_input.hpp"

namespace papilio::cli {
namespace {

struct PlotArgs {
  ReportInput input;
  std::string figure;
  std::string output;
  report::GnuplotOptions gnuplot;
};

Status run_plot(const PlotArgs& args) {
  PAPILIO_CHECK(check_not_same_file(args.input.input, args.output));
  PAPILIO_CHECK(args.gnuplot.validate());
  PAPILIO_TRY(const pipeline::ReportCaptures captures, load_report_input(args.input));
  PAPILIO_CHECK(report::plot_flight(captures.processed, args.input.input, args.figure, args.output, args.gnuplot));
  std::cout << "plot: wrote " << args.output << " (" << args.figure << ")\n";
  return {};
}

}  // namespace

void add_plot(CLI::App& app, Action& action) {
  auto* sub = app.add_subcommand("plot", "draw one of the paper's figures (8-11) with gnuplot as SVG or PNG");
  auto args = std::make_shared<PlotArgs>();
  add_report_input(sub, args->input, false);
  sub->add_option("--figure", args->figure, "trajectories, velocity, undulation, flapping, euler or spectrum")
      ->required()
      ->check(CLI::IsMember(report::figure_ids()));
  sub->add_option("-o,--output", args->output, "FIG.svg or FIG.png")->required()->type_name("FIG");
  sub->add_option("--width", args->gnuplot.width_px, "figure width in pixels")->capture_default_str();
  sub->add_option("--panel-height", args->gnuplot.panel_height_px, "height of each panel in pixels")->capture_default_str();
  sub->add_option("--font-size", args->gnuplot.font_pt, "font size in points")->capture_default_str();
  on_select(sub, action, [args] { return run_plot(*args); });
}

}  // namespace papilio::cli
