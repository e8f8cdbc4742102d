#include <papilio/io/fill_sidecar.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <optional>

#include <fmt/format.h>

#include "io/detail/block_writer.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

// Column of each capture marker in the sidecar (nullopt: not in the sidecar).
using ColumnMap = std::vector<std::optional<std::size_t>>;

Expected<ColumnMap> map_header(const std::vector<std::string_view>& fields, const std::string& source,
                               std::size_t line_number, Capture& capture) {
  if (fields.empty() || detail::trim(fields[0]) != "frame" || fields.size() % 2 != 1)
    return bad_data(fmt::format("{}: line {}: expected a header 'frame<TAB><marker>_fill<TAB><marker>_error_mm...'",
                                source, line_number));
  ColumnMap columns(capture.n_markers());
  for (std::size_t c = 1; c + 1 < fields.size(); c += 2) {
    const std::string_view fill = detail::trim(fields[c]);
    if (fill.size() < 5 || fill.substr(fill.size() - 5) != "_fill")
      return bad_data(fmt::format("{}: line {}: column {}: expected '<marker>_fill', found {}", source,
                                  line_number, c + 1, detail::quote(fill)));
    const std::string name(fill.substr(0, fill.size() - 5));
    const auto marker = capture.find_name(name);
    if (!marker) {
      capture.warnings.push_back(source + ": marker '" + name + "' is not in the capture; its fill record is ignored");
      continue;
    }
    columns[*marker] = c;
  }
  return columns;
}

Status apply_row(const std::vector<std::string_view>& fields, const ColumnMap& columns, std::size_t frame,
                 const std::string& source, std::size_t line_number, Capture& capture, std::size_t& n_contradictions) {
  for (std::size_t m = 0; m < columns.size(); ++m) {
    if (!columns[m]) continue;
    const std::size_t c = *columns[m];
    const auto how = fill_method_from_string(detail::trim(fields[c]));
    double error_mm = 0;
    if (!how)
      return bad_data(fmt::format("{}: line {}: column {}: unknown fill method {}", source, line_number, c + 1,
                                  detail::quote(fields[c])));
    if (!detail::parse_double(fields[c + 1], error_mm))
      return bad_data(fmt::format("{}: line {}: column {}: not a number: {}", source, line_number, c + 2,
                                  detail::quote(fields[c + 1])));
    const bool is_nan = capture.is_missing(frame, m);
    const bool says_missing = *how == FillMethod::missing;
    if (is_nan != says_missing) ++n_contradictions;
    capture.set_fill(frame, m, is_nan ? FillMethod::missing : (says_missing ? FillMethod::measured : *how));
    capture.set_error_mm(frame, m, error_mm);
  }
  return {};
}

}  // namespace

bool sample_record_is_implied(const Capture& capture, std::size_t f, std::size_t m) {
  const FillMethod implied = capture.is_missing(f, m) ? FillMethod::missing : FillMethod::measured;
  return capture.fill(f, m) == implied && std::isnan(capture.error_mm(f, m));
}

bool sidecar_row_needed(const Capture& capture, std::size_t frame) {
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    if (!sample_record_is_implied(capture, frame, m)) return true;
  return false;
}

bool fill_record_is_trivial(const Capture& capture) {
  for (std::size_t f = 0; f < capture.n_frames(); ++f)
    if (sidecar_row_needed(capture, f)) return false;
  return true;
}

Status write_fill_sidecar(const Capture& capture, const ChunkSink& sink, const NumberFormat& numbers) {
  std::string head = fmt::format("# papilio fill record: per frame (0-based) and marker, how the sample was made and "
                                 "its estimated error in mm (nan = not estimated); frames without a row are measured "
                                 "where present, missing where nan\n# frames: {}\nframe",
                                 capture.n_frames());
  for (const Marker& marker : capture.markers()) head += fmt::format("\t{}_fill\t{}_error_mm", marker.name, marker.name);
  head += '\n';
  PAPILIO_CHECK(sink(head));
  const std::size_t n_markers = capture.n_markers();
  auto rows = [&](std::size_t first, std::size_t last, std::string& out) {
    out.resize((last - first) * (21 + n_markers * (2 + 16 + 16)));
    char* p = out.data();
    for (std::size_t f = first; f < last; ++f) {
      if (!sidecar_row_needed(capture, f)) continue;
      p = std::to_chars(p, p + 21, f).ptr;
      for (std::size_t m = 0; m < n_markers; ++m) {
        const std::string_view how = to_string(capture.fill(f, m));
        *p++ = '\t';
        p = std::copy(how.begin(), how.end(), p);
        *p++ = '\t';
        p = detail::write_number(p, float(capture.error_mm(f, m)), numbers);
      }
      *p++ = '\n';
    }
    out.resize(std::size_t(p - out.data()));
  };
  return detail::write_blocks(capture.n_frames(), 1 << 15, rows, sink);
}

