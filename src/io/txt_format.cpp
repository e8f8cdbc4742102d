#include <papilio/io/txt_format.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "io/detail/block_writer.hpp"
#include "io/detail/capture_builder.hpp"
#include "io/detail/text_scan.hpp"
#include "io/detail/txt_parallel.hpp"
#include "io/detail/txt_rows.hpp"

namespace papilio::io::detail {

void read_txt_comment(std::string_view line, TxtHeader& header) {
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

namespace {

bool is_separator(char c) { return c == ' ' || c == '\t' || c == '\r'; }

}  // namespace

Status parse_txt_row(std::string_view line, std::size_t line_number, const std::string& source, double* row) {
  const char* p = line.data();
  const char* const end = p + line.size();
  std::size_t column = 0;
  while (true) {
    while (p < end && is_separator(*p)) ++p;
    if (p >= end) break;
    const char* field_end = p;
    if (column < k_txt_columns) {
      const char* start = p + (*p == '+' ? 1 : 0);
      const auto [ptr, ec] = std::from_chars(start, end, row[column]);
      field_end = ptr;
      const bool whole = ec == std::errc() && ptr > start && (ptr == end || is_separator(*ptr));
      if (!whole || std::isinf(row[column])) {
        while (field_end < end && !is_separator(*field_end)) ++field_end;
        const std::string_view field(p, std::size_t(field_end - p));
        return bad_data(fmt::format("{}: line {}: column {}: not a number: {}", source, line_number, column + 1,
                                    detail::quote(field)));
      }
      if (std::isnan(row[column])) row[column] = k_nan;  // drop the sign of -nan
    } else {
      while (field_end < end && !is_separator(*field_end)) ++field_end;
    }
    ++column;
    p = field_end;
  }
  if (column != k_txt_columns)
    return bad_data(fmt::format("{}: line {}: expected {} columns (thorax, right wing, left wing x y z), found {}",
                                source, line_number, k_txt_columns, column));
  return {};
}

}  // namespace papilio::io::detail

namespace papilio::io {
namespace {

using detail::k_txt_columns;
using detail::k_txt_roles;
using detail::trim;

// Parses the data lines of a buffer (LineCursor) one by one: the reference the block-parallel
// file reader (detail/txt_parallel.hpp) is tested against. After
// the first rows, the frame count is estimated from the file size so storage is allocated once.
template <class Lines>
Expected<Capture> parse_txt_lines(Lines& lines, std::size_t total_bytes, const std::string& source,
                                  std::optional<double> rate_hz) {
  detail::TxtHeader header;
  std::vector<Marker> markers;
  for (std::size_t i = 0; i < 3; ++i) markers.push_back({"", k_txt_roles[i]});
  detail::CaptureBuilder builder(markers);
  std::string_view line;
  std::size_t bytes_seen = 0;
  constexpr std::size_t k_sample_rows = 16384;  // rows read before estimating the rest from the file size
  while (lines.next(line)) {
    bytes_seen += line.size() + 1;
    const std::string_view content = trim(line);
    if (content.empty()) continue;
    if (content.front() == '#') {
      if (builder.n_frames() == 0) detail::read_txt_comment(content, header);
      continue;
    }
    PAPILIO_CHECK(detail::parse_txt_row(line, lines.line_number(), source, builder.add_frame()));
    if (builder.n_frames() == k_sample_rows && total_bytes > bytes_seen) {
      const std::size_t rest = (total_bytes - bytes_seen) / (bytes_seen / k_sample_rows);
      builder.reserve_frames(k_sample_rows + rest * 23 / 20);  // +15%: rows vary in length (nan vs numbers)
    }
  }
  if (builder.n_frames() == 0)
    return bad_data(source + ": no data rows (empty file?); expected lines of 9 numbers");
  const double rate = rate_hz.value_or(header.rate_hz.value_or(k_txt_default_rate_hz));
  PAPILIO_CHECK(detail::check_file_rate(rate, source));
  Capture capture = builder.finish(rate, source);
  for (std::size_t i = 0; i < 3; ++i) capture.marker(i).name = header.names[i];
  return capture;
}

Expected<std::array<std::size_t, 3>> txt_markers(const Capture& capture) {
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
  return index;
}

// Frames [first, last) as tab-separated rows of 9 numbers.
void format_rows(const Capture& capture, const std::array<std::size_t, 3>& index, const NumberFormat& numbers,
                 std::size_t first, std::size_t last, std::string& out) {
  std::array<const double*, 9> columns{};
  for (std::size_t c = 0; c < 9; ++c) columns[c] = capture.series(index[c / 3], int(c % 3)).data();
  constexpr std::size_t k_row_bytes = 9 * 33;
  std::size_t used = out.size();
  out.resize(used + (last - first) * k_row_bytes);
  char* p = out.data() + used;
  for (std::size_t f = first; f < last; ++f) {
    for (std::size_t c = 0; c < 9; ++c) {
      p = detail::write_number(p, columns[c][f], numbers);
      *p++ = c == 8 ? '\n' : '\t';
    }
  }
  out.resize(std::size_t(p - out.data()));
}

}  // namespace

Expected<Capture> parse_txt(std::string_view text, const std::string& source, std::optional<double> rate_hz) {
  detail::LineCursor cursor(detail::strip_bom(text));
  return parse_txt_lines(cursor, text.size(), source, rate_hz);
}

Expected<Capture> read_txt_file(const std::filesystem::path& path, const std::string& source,
                                std::optional<double> rate_hz) {
  return detail::read_txt_parallel(path, source, rate_hz);
}

Status write_txt(const Capture& capture, const ChunkSink& sink, const NumberFormat& numbers) {
  PAPILIO_TRY(const auto index, txt_markers(capture));
  std::string head = "# papilio txt: thorax, right wing, left wing x y z in mm; nan = missing\n";
  head += fmt::format("# rate_hz: {}\n", capture.rate_hz());
  for (std::size_t i = 0; i < 3; ++i)
    head += fmt::format("# {}: {}\n", to_string(k_txt_roles[i]), capture.marker(index[i]).name);
  PAPILIO_CHECK(sink(head));
  constexpr std::size_t k_frames_per_block = 1 << 15;
  return detail::write_blocks(
      capture.n_frames(), k_frames_per_block,
      [&](std::size_t first, std::size_t last, std::string& out) { format_rows(capture, index, numbers, first, last, out); },
      sink);
}

Expected<std::string> format_txt(const Capture& capture, const NumberFormat& numbers) {
  std::string out;
  PAPILIO_CHECK(write_txt(capture, [&out](std::string_view bytes) -> Status {
    out += bytes;
    return {};
  }, numbers));
  return out;
}

}  // namespace papilio::io
