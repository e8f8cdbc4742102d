// C3D reader: header -> processor -> parameters -> layout -> points, labels, events, fill record.
#include <papilio/io/c3d.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include <fmt/core.h>

#include "io/detail/c3d_bytes.hpp"
#include "io/detail/c3d_clean.hpp"
#include "io/detail/c3d_layout.hpp"
#include "io/detail/c3d_papilio.hpp"
#include "io/detail/c3d_parameters.hpp"

namespace papilio::io {
namespace {

using detail::C3dBytes;
using detail::C3dLayout;
using detail::C3dParameters;
using detail::k_block_bytes;
using detail::Processor;

// The processor byte (byte 4 of the parameter section); Intel with a warning when unknown.
Processor detect_processor(std::span<const std::byte> bytes, std::size_t section_offset,
                           std::vector<std::string>& warnings) {
  const C3dBytes view(bytes, Processor::intel);
  const std::uint8_t code = view.u8(section_offset + 3).value_or(0);
  if (code >= 84 && code <= 86) return Processor(code);
  warnings.push_back(fmt::format("unknown processor type {} in the parameter section; assuming Intel", code));
  return Processor::intel;
}

// Where parameter records must end: the data section when the header points to it, else the end
// the parameter header declares (byte 3, blocks; some writers get it wrong), else the file end.
std::size_t parameter_section_end(const C3dBytes& view, std::size_t section_offset) {
  const std::size_t parameter_block = view.u8(0).value_or(0);
  const std::size_t data_block = view.u16(16).value_or(0);  // header word 9
  if (data_block > parameter_block && (data_block - 1) * k_block_bytes <= view.size())
    return (data_block - 1) * k_block_bytes;
  const std::size_t n_blocks = view.u8(section_offset + 2).value_or(0);
  return n_blocks == 0 ? view.size() : std::min(view.size(), section_offset + n_blocks * k_block_bytes);
}

Status check_container(std::span<const std::byte> bytes, const std::string& source) {
  if (bytes.size() < k_block_bytes)
    return bad_data(fmt::format("{}: {} bytes, shorter than the 512-byte C3D header", source, bytes.size()));
  const std::size_t block = std::size_t(bytes[0]);
  if (block == 0 || (block - 1) * k_block_bytes + 4 > bytes.size())
    return bad_data(fmt::format("{}: not a C3D file: the header points to parameter block {} of a {}-byte file",
                                source, block, bytes.size()));
  if (std::uint8_t(bytes[1]) != 0x50)
    return bad_data(fmt::format("{}: not a C3D file: header key is 0x{:02x}, expected 0x50", source,
                                std::uint8_t(bytes[1])));
  return {};
}

// Millimetres per unit of POINT:UNITS; unknown units are taken as mm with a warning.
double mm_per_unit(const std::string& units, std::vector<std::string>& warnings) {
  std::string u;
  for (char c : units) u += char(std::tolower(static_cast<unsigned char>(c)));
  if (u == "mm" || u == "millimeters" || u == "millimetres") return 1.0;
  if (u == "m" || u == "meters" || u == "metres") return 1000.0;
  if (u == "cm") return 10.0;
  warnings.push_back(u.empty() ? "POINT:UNITS missing; assuming mm" : "POINT:UNITS '" + units + "' unknown; assuming mm");
  return 1.0;
}

// Labels for the used points: POINT:LABELS (+ LABELS2...), generated where missing or empty,
// made unique with a _2, _3 suffix where repeated.
std::vector<Marker> point_markers(const C3dParameters& params, std::size_t n_points, std::vector<std::string>& warnings) {
  const std::vector<std::string> labels = params.string_list("POINT", "LABELS");
  if (labels.size() < n_points && n_points > 0)
    warnings.push_back(fmt::format("POINT:LABELS names {} of {} points; the others are named Point<n>", labels.size(),
                                   n_points));
  std::vector<Marker> markers;
  std::set<std::string> seen;
  std::size_t n_renamed = 0;
  for (std::size_t p = 0; p < n_points; ++p) {
    std::string name = p < labels.size() && !labels[p].empty() ? labels[p] : fmt::format("Point{}", p + 1);
    const std::string base = name;
    for (int k = 2; seen.count(name); ++k) name = fmt::format("{}_{}", base, k);
    n_renamed += name != base ? 1 : 0;
    seen.insert(name);
    markers.push_back({name, Role::other});
  }
  if (n_renamed > 0) warnings.push_back(fmt::format("{} repeated point labels renamed with a _2, _3 suffix", n_renamed));
  return markers;
}

// The fourth word of a point as the 16-bit integer the C3D guide defines (float storage keeps
// it as a float holding that integer). Negative means invalid.
long residual_word(const C3dBytes& bytes, const C3dLayout& layout, std::size_t at) {
  if (!layout.is_float) return bytes.i16(at).value_or(-1);
  const float w = bytes.f32(at).value_or(-1.0f);
  if (!std::isfinite(w) || w < -0.5f || w > 65535.0f) return -1;
  return std::lround(w);
}

struct PointStats {
  std::size_t n_invalid = 0;
  std::size_t n_non_finite = 0;
};

void read_point(const C3dBytes& bytes, const C3dLayout& layout, std::size_t at, double mm_per, std::size_t frame,
                std::size_t point, Capture& capture, PointStats& stats) {
  const long word4 = residual_word(bytes, layout, at + 3 * layout.word_bytes());
  if (word4 < 0) {
    ++stats.n_invalid;
    capture.set_quality(frame, point, -1.0f, 0);
    return;
  }
  Eigen::Vector3d p;
  for (int axis = 0; axis < 3; ++axis) {
    const std::size_t offset = at + std::size_t(axis) * layout.word_bytes();
    p[axis] = layout.is_float ? double(bytes.f32(offset).value_or(NAN))
                              : double(bytes.i16(offset).value_or(0)) * layout.scale;
  }
  if (!p.allFinite()) {
    ++stats.n_non_finite;
    capture.set_quality(frame, point, -1.0f, 0);
    return;
  }
  capture.set_position(frame, point, p * mm_per, FillMethod::measured);
  const double residual_mm = double(word4 & 0xff) * std::abs(layout.scale) * mm_per;
  capture.set_quality(frame, point, float(residual_mm), std::uint16_t((word4 >> 8) & 0x7f));
}

PointStats read_points(const C3dBytes& bytes, const C3dLayout& layout, double mm_per, Capture& capture) {
  PointStats stats;
  if (capture.n_markers() > 0) capture.enable_quality();
  for (std::size_t f = 0; f < layout.n_frames; ++f) {
    const std::size_t frame_at = layout.data_offset() + f * layout.frame_bytes();
    for (std::size_t p = 0; p < layout.n_points; ++p)
      read_point(bytes, layout, frame_at + p * layout.point_bytes(), mm_per, f, p, capture, stats);
  }
  return stats;
}

bool is_printable(const std::string& text) {
  for (char c : text)
    if (std::uint8_t(c) < 0x20 || c == 0x7f) return false;
  return true;
}

// EVENT group events (time = minutes * 60 + seconds, from the first frame); label prefixed by
// its context ("Left Foot Strike"). Malformed events (control characters, bad times) are skipped.
std::vector<Event> group_events(const C3dParameters& params, std::vector<std::string>& warnings) {
  std::vector<Event> events;
  const std::size_t n = params.count("EVENT", "USED").value_or(0);
  const auto labels = params.string_list("EVENT", "LABELS");
  const auto contexts = params.string_list("EVENT", "CONTEXTS");
  const auto times = params.numbers("EVENT", "TIMES");
  std::size_t n_bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * i + 1 < times.size() ? times[2 * i] * 60.0 + times[2 * i + 1] : NAN;
    std::string label = i < labels.size() ? labels[i] : "";
    if (i < contexts.size() && !contexts[i].empty()) label = contexts[i] + " " + label;
    if (!std::isfinite(t) || !is_printable(label) || label.empty()) {
      ++n_bad;
      continue;
    }
    events.push_back({label, t});
  }
  if (n_bad > 0) warnings.push_back(fmt::format("EVENT: {} of {} events malformed and skipped", n_bad, n));
  return events;
}

void fill_info(const C3dParameters& params, const C3dLayout& layout, Processor processor, const std::string& units,
               C3dInfo& info) {
  info.processor = std::string(detail::to_string(processor));
  info.storage = layout.is_float ? "float" : "integer";
  info.point_scale = layout.scale;
  info.rate_hz = layout.rate_hz;
  info.units = units;
  info.first_frame = layout.first_frame;
  info.last_frame = layout.n_frames > 0 ? layout.first_frame + layout.n_frames - 1 : layout.first_frame;
  info.n_frames = layout.n_frames;
  info.n_frames_declared = layout.n_frames_declared;
  info.n_points_used = layout.n_points;
  info.analog_channels = params.count("ANALOG", "USED").value_or(0);
  info.analog_rate_hz = params.number("ANALOG", "RATE").value_or(0.0);
  info.data_block = layout.data_block;
  info.n_parameters = params.size();
}

// Builds the capture once the layout is known.
Capture read_capture(const C3dBytes& bytes, const detail::C3dHeader& header, const C3dParameters& params,
                     const C3dLayout& layout, std::vector<std::string>& warnings, C3dInfo& info) {
  const auto units_list = params.strings("POINT", "UNITS");
  const std::string units = units_list.empty() ? "" : units_list[0];
  const double mm_per = mm_per_unit(units, warnings);
  Capture capture(layout.n_frames, point_markers(params, layout.n_points, warnings), layout.rate_hz);
  const PointStats stats = read_points(bytes, layout, mm_per, capture);
  if (stats.n_non_finite > 0)
    warnings.push_back(fmt::format("{} valid point-frames had non-finite coordinates; read as missing", stats.n_non_finite));
  capture.events = group_events(params, warnings);
  if (capture.events.empty()) capture.events = header.events;
  info.has_papilio_group = detail::apply_papilio_group(params, capture, warnings);
  detail::apply_clean_parameters(params, capture, warnings);
  info.n_invalid = stats.n_invalid;
  fill_info(params, layout, bytes.processor(), units, info);
  info.point_descriptions = params.string_list("POINT", "DESCRIPTIONS");
  info.point_descriptions.resize(capture.n_markers());
  capture.metadata["format"] = "c3d";
  capture.metadata["units"] = units.empty() ? "mm" : units;
  capture.metadata["processor"] = info.processor;
  capture.metadata["storage"] = info.storage;
  return capture;
}

}  // namespace

