#include "support/synth_checks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

namespace papilio::test {

double any_missing_fraction(const Capture& c) {
  std::size_t n = 0;
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    bool any = false;
    for (std::size_t m = 0; m < c.n_markers(); ++m) any = any || c.is_missing(f, m);
    n += any ? 1 : 0;
  }
  return double(n) / double(c.n_frames());
}

double both_missing_fraction(const Capture& c, std::size_t a, std::size_t b) {
  std::size_t n = 0;
  for (std::size_t f = 0; f < c.n_frames(); ++f) n += (c.is_missing(f, a) && c.is_missing(f, b)) ? 1 : 0;
  return double(n) / double(c.n_frames());
}

Eigen::Vector3d mirror_through_body_plane(const Capture& c, std::size_t thorax, std::size_t frame, std::size_t m,
                                          const Eigen::Vector3d& p) {
  const std::size_t last = c.n_frames() - 1;
  const Eigen::Vector3d chord = frame + m <= last ? Eigen::Vector3d(c.position(frame + m, thorax) - c.position(frame, thorax))
                                                  : Eigen::Vector3d(c.position(last, thorax) - c.position(last - m, thorax));
  Eigen::Vector3d n(chord.y(), -chord.x(), 0.0);
  n /= n.norm();
  const Eigen::Matrix3d householder = Eigen::Matrix3d::Identity() - 2.0 * n * n.transpose();
  const Eigen::Vector3d origin = c.position(frame, thorax);
  return origin + householder * (p - origin);
}

double sine_amplitude(const std::vector<double>& y, double rate_hz, double frequency_hz, double* residual_mm) {
  const auto n = Eigen::Index(y.size());
  Eigen::MatrixXd A(n, 5);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = double(i) / rate_hz;
    const double w = 2 * std::numbers::pi * frequency_hz * t;
    A.row(i) << 1.0, t, t * t, std::cos(w), std::sin(w);
    b(i) = y[std::size_t(i)];
  }
  const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
  if (residual_mm) *residual_mm = std::sqrt((A * x - b).squaredNorm() / double(n));
  return std::hypot(x(3), x(4));
}

double max_abs_difference(const Capture& a, const Capture& b, std::size_t ma, std::size_t mb) {
  double worst = std::nan("");
  for (std::size_t f = 0; f < std::min(a.n_frames(), b.n_frames()); ++f) {
    if (a.is_missing(f, ma) || b.is_missing(f, mb)) continue;
    const double d = (a.position(f, ma) - b.position(f, mb)).cwiseAbs().maxCoeff();
    worst = std::isnan(worst) ? d : std::max(worst, d);
  }
  return worst;
}

}  // namespace papilio::test
