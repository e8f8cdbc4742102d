#pragma once
// The report of one flight in one call: the analyze stage's kinematics, spectra and Table 2 row
// turned into the figures of the paper (Figures 8-11), then the self-contained HTML page. What
// `papilio report` and the end of `papilio demo` run.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/report/report_data.hpp>

namespace papilio::report {

// Figures trajectories (8a), velocity (8b), undulation (9a, 9b), flapping (10a), euler (10b) and
// spectrum (11: beta, undulation, yaw/pitch/roll up to 50 Hz, dominant peaks marked), and the
// flight's Table 2 row (paper definitions; papilio's refined estimates in its note), from
// analyze::analyze_flight. `file` names the flight (its "flightNN" number goes in the row).
// Series are NaN where analyze has no value (gaps). Fails (bad_data) as analyze_flight does,
// e.g. without a thorax and both forewings.
Expected<ReportData> make_report_data(const Capture& processed, const std::string& file);

struct ReportSummary {
  std::size_t bytes = 0;
  std::size_t n_panels = 0;           // plots in the page
  std::vector<std::string> warnings;  // e.g. why there are no figures
};

struct FlightReportPage {
  std::string html;       // the whole self-contained page
  ReportSummary summary;  // bytes = html.size()
};

// make_report_data + render_html. When the analysis fails the page still has the trajectories and
// fill summary, and the reason as a warning. `raw` (before the fill) may be null. Never fails.
FlightReportPage render_flight_report(const Capture& processed, const Capture* raw, const std::string& file = "");

// render_flight_report, written atomically. When the analysis fails the page is still written, with the
// trajectories and fill summary and the reason as a warning. `raw` (before the fill) may be null.
// Fails (io) only when the file cannot be written.
Expected<ReportSummary> write_flight_report(const std::filesystem::path& path, const Capture& processed,
                                            const Capture* raw, const std::string& file = "");

}  // namespace papilio::report
