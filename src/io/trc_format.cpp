#include <papilio/io/trc_format.hpp>

#include <map>

#include <fmt/format.h>

#include "io/detail/capture_builder.hpp"
#include "io/detail/text_scan.hpp"
#include "io/detail/text_write.hpp"

namespace papilio::io {
namespace {

using detail::trim;

struct TrcHeader {
  char delimiter = '\t';
  std::map<std::string, std::string, std::less<>> values;  // DataRate -> "250.00", ...
  std::vector<std::string> names;
};

Status next_header_line(detail::LineCursor& cursor, std::string_view& line, const std::string& source,
                        std::string_view what) {
  if (cursor.next(line)) return {};
  return bad_data(fmt::format("{}: line {}: header ends early, expected {}", source, cursor.line_number() + 1, what));
}

Expected<TrcHeader> parse_header(detail::LineCursor& cursor, const std::string& source) {
  TrcHeader header;
  std::string_view line;
  PAPILIO_CHECK(next_header_line(cursor, line, source, "'PathFileType 4 (X/Y/Z) ...'"));
  if (trim(line).substr(0, 12) != "PathFileType")
    return bad_data(source + ": line 1: expected 'PathFileType' (is this a TRC file?)");
  PAPILIO_CHECK(next_header_line(cursor, line, source, "the keys line (DataRate CameraRate NumFrames ...)"));
  header.delimiter = line.find('\t') != std::string_view::npos ? '\t' : ',';
  std::vector<std::string_view> keys, values;
  detail::split(line, header.delimiter, keys);
  PAPILIO_CHECK(next_header_line(cursor, line, source, "the values of DataRate, CameraRate, NumFrames ..."));
  detail::split(line, header.delimiter, values);
  for (std::size_t i = 0; i < keys.size() && i < values.size(); ++i)
    if (!trim(keys[i]).empty()) header.values.emplace(std::string(trim(keys[i])), std::string(trim(values[i])));
  PAPILIO_CHECK(next_header_line(cursor, line, source, "the marker names line 'Frame# Time name ...'"));
  detail::split(line, header.delimiter, keys);
  for (std::size_t i = 2; i < keys.size(); ++i)
    if (!trim(keys[i]).empty()) header.names.emplace_back(trim(keys[i]));
  PAPILIO_CHECK(next_header_line(cursor, line, source, "the coordinates line 'X1 Y1 Z1 ...'"));
  return header;
}

std::optional<double> header_number(const TrcHeader& header, std::string_view key) {
  const auto it = header.values.find(key);
  double v = 0;
  if (it == header.values.end() || !detail::parse_double(it->second, v)) return std::nullopt;
  return v;
}

// The widest row's marker count (for files that declare no markers).
std::size_t markers_in_rows(std::string_view text, const TrcHeader& header) {
  detail::LineCursor cursor(text);
  std::string_view line;
  std::vector<std::string_view> fields;
  for (int i = 0; i < 5; ++i) cursor.next(line);
  std::size_t widest = 0;
  while (cursor.next(line)) {
    detail::split(line, header.delimiter, fields);
    for (std::size_t c = fields.size(); c > 2; --c)
      if (!trim(fields[c - 1]).empty()) {
        widest = std::max(widest, (c - 2 + 2) / 3);
        break;
      }
  }
  return widest;
}

std::vector<Marker> choose_markers(const TrcHeader& header, std::string_view text, const std::string& source,
                                   std::vector<std::string>& warnings) {
  const auto declared = header_number(header, "NumMarkers");
  std::size_t n = header.names.size();
  if (declared && *declared > double(n)) {
    // A claim beyond the names is believed as far as the rows go (a 50-byte file must not make
    // papilio allocate 1e9 markers, nor convert 1e30 or NaN to an integer; found by fuzzing).
    const std::size_t in_rows = markers_in_rows(text, header);
    n = *declared <= double(std::max(n, in_rows)) ? std::size_t(*declared) : std::max(n, in_rows);
    if (double(n) < *declared)
      warnings.push_back(fmt::format("{}: NumMarkers says {} but the names and rows hold {}; read {}", source,
                                     *declared, n, n));
  }
  if (n == 0) {
    n = markers_in_rows(text, header);
    if (n > 0) warnings.push_back(fmt::format("{}: no markers declared or named; read {} unnamed markers from the rows", source, n));
  } else if (header.names.size() != n) {
    warnings.push_back(fmt::format("{}: NumMarkers is {} but the name line names {}; unnamed ones are called M<k>",
                                   source, n, header.names.size()));
  }
  std::vector<Marker> markers;
  for (std::size_t m = 0; m < n; ++m)
    markers.push_back({m < header.names.size() ? header.names[m] : fmt::format("M{}", m + 1), Role::other});
  return markers;
}

Status parse_row(const std::vector<std::string_view>& fields, std::size_t n_markers, const std::string& source,
                 std::size_t line, double* row, std::size_t& n_ignored) {
  double frame_number = 0;
  if (!detail::parse_double(fields[0], frame_number))
    return bad_data(fmt::format("{}: line {}: column 1: frame number is not a number: {}", source, line,
                                detail::quote(fields[0])));
  for (std::size_t c = 2; c < fields.size(); ++c) {
    if (trim(fields[c]).empty()) continue;
    if (c - 2 >= 3 * n_markers) {
      ++n_ignored;
      continue;
    }
    if (!detail::parse_double(fields[c], row[c - 2]))
      return bad_data(fmt::format("{}: line {}: column {}: not a number: {}", source, line, c + 1,
                                  detail::quote(fields[c])));
  }
  return {};
}

double unit_scale_to_mm(const std::string& units, const std::string& source, std::vector<std::string>& warnings) {
  const std::string u = detail::lower(units);
  if (u == "mm") return 1.0;
  if (u == "cm") return 10.0;
  if (u == "m") return 1000.0;
  warnings.push_back(source + ": unknown Units " + detail::quote(units) + "; assuming mm");
  return 1.0;
}

Expected<double> choose_rate(const TrcHeader& header, const std::string& source, std::optional<double> rate_hz) {
  if (rate_hz) return *rate_hz;
  for (std::string_view key : {"DataRate", "CameraRate"})
    if (const auto rate = header_number(header, key); rate && *rate > 0) return *rate;
  return bad_data(source + ": line 3: no valid DataRate or CameraRate; give --rate");
}

}  // namespace

bool looks_like_trc(std::string_view head) { return detail::first_line(head).substr(0, 12) == "PathFileType"; }

Expected<Capture> parse_trc(std::string_view text, const std::string& source, std::optional<double> rate_hz) {
  text = detail::strip_bom(text);
  detail::LineCursor cursor(text);
  PAPILIO_TRY(const TrcHeader header, parse_header(cursor, source));
  std::vector<std::string> warnings;
  detail::CaptureBuilder builder(choose_markers(header, text, source, warnings));
  std::vector<std::string_view> fields;
  std::string_view line;
  std::size_t n_ignored = 0;
  while (cursor.next(line)) {
    if (detail::is_blank_or_separators(line)) continue;
    detail::split(line, header.delimiter, fields);
    PAPILIO_CHECK(parse_row(fields, builder.n_markers(), source, cursor.line_number(), builder.add_frame(), n_ignored));
  }
  if (builder.n_frames() == 0) return bad_data(source + ": no frames after the TRC header");
  if (builder.n_markers() == 0) return bad_data(source + ": no markers (NumMarkers 0, no names, no values)");
  const auto units = header.values.count("Units") ? header.values.at("Units") : std::string("mm");
  builder.scale(unit_scale_to_mm(units, source, warnings));
  PAPILIO_TRY(const double rate, choose_rate(header, source, rate_hz));
  PAPILIO_CHECK(detail::check_file_rate(rate, source));
  Capture capture = builder.finish(rate, source);
  if (n_ignored > 0)
    warnings.push_back(fmt::format("{}: {} values beyond the {} markers were ignored", source, n_ignored, capture.n_markers()));
  if (const auto declared = header_number(header, "NumFrames"); declared && *declared != double(capture.n_frames()))
    warnings.push_back(fmt::format("{}: NumFrames says {} but {} frames are present; read {}", source, *declared,
                                   capture.n_frames(), capture.n_frames()));
  capture.warnings.insert(capture.warnings.end(), warnings.begin(), warnings.end());
  capture.metadata["units"] = units;
  if (header.values.count("CameraRate")) capture.metadata["trc_camera_rate_hz"] = header.values.at("CameraRate");
  return capture;
}

Expected<std::string> format_trc(const Capture& capture, const NumberFormat& numbers) {
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  const std::size_t n = capture.n_frames();
  fmt::format_to(it, "PathFileType\t4\t(X/Y/Z)\tpapilio.trc\n"
                     "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n"
                     "{0}\t{0}\t{1}\t{2}\tmm\t{0}\t1\t{1}\nFrame#\tTime",
                 capture.rate_hz(), n, capture.n_markers());
  for (const Marker& m : capture.markers()) {
    if (m.name.find_first_of("\t\n") != std::string::npos)
      return bad_data("marker name '" + m.name + "' holds a tab or newline; TRC cannot keep it");
    fmt::format_to(it, "\t{}\t\t", m.name);
  }
  out.append(std::string_view("\n\t"));
  for (std::size_t m = 1; m <= capture.n_markers(); ++m) fmt::format_to(it, "\tX{0}\tY{0}\tZ{0}", m);
  out.append(std::string_view("\n\n"));
  detail::append_tab_rows(out, capture, numbers);
  return detail::to_string(out);
}

}  // namespace papilio::io
