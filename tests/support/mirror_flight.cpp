#include "support/mirror_flight.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace papilio::test {
namespace {

Eigen::Vector3d thorax_at(double t_s) {
  // ~1.2 m/s along a turning arc, climbing slowly, with a 3 mm undulation at the flapping rate.
  const double radius_mm = 600.0, speed_mm_s = 1200.0, angle = speed_mm_s * t_s / radius_mm;
  return {radius_mm * std::sin(angle), radius_mm * (1.0 - std::cos(angle)),
          1000.0 + 150.0 * t_s + 3.0 * std::sin(2.0 * std::numbers::pi * 10.0 * t_s)};
}

}  // namespace

Capture mirrored_flight(const MirrorFlightSpec& spec) {
  const std::size_t n = spec.n_frames;
  Capture c(n, {{"thorax", Role::thorax}, {"rwing", Role::right_wing}, {"lwing", Role::left_wing}}, spec.rate_hz);
  for (std::size_t f = 0; f < n; ++f) c.set_position(f, 0, thorax_at(double(f) / spec.rate_hz), FillMethod::measured);
  const double pi = std::numbers::pi;
  for (std::size_t f = 0; f < n; ++f) {
    const std::size_t start = std::min(f, n - 1 - spec.step_m);
    const Eigen::Vector3d a = (c.position(start + spec.step_m, 0) - c.position(start, 0)).normalized();
    const Eigen::Vector3d n_zero = a.cross(Eigen::Vector3d::UnitZ()).normalized();
    const double u = double(f) / double(n - 1);
    const double roll = spec.roll_span_deg * pi / 180.0 * (-0.4 + 1.5 * u - 0.9 * u * u * u);
    const Eigen::Vector3d normal = std::cos(roll) * n_zero + std::sin(roll) * a.cross(n_zero);
    const Eigen::Vector3d lift = normal.cross(a);  // in the plane, perpendicular to the axis
    const double t_s = double(f) / spec.rate_hz;
    const double beta = (55.0 + 40.0 * std::sin(2.0 * pi * spec.flap_hz * t_s)) * pi / 180.0;
    const double sweep_mm = 8.0 * std::cos(2.0 * pi * spec.flap_hz * t_s);
    const Eigen::Vector3d r_t = c.position(f, 0);
    const Eigen::Vector3d right = r_t + 40.0 * (std::cos(beta) * normal + std::sin(beta) * lift) + sweep_mm * a;
    const Eigen::Vector3d left = right - 2.0 * (right - r_t).dot(normal) * normal;
    c.set_position(f, 1, right, FillMethod::measured);
    c.set_position(f, 2, left, FillMethod::measured);
  }
  return c;
}

void cut(Capture& capture, std::size_t marker, std::size_t first, std::size_t count) {
  for (std::size_t f = first; f < first + count && f < capture.n_frames(); ++f) capture.clear(f, marker);
}

double mean_error_mm(const Capture& a, const Capture& b, std::size_t marker, const Capture& mask) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < mask.n_frames(); ++f) {
    if (!mask.is_missing(f, marker)) continue;
    sum += (a.position(f, marker) - b.position(f, marker)).norm();
    ++n;
  }
  return n > 0 ? sum / double(n) : 0.0;
}

}  // namespace papilio::test
