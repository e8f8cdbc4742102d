#include "support/flapping_flight.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace papilio::test {

double elevation_deg(const FlappingFlight& f, std::size_t i) {
  const double t = double(i) / f.rate_hz;
  return f.elevation_mean_deg + f.elevation_amp_deg * std::sin(2 * std::numbers::pi * f.flap_hz * t);
}

Capture make_flapping_flight(const FlappingFlight& f) {
  Capture c(f.n_frames, {{"thorax", Role::thorax}, {"RWing", Role::right_wing}, {"LWing", Role::left_wing}}, f.rate_hz);
  constexpr double k_rad = std::numbers::pi / 180.0;
  for (std::size_t i = 0; i < f.n_frames; ++i) {
    const double t = double(i) / f.rate_hz;
    const Eigen::Vector3d thorax(100.0 + f.speed_mm_s * t, 20.0,
                                 300.0 + f.undulation_mm * std::sin(2 * std::numbers::pi * f.flap_hz * t));
    const double e = elevation_deg(f, i) * k_rad;
    const Eigen::Vector3d right(-f.sweep_mm, -f.wing_mm * std::cos(e), f.wing_mm * std::sin(e));
    const Eigen::Vector3d left(-f.sweep_mm, f.wing_mm * std::cos(e), f.wing_mm * std::sin(e));
    c.set_position(i, 0, thorax, FillMethod::measured);
    c.set_position(i, 1, thorax + right, FillMethod::measured);
    c.set_position(i, 2, thorax + left, FillMethod::measured);
  }
  c.metadata["source"] = "synthetic flapping flight (tests)";
  return c;
}

double flapping_angle_deg(const Capture& capture, std::size_t frame) {
  const Eigen::Vector3d t = capture.position(frame, 0);
  const Eigen::Vector3d r = capture.position(frame, 1) - t;
  const Eigen::Vector3d l = capture.position(frame, 2) - t;
  return std::acos(std::clamp(r.normalized().dot(l.normalized()), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

}  // namespace papilio::test

namespace papilio::test {

double beta_from_body_spans_deg(const Eigen::Vector3d& right_span, const Eigen::Vector3d& left_span) {
  const double e_right = std::atan2(right_span.y(), -right_span.x());
  const double e_left = std::atan2(left_span.y(), left_span.x());
  return 180.0 - (e_right + e_left) * 180.0 / std::numbers::pi;
}

}  // namespace papilio::test
