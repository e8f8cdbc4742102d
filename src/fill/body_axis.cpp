#include <papilio/fill/body_axis.hpp>

#include <algorithm>
#include <cmath>

#include <papilio/core/median.hpp>
#include <papilio/core/parallel.hpp>
#include <papilio/fill/symmetric.hpp>
#include <papilio/fill/wing_predictors.hpp>

namespace papilio::fill {
namespace {

const Eigen::Vector3d k_nan3 = Eigen::Vector3d::Constant(k_nan);
constexpr double k_median_chi2_1 = 0.4549364231195724;  // median of chi-square, 1 degree of freedom
constexpr std::size_t k_min_noise_runs = 10;
constexpr std::size_t k_noise_frames = 50000;
constexpr std::size_t k_unknown_period_window = 25;

// Slope noise per frame of a least-squares line over n evenly spaced samples of unit noise.
double slope_noise(std::size_t n) {
  const double d = double(n);
  return std::sqrt(12.0 / (d * (d * d - 1.0)));
}

// m x the least-squares slope of the finite thorax samples in [centre - h, centre + h] within the
// capture, the centre clamped to its last frame (as the paper's axis is clamped to its end), so the
// window always holds h + 1 frames or more.
Eigen::Vector3d fitted_axis(const Capture& c, std::size_t thorax, long centre, long h, std::size_t step_m) {
  const long n = long(c.n_frames());
  centre = std::min(centre, n - 1);
  const long first = std::max(0L, centre - h), last = std::min(n - 1, centre + h);
  Eigen::Vector3d sum_x = Eigen::Vector3d::Zero(), sum_tx = Eigen::Vector3d::Zero();
  double sum_t = 0.0, sum_tt = 0.0, count = 0.0;
  for (long g = first; g <= last; ++g) {
    const Eigen::Vector3d x = c.position(std::size_t(g), thorax);
    if (!x.allFinite()) continue;
    const double t = double(g - centre);
    sum_x += x, sum_tx += t * x, sum_t += t, sum_tt += t * t, count += 1.0;
  }
  const double den = count * sum_tt - sum_t * sum_t;
  if (count < 3.0 || !(den > 0.0)) return k_nan3;
  const Eigen::Vector3d axis = double(step_m) * (count * sum_tx - sum_t * sum_x) / den;
  return axis.allFinite() && axis.squaredNorm() > 0.0 ? axis : k_nan3;
}

}  // namespace

double marker_noise_mm(const Capture& capture, std::size_t marker, int difference_order) {
  const auto k = std::size_t(std::clamp(difference_order, 1, 8));
  // Binomial weights of the k-th difference; Var(d_k) = C(2k, k) sigma^2 for white noise.
  std::vector<double> weight(k + 1, 1.0);
  for (std::size_t j = 1; j <= k; ++j) weight[j] = -weight[j - 1] * double(k - j + 1) / double(j);
  double variance_factor = 1.0;
  for (std::size_t j = 1; j <= k; ++j) variance_factor = variance_factor * double(k + j) / double(j);
  std::vector<double> squares;
  // A long capture reads every n-th frame's difference only: k_noise_frames of them fix the median.
  const std::size_t every = std::max<std::size_t>(1, capture.n_frames() / k_noise_frames);
  std::size_t run = 0;  // consecutive measured frames ending at f
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    run = is_measured_sample(capture, f, marker) ? run + 1 : 0;
    if (run < k + 1 || f % every != 0) continue;
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    for (std::size_t j = 0; j <= k; ++j) d += weight[j] * capture.position(f - j, marker);
    for (int a = 0; a < 3; ++a) squares.push_back(d[a] * d[a]);
  }
  if (squares.size() < 3 * k_min_noise_runs) return k_nan;
  return std::sqrt(median_in_place(squares) / (variance_factor * k_median_chi2_1));
}

double thorax_speed_mm_per_frame(const Capture& capture, std::size_t thorax) {
  std::vector<double> speeds;
  for (std::size_t f = 0; f + 1 < capture.n_frames(); ++f)
    if (is_measured_sample(capture, f, thorax) && is_measured_sample(capture, f + 1, thorax))
      speeds.push_back((capture.position(f + 1, thorax) - capture.position(f, thorax)).norm());
  return median_in_place(speeds);
}

AxisFit choose_axis_fit(const Capture& capture, std::size_t thorax, std::size_t step_m, double period_frames) {
  AxisFit fit{.noise_mm = marker_noise_mm(capture, thorax),
              .speed_mm_per_frame = thorax_speed_mm_per_frame(capture, thorax)};
  if (!(fit.noise_mm >= 0.0) || !(fit.speed_mm_per_frame > 0.0) || step_m == 0) return fit;
  fit.paper_heading_noise_rad = std::sqrt(2.0) * fit.noise_mm / (double(step_m) * fit.speed_mm_per_frame);
  if (fit.paper_heading_noise_rad <= k_max_heading_noise_rad) return fit;
  const std::size_t widest = std::max<std::size_t>(
      step_m + 1, std::isfinite(period_frames) ? std::size_t(period_frames / 2.0) : k_unknown_period_window);
  const double paper_slope_noise = std::sqrt(2.0) / double(step_m);
  for (std::size_t h = 1; 2 * h + 1 <= widest; ++h) {
    if (slope_noise(2 * h + 1) < paper_slope_noise) fit.halfwidth_frames = h;  // never noisier than the paper's
    if (fit.noise_mm * slope_noise(2 * h + 1) / fit.speed_mm_per_frame <= k_max_heading_noise_rad) break;
  }
  return fit;
}

std::vector<Eigen::Vector3d> fitted_body_axes(const Capture& capture, std::size_t thorax, std::size_t step_m,
                                              std::size_t halfwidth_frames) {
  if (halfwidth_frames == 0) return body_axes(capture, thorax, step_m);
  std::vector<Eigen::Vector3d> axes(capture.n_frames(), k_nan3);
  parallel_blocks(capture.n_frames(), k_frames_per_block, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t f = lo; f < hi; ++f)
      if (!capture.is_missing(f, thorax))
        axes[f] = fitted_axis(capture, thorax, long(f + step_m / 2), long(halfwidth_frames), step_m);
  });
  return axes;
}

}  // namespace papilio::fill
