#include <papilio/io/pose_tables.hpp>

#include <fmt/format.h>

#include "io/detail/csv_cells.hpp"
#include "io/detail/pose_columns.hpp"
#include "io/detail/table_rows.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

using Row = std::vector<std::string>;

struct DlcHeader {
  Row scorer, individuals, bodyparts, coords;
};

Row copy_cells(const detail::CsvCells& cells) {
  Row row;
  for (std::size_t c = 0; c < cells.size(); ++c) row.emplace_back(cells.at(c));
  return row;
}

std::string cell(const Row& row, std::size_t c) { return c < row.size() ? row[c] : std::string(); }

// The rows scorer, [individuals], bodyparts, coords, told by their first cell.
Expected<DlcHeader> read_header(detail::LineCursor& cursor, detail::CsvCells& cells, const std::string& source) {
  DlcHeader header;
  std::string_view line;
  while (header.coords.empty()) {
    if (!cursor.next(line))
      return bad_data(fmt::format("{}: line {}: the file ends before the 'coords,x,y,z,...' header row (a truncated "
                                  "DeepLabCut CSV)", source, cursor.line_number() + 1));
    cells.split(line);
    const std::string tag = detail::lower(cells.at(0));
    Row* row = tag == "scorer" ? &header.scorer : tag == "individuals" ? &header.individuals
             : tag == "bodyparts" ? &header.bodyparts : tag == "coords" ? &header.coords : nullptr;
    if (!row)
      return bad_data(fmt::format("{}: line {}: expected the header row scorer, individuals, bodyparts or coords, "
                                  "found {}", source, cursor.line_number(), detail::quote(cells.at(0))));
    *row = copy_cells(cells);
  }
  if (header.bodyparts.empty())
    return bad_data(fmt::format("{}: line {}: no 'bodyparts' row before 'coords'", source, cursor.line_number()));
  return header;
}

std::string marker_name(const DlcHeader& h, std::size_t c) {
  const std::string part = cell(h.bodyparts, c);
  return h.individuals.empty() ? part : cell(h.individuals, c) + ":" + part;
}

Expected<detail::TablePlan> plan_of(const DlcHeader& h, const std::string& source, std::size_t line) {
  detail::TablePlan plan;
  plan.frame_column = 0;
  std::size_t n = h.coords.size();
  while (n > 1 && h.coords[n - 1].empty()) --n;
  for (std::size_t c = 1; c < n; c += 3) {
    const std::string found = cell(h.coords, c) + "," + cell(h.coords, c + 1) + "," + cell(h.coords, c + 2);
    if (detail::lower(found).find("likelihood") != std::string::npos)
      return bad_data(fmt::format("{}: line {}: coords {}: a 2D DeepLabCut file (x, y, likelihood); papilio needs "
                                  "the 3D one (x, y, z) from triangulation", source, line, found));
    const bool same = marker_name(h, c + 1) == marker_name(h, c) && marker_name(h, c + 2) == marker_name(h, c);
    if (detail::lower(found) != "x,y,z" || !same)
      return bad_data(fmt::format("{}: line {}: column {}: expected coords x, y, z of one body part, found {}",
                                  source, line, c + 1, found));
    plan.names.push_back(marker_name(h, c));
    plan.xyz_columns.push_back({c, c + 1, c + 2});
  }
  if (plan.names.empty()) return bad_data(fmt::format("{}: line {}: no body parts", source, line));
  return plan;
}

}  // namespace

bool looks_like_dlc3d_csv(std::string_view head) {
  detail::CsvCells cells;
  cells.split(detail::first_line(head));
  return detail::lower(cells.at(0)) == "scorer";
}

Expected<Capture> parse_dlc3d_csv(std::string_view text, const ParseContext& context) {
  const std::string& source = context.source;
  detail::LineCursor cursor(detail::strip_bom(text));
  detail::CsvCells cells;
  PAPILIO_TRY(const DlcHeader header, read_header(cursor, cells, source));
  PAPILIO_TRY(const detail::TablePlan plan, plan_of(header, source, cursor.line_number()));
  PAPILIO_TRY(Capture capture, detail::read_point_rows(cursor, plan, context, "DeepLabCut 3D"));
  if (!header.scorer.empty()) capture.metadata["dlc_scorer"] = cell(header.scorer, 1);
  if (!header.individuals.empty()) capture.metadata["dlc_multi_animal"] = "true";
  return capture;
}

}  // namespace papilio::io
