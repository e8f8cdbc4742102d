#include <papilio/io/motive_csv.hpp>

#include <fmt/format.h>

#include <papilio/io/frame_conversion.hpp>

#include "io/detail/csv_cells.hpp"
#include "io/detail/motive_header.hpp"
#include "io/detail/table_rows.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

using detail::MotiveHeader;

// Frame in column 1, time in column 2, each marker's X, Y, Z, its Mean Marker Error if any.
detail::TablePlan plan_of(const MotiveHeader& header) {
  detail::TablePlan plan;
  plan.frame_column = 0;
  plan.time_column = 1;
  for (const auto& m : header.markers) {
    plan.names.push_back(m.name);
    plan.xyz_columns.push_back({m.x_column, m.x_column + 1, m.x_column + 2});
    plan.residual_columns.push_back(m.error_column);
  }
  return plan;
}

struct LengthUnits {
  double mm_per_unit = 1000.0;
  std::string name = "m";
  bool is_assumed = true;
};

// Length Units; without it Meters (Motive's default), warned by record_units.
Expected<LengthUnits> length_units(const MotiveHeader& header, const std::string& source) {
  const auto units = header.key("Length Units");
  if (!units) return LengthUnits{};
  const auto mm = mm_per_unit(*units);
  if (!mm)
    return bad_data(fmt::format("{}: Length Units {} is not a known unit (Meters, Centimeters or Millimeters)", source,
                                detail::quote(*units)));
  return LengthUnits{*mm, short_unit_name(*units), false};
}

void record_units(const LengthUnits& units, const std::string& source, Capture& capture) {
  capture.metadata["units"] = units.name;
  if (!units.is_assumed) return;
  capture.metadata["units_assumed"] = "Meters (Motive's default)";
  capture.warnings.push_back(source + ": no Length Units in the file (no header line?): read as Meters, Motive's "
                             "default (give --units if not)");
}

Expected<double> rate_of(const MotiveHeader& header, const detail::TableData& data, const ParseContext& context) {
  if (context.rate_hz) return *context.rate_hz;
  for (const char* key : {"Export Frame Rate", "Capture Frame Rate"}) {
    double rate = 0;
    if (const auto text = header.key(key); text && detail::parse_double(*text, rate)) {
      PAPILIO_CHECK(detail::check_file_rate(rate, context.source + ": " + key));
      return rate;
    }
  }
  if (const auto rate = data.rate_from_time()) return *rate;
  return usage_error(context.source + ": no Export Frame Rate in the file and no time span to tell the rate; give "
                                      "--rate HZ");
}

void record_metadata(const MotiveHeader& header, const detail::TableData& data, Capture& capture) {
  for (const auto& [key, value] : header.keys) {
    std::string name = "motive_";
    for (char c : detail::lower(detail::trim(key))) name.push_back(c == ' ' ? '_' : c);
    if (!detail::trim(value).empty()) capture.metadata[name] = value;
  }
  capture.metadata["motive_first_frame"] = std::to_string(data.first_number);
  if (data.first_time_s) capture.metadata["motive_first_time_s"] = fmt::format("{}", *data.first_time_s);
  if (header.n_rotation_columns > 0)
    capture.metadata["motive_rotation_columns_ignored"] = std::to_string(header.n_rotation_columns);
  if (header.n_quality_columns > 0)
    capture.metadata["motive_marker_quality_columns_ignored"] = std::to_string(header.n_quality_columns);
  if (capture.has_quality()) capture.metadata["residual_units"] = "mm";
}

void add_warnings(const MotiveHeader& header, const detail::TableData& data, const std::string& source,
                  Capture& capture) {
  data.add_warnings(source, capture);
  if (header.is_headerless)
    capture.warnings.push_back(source + ": no header rows: every three columns after Frame and Time are read as one "
                                        "marker's X, Y, Z (Marker 1, 2, ...)");
  std::size_t declared = 0;
  if (const auto total = header.key("Total Exported Frames");
      total && detail::parse_size(*total, declared) && declared != data.n_rows())
    capture.warnings.push_back(fmt::format("{}: Total Exported Frames says {} but the file has {} rows; the rows are "
                                           "read", source, declared, data.n_rows()));
  if (header.ignored.empty()) return;
  std::string list;
  for (const std::string& s : header.ignored) list += (list.empty() ? "" : ", ") + s;
  capture.warnings.push_back(source + ": columns not read: " + list);
}

// Rigid bodies, bones and their markers: solved by Motive from the markers, not seen themselves.
void mark_solved(const MotiveHeader& header, Capture& capture) {
  for (std::size_t m = 0; m < header.markers.size(); ++m)
    if (header.markers[m].is_solved)
      for (std::size_t f = 0; f < capture.n_frames(); ++f)
        if (!capture.is_missing(f, m)) capture.set_fill(f, m, FillMethod::solved);
}

}  // namespace

bool looks_like_motive_csv(std::string_view head) {
  detail::CsvCells cells;
  cells.split(detail::first_line(head));
  return cells.at(0) == "Format Version" || (cells.at(0).empty() && cells.at(1) == "Type");
}

Expected<Capture> parse_motive_csv(std::string_view text, const ParseContext& context) {
  const std::string& source = context.source;
  detail::LineCursor cursor(detail::strip_bom(text));
  detail::CsvCells cells;
  PAPILIO_TRY(const MotiveHeader header, detail::read_motive_header(cursor, cells, source));
  PAPILIO_TRY(const LengthUnits units, length_units(header, source));
  PAPILIO_TRY(detail::TableData data, detail::read_table_rows(cursor, cells, plan_of(header), source));
  PAPILIO_TRY(const double rate, rate_of(header, data, context));
  PAPILIO_CHECK(detail::check_file_rate(rate, source));
  Capture capture = data.finish(rate, units.mm_per_unit, units.mm_per_unit, source);
  record_units(units, source, capture);
  mark_solved(header, capture);
  record_metadata(header, data, capture);
  add_warnings(header, data, source, capture);
  return capture;
}

}  // namespace papilio::io
