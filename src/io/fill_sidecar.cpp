#include <papilio/io/fill_sidecar.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>

#include <fmt/format.h>

#include "io/detail/block_writer.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

// Columns of one capture marker in the sidecar: its fill/error pair and, when the file has them,
// its clean record (<m>_clean then <m>_raw_x, _raw_y, _raw_z).
struct MarkerColumns {
  std::size_t fill = 0;
  std::optional<std::size_t> clean;
};
// Per capture marker (nullopt: not in the sidecar), and how many columns a row must have at least.
struct ColumnMap {
  std::vector<std::optional<MarkerColumns>> markers;
  std::size_t n_required = 1;
};

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

std::optional<std::size_t> named_marker(std::string_view column, std::string_view suffix, const std::string& source,
                                        Capture& capture) {
  const std::string name(column.substr(0, column.size() - suffix.size()));
  const auto marker = capture.find_name(name);
  if (!marker && suffix == "_fill")
    capture.warnings.push_back(source + ": marker '" + name + "' is not in the capture; its fill record is ignored");
  return marker;
}

// Clean-record groups after the fill/error pairs; any other trailing column is ignored.
void map_clean_columns(const std::vector<std::string_view>& fields, std::size_t c, const std::string& source,
                       Capture& capture, ColumnMap& columns) {
  for (; c + 3 < fields.size(); ++c) {
    const std::string_view clean = detail::trim(fields[c]);
    if (!ends_with(clean, "_clean")) continue;
    const auto marker = named_marker(clean, "_clean", source, capture);
    if (!marker || !columns.markers[*marker]) continue;
    columns.markers[*marker]->clean = c;
    columns.n_required = std::max(columns.n_required, c + 4);
    c += 3;
  }
}

Expected<ColumnMap> map_header(const std::vector<std::string_view>& fields, const std::string& source,
                               std::size_t line_number, Capture& capture) {
  if (fields.size() < 3 || detail::trim(fields[0]) != "frame")
    return bad_data(fmt::format("{}: line {}: expected a header 'frame<TAB><marker>_fill<TAB><marker>_error_mm...'",
                                source, line_number));
  ColumnMap columns{std::vector<std::optional<MarkerColumns>>(capture.n_markers()), 1};
  std::size_t c = 1;
  for (; c + 1 < fields.size() && ends_with(detail::trim(fields[c]), "_fill"); c += 2) {
    if (const auto marker = named_marker(detail::trim(fields[c]), "_fill", source, capture))
      columns.markers[*marker] = MarkerColumns{c, std::nullopt};
    columns.n_required = c + 2;
  }
  if (c == 1)
    return bad_data(fmt::format("{}: line {}: column 2: expected '<marker>_fill', found {}", source, line_number,
                                detail::quote(detail::trim(fields[1]))));
  map_clean_columns(fields, c, source, capture, columns);
  return columns;
}

Status apply_clean(const std::vector<std::string_view>& fields, std::size_t c, std::size_t frame, std::size_t marker,
                   const std::string& source, std::size_t line_number, Capture& capture) {
  const std::string_view text = detail::trim(fields[c]);
  if (text.empty()) return {};
  const auto clean = parse_clean_text(text);
  if (!clean)
    return bad_data(fmt::format("{}: line {}: column {}: unknown clean record {}", source, line_number, c + 1,
                                detail::quote(text)));
  Eigen::Vector3d raw;
  for (int axis = 0; axis < 3; ++axis) {
    const std::string_view field = detail::trim(fields[c + 1 + std::size_t(axis)]);
    raw[axis] = k_nan;
    if (!field.empty() && !detail::parse_double(field, raw[axis]))
      return bad_data(fmt::format("{}: line {}: column {}: not a number: {}", source, line_number, c + 2 + axis,
                                  detail::quote(field)));
  }
  capture.clean.set(frame, marker, clean->kind, clean->detail, raw);
  return {};
}

Status apply_row(const std::vector<std::string_view>& fields, const ColumnMap& columns, std::size_t frame,
                 const std::string& source, std::size_t line_number, Capture& capture, std::size_t& n_contradictions) {
  for (std::size_t m = 0; m < columns.markers.size(); ++m) {
    if (!columns.markers[m]) continue;
    const std::size_t c = columns.markers[m]->fill;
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
    if (columns.markers[m]->clean)
      PAPILIO_CHECK(apply_clean(fields, *columns.markers[m]->clean, frame, m, source, line_number, capture));
  }
  return {};
}

