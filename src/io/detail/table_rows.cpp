#include "io/detail/table_rows.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace papilio::io::detail {
namespace {

bool is_missing_cell(std::string_view text, const TablePlan& plan) {
  return text.empty() || std::find(plan.missing.begin(), plan.missing.end(), text) != plan.missing.end();
}

Status parse_cell(const CsvCells& cells, std::size_t c, const TablePlan& plan, const std::string& source,
                  std::size_t line, double& out) {
  const std::string_view text = cells.at(c);
  if (is_missing_cell(text, plan)) return {};
  if (!parse_double(text, out))
    return bad_data(fmt::format("{}: line {}: column {}: not a number: {}", source, line, c + 1, quote(text)));
  return {};
}

// A frame number: a whole number, written as an integer or as a double with no fraction.
bool parse_frame_number(std::string_view text, std::size_t& number) {
  if (parse_size(text, number)) return true;
  double value = 0;
  if (!parse_double(text, value) || !(value >= 0) || value > 9e15 || value != std::floor(value)) return false;
  number = std::size_t(value);
  return true;
}

Status parse_values(const CsvCells& cells, const TablePlan& plan, const std::string& source, std::size_t line,
                    double* row, TableData& data) {
  for (std::size_t m = 0; m < plan.xyz_columns.size(); ++m) {
    for (std::size_t k = 0; k < 3; ++k)
      PAPILIO_CHECK(parse_cell(cells, plan.xyz_columns[m][k], plan, source, line, row[3 * m + k]));
    if (plan.residual_columns.empty() || !plan.residual_columns[m]) continue;
    double residual = k_nan;
    PAPILIO_CHECK(parse_cell(cells, *plan.residual_columns[m], plan, source, line, residual));
    if (std::isfinite(residual)) data.residuals.emplace_back(data.builder.n_frames() - 1, m, float(residual));
  }
  return {};
}

void note_time(const CsvCells& cells, const TablePlan& plan, TableData& data) {
  double time_s = k_nan;
  if (!plan.time_column || !parse_double(cells.at(*plan.time_column), time_s) || !std::isfinite(time_s)) return;
  if (!data.first_time_s) data.first_time_s = time_s;
  data.last_time_s = time_s;
}

Status parse_row(const CsvCells& cells, const TablePlan& plan, const std::string& source, std::size_t line,
                 TableData& data) {
  std::size_t number = data.n_rows() == 0 ? 0 : data.last_number + 1;
  if (plan.frame_column && !parse_frame_number(cells.at(*plan.frame_column), number))
    return bad_data(fmt::format("{}: line {}: column {}: frame number {} is not a whole number", source, line,
                                *plan.frame_column + 1, quote(cells.at(*plan.frame_column))));
  PAPILIO_TRY(double* row, data.placer.place(number, data.builder, source, line));
  if (data.n_rows() == 1) data.first_number = number;
  data.last_number = number;
  note_time(cells, plan, data);
  data.n_short += cells.size() <= plan.last_column() ? 1 : 0;
  for (std::size_t c = plan.last_column() + 1; c < cells.size() && !data.has_extra_values; ++c)
    data.has_extra_values = !cells.at(c).empty();
  return parse_values(cells, plan, source, line, row, data);
}

}  // namespace

std::size_t TablePlan::last_column() const {
  std::size_t last = 0;
  for (const auto& xyz : xyz_columns) last = std::max({last, xyz[0], xyz[1], xyz[2]});
  for (const auto& r : residual_columns)
    if (r) last = std::max(last, *r);
  if (frame_column) last = std::max(last, *frame_column);
  if (time_column) last = std::max(last, *time_column);
  return last;
}

std::optional<double> TableData::rate_from_time() const {
  if (!first_time_s || !last_time_s || last_number <= first_number || !(*last_time_s > *first_time_s))
    return std::nullopt;
  const double rate = double(last_number - first_number) / (*last_time_s - *first_time_s);
  return std::isfinite(rate) && rate > 0 ? std::optional<double>(rate) : std::nullopt;
}

Capture TableData::finish(double rate_hz, double scale, double residual_scale, const std::string& source) {
  builder.scale(scale);
  Capture capture = builder.finish(rate_hz, source);
  if (residuals.empty()) return capture;
  capture.enable_quality();
  for (const auto& [frame, marker, value] : residuals)
    if (!capture.is_missing(frame, marker)) capture.set_quality(frame, marker, float(value * residual_scale), 0);
  return capture;
}

void TableData::add_warnings(const std::string& source, Capture& capture) const {
  if (const std::string jump = placer.warning(source); !jump.empty()) capture.warnings.push_back(jump);
  if (n_short > 0)
    capture.warnings.push_back(fmt::format("{}: {} {} before the last column; the cells not there are read as "
                                           "missing", source, n_short, n_short == 1 ? "row ends" : "rows end"));
  if (has_extra_values) capture.warnings.push_back(source + ": values beyond the header's columns are ignored");
}

Expected<TableData> read_table_rows(LineCursor& cursor, CsvCells& cells, const TablePlan& plan,
                                    const std::string& source) {
  TableData data;
  std::vector<Marker> markers;
  for (const std::string& name : plan.names) markers.push_back({name, Role::other});
  data.builder = CaptureBuilder(std::move(markers));
  std::string_view line;
  while (cursor.next(line)) {
    if (!plan.comment.empty() && trim(line).substr(0, plan.comment.size()) == plan.comment) continue;
    cells.split(line);
    if (count_filled(cells.cells()) == 0) continue;
    PAPILIO_CHECK(parse_row(cells, plan, source, cursor.line_number(), data));
  }
  if (data.n_rows() == 0) return bad_data(source + ": no rows of data after the header");
  return data;
}

}  // namespace papilio::io::detail
