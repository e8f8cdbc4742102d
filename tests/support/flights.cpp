#include "support/flights.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/core.h>

#include <Eigen/Geometry>

#include <papilio/io/capture_io.hpp>

#include "support/paths.hpp"

namespace papilio::test {
namespace {

using Eigen::Vector3d;
constexpr double k_pi = std::numbers::pi;
double rad(double deg) { return deg * k_pi / 180.0; }

std::vector<Marker> wing_markers() {
  return {{"thorax", Role::thorax}, {"right_wing", Role::right_wing}, {"left_wing", Role::left_wing}};
}

double elevation_deg(double cycles, double mean, double amplitude, double d) {
  const double s = cycles - std::floor(cycles);
  if (s <= d) return mean + amplitude * std::cos(k_pi * s / d);
  return mean - amplitude * std::cos(k_pi * (s - d) / (1.0 - d));
}

}  // namespace

Capture SyntheticFlight::build() const {
  Capture c(n_frames, wing_markers(), rate_hz);
  const Vector3d h(std::cos(rad(heading_deg)), std::sin(rad(heading_deg)), 0.0);
  const Vector3d z = Vector3d::UnitZ();
  const Vector3d right = h.cross(z);
  const Vector3d q = -std::cos(rad(stroke_plane_deg)) * h + std::sin(rad(stroke_plane_deg)) * z;
  for (std::size_t i = 0; i < n_frames; ++i) {
    const double t = double(i) / rate_hz;
    const Vector3d thorax = Vector3d(100.0, -50.0, 200.0) + 1000.0 * speed_m_s * t * h +
                            (1000.0 * climb_m_s * t +
                             undulation_mm * std::sin(2 * k_pi * undulation_hz * t + rad(undulation_phase_deg))) * z;
    const double cycles = flapping_hz * t;
    const double e_r = rad(elevation_deg(cycles, mean_elevation_deg, right_amplitude_deg, downstroke_fraction));
    const double e_l = rad(elevation_deg(cycles - left_phase_lag_deg / 360.0,
                                         mean_elevation_deg + left_elevation_offset_deg,
                                         left_amplitude_deg, downstroke_fraction));
    const Eigen::AngleAxisd roll(rad(roll_deg), h);
    const Vector3d w_r = roll * (wing_length_mm * (std::cos(e_r) * right + std::sin(e_r) * q));
    const Vector3d w_l = roll * (wing_length_mm * (-std::cos(e_l) * right + std::sin(e_l) * q));
    c.set_position(i, 0, thorax, FillMethod::measured);
    c.set_position(i, 1, thorax + w_r, FillMethod::measured);
    c.set_position(i, 2, thorax + w_l, FillMethod::measured);
  }
  return c;
}

Capture load_flight_txt(const std::filesystem::path& path) {
  auto capture = io::read_capture(path);
  if (!capture) throw std::runtime_error(capture.error().message);
  return std::move(*capture);
}

std::filesystem::path flight_path(int number) {
  return shared_path(fmt::format("data/butterfly-flights/flight{:02d}.txt", number));
}

}  // namespace papilio::test
