// C3D writer: Intel processor, float storage (C3D User Guide, "3D Data - Floating-point Format").
#include <papilio/io/c3d.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "io/detail/c3d_bytes.hpp"
#include "io/detail/c3d_clean.hpp"
#include "io/detail/c3d_papilio.hpp"
#include "io/detail/c3d_parameters.hpp"

namespace papilio::io {
namespace {

using detail::C3dParameterWriter;
using detail::k_block_bytes;
using detail::put_f32;

enum GroupId : int { k_point = 1, k_analog = 2, k_force_platform = 3, k_trial = 4, k_event = 5, k_manufacturer = 6, k_papilio = 7 };

constexpr std::size_t k_max_points = 32767;   // POINT:USED is a 16-bit integer (signed for some readers)
constexpr std::size_t k_max_names = 255;      // strings per parameter: dimensions are bytes
constexpr std::size_t k_max_header_events = 18;
constexpr std::size_t k_max_label_chars = 125;  // 255 labels of 125 fit one parameter record (int16 offset)
constexpr std::size_t k_max_blocks = 255;     // the parameter header counts blocks in one byte

// Samples whose residual byte is the capture's own quality (a solved position keeps the solver's
// residual, e.g. Motive's Mean Marker Error); the others carry the fill's estimated error.
bool carries_residual(FillMethod how) {
  return how == FillMethod::measured || how == FillMethod::solved || how == FillMethod::missing;
}

// POINT:SCALE magnitude: the largest coordinate over 32000 (the guide's rule), raised where a
// residual or fill error would not fit the 8-bit residual byte; at least 1e-4 mm.
double point_scale(const Capture& c) {
  double max_coordinate = 0.0, max_residual = 0.0;
  for (std::size_t m = 0; m < c.n_markers(); ++m)
    for (std::size_t f = 0; f < c.n_frames(); ++f) {
      if (c.is_missing(f, m)) continue;
      max_coordinate = std::max(max_coordinate, c.position(f, m).cwiseAbs().maxCoeff());
      const double r = carries_residual(c.fill(f, m)) ? (c.has_quality() ? c.residual(f, m) : 0.0f) : c.error_mm(f, m);
      if (std::isfinite(r)) max_residual = std::max(max_residual, r);
    }
  return std::max({max_coordinate / 32000.0, max_residual / 255.0, 1e-4});
}

// The fourth word of a point, as the float of the 16-bit integer (camera mask << 8 | residual byte).
float residual_word(const Capture& c, std::size_t f, std::size_t m, double scale) {
  if (c.is_missing(f, m)) return -1.0f;
  const FillMethod how = c.fill(f, m);
  if (carries_residual(how)) {
    if (!c.has_quality()) return 0.0f;
    const double r = c.residual(f, m);
    if (!(r >= 0)) return 0.0f;
    const long byte = std::clamp(std::lround(r / scale), 0L, 255L);
    return float(((c.camera_mask(f, m) & 0x7f) << 8) | byte);
  }
  const double e = c.error_mm(f, m);
  if (!std::isfinite(e) || e <= 0) return 0.0f;
  return float(std::clamp(std::lround(e / scale), 1L, 255L));  // a known error never reads back as "none"
}

void add_chunked_strings(C3dParameterWriter& w, int group, const std::string& name, const std::string& description,
                         const std::vector<std::string>& values) {
  for (std::size_t chunk = 0; chunk == 0 || chunk * k_max_names < values.size(); ++chunk) {
    const auto first = values.begin() + std::ptrdiff_t(std::min(values.size(), chunk * k_max_names));
    const auto last = values.begin() + std::ptrdiff_t(std::min(values.size(), (chunk + 1) * k_max_names));
    w.add_strings(group, chunk == 0 ? name : name + std::to_string(chunk + 1), description, {first, last});
  }
}

// One description per point: its role when papilio knows one ("thorax", "right_wing", ...).
std::vector<std::string> descriptions(const Capture& c) {
  std::vector<std::string> out;
  for (const Marker& marker : c.markers()) out.emplace_back(marker.role == Role::other ? "" : to_string(marker.role));
  return out;
}

void add_point_group(C3dParameterWriter& w, const Capture& c, double scale, std::size_t data_block) {
  w.add_group(k_point, "POINT", "3-D point parameters");
  w.add_int(k_point, "USED", "number of points per frame", {std::int16_t(c.n_markers())}, {});
  w.add_float(k_point, "SCALE", "negative: float storage; residual unit (mm)", {-float(scale)}, {});
  w.add_float(k_point, "RATE", "frames per second", {float(c.rate_hz())}, {});
  w.add_int(k_point, "DATA_START", "first block of the data section", {std::int16_t(std::uint16_t(data_block))}, {});
  if (c.n_frames() <= 65535)
    w.add_int(k_point, "FRAMES", "number of frames", {std::int16_t(std::uint16_t(c.n_frames()))}, {});
  else
    w.add_float(k_point, "FRAMES", "number of frames", {float(c.n_frames())}, {});
  std::vector<std::string> labels;
  for (const Marker& marker : c.markers()) labels.push_back(marker.name);
  add_chunked_strings(w, k_point, "LABELS", "point labels", labels);
  add_chunked_strings(w, k_point, "DESCRIPTIONS", "point descriptions (papilio: the role)", descriptions(c));
  w.add_strings(k_point, "UNITS", "units of the coordinates", {"mm"}, true);
  w.add_strings(k_point, "X_SCREEN", "display axis", {"+X"}, true);
  w.add_strings(k_point, "Y_SCREEN", "display axis (papilio: +Z up)", {"+Z"}, true);
}

// Frame range as two unsigned 16-bit words, least significant first (TRIAL group, Vicon).
std::vector<std::int16_t> frame_words(std::size_t frame) {
  return {std::int16_t(std::uint16_t(frame & 0xffffu)), std::int16_t(std::uint16_t((frame >> 16) & 0xffffu))};
}

void add_other_groups(C3dParameterWriter& w, const Capture& c) {
  w.add_group(k_analog, "ANALOG", "analog data parameters (none)");
  w.add_int(k_analog, "USED", "number of analog channels", {0}, {});
  w.add_float(k_analog, "RATE", "analog samples per second", {float(c.rate_hz())}, {});
  w.add_float(k_analog, "GEN_SCALE", "general analog scale", {1.0f}, {});
  w.add_group(k_force_platform, "FORCE_PLATFORM", "force platforms (none)");
  w.add_int(k_force_platform, "USED", "number of force platforms", {0}, {});
  w.add_group(k_trial, "TRIAL", "frame range as 32-bit numbers");
  w.add_int(k_trial, "ACTUAL_START_FIELD", "first frame", frame_words(1), {2});
  w.add_int(k_trial, "ACTUAL_END_FIELD", "last frame", frame_words(c.n_frames()), {2});
  w.add_group(k_manufacturer, "MANUFACTURER", "software that wrote the file");
  w.add_strings(k_manufacturer, "COMPANY", "", {"papilio"}, true);
  w.add_strings(k_manufacturer, "SOFTWARE", "", {"papilio"}, true);
  w.add_strings(k_manufacturer, "VERSION_LABEL", "", {PAPILIO_VERSION}, true);
}

void add_event_group(C3dParameterWriter& w, const Capture& c) {
  const std::size_t n = std::min(c.events.size(), k_max_names);
  w.add_group(k_event, "EVENT", "events");
  w.add_int(k_event, "USED", "number of events", {std::int16_t(n)}, {});
  if (n == 0) return;
  std::vector<std::string> labels, contexts(n, "");
  std::vector<float> times;
  for (std::size_t i = 0; i < n; ++i) {
    labels.push_back(c.events[i].label);
    const double minutes = std::floor(c.events[i].time_s / 60.0);
    times.push_back(float(minutes));
    times.push_back(float(c.events[i].time_s - 60.0 * minutes));
  }
  w.add_strings(k_event, "CONTEXTS", "event contexts", contexts);
  w.add_strings(k_event, "LABELS", "event labels", labels);
  w.add_float(k_event, "TIMES", "minutes, seconds from the first frame", times, {2, n});
}

C3dParameterWriter build_parameters(const Capture& c, double scale, const std::vector<detail::FillRun>& runs,
                                    std::size_t data_block) {
  C3dParameterWriter w;
  add_point_group(w, c, scale, data_block);
  add_other_groups(w, c);
  add_event_group(w, c);
  detail::add_papilio_group(w, k_papilio, runs, c.metadata);
  detail::add_clean_parameters(w, k_papilio, c);
  return w;
}

void put_word(std::string& out, std::size_t n, std::uint16_t value) { detail::patch_u16(out, 2 * (n - 1), value); }

void put_real(std::string& out, std::size_t n, float value) {
  std::string bytes;
  put_f32(bytes, value);
  out.replace(2 * (n - 1), 4, bytes);
}

std::string header_block(const Capture& c, double scale, std::size_t data_block) {
  std::string h(k_block_bytes, '\0');
  h[0] = 2;
  h[1] = 0x50;
  put_word(h, 2, std::uint16_t(c.n_markers()));
  put_word(h, 4, 1);
  put_word(h, 5, std::uint16_t(std::min<std::size_t>(c.n_frames(), 65535)));
  put_real(h, 7, -float(scale));
  put_word(h, 9, std::uint16_t(data_block));
  put_word(h, 10, 1);
  put_real(h, 11, float(c.rate_hz()));
  put_word(h, 150, 12345);
  const std::size_t n_events = std::min(c.events.size(), k_max_header_events);
  put_word(h, 151, std::uint16_t(n_events));
  for (std::size_t i = 0; i < n_events; ++i) {
    put_real(h, 153 + 2 * i, float(c.events[i].time_s));
    const std::string label = (c.events[i].label + "    ").substr(0, 4);
    h.replace(2 * 198 + 4 * i, 4, label);
  }
  return h;
}

void append_points(std::string& out, const Capture& c, double scale) {
  out.reserve(out.size() + c.n_frames() * c.n_markers() * 16);
  for (std::size_t f = 0; f < c.n_frames(); ++f)
    for (std::size_t m = 0; m < c.n_markers(); ++m) {
      const bool missing = c.is_missing(f, m);
      const Eigen::Vector3d p = missing ? Eigen::Vector3d::Zero() : c.position(f, m);
      for (int axis = 0; axis < 3; ++axis) put_f32(out, float(p[axis]));
      put_f32(out, residual_word(c, f, m, scale));
    }
}

Status check_storable(const Capture& c) {
  if (c.n_markers() > k_max_points)
    return bad_data(fmt::format("C3D holds at most {} points, the capture has {}", k_max_points, c.n_markers()));
  for (const Marker& m : c.markers())
    if (m.name.size() > k_max_label_chars)
      return bad_data(fmt::format("C3D point labels hold at most {} characters here: '{}'", k_max_label_chars, m.name));
  if (!std::isfinite(c.rate_hz()) || c.rate_hz() <= 0)
    return bad_data(fmt::format("C3D needs a positive frame rate, the capture has {}", c.rate_hz()));
  return {};
}

}  // namespace

Expected<std::string> encode_c3d(const Capture& capture) {
  PAPILIO_CHECK(check_storable(capture));
  const double scale = point_scale(capture);
  const std::vector<detail::FillRun> runs = detail::fill_runs(capture);
  const std::size_t n_blocks = build_parameters(capture, scale, runs, 0).n_blocks();
  if (n_blocks > k_max_blocks)
    return bad_data(fmt::format("the C3D parameter section would need {} blocks (at most {}): {} fill runs, {} "
                                "cleaned samples, {} points",
                                n_blocks, k_max_blocks, runs.size(), capture.clean.size(), capture.n_markers()));
  const std::size_t data_block = 2 + n_blocks;
  std::string out = header_block(capture, scale, data_block);
  out += build_parameters(capture, scale, runs, data_block).section();
  append_points(out, capture, scale);
  out.resize((out.size() + k_block_bytes - 1) / k_block_bytes * k_block_bytes, '\0');
  return out;
}

}  // namespace papilio::io
