#include <papilio/synth/synth.hpp>

#include <cmath>

#include <fmt/core.h>

namespace papilio::synth {
namespace {

// Fails (usage) unless lo <= value <= hi (and finite).
Status check_range(const char* name, double value, double lo, double hi) {
  if (std::isfinite(value) && value >= lo && value <= hi) return {};
  return usage_error(fmt::format("synth: {} must be in [{}, {}], got {}", name, lo, hi, value));
}

// Fails (usage) unless lo < value <= hi (and finite).
Status check_open_range(const char* name, double value, double lo, double hi) {
  if (std::isfinite(value) && value > lo && value <= hi) return {};
  return usage_error(fmt::format("synth: {} must be in ({}, {}], got {}", name, lo, hi, value));
}

}  // namespace

std::string_view to_string(Asymmetry asymmetry) {
  switch (asymmetry) {
    case Asymmetry::none: return "none";
    case Asymmetry::mild: return "mild";
    case Asymmetry::strong: return "strong";
  }
  return "mild";
}

Expected<Asymmetry> asymmetry_from_string(std::string_view name) {
  for (Asymmetry a : {Asymmetry::none, Asymmetry::mild, Asymmetry::strong})
    if (name == to_string(a)) return a;
  return usage_error(fmt::format("synth: unknown asymmetry '{}' (expected none, mild or strong)", name));
}

Status SynthOptions::validate() const {
  PAPILIO_CHECK(check_open_range("rate_hz", rate_hz, 0, 100000));
  PAPILIO_CHECK(check_open_range("duration_s", duration_s, 0, 600));
  PAPILIO_CHECK(check_range("missing_fraction", missing_fraction, 0, 0.95));
  PAPILIO_CHECK(check_range("noise_mm", noise_mm, 0, 10));
  PAPILIO_CHECK(check_open_range("flap_frequency_hz", flap_frequency_hz, 0, rate_hz / 4));
  PAPILIO_CHECK(check_open_range("flap_amplitude_deg", flap_amplitude_deg, 0, 200));
  PAPILIO_CHECK(check_range("flap_mean_deg", flap_mean_deg, 5 + flap_amplitude_deg / 2, 355 - flap_amplitude_deg / 2));
  PAPILIO_CHECK(check_range("speed_m_s", speed_m_s, 0.05, 20));
  PAPILIO_CHECK(check_range("undulation_amplitude_mm", undulation_amplitude_mm, 0, 50));
  PAPILIO_CHECK(check_open_range("wing_distance_mm", wing_distance_mm, 0, 500));
  PAPILIO_CHECK(check_range("dorsal_ventral_offset_mm", dorsal_ventral_offset_mm, 0, 20));
  if (markers != 3 && markers != 5)
    return usage_error(fmt::format("synth: markers must be 3 or 5, got {}", markers));
  if (body_axis_step_frames < 1 || body_axis_step_frames > 1000)
    return usage_error(fmt::format("synth: body_axis_step_frames must be in [1, 1000], got {}", body_axis_step_frames));
  const double n_frames = std::round(duration_s * rate_hz);
  if (n_frames < double(body_axis_step_frames) + 2 || n_frames < 10)
    return usage_error(fmt::format("synth: duration_s x rate_hz gives {} frames; at least {} needed", n_frames,
                                   std::max(10, body_axis_step_frames + 2)));
  if (n_frames > 2e6) return usage_error(fmt::format("synth: {} frames is too many (at most 2e6)", n_frames));
  return {};
}

}  // namespace papilio::synth