std::string format_fill_sidecar(const Capture& capture, const NumberFormat& numbers) {
  std::string out;
  (void)write_fill_sidecar(capture, [&out](std::string_view bytes) -> Status {
    out += bytes;
    return {};
  }, numbers);
  return out;
}

namespace {

// "# frames: N" (the capture's frame count, written since rows may be left out), else nullopt.
std::optional<std::size_t> declared_frames(std::string_view line) {
  constexpr std::string_view key = "# frames:";
  if (line.substr(0, key.size()) != key) return std::nullopt;
  const std::string_view value = detail::trim(line.substr(key.size()));
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
  return ec == std::errc() && end == value.data() + value.size() ? std::optional(n) : std::nullopt;
}

// The frame index of a data row; fails (bad_data) naming the line when it is not a number.
Expected<std::size_t> row_frame(std::string_view field, const std::string& source, std::size_t line_number) {
  const std::string_view text = detail::trim(field);
  std::size_t frame = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), frame);
  if (ec != std::errc() || end != text.data() + text.size())
    return bad_data(fmt::format("{}: line {}: column 1: frame is not a number: {}", source, line_number, detail::quote(field)));
  return frame;
}

Status check_row_shape(const std::vector<std::string_view>& fields, const ColumnMap& columns,
                       const std::string& source, std::size_t line_number) {
  if (fields.size() % 2 != 1 || fields.size() < 3)
    return bad_data(fmt::format("{}: line {}: expected frame then fill/error pairs, found {} columns", source,
                                line_number, fields.size()));
  for (const auto& c : columns)
    if (c && *c + 1 >= fields.size())
      return bad_data(fmt::format("{}: line {}: row has {} columns, header more", source, line_number, fields.size()));
  return {};
}

}  // namespace

Status apply_fill_sidecar(std::string_view text, const std::string& source, Capture& target) {
  Capture capture = target;  // applied to a copy: a sidecar for another capture changes nothing
  detail::LineCursor cursor(detail::strip_bom(text));
  std::string_view line;
  std::vector<std::string_view> fields;
  std::optional<ColumnMap> columns;
  std::optional<std::size_t> declared;
  std::size_t n_rows = 0, n_contradictions = 0;
  long previous = -1;
  bool matches = true;
  while (matches && cursor.next(line)) {
    const std::string_view trimmed = detail::trim(line);
    if (trimmed.empty() || trimmed.front() == '#') {
      if (const auto n = declared_frames(trimmed)) declared = n;
      continue;
    }
    detail::split(line, '\t', fields);
    if (!columns) {
      PAPILIO_TRY(columns, map_header(fields, source, cursor.line_number(), capture));
      continue;
    }
    PAPILIO_CHECK(check_row_shape(fields, *columns, source, cursor.line_number()));
    PAPILIO_TRY(const std::size_t frame, row_frame(fields[0], source, cursor.line_number()));
    matches = frame < capture.n_frames() && long(frame) > previous;  // rows ascend, inside the capture
    if (!matches) break;
    PAPILIO_CHECK(apply_row(fields, *columns, frame, source, cursor.line_number(), capture, n_contradictions));
    previous = long(frame), ++n_rows;
  }
  // Without "# frames: N" (earlier versions), every frame has its row.
  matches = matches && columns && (declared ? *declared == capture.n_frames() : n_rows == capture.n_frames());
  if (!matches) {
    target.warnings.push_back(fmt::format("{}: fill record does not match the capture's {} frames; ignored", source,
                                          capture.n_frames()));
    return {};
  }
  if (n_contradictions > 0)
    capture.warnings.push_back(fmt::format("{}: {} fill records contradicted the data (value vs missing); "
                                           "the data wins", source, n_contradictions));
  target = std::move(capture);
  return {};
}

}  // namespace papilio::io
