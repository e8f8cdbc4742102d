// parse_capture and the one conversion into papilio's frame (io/format_registry.hpp).
#include <fmt/format.h>

#include <papilio/io/format_registry.hpp>
#include <papilio/io/frame_conversion.hpp>

namespace papilio::io {
namespace {

std::string metadata_or(const Capture& capture, const std::string& key, const std::string& fallback) {
  const auto it = capture.metadata.find(key);
  return it == capture.metadata.end() ? fallback : it->second;
}

// The file's unit (what the reader recorded, else mm) replaced by --units where given.
Status convert_units(Capture& capture, const FormatEntry& format, const ParseContext& context) {
  const bool is_stated = capture.metadata.count("units") > 0;
  const std::string file_units = metadata_or(capture, "units", "mm");
  if (!context.units) {
    if (!format.states_units && !is_stated)
      capture.warnings.push_back(fmt::format("{}: {} files do not state their length unit; read as mm (give --units "
                                             "mm, cm or m)", context.source, format.name));
    capture.metadata["units"] = short_unit_name(file_units);
    return {};
  }
  const auto wanted = mm_per_unit(*context.units);
  if (!wanted) return usage_error(fmt::format("--units {}: not a length unit (mm, cm or m)", *context.units));
  const double read_as = mm_per_unit(file_units).value_or(1.0);
  if (*wanted != read_as) {
    const bool residual_in_mm = metadata_or(capture, "residual_units", "") == "mm";
    scale_positions(capture, *wanted / read_as, residual_in_mm);
    if (is_stated && !capture.metadata.count("units_assumed"))
      capture.warnings.push_back(fmt::format("{}: --units {} overrides the file's unit {}", context.source,
                                             *context.units, file_units));
  }
  capture.metadata["units"] = short_unit_name(*context.units);
  capture.metadata.erase("units_assumed");
  return {};
}

}  // namespace

Status to_papilio_frame(Capture& capture, const FormatEntry& format, const ParseContext& context) {
  PAPILIO_CHECK(convert_units(capture, format, context));
  UpAxis up = format.up_axis;
  if (const auto it = capture.metadata.find("up_axis"); it != capture.metadata.end())
    up = up_axis_from_string(it->second).value_or(up);
  if (context.up_axis) up = *context.up_axis;
  rotate_to_z_up(capture, up);
  capture.metadata["up_axis"] = std::string(to_string(up));
  return {};
}

Expected<Capture> parse_capture(const FormatEntry& format, std::string_view bytes, const ParseContext& context) {
  PAPILIO_TRY(Capture capture, format.parse(bytes, context));
  PAPILIO_CHECK(to_papilio_frame(capture, format, context));
  return capture;
}

}  // namespace papilio::io
