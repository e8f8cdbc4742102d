#include <papilio/report/gnuplot_plot.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include <papilio/core/atomic_file.hpp>
#include <papilio/report/flight_report.hpp>

#include "report/bundle.hpp"
#include "report/child_process.hpp"

namespace papilio::report {
namespace {

// A string as a gnuplot double-quoted literal (the terminals are noenhanced: no markup).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : "NaN"; }

std::string terminal(const std::filesystem::path& output, const GnuplotOptions& o, std::size_t n_panels) {
  const int height = o.panel_height_px * int(std::max<std::size_t>(1, n_panels));
  const std::string font = fmt::format("font \"DejaVu Sans,{}\"", o.font_pt);
  if (output.extension() == ".svg")
    return fmt::format("set terminal svg size {},{} dynamic noenhanced {} background rgb 'white'", o.width_px, height, font);
  return fmt::format("set terminal pngcairo size {},{} noenhanced {} background rgb 'white'", o.width_px, height, font);
}

std::string panel_commands(const PlotPanel& p, const std::string& data, std::size_t block, std::size_t peak_block) {
  std::string s = fmt::format("set title {}\nset xlabel {}\nset ylabel {}\n", quoted(p.title), quoted(p.x_label), quoted(p.y_label));
  s += "plot ";
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const PlotSeries& series = p.series[k];
    s += fmt::format("{}{} index {} using 1:{} with lines lw 2 lc {} dt {} title {}", k ? ", \\\n     " : "",
                     quoted(data), block, k + 2, k + 1, series.is_dashed ? 2 : 1, quoted(series.name));
  }
  if (!p.peaks.empty())
    s += fmt::format(", \\\n     {0} index {1} using 1:2 with points pt 7 ps 1.3 lc rgb 'black' title 'peaks', \\\n"
                     "     {0} index {1} using 1:2:3 with labels offset 1,1 left notitle",
                     quoted(data), peak_block);
  return s + "\n";
}

}  // namespace

Status GnuplotOptions::validate() const {
  if (width_px < 200 || width_px > 8000 || panel_height_px < 200 || panel_height_px > 8000)
    return usage_error("plot: width and panel height must be 200..8000 pixels");
  if (font_pt < 6 || font_pt > 40) return usage_error("plot: font size must be 6..40 pt");
  return {};
}

std::string gnuplot_data(const Figure& figure) {
  std::string out;
  for (const PlotPanel& p : figure.panels) {
    out += "# " + p.x_label;
    for (const PlotSeries& s : p.series) out += "\t" + s.name;
    out += "\n";
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      out += number(p.x[i]);
      for (const PlotSeries& s : p.series) out += "\t" + number(i < s.values.size() ? s.values[i] : k_nan);
      out += "\n";
    }
    out += "\n\n";
  }
  for (const PlotPanel& p : figure.panels) {
    out += "# peaks of " + p.title + "\n";
    for (const PlotPeak& k : p.peaks) out += number(k.x) + "\t" + number(k.y) + "\t" + quoted(k.label) + "\n";
    if (p.peaks.empty()) out += "NaN\tNaN\t\"\"\n";
    out += "\n\n";
  }
  return out;
}

Expected<std::string> gnuplot_script(const Figure& figure, const std::string& data_file,
                                     const std::filesystem::path& output, const GnuplotOptions& options) {
  PAPILIO_CHECK(options.validate());
  const std::string ext = output.extension().string();
  if (ext != ".svg" && ext != ".png") return usage_error(output.string() + ": plot output must end in .svg or .png");
  std::string s = terminal(output, options, figure.panels.size()) + "\n";
  s += fmt::format("set output {}\nset datafile missing 'NaN'\nset datafile separator \"\\t\"\n", quoted(output.string()));
  s += "set grid\nset key outside right top vertical box\nset border lw 1.2\nset tics out nomirror\n";
  s += fmt::format("set multiplot layout {},1 title {}\n", std::max<std::size_t>(1, figure.panels.size()), quoted(figure.title));
  for (std::size_t p = 0; p < figure.panels.size(); ++p)
    s += panel_commands(figure.panels[p], data_file, p, figure.panels.size() + p);
  return s + "unset multiplot\nset output\n";
}

Status plot_figure(const Figure& figure, const std::filesystem::path& output, const GnuplotOptions& options) {
  PAPILIO_TRY(detail::TempFolder scratch, detail::TempFolder::create("papilio-plot"));
  const std::filesystem::path image = scratch.path() / ("figure" + output.extension().string());
  PAPILIO_TRY(const std::string script, gnuplot_script(figure, (scratch.path() / "data.tsv").string(), image, options));
  PAPILIO_CHECK(write_file_atomic(scratch.path() / "data.tsv", gnuplot_data(figure)));
  PAPILIO_CHECK(write_file_atomic(scratch.path() / "figure.gp", script));
  PAPILIO_CHECK(detail::run_program(detail::gnuplot_program(), {(scratch.path() / "figure.gp").string()}, scratch.path()));
  PAPILIO_TRY(const std::string bytes, read_file(image));
  return write_file_atomic(output, bytes);
}

Status plot_flight(const Capture& processed, const std::string& file, const std::string& figure_id,
                   const std::filesystem::path& output, const GnuplotOptions& options) {
  const auto& ids = figure_ids();
  if (std::find(ids.begin(), ids.end(), figure_id) == ids.end())
    return usage_error("--figure: unknown figure '" + figure_id + "' (trajectories, velocity, undulation, flapping, euler, spectrum)");
  PAPILIO_TRY(const ReportData data, make_report_data(processed, file));
  return plot_figure(*find_figure(data, figure_id), output, options);
}

}  // namespace papilio::report
