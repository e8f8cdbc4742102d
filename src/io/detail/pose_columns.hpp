#pragma once
// Column-name helpers of the point-table readers (io/pose_tables.hpp, the layout guess).
#include <optional>
#include <string>
#include <string_view>

#include <papilio/core/expected.hpp>
#include <papilio/io/parse_context.hpp>

#include "io/detail/table_rows.hpp"

namespace papilio::io::detail {

// "wing_l_x" with suffix "_x" -> "wing_l"; none when `name` does not end with it (exact case).
std::optional<std::string_view> base_of(std::string_view name, std::string_view suffix);

// A cursor past the first line of `text`, whose cells `cells` now holds; bad_data "empty file"
// naming `source` when there is no line.
Expected<LineCursor> first_line_cells(std::string_view text, CsvCells& cells, const std::string& source);

// The rows after `cursor` as `plan` says, into a capture at the rate the user gave (the point
// tables state none: without context.rate_hz a usage error naming `what`, e.g. "DLTdv");
// positions and residuals as read (mm unless --units), the rows' warnings added.
Expected<Capture> read_point_rows(LineCursor& cursor, const TablePlan& plan, const ParseContext& context,
                                  std::string_view what);

}  // namespace papilio::io::detail