// Appends the clean columns of one sample: "<kind>:<detail>" and the input's x, y, z (all empty
// when the sample was not changed). `out` must have room for the detail plus 4 * 32 characters.
char* write_clean_cells(const Capture& capture, std::size_t frame, std::size_t marker, char* p) {
  const CleanRecord::Entry* entry = capture.clean.find(frame, marker);
  *p++ = '\t';
  if (!entry) return std::fill_n(p, 3, '\t');
  const std::string text = capture.clean.text(*entry);
  p = std::copy(text.begin(), text.end(), p);
  for (int axis = 0; axis < 3; ++axis) {
    *p++ = '\t';
    p = detail::write_shortest(p, entry->raw_mm[axis], "");
  }
  return p;
}

// Bytes one row can take at most (the clean details are marker names, reasons, fragment names).
std::size_t max_row_bytes(const Capture& capture) {
  std::size_t longest_detail = 0;
  for (std::size_t m = 0; m < capture.clean.n_marker_slots(); ++m)
    for (const auto& [frame, entry] : capture.clean.marker_entries(m))
      longest_detail = std::max(longest_detail, capture.clean.text(entry).size());
  const std::size_t per_marker = 2 + 16 + 16 + (capture.clean.empty() ? 0 : 4 + longest_detail + 3 * 32);
  return 21 + capture.n_markers() * per_marker;
}

}  // namespace

bool fill_record_is_trivial(const Capture& capture) {
  if (!capture.clean.empty()) return false;
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    for (std::size_t f = 0; f < capture.n_frames(); ++f) {
      const FillMethod implied = capture.is_missing(f, m) ? FillMethod::missing : FillMethod::measured;
      if (capture.fill(f, m) != implied || !std::isnan(capture.error_mm(f, m))) return false;
    }
  return true;
}

Status write_fill_sidecar(const Capture& capture, const ChunkSink& sink) {
  std::string head = "# papilio fill record: per frame (0-based) and marker, how the sample was made and its "
                     "estimated error in mm (nan = not estimated)";
  const bool has_clean = !capture.clean.empty();
  if (has_clean)
    head += "; then per marker what the clean stage changed (kind:detail) and the input's x y z there";
  head += "\nframe";
  for (const Marker& marker : capture.markers()) head += fmt::format("\t{}_fill\t{}_error_mm", marker.name, marker.name);
  if (has_clean)
    for (const Marker& m : capture.markers())
      head += fmt::format("\t{0}_clean\t{0}_raw_x\t{0}_raw_y\t{0}_raw_z", m.name);
  head += '\n';
  PAPILIO_CHECK(sink(head));
  const std::size_t n_markers = capture.n_markers();
  const std::size_t row_bytes = max_row_bytes(capture);
  auto rows = [&](std::size_t first, std::size_t last, std::string& out) {
    out.resize((last - first) * row_bytes);
    char* p = out.data();
    for (std::size_t f = first; f < last; ++f) {
      p = std::to_chars(p, p + 21, f).ptr;
      for (std::size_t m = 0; m < n_markers; ++m) {
        const std::string_view how = to_string(capture.fill(f, m));
        *p++ = '\t';
        p = std::copy(how.begin(), how.end(), p);
        *p++ = '\t';
        p = detail::write_shortest(p, float(capture.error_mm(f, m)));
      }
      if (has_clean)
        for (std::size_t m = 0; m < n_markers; ++m) p = write_clean_cells(capture, f, m, p);
      *p++ = '\n';
    }
    out.resize(std::size_t(p - out.data()));
  };
  return detail::write_blocks(capture.n_frames(), 1 << 15, rows, sink);
}

std::string format_fill_sidecar(const Capture& capture) {
  std::string out;
  (void)write_fill_sidecar(capture, [&out](std::string_view bytes) -> Status {
    out += bytes;
    return {};
  });
  return out;
}

Status apply_fill_sidecar(std::string_view text, const std::string& source, Capture& target) {
  Capture capture = target;  // applied to a copy: a sidecar for another capture changes nothing
  capture.clean = {};
  detail::LineCursor cursor(detail::strip_bom(text));
  std::string_view line;
  std::vector<std::string_view> fields;
  std::optional<ColumnMap> columns;
  std::size_t frame = 0, n_contradictions = 0;
  while (cursor.next(line)) {
    if (detail::trim(line).empty() || detail::trim(line).front() == '#') continue;
    detail::split(line, '\t', fields);
    if (!columns) {
      PAPILIO_TRY(columns, map_header(fields, source, cursor.line_number(), capture));
      continue;
    }
    if (frame >= capture.n_frames()) {
      ++frame;
      break;
    }
    if (fields.size() < columns->n_required)
      return bad_data(fmt::format("{}: line {}: row has {} columns, the header {}", source, cursor.line_number(),
                                  fields.size(), columns->n_required));
    PAPILIO_CHECK(apply_row(fields, *columns, frame, source, cursor.line_number(), capture, n_contradictions));
    ++frame;
  }
  if (!columns || frame != capture.n_frames()) {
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
