#include "io/detail/pose_columns.hpp"

#include <fmt/format.h>

namespace papilio::io::detail {

std::optional<std::string_view> base_of(std::string_view name, std::string_view suffix) {
  if (name.size() <= suffix.size() || name.substr(name.size() - suffix.size()) != suffix) return std::nullopt;
  return name.substr(0, name.size() - suffix.size());
}

Expected<LineCursor> first_line_cells(std::string_view text, CsvCells& cells, const std::string& source) {
  LineCursor cursor(strip_bom(text));
  std::string_view line;
  if (!cursor.next(line)) return bad_data(source + ": empty file");
  cells.split(line);
  return cursor;
}

Expected<Capture> read_point_rows(LineCursor& cursor, const TablePlan& plan, const ParseContext& context,
                                  std::string_view what) {
  if (!context.rate_hz)
    return usage_error(fmt::format("{}: {} files do not state their frame rate; give --rate HZ (the cameras' frames "
                                   "per second)", context.source, what));
  CsvCells cells;
  PAPILIO_TRY(TableData data, read_table_rows(cursor, cells, plan, context.source));
  Capture capture = data.finish(*context.rate_hz, 1.0, 1.0, context.source);
  data.add_warnings(context.source, capture);
  return capture;
}

}  // namespace papilio::io::detail
