#include "io/detail/csv_cells.hpp"

#include "io/detail/text_scan.hpp"

namespace papilio::io::detail {

std::string_view CsvCells::quoted_cell(std::string_view line, std::size_t& pos) {
  std::string unescaped;
  bool doubled = false;
  ++pos;  // the opening quote
  const std::size_t start = pos;
  while (pos < line.size()) {
    if (line[pos] != '"') {
      unescaped.push_back(line[pos++]);
      continue;
    }
    if (pos + 1 < line.size() && line[pos + 1] == '"') {
      unescaped.push_back('"');
      doubled = true;
      pos += 2;
      continue;
    }
    break;
  }
  const std::string_view inside = line.substr(start, pos - start);
  if (pos < line.size()) ++pos;  // the closing quote
  while (pos < line.size() && line[pos] != m_delimiter) ++pos;  // text after the quote is dropped
  if (!doubled) return inside;
  m_unescaped.push_back(std::move(unescaped));
  return m_unescaped.back();
}

const std::vector<std::string_view>& CsvCells::split(std::string_view line) {
  m_cells.clear();
  m_unescaped.clear();
  if (m_delimiter == ' ') {
    split_whitespace(line, m_cells);
    return m_cells;
  }
  std::size_t pos = 0;
  while (true) {
    std::size_t first = pos;
    while (first < line.size() && (line[first] == ' ' || line[first] == '\t') && line[first] != m_delimiter) ++first;
    if (first < line.size() && line[first] == '"') {
      pos = first;
      m_cells.push_back(quoted_cell(line, pos));
    } else {
      const std::size_t end = line.find(m_delimiter, pos);
      m_cells.push_back(line.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos));
      pos = end == std::string_view::npos ? line.size() : end;
    }
    if (pos >= line.size()) return m_cells;
    ++pos;  // the delimiter
  }
}

std::string_view CsvCells::at(std::size_t index) const {
  return index < m_cells.size() ? trim(m_cells[index]) : std::string_view{};
}

std::size_t count_filled(const std::vector<std::string_view>& cells) {
  std::size_t n = 0;
  for (std::string_view c : cells) n += trim(c).empty() ? 0 : 1;
  return n;
}

}  // namespace papilio::io::detail
