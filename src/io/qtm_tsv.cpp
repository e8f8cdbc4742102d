#include <papilio/io/qtm_tsv.hpp>

#include <array>
#include <map>

#include <fmt/format.h>

#include "io/detail/capture_builder.hpp"
#include "io/detail/text_scan.hpp"
#include "io/detail/text_write.hpp"

namespace papilio::io {
namespace {

using detail::trim;

struct QtmHeader {
  std::map<std::string, std::string, std::less<>> values;  // KEY -> first value
  std::vector<std::string> names;
  bool has_names = false;
  std::vector<std::array<std::size_t, 3>> xyz_columns;
  bool has_column_line = false;
};

bool is_header_key(std::string_view field) {
  if (field.empty()) return false;
  for (char c : field)
    if (!((c >= 'A' && c <= 'Z') || c == '_' || (c >= '0' && c <= '9'))) return false;
  return field.front() >= 'A' && field.front() <= 'Z';
}

Status map_column_line(const std::vector<std::string_view>& fields, const std::string& source, std::size_t line_number,
                       QtmHeader& header) {
  std::map<std::string, std::size_t, std::less<>> index;
  for (std::size_t c = 0; c < fields.size(); ++c) index.emplace(std::string(trim(fields[c])), c);
  header.has_column_line = true;
  for (const std::string& name : header.names) {
    std::array<std::size_t, 3> xyz{};
    for (int axis = 0; axis < 3; ++axis) {
      const std::string column = name + " " + "XYZ"[axis];
      const auto it = index.find(column);
      if (it == index.end())
        return bad_data(fmt::format("{}: line {}: no column '{}' for marker '{}'", source, line_number, column, name));
      xyz[std::size_t(axis)] = it->second;
    }
    header.xyz_columns.push_back(xyz);
  }
  return {};
}

// Without a column line: 3 values per marker, optionally after frame and time.
Status map_plain_row(std::size_t n_fields, const std::string& source, std::size_t line_number, QtmHeader& header) {
  const std::size_t n = header.names.size();
  std::size_t offset = 0;
  if (n_fields == 3 * n + 2) offset = 2;
  else if (n_fields != 3 * n)
    return bad_data(fmt::format("{}: line {}: expected {} columns (x y z of {} markers, optionally after frame and "
                                "time), found {}", source, line_number, 3 * n, n, n_fields));
  for (std::size_t m = 0; m < n; ++m) header.xyz_columns.push_back({offset + 3 * m, offset + 3 * m + 1, offset + 3 * m + 2});
  return {};
}

void read_header_line(const std::vector<std::string_view>& fields, QtmHeader& header) {
  const std::string key(trim(fields[0]));
  if (key == "MARKER_NAMES") {
    header.has_names = true;
    for (std::size_t c = 1; c < fields.size(); ++c)
      if (!trim(fields[c]).empty()) header.names.emplace_back(trim(fields[c]));
    return;
  }
  header.values.emplace(key, fields.size() > 1 ? std::string(trim(fields[1])) : std::string());
}

Status parse_row(const std::vector<std::string_view>& fields, const QtmHeader& header, const std::string& source,
                 std::size_t line_number, double* row, std::size_t& n_zero_triples) {
  for (std::size_t m = 0; m < header.xyz_columns.size(); ++m) {
    for (std::size_t axis = 0; axis < 3; ++axis) {
      const std::size_t c = header.xyz_columns[m][axis];
      if (c >= fields.size() || trim(fields[c]).empty()) continue;
      if (!detail::parse_double(fields[c], row[3 * m + axis]))
        return bad_data(fmt::format("{}: line {}: column {}: not a number: {}", source, line_number, c + 1,
                                    detail::quote(fields[c])));
    }
    double* p = row + 3 * m;
    if (p[0] == 0.0 && p[1] == 0.0 && p[2] == 0.0) {
      p[0] = p[1] = p[2] = k_nan;
      ++n_zero_triples;
    }
  }
  return {};
}

void warn_counts(const QtmHeader& header, const std::string& source, Capture& capture) {
  std::size_t declared = 0;
  const auto frames = header.values.find("NO_OF_FRAMES");
  if (frames != header.values.end() && detail::parse_size(frames->second, declared) && declared != capture.n_frames())
    capture.warnings.push_back(fmt::format("{}: NO_OF_FRAMES says {} but {} frames are present; read {}", source,
                                           declared, capture.n_frames(), capture.n_frames()));
  const auto markers = header.values.find("NO_OF_MARKERS");
  if (markers != header.values.end() && detail::parse_size(markers->second, declared) && declared != capture.n_markers())
    capture.warnings.push_back(fmt::format("{}: NO_OF_MARKERS says {} but MARKER_NAMES lists {}", source, declared,
                                           capture.n_markers()));
}

Expected<double> header_rate(const QtmHeader& header, const std::string& source, std::optional<double> rate_hz) {
  if (rate_hz) return *rate_hz;
  double rate = 0;
  const auto it = header.values.find("FREQUENCY");
  if (it == header.values.end() || !detail::parse_double(it->second, rate))
    return bad_data(source + ": no valid FREQUENCY line; give --rate");
  PAPILIO_CHECK(detail::check_file_rate(rate, source + ": FREQUENCY"));
  return rate;
}

}  // namespace

bool looks_like_qtm_tsv(std::string_view head) {
  const std::string_view line = detail::first_line(head);
  return line.substr(0, 12) == "NO_OF_FRAMES" || line.substr(0, 13) == "NO_OF_CAMERAS";
}

Expected<Capture> parse_qtm_tsv(std::string_view text, const std::string& source, std::optional<double> rate_hz) {
  QtmHeader header;
  std::optional<detail::CaptureBuilder> builder;
  std::vector<std::string_view> fields;
  std::size_t n_zero_triples = 0;
  detail::LineCursor cursor(detail::strip_bom(text));
  std::string_view line;
  while (cursor.next(line)) {
    if (trim(line).empty()) continue;
    detail::split(line, '\t', fields);
    const std::string_view first = trim(fields[0]);
    if (!builder) {
      if (is_header_key(first)) {
        read_header_line(fields, header);
        continue;
      }
      if (!header.has_names || header.names.empty())
        return bad_data(fmt::format("{}: line {}: data before a MARKER_NAMES line (is this a QTM TSV export?)",
                                    source, cursor.line_number()));
      std::vector<Marker> markers;
      for (const std::string& name : header.names) markers.push_back({name, Role::other});
      builder.emplace(markers);
      if (first == "Frame") {
        PAPILIO_CHECK(map_column_line(fields, source, cursor.line_number(), header));
        continue;
      }
      PAPILIO_CHECK(map_plain_row(fields.size(), source, cursor.line_number(), header));
    }
    PAPILIO_CHECK(parse_row(fields, header, source, cursor.line_number(), builder->add_frame(), n_zero_triples));
  }
  if (!builder || builder->n_frames() == 0) return bad_data(source + ": no data rows after the QTM header");
  PAPILIO_TRY(const double rate, header_rate(header, source, rate_hz));
  Capture capture = builder->finish(rate, source);
  warn_counts(header, source, capture);
  if (n_zero_triples > 0)
    capture.metadata["qtm_zero_triples_as_missing"] = std::to_string(n_zero_triples);
  for (const auto& [key, value] : header.values)
    if (key == "DESCRIPTION" || key == "TIME_STAMP" || key == "NO_OF_CAMERAS") capture.metadata["qtm_" + detail::lower(key)] = value;
  return capture;
}

Expected<std::string> format_qtm_tsv(const Capture& capture, const NumberFormat& numbers) {
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  fmt::format_to(it, "NO_OF_FRAMES\t{}\nNO_OF_CAMERAS\t0\nNO_OF_MARKERS\t{}\nFREQUENCY\t{}\nNO_OF_ANALOG\t0\n",
                 capture.n_frames(), capture.n_markers(), capture.rate_hz());
  fmt::format_to(it, "ANALOG_FREQUENCY\t0\nDESCRIPTION\twritten by papilio\nTIME_STAMP\t\nDATA_INCLUDED\t3D\nMARKER_NAMES");
  for (const Marker& m : capture.markers()) fmt::format_to(it, "\t{}", m.name);
  fmt::format_to(it, "\nFrame\tTime");
  for (const Marker& m : capture.markers()) fmt::format_to(it, "\t{0} X\t{0} Y\t{0} Z", m.name);
  out.push_back('\n');
  detail::append_tab_rows(out, capture, numbers);
  return detail::to_string(out);
}

}  // namespace papilio::io
