#include <papilio/io/capture_io.hpp>

#include <array>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <papilio/core/atomic_file.hpp>
#include <papilio/io/fill_sidecar.hpp>
#include <papilio/io/format_registry.hpp>
#include <papilio/io/frame_conversion.hpp>
#include <papilio/io/roles.hpp>

#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace fs = std::filesystem;
namespace {

constexpr std::array<Role, 7> k_map_roles{Role::thorax, Role::right_wing, Role::left_wing, Role::right_wing_dorsal,
                                          Role::right_wing_ventral, Role::left_wing_dorsal, Role::left_wing_ventral};

std::string extension_of(const fs::path& path) {
  std::string ext = path.extension().string();
  if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
  return detail::lower(ext);
}

bool is_fill_role(Role role) { return role != Role::other; }

// A thorax or wing marker with no sample at all cannot be filled: an error naming it.
Status check_role_markers_seen(const Capture& capture, const std::string& source) {
  for (std::size_t m = 0; m < capture.n_markers(); ++m) {
    const Marker& marker = capture.marker(m);
    if (!is_fill_role(marker.role) || capture.missing_count(m) < capture.n_frames()) continue;
    return bad_data(fmt::format("{}: marker '{}' ({}) is missing in every frame", source, marker.name,
                                to_string(marker.role)));
  }
  return {};
}

// Largest coordinate magnitude accepted, mm (1000 km). Anything beyond is a corrupt value, not a
// position, and would overflow the squares and cross products of the fill (1e308^2 = inf).
constexpr double k_max_plausible_mm = 1e9;

// Fails (bad_data) on the first infinite or implausibly large coordinate, naming marker and frame.
Status check_plausible_positions(const Capture& capture, const std::string& source) {
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    for (int axis = 0; axis < 3; ++axis) {
      const std::span<const double> s = capture.series(m, axis);
      for (std::size_t f = 0; f < s.size(); ++f)
        if (!std::isnan(s[f]) && !(std::abs(s[f]) <= k_max_plausible_mm))
          return bad_data(fmt::format("{}: frame {}: marker '{}' {}: coordinate {} mm is not a position "
                                      "(|value| must be at most {:g} mm)",
                                      source, f + 1, capture.marker(m).name, "xyz"[axis], s[f], k_max_plausible_mm));
    }
  return {};
}

// Fails (bad_data) when two markers share a name: roles, marker maps and outputs address markers
// by name, so a duplicate would silently pick one of them.
Status check_unique_names(const Capture& capture, const std::string& source) {
  std::map<std::string, std::size_t> seen;
  for (std::size_t m = 0; m < capture.n_markers(); ++m) {
    const auto [it, fresh] = seen.emplace(capture.marker(m).name, m);
    if (!fresh)
      return bad_data(fmt::format("{}: marker name '{}' is used twice (markers {} and {}); names must be unique",
                                  source, it->first, it->second + 1, m + 1));
  }
  return {};
}

void warn_all_missing_others(Capture& capture, const std::string& source) {
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    if (capture.marker(m).role == Role::other && capture.n_frames() > 0 &&
        capture.missing_count(m) == capture.n_frames())
      capture.warnings.push_back(fmt::format("{}: marker '{}' is missing in every frame", source, capture.marker(m).name));
}

void load_sidecar_if_present(const fs::path& path, Capture& capture) {
  const fs::path sidecar = fill_sidecar_path(path);
  std::error_code ec;
  if (!fs::is_regular_file(sidecar, ec)) return;
  auto text = read_file(sidecar);
  if (!text) {
    capture.warnings.push_back(text.error().message + "; fill record not loaded");
    return;
  }
  if (auto status = apply_fill_sidecar(*text, sidecar.string(), capture); !status)
    capture.warnings.push_back(status.error().message + "; fill record not loaded");
}

// The reader's result: streamed from the file when the format can, else parsed from its bytes;
// converted into papilio's frame either way.
Expected<Capture> parse_with(const FormatEntry& format, const fs::path& path, const ParseContext& context) {
  if (!format.read_path) {
    PAPILIO_TRY(const std::string bytes, read_file(path));
    return parse_capture(format, bytes, context);
  }
  PAPILIO_TRY(Capture capture, format.read_path(path, context));
  PAPILIO_CHECK(to_papilio_frame(capture, format, context));
  return capture;
}

Expected<ParseContext> context_of(const fs::path& path, const ReadOptions& options) {
  ParseContext context;
  context.source = path.string();
  context.rate_hz = options.rate_hz;
  context.path = path;
  context.units = options.units;
  if (options.up_axis) context.up_axis = up_axis_from_string(*options.up_axis);
  if (options.layout) {
    PAPILIO_TRY(context.layout, TableLayout::from_json_file(*options.layout));
  }
  return context;
}

}  // namespace

