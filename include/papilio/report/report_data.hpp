#pragma once
// What the report and `papilio plot` draw besides the trajectories: the paper's Figures 8-11 as
// panels of series, and the flight's Table 2 row. Filled from the analyze stage by
// make_report_data (flight_report.hpp); any caller may build one by hand.
#include <string>
#include <vector>

namespace papilio::report {

struct PlotSeries {
  std::string name;             // legend text, e.g. "v_x"
  std::vector<double> values;   // one per x; NaN = no value (a gap in the line)
  bool is_dashed = false;       // e.g. a mean or a trend
};

// A marked point (a spectrum peak), in the panel's units.
struct PlotPeak {
  double x = 0.0;
  double y = 0.0;
  std::string label;
};

struct PlotPanel {
  std::string title;
  std::string x_label;  // with unit, e.g. "time [s]"
  std::string y_label;  // with unit, e.g. "velocity [m/s]"
  std::vector<double> x;
  std::vector<PlotSeries> series;
  std::vector<PlotPeak> peaks;
};

// One figure of `papilio plot --figure ID`; ids: trajectories, velocity, undulation, flapping,
// euler, spectrum.
struct Figure {
  std::string id;
  std::string title;
  std::vector<PlotPanel> panels;
  std::string note;
};

// The flight's row of the paper's Table 2 (columns with units), as display text.
struct TableRow {
  std::vector<std::string> columns;
  std::vector<std::string> values;
  std::string note;
};

struct ReportData {
  std::string title;  // empty: the capture's source name
  std::vector<Figure> figures;
  TableRow table2;
  std::vector<std::string> warnings;
};

// The figure ids `papilio plot` accepts, in the order the report shows them.
const std::vector<std::string>& figure_ids();

// The figure with this id, or nullptr.
const Figure* find_figure(const ReportData& data, const std::string& id);

}  // namespace papilio::report
