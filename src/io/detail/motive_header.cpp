#include "io/detail/motive_header.hpp"

#include <algorithm>
#include <array>
#include <map>

#include <fmt/format.h>

namespace papilio::io::detail {
namespace {

using Row = std::vector<std::string>;

// A header row kept by what it holds; the cells of a row are copied (the splitter reuses them).
struct RawHeader {
  std::vector<std::pair<std::string, std::string>> keys;
  Row types, names, ids, parents, measures, axes;
  std::size_t axis_line = 0;
};

constexpr std::size_t k_max_header_lines = 64;

Row copy_cells(const CsvCells& cells) {
  Row row;
  for (std::size_t c = 0; c < cells.size(); ++c) row.emplace_back(cells.at(c));
  return row;
}

std::string cell(const Row& row, std::size_t c) { return c < row.size() ? row[c] : std::string(); }

bool is_measure_row(const CsvCells& cells) {
  return cells.at(0).empty() && cells.at(1).empty() && count_filled(cells.cells()) > 0;
}

void read_keys(const CsvCells& cells, RawHeader& raw) {
  for (std::size_t c = 0; c < cells.size(); c += 2)
    if (!cells.at(c).empty()) raw.keys.emplace_back(std::string(cells.at(c)), std::string(cells.at(c + 1)));
}

// Files one non-blank header line into `raw`; true once it was the axis row.
bool file_row(const CsvCells& cells, bool is_first, RawHeader& raw) {
  const std::string tag = lower(cells.at(1));
  if (cells.at(0) == "Frame") {
    raw.axes = copy_cells(cells);
    return true;
  }
  if (cells.at(0).empty() && tag == "type") raw.types = copy_cells(cells);
  else if (cells.at(0).empty() && tag == "name") raw.names = copy_cells(cells);
  else if (cells.at(0).empty() && tag == "id") raw.ids = copy_cells(cells);
  else if (cells.at(0).empty() && tag == "parent") raw.parents = copy_cells(cells);
  else if (is_measure_row(cells)) raw.measures = copy_cells(cells);
  else if (is_first) read_keys(cells, raw);
  return false;
}

Expected<RawHeader> read_raw(LineCursor& cursor, CsvCells& cells, const std::string& source) {
  RawHeader raw;
  std::string_view line;
  bool is_first = true;
  for (std::size_t n = 0; n < k_max_header_lines; ++n) {
    if (!cursor.next(line))
      return bad_data(fmt::format("{}: line {}: the file ends in its header, before the 'Frame,Time (Seconds),X,Y,Z,...' "
                                  "row (a truncated Motive CSV)", source, cursor.line_number() + 1));
    cells.split(line);
    if (count_filled(cells.cells()) == 0) continue;
    if (file_row(cells, is_first, raw)) {
      raw.axis_line = cursor.line_number();
      return raw;
    }
    is_first = false;
  }
  return bad_data(fmt::format("{}: no 'Frame,Time (Seconds),X,Y,Z,...' row in the first {} lines: not a Motive CSV "
                              "export", source, k_max_header_lines));
}

bool is_known_type(const std::string& type) {
  static const std::array<std::string_view, 5> k_types = {"marker", "rigid body", "rigid body marker", "bone",
                                                          "bone marker"};
  const std::string t = lower(type);
  return std::find(k_types.begin(), k_types.end(), t) != k_types.end();
}

// The identity of a column: type, name and ID (the rows that say which object it belongs to).
std::string object_of(const RawHeader& raw, std::size_t c) {
  return cell(raw.types, c) + '\x1f' + cell(raw.names, c) + '\x1f' + cell(raw.ids, c);
}

std::string default_name(const RawHeader& raw, std::size_t c, std::size_t k) {
  const std::string type = raw.types.empty() ? "Marker" : cell(raw.types, c);
  const std::string id = cell(raw.ids, c);
  return id.empty() ? fmt::format("{} {}", type, k) : fmt::format("{} {}", type, id);
}

Status add_position(const RawHeader& raw, std::size_t c, const std::string& source, MotiveHeader& header) {
  static const std::array<std::string_view, 3> k_xyz = {"x", "y", "z"};
  std::string found;
  bool is_triple = c + 2 < raw.axes.size();
  for (std::size_t k = 0; k < 3; ++k) {
    const bool same_object = k == 0 || (c + k < raw.axes.size() && object_of(raw, c + k) == object_of(raw, c) &&
                                        lower(cell(raw.measures, c + k)) == "position");
    if (same_object && c + k < raw.axes.size()) found += (found.empty() ? "" : ", ") + cell(raw.axes, c + k);
    is_triple = is_triple && same_object && lower(cell(raw.axes, c + k)) == k_xyz[k];
  }
  const std::string type = raw.types.empty() ? "Marker" : cell(raw.types, c);
  std::string name = cell(raw.names, c);
  if (name.empty()) name = default_name(raw, c, header.markers.size() + 1);
  if (!is_triple)
    return bad_data(fmt::format("{}: line {}: column {}: {} '{}' has Position {} instead of X, Y, Z", source,
                                raw.axis_line, c + 1, type, name, found.empty() ? "nothing" : found));
  const bool is_marker = lower(type) == "marker";
  header.markers.push_back({name, type, cell(raw.ids, c), c, std::nullopt, !is_marker});
  header.last_column = std::max(header.last_column, c + 2);
  return {};
}

void attach_error(const RawHeader& raw, std::size_t c, MotiveHeader& header) {
  for (MotiveMarkerColumns& m : header.markers)
    if (object_of(raw, m.x_column) == object_of(raw, c)) {
      m.error_column = c;
      header.last_column = std::max(header.last_column, c);
      return;
    }
  header.ignored.push_back(fmt::format("Mean Marker Error of '{}' (column {}: no position)", cell(raw.names, c), c + 1));
}

Status read_columns(const RawHeader& raw, const std::string& source, MotiveHeader& header) {
  std::vector<std::size_t> error_columns;
  for (std::size_t c = 2; c < raw.axes.size(); ++c) {
    const std::string measure = lower(cell(raw.measures, c));
    const std::string type = raw.types.empty() ? "Marker" : cell(raw.types, c);
    if (measure.empty() && cell(raw.axes, c).empty()) continue;  // a last empty cell
    if (!is_known_type(type)) {
      header.ignored.push_back(fmt::format("{} (column {}, type '{}')", cell(raw.names, c), c + 1, type));
      continue;
    }
    if (measure == "position") {
      PAPILIO_CHECK(add_position(raw, c, source, header));
      c += 2;
    } else if (measure == "rotation") {
      ++header.n_rotation_columns;
    } else if (measure == "marker quality") {
      ++header.n_quality_columns;
    } else if (measure == "mean marker error") {
      error_columns.push_back(c);
    } else {
      header.ignored.push_back(fmt::format("'{}' {} (column {})", cell(raw.names, c), cell(raw.measures, c), c + 1));
    }
  }
  for (std::size_t c : error_columns) attach_error(raw, c, header);
  if (header.markers.empty())
    return bad_data(fmt::format("{}: line {}: no Position columns: the export holds no marker positions", source,
                                raw.axis_line));
  return {};
}

// Names that repeat: types other than Marker get theirs in brackets, then a number if still needed.
void disambiguate(std::vector<MotiveMarkerColumns>& markers) {
  std::map<std::string, std::size_t> uses;
  for (const auto& m : markers) ++uses[m.name];
  for (auto& m : markers)
    if (uses[m.name] > 1 && lower(m.type) != "marker") m.name += " (" + lower(m.type) + ")";
  std::map<std::string, std::size_t> seen;
  for (auto& m : markers)
    if (const std::size_t k = ++seen[m.name]; k > 1) m.name += fmt::format(" ({})", k);
}

// The cells of the first non-blank line when it is a row of numbers starting with a frame number.
std::optional<std::size_t> numeric_first_row(LineCursor cursor, CsvCells& cells) {
  std::string_view line;
  while (cursor.next(line)) {
    cells.split(line);
    if (count_filled(cells.cells()) == 0) continue;
    std::size_t frame = 0, n = cells.size();
    while (n > 0 && cells.at(n - 1).empty()) --n;
    if (!parse_size(cells.at(0), frame)) return std::nullopt;
    for (std::size_t c = 1; c < n; ++c) {
      double v = 0;
      if (!cells.at(c).empty() && !parse_double(cells.at(c), v)) return std::nullopt;
    }
    return n;
  }
  return std::nullopt;
}

Expected<MotiveHeader> headerless(std::size_t n_cells, const std::string& source) {
  if (n_cells < 5 || (n_cells - 2) % 3 != 0)
    return bad_data(fmt::format("{}: no header rows and {} columns after Frame and Time, not X, Y, Z triples: export "
                                "with the header (rotations cannot be told from positions without it) or describe "
                                "the file with --layout", source, n_cells < 2 ? 0 : n_cells - 2));
  MotiveHeader header;
  header.is_headerless = true;
  for (std::size_t c = 2; c + 2 < n_cells; c += 3)
    header.markers.push_back({fmt::format("Marker {}", header.markers.size() + 1), "Marker", "", c, std::nullopt, false});
  header.last_column = n_cells - 1;
  return header;
}

}  // namespace

std::optional<std::string> MotiveHeader::key(std::string_view name) const {
  for (const auto& [k, v] : keys)
    if (lower(k) == lower(name) && !trim(v).empty()) return v;
  return std::nullopt;
}

Expected<MotiveHeader> read_motive_header(LineCursor& cursor, CsvCells& cells, const std::string& source) {
  if (const auto n_cells = numeric_first_row(cursor, cells)) return headerless(*n_cells, source);
  PAPILIO_TRY(const RawHeader raw, read_raw(cursor, cells, source));
  if (raw.measures.empty())
    return bad_data(fmt::format("{}: line {}: no ',,Rotation,...,Position,...' row before the Frame/Time row: a "
                                "Motive CSV needs it to tell positions from rotations", source, raw.axis_line));
  MotiveHeader header;
  header.keys = raw.keys;
  PAPILIO_CHECK(read_columns(raw, source, header));
  disambiguate(header.markers);
  return header;
}

}  // namespace papilio::io::detail