bool MarkerMap::empty() const {
  for (Role role : k_map_roles)
    if (get(role)) return false;
  return true;
}

const std::optional<std::string>& MarkerMap::get(Role role) const {
  static const std::optional<std::string> k_none;
  switch (role) {
    case Role::thorax: return thorax;
    case Role::right_wing: return right_wing;
    case Role::left_wing: return left_wing;
    case Role::right_wing_dorsal: return right_wing_dorsal;
    case Role::right_wing_ventral: return right_wing_ventral;
    case Role::left_wing_dorsal: return left_wing_dorsal;
    case Role::left_wing_ventral: return left_wing_ventral;
    case Role::other: break;
  }
  return k_none;
}

std::optional<std::string>& MarkerMap::get(Role role) {
  return const_cast<std::optional<std::string>&>(static_cast<const MarkerMap&>(*this).get(role));
}

Expected<MarkerMap> MarkerMap::from_json_file(const fs::path& path) {
  PAPILIO_TRY(const std::string text, read_file(path));
  return from_json(nlohmann::json::parse(text, nullptr, false), path.string());
}

Expected<MarkerMap> MarkerMap::from_json(const nlohmann::json& json, const std::string& source) {
  if (json.is_discarded() || !json.is_object())
    return bad_data(source + ": not a JSON object like {\"thorax\": \"T\", \"right_wing\": \"RW\", ...}");
  MarkerMap map;
  for (const auto& [key, value] : json.items()) {
    std::string role_name = detail::lower(key);
    for (char& c : role_name) c = c == '-' ? '_' : c;
    const auto role = role_from_string(role_name);
    if (!role || *role == Role::other)
      return bad_data(source + ": unknown role key '" + key +
                      "' (expected thorax, right_wing, left_wing, right_wing_dorsal, right_wing_ventral, "
                      "left_wing_dorsal, left_wing_ventral)");
    if (!value.is_string()) return bad_data(source + ": role '" + key + "' must name a marker (a string)");
    map.get(*role) = value.get<std::string>();
  }
  return map;
}

MarkerMap MarkerMap::overridden_by(const MarkerMap& top) const {
  MarkerMap out = *this;
  for (Role role : k_map_roles)
    if (top.get(role)) out.get(role) = top.get(role);
  return out;
}

Status ReadOptions::validate() const {
  if (rate_hz) PAPILIO_CHECK(validate_rate(*rate_hz, "--rate"));
  if (format) {
    bool known = false;
    for (const FormatEntry& f : format_table())
      known |= f.name == detail::lower(*format) || (!f.extension.empty() && f.extension == detail::lower(*format));
    if (!known) return usage_error("--format " + *format + ": unknown format");
  }
  if (up_axis && !up_axis_from_string(*up_axis))
    return usage_error("--up-axis " + *up_axis + ": expected +x, -x, +y, -y, +z or -z");
  if (units && !mm_per_unit(*units)) return usage_error("--units " + *units + ": expected mm, cm or m");
  if (layout && format && detail::lower(*format) != "layout")
    return usage_error("--layout reads the file as a described table; it cannot be combined with --format " + *format);
  return {};
}

Status NumberFormat::validate() const {
  if (decimals < 0 || decimals > 9) return usage_error("--decimals must be 0..9 (got " + std::to_string(decimals) + ")");
  return {};
}

Status WriteOptions::validate() const {
  if (format && !find_format(detail::lower(*format))) return usage_error("--format " + *format + ": unknown format");
  return numbers.validate();
}

fs::path fill_sidecar_path(const fs::path& path) {
  fs::path out = path;
  out += ".fill.tsv";
  return out;
}


Expected<Capture> read_capture(const fs::path& path, const ReadOptions& options) {
  PAPILIO_CHECK(options.validate());
  const std::string source = path.string();
  PAPILIO_TRY(const std::string head, read_file_head(path, 4096));  // enough to choose the reader
  if (head.empty()) return bad_data(source + ": empty file");
  PAPILIO_TRY(const ParseContext context, context_of(path, options));
  const auto format_name = options.layout ? std::optional<std::string>("layout") : options.format;
  PAPILIO_TRY(const FormatEntry* format, choose_reader(source, extension_of(path), head, format_name));
  PAPILIO_TRY(Capture capture, parse_with(*format, path, context));
  PAPILIO_CHECK(check_unique_names(capture, source));
  PAPILIO_CHECK(check_plausible_positions(capture, source));
  capture.metadata["format"] = std::string(format->name);
  capture.metadata["source"] = source;
  if (!format->has_inline_fill) load_sidecar_if_present(path, capture);
  PAPILIO_CHECK(assign_roles(capture, options.roles, options.guess_roles));
  PAPILIO_CHECK(check_role_markers_seen(capture, source));
  warn_all_missing_others(capture, source);
  return capture;
}

