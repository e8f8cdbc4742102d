#pragma once
// Figure 11 and the Table 2 row from the analyze stage. Private to src/report.
#include <papilio/analyze/flight_metrics.hpp>
#include <papilio/report/report_data.hpp>

namespace papilio::report::detail {

// Amplitude spectra of beta, the undulation and yaw/pitch/roll up to max_hz, the dominant
// frequencies of analyze (raw bins) marked.
Figure spectrum_figure(const analyze::FlightAnalysis& analysis, double max_hz = 50.0);

// The paper's Table 2 columns (two decimals; "n/a" where not resolvable); papilio's refined
// estimates in the note.
TableRow table2_row(const analyze::FlightMetrics& metrics);

}  // namespace papilio::report::detail
