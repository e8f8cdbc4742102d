#include "io/detail/c3d_layout.hpp"

#include <cmath>

#include <fmt/core.h>

namespace papilio::io::detail {
namespace {

constexpr std::uint16_t k_event_label_key = 12345;
constexpr std::size_t k_max_header_events = 18;

std::size_t word(const C3dBytes& bytes, std::size_t n) { return bytes.u16(2 * (n - 1)).value_or(0); }
double real(const C3dBytes& bytes, std::size_t n) { return bytes.f32(2 * (n - 1)).value_or(0.0f); }

std::vector<Event> parse_header_events(const C3dBytes& bytes) {
  std::vector<Event> events;
  if (word(bytes, 150) != k_event_label_key) return events;
  const std::size_t n = word(bytes, 151);
  if (n == 0 || n > k_max_header_events) return events;
  for (std::size_t i = 0; i < n; ++i) {
    const double time_s = bytes.f32(2 * 152 + 4 * i).value_or(NAN);  // words 153-188
    const std::string label = trim_c3d(bytes.text(2 * 198 + 4 * i, 4).value_or(""));  // words 199-234
    if (std::isfinite(time_s)) events.push_back({label, time_s});
  }
  return events;
}

bool differs(double a, double b) { return std::abs(a - b) > 1e-4 * std::max(std::abs(a), std::abs(b)); }

std::size_t resolve_points(const C3dHeader& header, const C3dParameters& params, std::vector<std::string>& warnings) {
  auto used = params.count("POINT", "USED");
  if (!used) return header.n_points;
  if (*used != header.n_points)
    warnings.push_back(fmt::format("header says {} points, POINT:USED {}; using POINT:USED", header.n_points, *used));
  return *used;
}

// The header scale (word 7-8) decodes the data section; POINT:SCALE is its copy. Where they
// disagree the header wins: in c3d.org sample06 the header's 0.0551 gives a 1.45 m shoulder height
// and a 1.2 m/s walk, POINT:SCALE's 0.0215 a 0.57 m one.
Expected<double> resolve_scale(const C3dHeader& header, const C3dParameters& params, std::vector<std::string>& warnings) {
  auto scale = params.number("POINT", "SCALE");
  const bool param_ok = scale && std::isfinite(*scale) && *scale != 0.0;
  if (std::isfinite(header.scale) && header.scale != 0.0) {
    if (param_ok && differs(*scale, header.scale))
      warnings.push_back(fmt::format("header scale {:.6g} differs from POINT:SCALE {:.6g}; using the header",
                                     header.scale, *scale));
    return header.scale;
  }
  if (param_ok) {
    warnings.push_back("header scale is 0 or not finite; using POINT:SCALE");
    return *scale;
  }
  return bad_data("neither the header nor POINT:SCALE gives a usable scale");
}

Expected<double> resolve_rate(const C3dHeader& header, const C3dParameters& params, std::vector<std::string>& warnings) {
  auto rate = params.number("POINT", "RATE");
  if (rate && std::isfinite(*rate) && *rate > 0) {
    if (differs(*rate, header.rate_hz))
      warnings.push_back(fmt::format("header rate {:.6g} Hz differs from POINT:RATE {:.6g} Hz; using POINT:RATE",
                                     header.rate_hz, *rate));
    return *rate;
  }
  if (std::isfinite(header.rate_hz) && header.rate_hz > 0) {
    if (!params.empty()) warnings.push_back("POINT:RATE missing or not positive; using the header rate");
    return header.rate_hz;
  }
  return bad_data("neither POINT:RATE nor the header gives a positive frame rate");
}

bool valid_data_block(const C3dBytes& bytes, const C3dHeader& header, std::size_t block) {
  return block > header.parameter_block && (block - 1) * k_block_bytes <= bytes.size();
}

Expected<std::size_t> resolve_data_block(const C3dBytes& bytes, const C3dHeader& header, const C3dParameters& params,
                                         std::vector<std::string>& warnings) {
  const std::size_t from_params = params.count("POINT", "DATA_START").value_or(0);
  if (valid_data_block(bytes, header, header.data_block)) {
    if (from_params != header.data_block && params.find("POINT", "DATA_START"))
      warnings.push_back(fmt::format("POINT:DATA_START is {} but the header points to block {}; using the header",
                                     from_params, header.data_block));
    return header.data_block;
  }
  if (valid_data_block(bytes, header, from_params)) {
    warnings.push_back(fmt::format("header data pointer {} is invalid; using POINT:DATA_START {}", header.data_block,
                                   from_params));
    return from_params;
  }
  return bad_data(fmt::format("no valid data start (header block {}, POINT:DATA_START {}, file of {} bytes)",
                              header.data_block, from_params, bytes.size()));
}

// A 32-bit frame number stored as two unsigned 16-bit words, least significant first.
std::optional<std::size_t> trial_field(const C3dParameters& params, std::string_view name) {
  auto low = params.count("TRIAL", name, 0);
  auto high = params.count("TRIAL", name, 1);
  if (!low || !high) return std::nullopt;
  return std::size_t(*low) + (std::size_t(*high) << 16);
}

// Frame count and first frame number: TRIAL fields, then POINT:LONG_FRAMES, POINT:FRAMES, header.
void resolve_frames(const C3dHeader& header, const C3dParameters& params, C3dLayout& layout,
                    std::vector<std::string>& warnings) {
  const std::size_t header_frames = header.last_frame >= header.first_frame ? header.last_frame - header.first_frame + 1 : 0;
  layout.first_frame = header.first_frame;
  auto start = trial_field(params, "ACTUAL_START_FIELD");
  auto end = trial_field(params, "ACTUAL_END_FIELD");
  auto long_frames = params.count("POINT", "LONG_FRAMES");
  auto frames = params.count("POINT", "FRAMES");
  if (start && end && *end >= *start) {
    layout.first_frame = *start;
    layout.n_frames_declared = *end - *start + 1;
  } else if (long_frames && *long_frames > 0) {
    layout.n_frames_declared = *long_frames;
  } else if (frames) {
    layout.n_frames_declared = *frames;
  } else {
    layout.n_frames_declared = header_frames;
  }
  if (layout.n_frames_declared != header_frames && header.last_frame < 65535)
    warnings.push_back(fmt::format("header says {} frames, the parameters {}; using the parameters", header_frames,
                                   layout.n_frames_declared));
}

// Frames whose bytes are all present; a shorter data section than announced is warned about.
// Not even one whole frame when frames are declared means the counts themselves are corrupt (a
// header claiming gigabytes in a small file): an error, not an empty capture.
Status count_present_frames(const C3dBytes& bytes, C3dLayout& layout, std::vector<std::string>& warnings) {
  layout.n_frames = layout.n_frames_declared;
  if (layout.frame_bytes() == 0) return {};
  const std::size_t available = bytes.size() > layout.data_offset() ? bytes.size() - layout.data_offset() : 0;
  const std::size_t present = available / layout.frame_bytes();
  if (present == 0 && layout.n_frames_declared > 0)
    return bad_data(fmt::format("{} frames of {} points are declared ({} bytes per frame, {:.3g} GB in all) but "
                                "the data section holds only {} bytes: the header or POINT parameters are corrupt",
                                layout.n_frames_declared, layout.n_points, layout.frame_bytes(),
                                double(layout.frame_bytes()) * double(layout.n_frames_declared) / 1e9, available));
  if (present < layout.n_frames_declared) {
    warnings.push_back(fmt::format("the file ends after {} of {} frames; read the {} present", present,
                                   layout.n_frames_declared, present));
    layout.n_frames = present;
  }
  return {};
}

void check_analog(const C3dHeader& header, const C3dParameters& params, const C3dLayout& layout,
                  std::vector<std::string>& warnings) {
  auto used = params.count("ANALOG", "USED");
  auto rate = params.number("ANALOG", "RATE");
  if (!used || !rate || !std::isfinite(*rate) || layout.rate_hz <= 0) return;
  const double per_frame = double(*used) * std::round(*rate / layout.rate_hz);
  if (*used > 0 && per_frame != double(header.analog_per_frame))
    warnings.push_back(fmt::format("ANALOG:USED {} at {:.6g} Hz means {} analog values per frame, the header {}; "
                                   "using the header's count",
                                   *used, *rate, per_frame, header.analog_per_frame));
}

}  // namespace

C3dHeader parse_header(const C3dBytes& bytes) {
  C3dHeader h;
  h.parameter_block = bytes.u8(0).value_or(0);
  h.format_key = bytes.u8(1).value_or(0);
  h.n_points = word(bytes, 2);
  h.analog_per_frame = word(bytes, 3);
  h.first_frame = word(bytes, 4);
  h.last_frame = word(bytes, 5);
  h.scale = real(bytes, 7);
  h.data_block = word(bytes, 9);
  h.analog_samples_per_frame = word(bytes, 10);
  h.rate_hz = real(bytes, 11);
  h.events = parse_header_events(bytes);
  return h;
}

Expected<C3dLayout> resolve_layout(const C3dBytes& bytes, const C3dHeader& header, const C3dParameters& params,
                                   std::vector<std::string>& warnings) {
  C3dLayout layout;
  layout.n_points = resolve_points(header, params, warnings);
  layout.analog_per_frame = header.analog_per_frame;
  PAPILIO_TRY(layout.scale, resolve_scale(header, params, warnings));
  layout.is_float = layout.scale < 0;
  PAPILIO_TRY(layout.rate_hz, resolve_rate(header, params, warnings));
  PAPILIO_TRY(layout.data_block, resolve_data_block(bytes, header, params, warnings));
  resolve_frames(header, params, layout, warnings);
  check_analog(header, params, layout, warnings);
  PAPILIO_CHECK(count_present_frames(bytes, layout, warnings));
  return layout;
}

}  // namespace papilio::io::detail
