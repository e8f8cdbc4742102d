#pragma once
// Shared helpers of the text readers: a line cursor over a buffer (LF, CRLF, a last line without
// newline), field splitting, and number parsing with std::from_chars (no iostreams per number).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <papilio/core/expected.hpp>

namespace papilio::io::detail {

// Walks a text buffer line by line. Lines are returned without their "\n" / "\r\n"; `line_number`
// is 1-based and counts every line, blank or not.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text);
  // False at the end of the buffer; otherwise sets `line` to the next line.
  bool next(std::string_view& line);
  std::size_t line_number() const { return m_line_number; }
  // The rest of the buffer after the current line (for sniffing ahead).
  bool at_end() const { return m_pos >= m_text.size(); }

 private:
  std::string_view m_text;
  std::size_t m_pos = 0;
  std::size_t m_line_number = 0;
};

// Drops a UTF-8 byte-order mark at the start of a buffer.
std::string_view strip_bom(std::string_view text);
// The first line of a buffer (after a BOM), without its line ending.
std::string_view first_line(std::string_view text);

std::string_view trim(std::string_view s);
// True when the line holds only spaces, tabs, commas (a separator line) or nothing.
bool is_blank_or_separators(std::string_view line);

// Splits on one delimiter character, keeping empty fields ("a,,b" -> 3 fields).
void split(std::string_view line, char delimiter, std::vector<std::string_view>& fields);
// Splits on runs of spaces and tabs (no empty fields).
void split_whitespace(std::string_view line, std::vector<std::string_view>& fields);

// Parses a whole field as a double: surrounding spaces allowed, a leading '+' allowed, E-notation,
// nan/NaN/NAN -> NaN. An empty field is NOT a number (callers decide what blank means).
// Infinity and trailing garbage are rejected. Returns false on failure.
bool parse_double(std::string_view field, double& value);
// Whole-field unsigned integer.
bool parse_size(std::string_view field, std::size_t& value);

// A rate read from a file: bad_data (not usage) when it is not a finite number above 0.
Status check_file_rate(double rate_hz, const std::string& source);

// Lower-cased copy (ASCII).
std::string lower(std::string_view s);
// Shortens a field for an error message: "'abc'" or "'abcdefghij...'".
std::string quote(std::string_view field);

}  // namespace papilio::io::detail