namespace {

// Writes through the format's streaming writer, or its whole bytes; nothing is left on failure.
Status write_streamed(const fs::path& path, const Capture& capture, const FormatEntry& format,
                      const NumberFormat& numbers) {
  if (!format.write) {
    auto content = format.format(capture, numbers);
    if (!content) return bad_data(path.string() + ": " + content.error().message);
    return write_file_atomic(path, *content);
  }
  PAPILIO_TRY(AtomicFile file, AtomicFile::create(path));
  const Status written =
      format.write(capture, [&file](std::string_view bytes) { return file.write(bytes); }, numbers);
  if (!written && written.error().code == ErrorCode::bad_data) return bad_data(path.string() + ": " + written.error().message);
  PAPILIO_CHECK(written);
  return file.commit();
}

}  // namespace

Status write_capture(const fs::path& path, const Capture& capture, const WriteOptions& options) {
  PAPILIO_CHECK(options.validate());
  const bool is_stdout = path == "-";
  const std::optional<std::string> format_name = options.format ? options.format
                                                 : is_stdout   ? std::optional<std::string>("txt")
                                                               : std::nullopt;
  PAPILIO_TRY(const FormatEntry* format, choose_writer(path.string(), extension_of(path), format_name));
  PAPILIO_CHECK(write_streamed(path, capture, *format, options.numbers));
  if (format->has_inline_fill || is_stdout) return {};
  const fs::path sidecar = fill_sidecar_path(path);
  if (!fill_record_is_trivial(capture)) {
    PAPILIO_TRY(AtomicFile file, AtomicFile::create(sidecar));
    PAPILIO_CHECK(
        write_fill_sidecar(capture, [&file](std::string_view bytes) { return file.write(bytes); }, options.numbers));
    return file.commit();
  }
  std::error_code ec;
  fs::remove(sidecar, ec);  // a stale record of an earlier write would be read back wrongly
  return {};
}

}  // namespace papilio::io

namespace papilio::io {
namespace {

Expected<std::vector<Marker>> array_markers(std::vector<std::string> names, std::size_t n_markers,
                                            const std::vector<std::string>& roles, const std::string& source) {
  if (names.empty())
    for (std::size_t m = 0; m < n_markers; ++m) names.push_back("marker" + std::to_string(m + 1));
  if (names.size() != n_markers)
    return usage_error(fmt::format("{}: {} marker names for {} markers", source, names.size(), n_markers));
  if (!roles.empty() && roles.size() != n_markers)
    return usage_error(fmt::format("{}: {} roles for {} markers", source, roles.size(), n_markers));
  std::vector<Marker> markers;
  for (std::size_t m = 0; m < n_markers; ++m) {
    markers.push_back({std::move(names[m]), Role::other});
    if (roles.empty()) continue;
    const auto role = role_from_string(roles[m]);
    if (!role) return usage_error(fmt::format("{}: marker '{}': unknown role '{}'", source, markers[m].name, roles[m]));
    markers[m].role = *role;
  }
  return markers;
}

}  // namespace

Expected<Capture> capture_from_array(std::span<const double> frame_major_mm, std::size_t n_frames,
                                     std::vector<std::string> names, const std::vector<std::string>& roles,
                                     double rate_hz, const std::string& source) {
  PAPILIO_CHECK(validate_rate(rate_hz, source));
  const std::size_t n_markers = n_frames ? frame_major_mm.size() / (3 * n_frames) : names.size();
  if (n_markers * 3 * n_frames != frame_major_mm.size())
    return usage_error(fmt::format("{}: {} values are not {} frames x markers x 3", source, frame_major_mm.size(), n_frames));
  PAPILIO_TRY(std::vector<Marker> markers, array_markers(std::move(names), n_markers, roles, source));
  std::vector<double> xyz(frame_major_mm.size());
  for (std::size_t f = 0; f < n_frames; ++f)
    for (std::size_t s = 0; s < 3 * n_markers; ++s) xyz[s * n_frames + f] = frame_major_mm[f * 3 * n_markers + s];
  std::size_t n_partial = 0;
  Capture capture(n_frames, std::move(markers), rate_hz, std::move(xyz), &n_partial);
  PAPILIO_CHECK(check_unique_names(capture, source));
  PAPILIO_CHECK(check_plausible_positions(capture, source));
  capture.metadata["format"] = "array";
  capture.metadata["source"] = source;
  if (n_partial > 0)
    capture.warnings.push_back(fmt::format("{}: {} samples had only some of x, y, z; treated as missing", source, n_partial));
  PAPILIO_CHECK(assign_roles(capture, MarkerMap{}, roles.empty()));
  PAPILIO_CHECK(check_role_markers_seen(capture, source));
  return capture;
}

}  // namespace papilio::io
