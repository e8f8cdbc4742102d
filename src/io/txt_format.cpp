#include <papilio/io/txt_format.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "io/detail/capture_builder.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

using detail::trim;

constexpr std::size_t k_txt_columns = 9;
constexpr std::array<Role, 3> k_txt_roles{Role::thorax, Role::right_wing, Role::left_wing};

struct TxtHeader {
  std::optional<double> rate_hz;
  std::array<std::string, 3> names{"thorax", "right_wing", "left_wing"};
};

// "# rate_hz: 250" or "# thorax: T"; other comments are ignored.
void read_comment(std::string_view line, TxtHeader& header) {
  line = trim(line.substr(1));
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) return;
  const std::string_view key = trim(line.substr(0, colon));
  const std::string_view value = trim(line.substr(colon + 1));
  double rate = 0;
  if (key == "rate_hz" && detail::parse_double(value, rate)) header.rate_hz = rate;
  for (std::size_t i = 0; i < k_txt_roles.size(); ++i)
    if (key == to_string(k_txt_roles[i]) && !value.empty()) header.names[i] = std::string(value);
}

// Parses the numbers of one data line straight into `row` (9 values); the error names the line.
Status parse_row(std::string_view line, std::size_t line_number, const std::string& source, double* row) {
  std::size_t column = 0;
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (true) {
    while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= n) break;
    std::size_t end = i;
    while (end < n && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
    if (column < k_txt_columns) {
      const std::string_view field = line.substr(i, end - i);
      if (!detail::parse_double(field, row[column]))
        return bad_data(fmt::format("{}: line {}: column {}: not a number: {}", source, line_number,
                                    column + 1, detail::quote(field)));
    }
    ++column;
    i = end;
  }
  if (column != k_txt_columns)
    return bad_data(fmt::format("{}: line {}: expected {} columns (thorax, right wing, left wing x y z), found {}",
                                source, line_number, k_txt_columns, column));
  return {};
}

void append_number(fmt::memory_buffer& out, double v) {
  if (std::isnan(v)) {
    out.append(std::string_view("nan"));
    return;
  }
  fmt::format_to(std::back_inserter(out), "{}", v);
}

}  // namespace

Expected<Capture> parse_txt(std::string_view text, const std::string& source, std::optional<double> rate_hz) {
  TxtHeader header;
  std::vector<Marker> markers;
  for (std::size_t i = 0; i < 3; ++i) markers.push_back({"", k_txt_roles[i]});
  detail::CaptureBuilder builder(markers);
  detail::LineCursor cursor(detail::strip_bom(text));
  std::string_view line;
  while (cursor.next(line)) {
    const std::string_view content = trim(line);
    if (content.empty()) continue;
    if (content.front() == '#') {
      if (builder.n_frames() == 0) read_comment(content, header);
      continue;
    }
    PAPILIO_CHECK(parse_row(line, cursor.line_number(), source, builder.add_frame()));
  }
  if (builder.n_frames() == 0)
    return bad_data(source + ": no data rows (empty file?); expected lines of 9 numbers");
  const double rate = rate_hz.value_or(header.rate_hz.value_or(k_txt_default_rate_hz));
  PAPILIO_CHECK(detail::check_file_rate(rate, source));
  Capture capture = builder.finish(rate, source);
  for (std::size_t i = 0; i < 3; ++i) capture.marker(i).name = header.names[i];
  return capture;
}

Expected<std::string> format_txt(const Capture& capture) {
  std::array<std::size_t, 3> index{};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto found = capture.find_role(k_txt_roles[i]);
    if (!found)
      return bad_data(fmt::format("txt needs markers with the roles thorax, right_wing, left_wing; this capture has "
                                  "no {} (name it with --{}, or write .csv/.tsv/.trc)",
                                  to_string(k_txt_roles[i]), i == 0 ? "thorax" : i == 1 ? "right-wing" : "left-wing"));
    index[i] = *found;
  }
  if (capture.n_markers() != 3)
    return bad_data(fmt::format("txt holds exactly 3 markers (thorax, right wing, left wing); this capture has {} "
                                "(write .csv, .tsv or .trc to keep them all)", capture.n_markers()));
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "# papilio txt: thorax, right wing, left wing x y z in mm; nan = missing\n");
  fmt::format_to(std::back_inserter(out), "# rate_hz: {}\n", capture.rate_hz());
  for (std::size_t i = 0; i < 3; ++i)
    fmt::format_to(std::back_inserter(out), "# {}: {}\n", to_string(k_txt_roles[i]), capture.marker(index[i]).name);
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    for (std::size_t i = 0; i < 3; ++i) {
      for (int axis = 0; axis < 3; ++axis) {
        if (i + std::size_t(axis) > 0) out.push_back('\t');
        append_number(out, capture.series(index[i], axis)[f]);
      }
    }
    out.push_back('\n');
  }
  return std::string(out.data(), out.size());
}

}  // namespace papilio::io
