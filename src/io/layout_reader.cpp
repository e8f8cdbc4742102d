#include <papilio/io/layout_reader.hpp>

#include <fmt/format.h>

#include <papilio/io/frame_conversion.hpp>

#include "io/detail/csv_cells.hpp"
#include "io/detail/table_rows.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

using Header = std::vector<std::string>;

std::string listed(const Header& header) {
  std::string out;
  for (std::size_t c = 0; c < header.size() && c < 12; ++c) out += (out.empty() ? "'" : ", '") + header[c] + "'";
  return header.size() > 12 ? out + ", ..." : out;
}

// A column by number, or by its exact name in the header, else by its name ignoring case.
Expected<std::size_t> resolve(const ColumnRef& ref, const Header& header, const std::string& source) {
  if (ref.number > 0) return ref.number - 1;
  if (header.empty())
    return usage_error(fmt::format("{}: layout: column '{}' is named but the layout has no header_line; give its "
                                   "number", source, ref.name));
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == ref.name) return c;
  for (std::size_t c = 0; c < header.size(); ++c)
    if (detail::lower(header[c]) == detail::lower(ref.name)) return c;
  return usage_error(fmt::format("{}: layout: no column '{}' in the header line (columns: {})", source, ref.name,
                                 listed(header)));
}

// Reads up to the header line (keeping its cells) and to the line before the first data line.
Expected<Header> skip_to_data(const TableLayout& layout, detail::LineCursor& cursor, detail::CsvCells& cells,
                              const std::string& source) {
  Header header;
  const std::size_t first_data = layout.first_data_line ? layout.first_data_line : layout.header_line + 1;
  std::string_view line;
  while (cursor.line_number() + 1 < first_data) {
    if (!cursor.next(line))
      return bad_data(fmt::format("{}: line {}: the file ends before the layout's first data line {}", source,
                                  cursor.line_number() + 1, first_data));
    if (cursor.line_number() != layout.header_line) continue;
    cells.split(line);
    for (std::size_t c = 0; c < cells.size(); ++c) header.emplace_back(cells.at(c));
  }
  return header;
}

Expected<detail::TablePlan> plan_of(const TableLayout& layout, const Header& header, const std::string& source) {
  detail::TablePlan plan;
  for (const LayoutMarker& m : layout.markers) {
    plan.names.push_back(m.name);
    PAPILIO_TRY(const std::size_t x, resolve(m.x, header, source));
    PAPILIO_TRY(const std::size_t y, resolve(m.y, header, source));
    PAPILIO_TRY(const std::size_t z, resolve(m.z, header, source));
    plan.xyz_columns.push_back({x, y, z});
  }
  if (layout.frame_column) {
    PAPILIO_TRY(plan.frame_column, resolve(*layout.frame_column, header, source));
  }
  if (layout.time_column) {
    PAPILIO_TRY(plan.time_column, resolve(*layout.time_column, header, source));
  }
  plan.missing = layout.missing;
  plan.comment = layout.comment;
  return plan;
}

Expected<double> rate_of(const TableLayout& layout, const detail::TableData& data, const ParseContext& context) {
  if (context.rate_hz) return *context.rate_hz;
  if (layout.rate_hz) return *layout.rate_hz;
  if (const auto rate = data.rate_from_time()) return *rate;
  return usage_error(context.source + ": the layout gives no rate_hz and no time column tells it; give --rate HZ");
}

}  // namespace

Expected<Capture> parse_layout_table(std::string_view text, const ParseContext& context) {
  if (!context.layout) return usage_error(context.source + ": format 'layout' needs --layout FILE.json");
  const TableLayout& layout = *context.layout;
  PAPILIO_CHECK(layout.validate(context.source));
  detail::LineCursor cursor(detail::strip_bom(text));
  detail::CsvCells cells(layout.delimiter_char());
  PAPILIO_TRY(const Header header, skip_to_data(layout, cursor, cells, context.source));
  PAPILIO_TRY(const detail::TablePlan plan, plan_of(layout, header, context.source));
  PAPILIO_TRY(detail::TableData data, detail::read_table_rows(cursor, cells, plan, context.source));
  PAPILIO_TRY(const double rate, rate_of(layout, data, context));
  PAPILIO_CHECK(detail::check_file_rate(rate, context.source));
  Capture capture = data.finish(rate, *mm_per_unit(layout.units), 1.0, context.source);
  data.add_warnings(context.source, capture);
  for (std::size_t m = 0; m < layout.markers.size(); ++m)
    if (layout.markers[m].role) capture.marker(m).role = *layout.markers[m].role;
  capture.metadata["units"] = short_unit_name(layout.units);
  capture.metadata["up_axis"] = std::string(to_string(*up_axis_from_string(layout.up_axis)));
  return capture;
}

}  // namespace papilio::io
