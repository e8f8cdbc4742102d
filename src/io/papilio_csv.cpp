#include <papilio/io/papilio_csv.hpp>

#include <cmath>

#include <fmt/format.h>

#include "io/detail/capture_builder.hpp"
#include "io/detail/text_scan.hpp"
#include "io/detail/text_write.hpp"

namespace papilio::io {
namespace {

using detail::trim;

constexpr std::size_t k_columns_per_marker = 5;
constexpr std::string_view k_suffixes[k_columns_per_marker] = {"_x", "_y", "_z", "_fill", "_error_mm"};
// Written after a marker's five columns when the clean stage changed anything.
constexpr std::size_t k_clean_columns = 4;
constexpr std::string_view k_clean_suffixes[k_clean_columns] = {"_clean", "_raw_x", "_raw_y", "_raw_z"};

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

bool is_column(std::string_view column, std::string_view name, std::string_view suffix) {
  column = trim(column);
  return ends_with(column, suffix) && column.substr(0, column.size() - suffix.size()) == name;
}

// One marker's columns: x at `first`, then y, z, fill, error, and (when present) the clean block.
struct CsvMarker {
  Marker marker;
  std::size_t first = 0;
  bool has_clean = false;
};

Expected<std::vector<CsvMarker>> parse_header(const std::vector<std::string_view>& fields, const std::string& source) {
  if (fields.size() < 2 || trim(fields[0]) != "frame" || trim(fields[1]) != "time")
    return bad_data(source + ": line 1: expected the header frame,time,<m>_x,<m>_y,<m>_z,<m>_fill,<m>_error_mm,...");
  std::vector<CsvMarker> markers;
  for (std::size_t c = 2; c < fields.size();) {
    const std::string_view x = trim(fields[c]);
    const std::string_view name = x.substr(0, x.size() >= 2 ? x.size() - 2 : 0);
    for (std::size_t k = 0; k < k_columns_per_marker; ++k)
      if (c + k >= fields.size() || !is_column(fields[c + k], name, k_suffixes[k]))
        return bad_data(fmt::format("{}: line 1: column {}: expected '{}{}', found {}", source, c + k + 1, name,
                                    k_suffixes[k], c + k < fields.size() ? detail::quote(trim(fields[c + k])) : "nothing"));
    CsvMarker marker{{std::string(name), Role::other}, c, false};
    c += k_columns_per_marker;
    marker.has_clean = c + k_clean_columns <= fields.size();
    for (std::size_t k = 0; k < k_clean_columns && marker.has_clean; ++k)
      marker.has_clean = is_column(fields[c + k], name, k_clean_suffixes[k]);
    if (marker.has_clean) c += k_clean_columns;
    markers.push_back(std::move(marker));
  }
  return markers;
}

struct Records {
  std::vector<std::optional<FillMethod>> fill;  // frame-major, per marker; nullopt = blank
  std::vector<double> error_mm;
  std::vector<double> time_s;
  CleanRecord clean;
};

Status parse_clean(const std::vector<std::string_view>& fields, std::size_t c, std::size_t frame, std::size_t marker,
                   const std::string& source, std::size_t line, Records& records) {
  const auto fail = [&](std::size_t column, std::string_view what) {
    return bad_data(fmt::format("{}: line {}: column {}: {}: {}", source, line, column + 1, what,
                                detail::quote(fields[column])));
  };
  const std::string_view text = trim(fields[c]);
  if (text.empty()) return {};
  const auto clean = parse_clean_text(text);
  if (!clean) return fail(c, "unknown clean record");
  Eigen::Vector3d raw = Eigen::Vector3d::Constant(k_nan);
  for (int axis = 0; axis < 3; ++axis) {
    const std::size_t column = c + 1 + std::size_t(axis);
    if (!trim(fields[column]).empty() && !detail::parse_double(fields[column], raw[axis]))
      return fail(column, "not a number");
  }
  records.clean.set(frame, marker, clean->kind, clean->detail, raw);
  return {};
}

Status parse_row(const std::vector<std::string_view>& fields, const std::vector<CsvMarker>& markers,
                 const std::string& source, std::size_t line, double* xyz, Records& records) {
  const auto fail = [&](std::size_t c, std::string_view what) {
    return bad_data(fmt::format("{}: line {}: column {}: {}: {}", source, line, c + 1, what, detail::quote(fields[c])));
  };
  double time = 0;
  if (!detail::parse_double(fields[1], time)) return fail(1, "not a number");
  const std::size_t frame = records.time_s.size();
  records.time_s.push_back(time);
  for (std::size_t m = 0; m < markers.size(); ++m) {
    const std::size_t c = markers[m].first;
    for (std::size_t axis = 0; axis < 3; ++axis)
      if (!trim(fields[c + axis]).empty() && !detail::parse_double(fields[c + axis], xyz[3 * m + axis]))
        return fail(c + axis, "not a number");
    const std::string_view fill = trim(fields[c + 3]);
    const auto how = fill_method_from_string(fill);
    if (!fill.empty() && !how) return fail(c + 3, "unknown fill method");
    records.fill.push_back(fill.empty() ? std::nullopt : how);
    double error = k_nan;
    if (!trim(fields[c + 4]).empty() && !detail::parse_double(fields[c + 4], error)) return fail(c + 4, "not a number");
    records.error_mm.push_back(error);
    if (markers[m].has_clean)
      PAPILIO_CHECK(parse_clean(fields, c + k_columns_per_marker, frame, m, source, line, records));
  }
  return {};
}

Expected<double> rate_from_times(const std::vector<double>& time_s, const std::string& source) {
  const double span_s = time_s.size() >= 2 ? time_s.back() - time_s.front() : 0.0;
  if (!(span_s > 0)) return bad_data(source + ": cannot tell the rate from the time column; give --rate");
  const double rate = double(time_s.size() - 1) / span_s;
  return std::round(rate * 1e6) / 1e6;
}

void apply_records(Records& records, Capture& capture) {
  capture.clean = std::move(records.clean);
  for (std::size_t f = 0; f < capture.n_frames(); ++f)
    for (std::size_t m = 0; m < capture.n_markers(); ++m) {
      const std::size_t i = f * capture.n_markers() + m;
      const auto& how = records.fill[i];
      if (!capture.is_missing(f, m) && how && *how != FillMethod::missing) capture.set_fill(f, m, *how);
      capture.set_error_mm(f, m, records.error_mm[i]);
    }
}

}  // namespace

bool looks_like_papilio_csv(std::string_view head) {
  return detail::first_line(head).substr(0, 11) == "frame,time,";
}

Expected<Capture> parse_papilio_csv(std::string_view text, const std::string& source, std::optional<double> rate_hz) {
  detail::LineCursor cursor(detail::strip_bom(text));
  std::string_view line;
  std::vector<std::string_view> fields;
  if (!cursor.next(line)) return bad_data(source + ": empty file");
  detail::split(line, ',', fields);
  PAPILIO_TRY(const std::vector<CsvMarker> columns, parse_header(fields, source));
  const std::size_t n_columns = fields.size();
  std::vector<Marker> markers;
  for (const CsvMarker& column : columns) markers.push_back(column.marker);
  detail::CaptureBuilder builder(markers);
  Records records;
  while (cursor.next(line)) {
    if (trim(line).empty()) continue;
    detail::split(line, ',', fields);
    if (fields.size() != n_columns)
      return bad_data(fmt::format("{}: line {}: expected {} columns, found {}", source, cursor.line_number(), n_columns,
                                  fields.size()));
    PAPILIO_CHECK(parse_row(fields, columns, source, cursor.line_number(), builder.add_frame(), records));
  }
  if (builder.n_frames() == 0) return bad_data(source + ": no data rows after the header");
  double rate = 0;
  if (rate_hz) {
    rate = *rate_hz;
  } else {
    PAPILIO_TRY(rate, rate_from_times(records.time_s, source));
  }
  PAPILIO_CHECK(detail::check_file_rate(rate, source));
  Capture capture = builder.finish(rate, source);
  apply_records(records, capture);
  return capture;
}

namespace {

void append_clean_cells(const Capture& capture, std::size_t frame, std::size_t marker, fmt::memory_buffer& out) {
  const CleanRecord::Entry* entry = capture.clean.find(frame, marker);
  if (!entry) {
    out.append(std::string_view(",,,,"));
    return;
  }
  out.push_back(',');
  out.append(capture.clean.text(*entry));
  for (int axis = 0; axis < 3; ++axis) {
    out.push_back(',');
    detail::append_number(out, entry->raw_mm[axis], "");
  }
}

Status check_csv_name(std::string_view what, const std::string& name) {
  if (name.find_first_of(",\"\n") != std::string::npos)
    return bad_data(fmt::format("{} '{}' holds a comma, quote or newline; CSV cannot keep it", what, name));
  return {};
}

}  // namespace

Expected<std::string> format_papilio_csv(const Capture& capture) {
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  const bool has_clean = !capture.clean.empty();
  out.append(std::string_view("frame,time"));
  for (const Marker& m : capture.markers()) {
    PAPILIO_CHECK(check_csv_name("marker name", m.name));
    for (std::string_view suffix : k_suffixes) fmt::format_to(it, ",{}{}", m.name, suffix);
    if (has_clean)
      for (std::string_view suffix : k_clean_suffixes) fmt::format_to(it, ",{}{}", m.name, suffix);
  }
  out.push_back('\n');
  for (std::size_t m = 0; m < capture.clean.n_marker_slots(); ++m)
    for (const auto& [frame, entry] : capture.clean.marker_entries(m))
      PAPILIO_CHECK(check_csv_name("clean record", capture.clean.text(entry)));
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    fmt::format_to(it, "{},{}", f, double(f) / capture.rate_hz());
    for (std::size_t m = 0; m < capture.n_markers(); ++m) {
      for (int axis = 0; axis < 3; ++axis) {
        out.push_back(',');
        detail::append_number(out, capture.series(m, axis)[f], "");
      }
      fmt::format_to(it, ",{},", to_string(capture.fill(f, m)));
      detail::append_number(out, capture.error_mm(f, m), "");
      if (has_clean) append_clean_cells(capture, f, m, out);
    }
    out.push_back('\n');
  }
  return detail::to_string(out);
}

}  // namespace papilio::io
