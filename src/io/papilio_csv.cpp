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

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

Expected<std::vector<Marker>> parse_header(const std::vector<std::string_view>& fields, const std::string& source) {
  if (fields.size() < 2 || trim(fields[0]) != "frame" || trim(fields[1]) != "time" ||
      (fields.size() - 2) % k_columns_per_marker != 0)
    return bad_data(source + ": line 1: expected the header frame,time,<m>_x,<m>_y,<m>_z,<m>_fill,<m>_error_mm,...");
  std::vector<Marker> markers;
  for (std::size_t c = 2; c < fields.size(); c += k_columns_per_marker) {
    const std::string_view x = trim(fields[c]);
    const std::string_view name = x.substr(0, x.size() >= 2 ? x.size() - 2 : 0);
    for (std::size_t k = 0; k < k_columns_per_marker; ++k) {
      const std::string_view column = trim(fields[c + k]);
      if (!ends_with(column, k_suffixes[k]) || column.substr(0, column.size() - k_suffixes[k].size()) != name)
        return bad_data(fmt::format("{}: line 1: column {}: expected '{}{}', found {}", source, c + k + 1, name,
                                    k_suffixes[k], detail::quote(column)));
    }
    markers.push_back({std::string(name), Role::other});
  }
  return markers;
}

struct Records {
  std::vector<std::optional<FillMethod>> fill;  // frame-major, per marker; nullopt = blank
  std::vector<double> error_mm;
  std::vector<double> time_s;
};

Status parse_row(const std::vector<std::string_view>& fields, std::size_t n_markers, const std::string& source,
                 std::size_t line, double* xyz, Records& records) {
  const auto fail = [&](std::size_t c, std::string_view what) {
    return bad_data(fmt::format("{}: line {}: column {}: {}: {}", source, line, c + 1, what, detail::quote(fields[c])));
  };
  double time = 0;
  if (!detail::parse_double(fields[1], time)) return fail(1, "not a number");
  records.time_s.push_back(time);
  for (std::size_t m = 0; m < n_markers; ++m) {
    const std::size_t c = 2 + k_columns_per_marker * m;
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
  }
  return {};
}

Expected<double> rate_from_times(const std::vector<double>& time_s, const std::string& source) {
  const double span_s = time_s.size() >= 2 ? time_s.back() - time_s.front() : 0.0;
  if (!(span_s > 0)) return bad_data(source + ": cannot tell the rate from the time column; give --rate");
  const double rate = double(time_s.size() - 1) / span_s;
  return std::round(rate * 1e6) / 1e6;
}

void apply_records(const Records& records, Capture& capture) {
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
  PAPILIO_TRY(std::vector<Marker> markers, parse_header(fields, source));
  const std::size_t n_columns = fields.size();
  detail::CaptureBuilder builder(markers);
  Records records;
  while (cursor.next(line)) {
    if (trim(line).empty()) continue;
    detail::split(line, ',', fields);
    if (fields.size() != n_columns)
      return bad_data(fmt::format("{}: line {}: expected {} columns, found {}", source, cursor.line_number(), n_columns,
                                  fields.size()));
    PAPILIO_CHECK(parse_row(fields, markers.size(), source, cursor.line_number(), builder.add_frame(), records));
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

Expected<std::string> format_papilio_csv(const Capture& capture, const NumberFormat& numbers) {
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  out.append(std::string_view("frame,time"));
  for (const Marker& m : capture.markers()) {
    if (m.name.find_first_of(",\"\n") != std::string::npos)
      return bad_data("marker name '" + m.name + "' holds a comma, quote or newline; CSV cannot keep it");
    for (std::string_view suffix : k_suffixes) fmt::format_to(it, ",{}{}", m.name, suffix);
  }
  out.push_back('\n');
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    fmt::format_to(it, "{},{}", f, double(f) / capture.rate_hz());
    for (std::size_t m = 0; m < capture.n_markers(); ++m) {
      for (int axis = 0; axis < 3; ++axis) {
        out.push_back(',');
        detail::append_number(out, capture.series(m, axis)[f], numbers, "");
      }
      fmt::format_to(it, ",{},", to_string(capture.fill(f, m)));
      detail::append_number(out, float(capture.error_mm(f, m)), numbers, "");
    }
    out.push_back('\n');
  }
  return detail::to_string(out);
}

}  // namespace papilio::io
