#include "support/toy_flights.hpp"

#include <cmath>

#include <Eigen/Geometry>


namespace papilio::test {
namespace {

Eigen::Vector3d thorax_at(double t_s) {
  return {1000.0 * t_s, 200.0 * std::sin(3.0 * t_s), 300.0 + 3.0 * std::sin(2 * M_PI * 10.0 * t_s)};
}

Eigen::Vector3d right_wing_at(double t_s) {
  const double beat = 2 * M_PI * 10.0 * t_s;
  return {5.0 * std::cos(beat), -40.0 * std::cos(0.8 * std::sin(beat)), 40.0 * std::sin(0.8 * std::sin(beat))};
}

// The reflection of `p` through the plane containing `origin` and `axis`, rolled by `roll_rad`
// from vertical about the axis.
Eigen::Vector3d reflect(const Eigen::Vector3d& p, const Eigen::Vector3d& origin, const Eigen::Vector3d& axis,
                        double roll_rad) {
  const Eigen::Vector3d a = axis.normalized();
  Eigen::Vector3d n = a.cross(Eigen::Vector3d::UnitZ()).normalized();
  n = std::cos(roll_rad) * n + std::sin(roll_rad) * a.cross(n);
  return p - 2.0 * (p - origin).dot(n) * n;
}

}  // namespace

Capture toy_flight(const ToyFlightOptions& options) {
  Capture c(options.n_frames, {{"thorax", Role::thorax}, {"rwing", Role::right_wing}, {"lwing", Role::left_wing}},
            options.rate_hz);
  const auto n = options.n_frames;
  for (std::size_t f = 0; f < n; ++f) {
    const double t = double(f) / options.rate_hz;
    const Eigen::Vector3d thorax = thorax_at(t);
    const Eigen::Vector3d right = thorax + right_wing_at(t);
    Eigen::Vector3d left = thorax + right_wing_at(t + 0.013).cwiseProduct(Eigen::Vector3d(1, -1, 1));
    if (options.mirror_step_m > 0) {
      const double m_s = double(options.mirror_step_m) / options.rate_hz;
      const bool ahead = f + std::size_t(options.mirror_step_m) < n;
      const Eigen::Vector3d axis = ahead ? thorax_at(t + m_s) - thorax : thorax - thorax_at(t - m_s);
      left = reflect(right, thorax, axis, options.roll_rad);
    }
    c.set_position(f, 0, thorax, FillMethod::measured);
    c.set_position(f, 1, right, FillMethod::measured);
    c.set_position(f, 2, left, FillMethod::measured);
  }
  return c;
}

}  // namespace papilio::test
