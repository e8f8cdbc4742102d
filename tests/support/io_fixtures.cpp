#include "support/io_fixtures.hpp"

#include <cmath>
#include <numbers>

namespace papilio::test {
namespace {

Eigen::Vector3d thorax_at(double t_s) {
  return {100.0 + 1000.0 * t_s, 20.0 + 0.123456789 * t_s, 300.0 + 3.0 * std::sin(2 * std::numbers::pi * 10 * t_s)};
}

Eigen::Vector3d wing_offset(double t_s, double side) {  // side +1 left (+Y), -1 right
  const double angle = 1.2 * std::sin(2 * std::numbers::pi * 10 * t_s);
  return {-5.0, side * 40.0 * std::cos(angle), 40.0 * std::sin(angle)};
}

}  // namespace

Capture flapping_capture(std::size_t n_frames, double rate_hz) {
  Capture c(n_frames, {{"T", Role::thorax}, {"RW", Role::right_wing}, {"LW", Role::left_wing}}, rate_hz);
  for (std::size_t f = 0; f < n_frames; ++f) {
    const double t = double(f) / rate_hz;
    c.set_position(f, 0, thorax_at(t), FillMethod::measured);
    c.set_position(f, 1, thorax_at(t) + wing_offset(t, -1), FillMethod::measured);
    c.set_position(f, 2, thorax_at(t) + wing_offset(t, +1), FillMethod::measured);
  }
  return c;
}

Capture five_marker_capture(std::size_t n_frames, double rate_hz) {
  Capture c(n_frames, {{"T", Role::other}, {"RD", Role::other}, {"RV", Role::other}, {"LD", Role::other},
                       {"LV", Role::other}}, rate_hz);
  const Eigen::Vector3d up(0, 0, 1.5);
  for (std::size_t f = 0; f < n_frames; ++f) {
    const double t = double(f) / rate_hz;
    c.set_position(f, 0, thorax_at(t), FillMethod::measured);
    c.set_position(f, 1, thorax_at(t) + wing_offset(t, -1) + up, FillMethod::measured);
    c.set_position(f, 2, thorax_at(t) + wing_offset(t, -1) - up, FillMethod::measured);
    c.set_position(f, 3, thorax_at(t) + wing_offset(t, +1) + up, FillMethod::measured);
    c.set_position(f, 4, thorax_at(t) + wing_offset(t, +1) - up, FillMethod::measured);
  }
  return c;
}

double max_abs_difference(const Capture& a, const Capture& b) {
  if (a.n_frames() != b.n_frames() || a.n_markers() != b.n_markers()) return INFINITY;
  double worst = 0;
  for (std::size_t m = 0; m < a.n_markers(); ++m)
    for (int axis = 0; axis < 3; ++axis)
      for (std::size_t f = 0; f < a.n_frames(); ++f) {
        const double x = a.series(m, axis)[f], y = b.series(m, axis)[f];
        if (std::isnan(x) != std::isnan(y)) return NAN;
        if (!std::isnan(x)) worst = std::max(worst, std::abs(x - y));
      }
  return worst;
}

bool same_missing_and_fill(const Capture& a, const Capture& b) {
  if (a.n_frames() != b.n_frames() || a.n_markers() != b.n_markers()) return false;
  for (std::size_t m = 0; m < a.n_markers(); ++m)
    for (std::size_t f = 0; f < a.n_frames(); ++f)
      if (a.is_missing(f, m) != b.is_missing(f, m) || a.fill(f, m) != b.fill(f, m)) return false;
  return true;
}

}  // namespace papilio::test
