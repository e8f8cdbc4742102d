#include <papilio/io/table_layout.hpp>

#include <algorithm>
#include <array>
#include <map>

#include <fmt/format.h>

#include "io/detail/csv_cells.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

constexpr std::size_t k_sample_lines = 60;

struct SampleLine {
  std::size_t number = 0;  // 1-based
  std::string_view text;
};

std::vector<SampleLine> sample(std::string_view text) {
  std::vector<SampleLine> lines;
  detail::LineCursor cursor(detail::strip_bom(text));
  std::string_view line;
  while (lines.size() < k_sample_lines && cursor.next(line))
    if (!detail::trim(line).empty()) lines.push_back({cursor.line_number(), line});
  if (!cursor.at_end() && lines.size() > 1) lines.pop_back();  // the sample may cut the last line
  return lines;
}

using Cells = std::vector<std::string>;

Cells cells_of(std::string_view line, char delimiter) {
  detail::CsvCells cells(delimiter);
  cells.split(line);
  Cells out;
  for (std::size_t c = 0; c < cells.size(); ++c) out.emplace_back(cells.at(c));
  return out;
}

bool is_number_or_blank(const std::string& cell) {
  double v = 0;
  return cell.empty() || detail::parse_double(cell, v);
}

bool is_numeric_row(std::string_view line, char delimiter) {
  const Cells cells = cells_of(line, delimiter);
  const bool any = std::any_of(cells.begin(), cells.end(), [](const std::string& c) { return !c.empty(); });
  return any && std::all_of(cells.begin(), cells.end(), is_number_or_blank);
}

// The delimiter that splits the last lines (the later half, at most 10: past any preamble) alike
// into the most cells; whitespace when none does.
char guess_delimiter(const std::vector<SampleLine>& lines) {
  char best = ' ';
  std::size_t best_cells = 1;
  const std::size_t from = lines.size() - std::min<std::size_t>(10, (lines.size() + 1) / 2);
  for (char d : {',', '\t', ';', '|'}) {
    const std::size_t n = cells_of(lines[from].text, d).size();
    bool same = n > 1;
    for (std::size_t i = from; i < lines.size() && same; ++i) same = cells_of(lines[i].text, d).size() == n;
    if (same && n > best_cells) best = d, best_cells = n;
  }
  return best;
}

// A column name ending in an axis letter after a separator ("T_x", "wing.Y", "RW X", "T:z") or
// as a capital after a small letter ("thoraxX"): the marker's name and the axis 0..2.
std::optional<std::pair<std::string, int>> axis_name(std::string_view name) {
  if (name.size() < 2) return std::nullopt;
  const char last = name.back();
  const int axis = last == 'x' || last == 'X' ? 0 : last == 'y' || last == 'Y' ? 1 : last == 'z' || last == 'Z' ? 2 : -1;
  if (axis < 0) return std::nullopt;
  const char before = name[name.size() - 2];
  if (before == '_' || before == '.' || before == ' ' || before == ':' || before == '-') {
    const std::string_view base = detail::trim(name.substr(0, name.size() - 2));
    return base.empty() ? std::nullopt : std::optional(std::pair{std::string(base), axis});
  }
  if (last >= 'X' && last <= 'Z' && before >= 'a' && before <= 'z')
    return std::pair{std::string(name.substr(0, name.size() - 1)), axis};
  return std::nullopt;
}

bool is_frame_name(std::string_view name) {
  static const std::array<std::string_view, 8> k = {"frame", "frames", "frame#", "frame number", "frame_number",
                                                    "fnum", "frame_no", "index"};
  return std::find(k.begin(), k.end(), detail::lower(name)) != k.end();
}

bool is_time_name(std::string_view name) {
  const std::string n = detail::lower(name);
  return n == "t" || n == "seconds" || n == "timestamp" || n.rfind("time", 0) == 0;
}

ColumnRef ref(const Cells& header, std::size_t c) {
  return c >= header.size() || header[c].empty() ? ColumnRef{"", c + 1} : ColumnRef{std::string(header[c]), 0};
}

// Markers from names <m>_x <m>_y <m>_z wherever they stand, in the order of their x columns.
void markers_by_name(const Cells& header, TableLayout& layout) {
  std::map<std::string, std::array<std::optional<std::size_t>, 3>> found;
  std::vector<std::string> order;
  for (std::size_t c = 0; c < header.size(); ++c)
    if (const auto a = axis_name(header[c])) {
      auto& slot = found[a->first][std::size_t(a->second)];
      if (!slot) slot = c;
      if (a->second == 0) order.push_back(a->first);
    }
  for (const std::string& name : order)
    if (const auto& xyz = found[name]; xyz[0] && xyz[1] && xyz[2])
      layout.markers.push_back({name, ref(header, *xyz[0]), ref(header, *xyz[1]), ref(header, *xyz[2]), {}});
}

// Without axis names: consecutive triples of the columns that are neither frame nor time.
void markers_by_triples(const Cells& header, std::size_t n_columns, TableLayout& layout) {
  std::vector<std::size_t> free;
  for (std::size_t c = 0; c < n_columns; ++c) {
    const bool is_frame = layout.frame_column && layout.frame_column->describe() == ref(header, c).describe();
    const bool is_time = layout.time_column && layout.time_column->describe() == ref(header, c).describe();
    if (!is_frame && !is_time) free.push_back(c);
  }
  for (std::size_t k = 0; k + 2 < free.size(); k += 3)
    layout.markers.push_back({fmt::format("M{}", k / 3 + 1), ref(header, free[k]), ref(header, free[k + 1]),
                              ref(header, free[k + 2]), {}});
  if (free.size() % 3 != 0)
    layout.notes.push_back(fmt::format("{} column(s) left over after the triples: check the markers", free.size() % 3));
}

void find_frame_and_time(const Cells& header, TableLayout& layout) {
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (!layout.frame_column && is_frame_name(header[c])) layout.frame_column = ref(header, c);
    else if (!layout.time_column && is_time_name(header[c])) layout.time_column = ref(header, c);
  }
}

void add_notes(TableLayout& layout) {
  layout.notes.insert(layout.notes.begin(),
                      {"guessed by papilio inspect: check every entry, then read the file with --layout THIS.json",
                       "units (mm) and up_axis (+z) are placeholders: set what the file holds"});
  if (!layout.rate_hz && !layout.time_column) layout.notes.push_back("no time column: set rate_hz or give --rate");
}

}  // namespace

TableLayout guess_layout(std::string_view text) {
  TableLayout layout;
  const std::vector<SampleLine> lines = sample(text);
  if (lines.empty()) return layout;
  const char delimiter = guess_delimiter(lines);
  layout.delimiter = delimiter == ' ' ? "whitespace" : std::string(1, delimiter);
  std::size_t first_data = lines.size();
  while (first_data > 0 && is_numeric_row(lines[first_data - 1].text, delimiter)) --first_data;
  Cells header;
  layout.header_line = 0;
  if (first_data > 0) {
    layout.header_line = lines[first_data - 1].number;
    header = cells_of(lines[first_data - 1].text, delimiter);
  }
  layout.first_data_line = first_data < lines.size() ? lines[first_data].number : layout.header_line + 1;
  find_frame_and_time(header, layout);
  markers_by_name(header, layout);
  if (layout.markers.empty())
    markers_by_triples(header, first_data < lines.size() ? cells_of(lines[first_data].text, delimiter).size() : 0,
                       layout);
  add_notes(layout);
  return layout;
}

}  // namespace papilio::io
