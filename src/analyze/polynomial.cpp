#include <papilio/analyze/polynomial.hpp>

#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace papilio::analyze {
namespace {

double scaled_index(std::size_t i, std::size_t n) {
  return n > 1 ? 2.0 * double(i) / double(n - 1) - 1.0 : 0.0;
}

Eigen::RowVectorXd powers(double x, int degree) {
  Eigen::RowVectorXd row(degree + 1);
  double p = 1.0;
  for (int d = 0; d <= degree; ++d, p *= x) row[d] = p;
  return row;
}

}  // namespace

std::vector<double> polynomial_trend(std::span<const double> series, int degree) {
  const std::size_t n = series.size();
  std::vector<std::size_t> finite;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(series[i])) finite.push_back(i);
  if (finite.empty()) return std::vector<double>(n, std::numeric_limits<double>::quiet_NaN());
  const int used_degree = std::min<int>(degree, int(finite.size()) - 1);
  Eigen::MatrixXd a(finite.size(), used_degree + 1);
  Eigen::VectorXd b(finite.size());
  for (std::size_t r = 0; r < finite.size(); ++r) {
    a.row(Eigen::Index(r)) = powers(scaled_index(finite[r], n), used_degree);
    b[Eigen::Index(r)] = series[finite[r]];
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  std::vector<double> trend(n);
  for (std::size_t i = 0; i < n; ++i) trend[i] = powers(scaled_index(i, n), used_degree).dot(c);
  return trend;
}

}  // namespace papilio::analyze
