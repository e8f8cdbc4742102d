#pragma once
// A set of analysed flights: the flat table of columns, mean +- sample sd over flights (the
// paper's bottom row), and the JSON and CSV outputs of `papilio analyze`.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <papilio/analyze/flight_metrics.hpp>

namespace papilio::analyze {

// One scalar column of a flight: key as in the JSON ("pitch_range_deg.min",
// "dominant_frequency_hz.yaw" for nested values); nullopt when not available.
struct Column {
  std::string key;
  std::optional<double> value;
};
std::vector<Column> table_columns(const FlightMetrics& m);

// Mean, sample sd (n - 1) and n over the flights where a column has a value, in column order.
std::vector<std::pair<std::string, Spread>> summarize(const std::vector<FlightMetrics>& flights);

// One flight as JSON (every field of FlightMetrics; the paper's Table 2 row and the difference
// when the flight number is in Table 2; null for values that are not resolvable).
nlohmann::ordered_json flight_json(const FlightMetrics& m);

// {"flights": [...], "summary": {KEY: {"mean", "sd", "n"}}, "definitions": {...}}.
std::string flights_json(const std::vector<FlightMetrics>& flights);

// One row per flight (file, then every column), then rows "mean", "sd" and "n". Empty cells for
// missing values.
std::string flights_csv(const std::vector<FlightMetrics>& flights);

}  // namespace papilio::analyze
