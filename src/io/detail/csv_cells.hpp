#pragma once
// Splitting one line of a delimited table into cells the way spreadsheets write them: a cell may
// be quoted ("a,b"), a quote inside a quoted cell is doubled (""), spaces around a quoted cell
// are dropped. Lines are split one at a time (a quoted cell cannot hold a line break). The
// delimiter ' ' means runs of spaces and tabs (no empty cells, no quoting).
#include <deque>
#include <string>
#include <string_view>
#include <vector>

namespace papilio::io::detail {

class CsvCells {
 public:
  explicit CsvCells(char delimiter = ',') : m_delimiter(delimiter) {}
  // Splits `line` (without its line ending). The cells stay valid until the next split; empty
  // cells are kept ("a,,b" -> 3 cells, "a," -> 2). A quote left open runs to the end of the line.
  const std::vector<std::string_view>& split(std::string_view line);
  const std::vector<std::string_view>& cells() const { return m_cells; }
  std::size_t size() const { return m_cells.size(); }
  // The trimmed cell, or "" beyond the last cell.
  std::string_view at(std::size_t index) const;
  char delimiter() const { return m_delimiter; }

 private:
  std::string_view quoted_cell(std::string_view line, std::size_t& pos);

  char m_delimiter;
  std::vector<std::string_view> m_cells;
  std::deque<std::string> m_unescaped;  // cells whose doubled quotes had to be undone
};

// The number of cells of `line` that are not empty after trimming.
std::size_t count_filled(const std::vector<std::string_view>& cells);

}  // namespace papilio::io::detail
