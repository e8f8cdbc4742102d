#pragma once
// The paper's published Table 2 (Chen et al. 2022, Section 6), as reference values only: papilio's
// numbers are computed from the data and printed beside these with the difference.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <papilio/analyze/flight_metrics.hpp>

namespace papilio::analyze {

struct PaperTable2Row {
  int flight = 0;  // the paper's flight number = NN of the public dataset's flightNN.txt
  double length_s = 0.0;
  double flapping_frequency_hz = 0.0;
  double flapping_amplitude_deg = 0.0;
  double undulation_frequency_hz = 0.0;
  double undulation_amplitude_mm = 0.0;
  double velocity_m_s = 0.0;
};

// The six flights of Table 2 (2, 5, 7, 11, 12, 15; flight 15 is not in the public set).
std::span<const PaperTable2Row> paper_table2();
// The paper's bottom row, "Total": mean and sd over all its 18 flights, as two rows.
const PaperTable2Row& paper_table2_mean();
const PaperTable2Row& paper_table2_sd();
// The row of a flight number, if the paper lists it.
std::optional<PaperTable2Row> paper_table2_row(int flight);

// A papilio row in the same shape (NaN where a value is not resolvable).
PaperTable2Row table2_row(const FlightMetrics& m);

// The printed report: per flight its Table 2 row and refined values, the paper's row and the
// difference where the paper has the flight (matched by the number in the file name), messages,
// then mean +- sample sd over the set beside the paper's total row.
std::string format_table2(const std::vector<FlightMetrics>& flights);

}  // namespace papilio::analyze
