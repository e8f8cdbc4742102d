#include "io/detail/text_scan.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace papilio::io::detail {

LineCursor::LineCursor(std::string_view text) : m_text(text) {}

bool LineCursor::next(std::string_view& line) {
  if (m_pos >= m_text.size()) return false;
  const char* begin = m_text.data() + m_pos;
  const std::size_t left = m_text.size() - m_pos;
  const void* nl = std::memchr(begin, '\n', left);
  std::size_t length = nl ? std::size_t(static_cast<const char*>(nl) - begin) : left;
  m_pos += nl ? length + 1 : length;
  if (length > 0 && begin[length - 1] == '\r') --length;
  line = std::string_view(begin, length);
  ++m_line_number;
  return true;
}

std::string_view strip_bom(std::string_view text) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  return text;
}

std::string_view first_line(std::string_view text) {
  LineCursor cursor(strip_bom(text));
  std::string_view line;
  return cursor.next(line) ? line : std::string_view{};
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool is_blank_or_separators(std::string_view line) {
  for (char c : line)
    if (c != ' ' && c != '\t' && c != ',' && c != '\r') return false;
  return true;
}

void split(std::string_view line, char delimiter, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(delimiter, start);
    if (end == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return;
    }
    fields.push_back(line.substr(start, end - start));
    start = end + 1;
  }
}

void split_whitespace(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < n && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
}

bool parse_double(std::string_view field, double& value) {
  field = trim(field);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return false;
  const char* end = field.data() + field.size();
  const auto result = std::from_chars(field.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return false;
  if (std::isinf(value)) return false;
  if (std::isnan(value)) value = std::numeric_limits<double>::quiet_NaN();  // drop the sign of -nan
  return true;
}

bool parse_size(std::string_view field, std::size_t& value) {
  field = trim(field);
  if (field.empty()) return false;
  const char* end = field.data() + field.size();
  const auto result = std::from_chars(field.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

Status check_file_rate(double rate_hz, const std::string& source) {
  if (std::isfinite(rate_hz) && rate_hz > 0) return {};
  return bad_data(source + ": rate must be a finite number of Hz above 0, got " + std::to_string(rate_hz));
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return out;
}

std::string quote(std::string_view field) {
  constexpr std::size_t k_max_chars = 24;
  if (field.size() > k_max_chars) return "'" + std::string(field.substr(0, k_max_chars)) + "...'";
  return "'" + std::string(field) + "'";
}

}  // namespace papilio::io::detail