Expected<Capture> parse_c3d(std::span<const std::byte> bytes, const std::string& source, C3dInfo* info) {
  PAPILIO_CHECK(check_container(bytes, source));
  std::vector<std::string> warnings;
  const std::size_t section_offset = (std::size_t(bytes[0]) - 1) * k_block_bytes;
  const C3dBytes view(bytes, detect_processor(bytes, section_offset, warnings));
  const detail::C3dHeader header = detail::parse_header(view);
  const C3dParameters params =
      detail::parse_parameters(view, section_offset, parameter_section_end(view, section_offset), warnings);
  if (params.empty()) warnings.push_back("the parameter section is empty; points read from the header alone");
  auto layout = detail::resolve_layout(view, header, params, warnings);
  if (!layout) return bad_data(source + ": " + layout.error().message);
  C3dInfo local;
  C3dInfo& out = info ? *info : local;
  out = C3dInfo{};
  out.parameter_block = header.parameter_block;
  Capture capture = read_capture(view, header, params, *layout, warnings, out);
  for (std::string& w : warnings) w = source + ": " + w;
  capture.warnings = warnings;
  out.warnings = warnings;
  return capture;
}

Expected<Capture> parse_c3d_file(std::string_view bytes, const std::string& source, std::optional<double> rate_hz) {
  auto capture = parse_c3d(std::as_bytes(std::span<const char>(bytes.data(), bytes.size())), source);
  if (capture && rate_hz) capture->set_rate_hz(*rate_hz);
  return capture;
}

bool sniff_c3d(std::string_view head) {
  return head.size() >= 2 && std::uint8_t(head[0]) >= 1 && std::uint8_t(head[0]) < 0x20 && std::uint8_t(head[1]) == 0x50;
}

}  // namespace papilio::io
