#include <papilio/io/vicon_csv.hpp>

#include <fmt/format.h>

#include "io/detail/capture_builder.hpp"
#include "io/detail/text_scan.hpp"
#include "io/detail/text_write.hpp"

namespace papilio::io {
namespace {

using detail::trim;

Status expect_line(detail::LineCursor& cursor, std::string_view& line, std::vector<std::string_view>& fields,
                   const std::string& source, std::string_view what) {
  if (!cursor.next(line))
    return bad_data(fmt::format("{}: line {}: file ends early, expected {}", source, cursor.line_number() + 1, what));
  detail::split(line, ',', fields);
  return {};
}

Expected<std::vector<Marker>> parse_names(const std::vector<std::string_view>& fields, const std::string& source,
                                          std::size_t line) {
  std::vector<Marker> markers;
  for (std::size_t c = 2; c < fields.size(); ++c) {
    const std::string_view name = trim(fields[c]);
    if (name.empty()) continue;
    if ((c - 2) % 3 != 0)
      return bad_data(fmt::format("{}: line {}: column {}: marker name {} is not at the start of an X,Y,Z triple",
                                  source, line, c + 1, detail::quote(name)));
    markers.resize((c - 2) / 3 + 1);
    markers.back().name = std::string(name);
  }
  for (std::size_t m = 0; m < markers.size(); ++m)
    if (markers[m].name.empty()) markers[m].name = fmt::format("M{}", m + 1);
  if (markers.empty()) return bad_data(fmt::format("{}: line {}: no marker names", source, line));
  return markers;
}

Expected<double> parse_scale(const std::vector<std::string_view>& fields, const std::string& source, std::size_t line) {
  std::string_view unit;
  for (std::size_t c = 2; c < fields.size(); ++c) {
    const std::string_view u = trim(fields[c]);
    if (u.empty()) continue;
    if (!unit.empty() && u != unit)
      return bad_data(fmt::format("{}: line {}: mixed units {} and {}", source, line, detail::quote(unit), detail::quote(u)));
    unit = u;
  }
  if (unit == "mm" || unit.empty()) return 1.0;
  if (unit == "cm") return 10.0;
  if (unit == "m") return 1000.0;
  return bad_data(fmt::format("{}: line {}: unknown unit {} (expected mm, cm or m)", source, line, detail::quote(unit)));
}

Status parse_row(const std::vector<std::string_view>& fields, std::size_t n_markers, const std::string& source,
                 std::size_t line, double* row) {
  for (std::size_t c = 2; c < fields.size() && c - 2 < 3 * n_markers; ++c) {
    if (trim(fields[c]).empty()) continue;
    if (!detail::parse_double(fields[c], row[c - 2]))
      return bad_data(fmt::format("{}: line {}: column {}: not a number: {}", source, line, c + 1, detail::quote(fields[c])));
  }
  return {};
}

}  // namespace

bool looks_like_vicon_csv(std::string_view head) {
  std::string_view line = detail::first_line(head);
  line = line.substr(0, line.find(','));
  return trim(line) == "Trajectories";
}

Expected<Capture> parse_vicon_csv(std::string_view text, const std::string& source, std::optional<double> rate_hz) {
  detail::LineCursor cursor(detail::strip_bom(text));
  std::string_view line;
  std::vector<std::string_view> fields;
  PAPILIO_CHECK(expect_line(cursor, line, fields, source, "'Trajectories'"));
  if (trim(fields[0]) != "Trajectories") return bad_data(source + ": line 1: expected 'Trajectories' (a Vicon Nexus CSV)");
  PAPILIO_CHECK(expect_line(cursor, line, fields, source, "the rate in Hz"));
  double file_rate = 0;
  if (!detail::parse_double(fields[0], file_rate) && !rate_hz)
    return bad_data(fmt::format("{}: line 2: expected the rate in Hz, found {}", source, detail::quote(fields[0])));
  PAPILIO_CHECK(expect_line(cursor, line, fields, source, "marker names"));
  PAPILIO_TRY(std::vector<Marker> markers, parse_names(fields, source, cursor.line_number()));
  PAPILIO_CHECK(expect_line(cursor, line, fields, source, "'Frame,Sub Frame,X,Y,Z,...'"));
  if (trim(fields[0]) != "Frame")
    return bad_data(fmt::format("{}: line {}: expected 'Frame,Sub Frame,X,Y,Z,...'", source, cursor.line_number()));
  PAPILIO_CHECK(expect_line(cursor, line, fields, source, "the units line"));
  PAPILIO_TRY(const double scale, parse_scale(fields, source, cursor.line_number()));
  detail::CaptureBuilder builder(std::move(markers));
  while (cursor.next(line) && !detail::is_blank_or_separators(line)) {
    detail::split(line, ',', fields);
    PAPILIO_CHECK(parse_row(fields, builder.n_markers(), source, cursor.line_number(), builder.add_frame()));
  }
  if (builder.n_frames() == 0) return bad_data(source + ": no frames in the Trajectories section");
  builder.scale(scale);
  const double rate = rate_hz.value_or(file_rate);
  PAPILIO_CHECK(detail::check_file_rate(rate, source));
  Capture capture = builder.finish(rate, source);
  capture.metadata["units"] = scale == 1.0 ? "mm" : scale == 10.0 ? "cm" : "m";
  return capture;
}

Expected<std::string> format_vicon_csv(const Capture& capture, const NumberFormat& numbers) {
  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  const std::string padding(3 * capture.n_markers() + 1, ',');
  fmt::format_to(it, "Trajectories{}\n{}{}\n,", padding, capture.rate_hz(), padding);
  for (const Marker& m : capture.markers()) {
    if (m.name.find_first_of(",\"\n") != std::string::npos)
      return bad_data("marker name '" + m.name + "' holds a comma, quote or newline; CSV cannot keep it");
    fmt::format_to(it, ",{},,", m.name);
  }
  out.append(std::string_view("\nFrame,Sub Frame"));
  for (std::size_t m = 0; m < capture.n_markers(); ++m) out.append(std::string_view(",X,Y,Z"));
  out.append(std::string_view("\n,"));
  for (std::size_t m = 0; m < capture.n_markers(); ++m) out.append(std::string_view(",mm,mm,mm"));
  out.push_back('\n');
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    fmt::format_to(it, "{},0", f + 1);
    for (std::size_t m = 0; m < capture.n_markers(); ++m)
      for (int axis = 0; axis < 3; ++axis) {
        out.push_back(',');
        detail::append_number(out, capture.series(m, axis)[f], numbers, "");
      }
    out.push_back('\n');
  }
  return detail::to_string(out);
}

}  // namespace papilio::io
