#include <papilio/io/pose_tables.hpp>

#include <map>

#include <fmt/format.h>

#include "io/detail/csv_cells.hpp"
#include "io/detail/pose_columns.hpp"
#include "io/detail/table_rows.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

using ColumnIndex = std::map<std::string, std::size_t, std::less<>>;

ColumnIndex index_columns(const detail::CsvCells& cells) {
  ColumnIndex index;
  for (std::size_t c = 0; c < cells.size(); ++c) index.emplace(std::string(cells.at(c)), c);
  return index;
}

// Body parts in the order of their _x columns, each with its _y and _z.
std::vector<std::string> body_parts(const detail::CsvCells& cells, const ColumnIndex& index) {
  std::vector<std::string> parts;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto base = detail::base_of(cells.at(c), "_x");
    if (base && index.count(std::string(*base) + "_y") && index.count(std::string(*base) + "_z"))
      parts.emplace_back(*base);
  }
  return parts;
}

bool has_anipose_extra(const std::string& part, const ColumnIndex& index) {
  return index.count(part + "_error") || index.count(part + "_score") || index.count(part + "_ncams");
}

Expected<detail::TablePlan> plan_of(const detail::CsvCells& cells, const std::string& source) {
  const ColumnIndex index = index_columns(cells);
  detail::TablePlan plan;
  for (const std::string& part : body_parts(cells, index)) {
    plan.names.push_back(part);
    plan.xyz_columns.push_back({index.at(part + "_x"), index.at(part + "_y"), index.at(part + "_z")});
    const auto error = index.find(part + "_error");
    plan.residual_columns.push_back(error == index.end() ? std::nullopt : std::optional<std::size_t>(error->second));
  }
  if (plan.names.empty())
    return bad_data(source + ": line 1: no <part>_x,<part>_y,<part>_z columns (an Anipose pose-3d CSV has them)");
  if (const auto fnum = index.find("fnum"); fnum != index.end()) plan.frame_column = fnum->second;
  return plan;
}

// M_00..M_22 and center_0..2 of the first row: the axes Anipose applied (constant over a file).
void record_axes(detail::LineCursor cursor, const detail::CsvCells& header, Capture& capture) {
  const ColumnIndex index = index_columns(header);
  detail::CsvCells cells;
  std::string_view line;
  while (cursor.next(line) && detail::count_filled(cells.split(line)) == 0) {
  }
  std::string matrix, center;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      if (const auto it = index.find(fmt::format("M_{}{}", i, j)); it != index.end())
        matrix += (matrix.empty() ? "" : " ") + std::string(cells.at(it->second));
    if (const auto it = index.find(fmt::format("center_{}", i)); it != index.end())
      center += (center.empty() ? "" : " ") + std::string(cells.at(it->second));
  }
  if (!matrix.empty()) capture.metadata["anipose_M"] = matrix;
  if (!center.empty()) capture.metadata["anipose_center"] = center;
}

}  // namespace

bool looks_like_anipose_csv(std::string_view head) {
  detail::CsvCells cells;
  cells.split(detail::first_line(head));
  const ColumnIndex index = index_columns(cells);
  for (const std::string& part : body_parts(cells, index))
    if (has_anipose_extra(part, index) || index.count("fnum")) return true;
  return false;
}

Expected<Capture> parse_anipose_csv(std::string_view text, const ParseContext& context) {
  detail::CsvCells header;
  PAPILIO_TRY(detail::LineCursor cursor, detail::first_line_cells(text, header, context.source));
  PAPILIO_TRY(const detail::TablePlan plan, plan_of(header, context.source));
  const detail::LineCursor first_row = cursor;
  PAPILIO_TRY(Capture capture, detail::read_point_rows(cursor, plan, context, "Anipose"));
  record_axes(first_row, header, capture);
  if (capture.has_quality()) capture.metadata["residual_units"] = "px";
  return capture;
}

}  // namespace papilio::io
