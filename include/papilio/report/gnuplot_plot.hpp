#pragma once
// Publication figures through gnuplot (Debian gnuplot-nox, found at configure time): `papilio
// plot IN --figure ID -o FIG.svg|.png`. papilio writes a data file and a script into a fresh
// temporary folder, runs gnuplot on them as a child process and moves the result into place.
#include <filesystem>
#include <string>

#include <papilio/core/capture.hpp>
#include <papilio/report/report_data.hpp>

namespace papilio::report {

struct GnuplotOptions {
  int width_px = 1000;        // figure width; each panel is panel_height_px high
  int panel_height_px = 400;
  int font_pt = 13;           // DejaVu Sans
  Status validate() const;    // sizes in 200..8000 px, font 6..40 pt
};

// The gnuplot script that draws `figure` from `data_file` into `output` (terminal by the output's
// extension: .svg -> svg, .png -> pngcairo). Axes carry the panels' labels with units; every
// series is in the legend; peaks are marked and labelled. Fails (usage) for another extension.
Expected<std::string> gnuplot_script(const Figure& figure, const std::string& data_file,
                                     const std::filesystem::path& output, const GnuplotOptions& options = {});

// The data file the script reads: one block per panel (x then one column per series, NaN as
// "NaN"), then one block of peaks (x y label) per panel, blocks separated by two blank lines.
std::string gnuplot_data(const Figure& figure);

// Draws `figure` into `output` (.svg or .png) atomically. Fails: usage (extension, options), io
// (gnuplot could not run or failed: its first error line is in the message; output unwritable).
Status plot_figure(const Figure& figure, const std::filesystem::path& output, const GnuplotOptions& options = {});

// make_report_data(processed, file) then plot_figure of the figure `figure_id` (figure_ids()).
// Fails (usage) on an unknown id, as make_report_data, or as plot_figure.
Status plot_flight(const Capture& processed, const std::string& file, const std::string& figure_id,
                   const std::filesystem::path& output, const GnuplotOptions& options = {});

}  // namespace papilio::report
