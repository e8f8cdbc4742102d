#include <papilio/analyze/spectrum.hpp>

#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>

namespace papilio::analyze {
namespace {

std::vector<double> mean_removed(std::span<const double> series) {
  const double n = double(series.size());
  const double mean = std::accumulate(series.begin(), series.end(), 0.0) / n;
  std::vector<double> out(series.begin(), series.end());
  for (double& v : out) v -= mean;
  return out;
}

double bin_scale(std::size_t k, std::size_t n) {
  const bool is_edge = k == 0 || (n % 2 == 0 && k == n / 2);
  return (is_edge ? 1.0 : 2.0) / double(n);
}

}  // namespace

Spectrum amplitude_spectrum(std::span<const double> series, double rate_hz) {
  Spectrum out;
  out.rate_hz = rate_hz;
  out.n_samples = series.size();
  if (series.empty()) return out;
  const std::vector<double> x = mean_removed(series);
  std::vector<std::complex<double>> coefficients;
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  fft.fwd(coefficients, x);
  const std::size_t n = x.size();
  const std::size_t n_bins = n / 2 + 1;
  out.frequency_hz.resize(n_bins);
  out.amplitude.resize(n_bins);
  for (std::size_t k = 0; k < n_bins; ++k) {
    out.frequency_hz[k] = double(k) * rate_hz / double(n);
    out.amplitude[k] = std::abs(coefficients[k]) * bin_scale(k, n);
  }
  return out;
}

std::optional<Peak> find_peak(const Spectrum& spectrum, double min_hz) {
  std::optional<Peak> best;
  for (std::size_t k = 0; k < spectrum.amplitude.size(); ++k) {
    if (!(spectrum.frequency_hz[k] > min_hz)) continue;
    if (!best || spectrum.amplitude[k] > best->amplitude)
      best = Peak{k, spectrum.frequency_hz[k], spectrum.amplitude[k]};
  }
  return best;
}

static void design_row(Eigen::VectorXd& row, std::size_t i, std::size_t n, double w, int n_harmonics,
                int trend_degree) {
  const double u = n > 1 ? 2.0 * double(i) / double(n - 1) - 1.0 : 0.0;
  double p = 1.0;
  for (int d = 0; d <= trend_degree; ++d, p *= u) row[d] = p;
  for (int h = 1; h <= n_harmonics; ++h) {
    row[trend_degree + 2 * h - 1] = std::cos(w * h * double(i));
    row[trend_degree + 2 * h] = std::sin(w * h * double(i));
  }
}

SineFit fit_sine(std::span<const double> series, double rate_hz, double frequency_hz,
                 int n_harmonics, int trend_degree) {
  // Normal equations of the linear model; the baseline absorbs the mean.
  const int n_params = 1 + trend_degree + 2 * n_harmonics;
  const std::size_t n = series.size();
  Eigen::MatrixXd ata = Eigen::MatrixXd::Zero(n_params, n_params);
  Eigen::VectorXd atb = Eigen::VectorXd::Zero(n_params);
  Eigen::VectorXd row(n_params);
  double sum = 0.0;
  const double w = 2.0 * std::numbers::pi * frequency_hz / rate_hz;
  for (std::size_t i = 0; i < n; ++i) {
    design_row(row, i, n, w, n_harmonics, trend_degree);
    ata.selfadjointView<Eigen::Lower>().rankUpdate(row);
    atb += row * series[i];
    sum += series[i];
  }
  SineFit fit;
  fit.frequency_hz = frequency_hz;
  if (n < std::size_t(n_params)) return fit;
  ata = ata.selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd p = ata.ldlt().solve(atb);
  const int k = trend_degree + 1;
  fit.offset = p[0];
  fit.amplitude = std::hypot(p[k], p[k + 1]);
  fit.phase_rad = std::atan2(p[k + 1], p[k]);
  // Explained sum of squares beyond the mean-only model.
  fit.explained = p.dot(atb) - sum * sum / double(n);
  fit.baseline.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    design_row(row, i, n, w, n_harmonics, trend_degree);
    fit.baseline[i] = row.head(k).dot(p.head(k));
  }
  return fit;
}

SineFit refine_peak(std::span<const double> series, double rate_hz, const Peak& peak,
                    int n_harmonics, int trend_degree) {
  const double bin_hz = rate_hz / double(series.size());
  const double lo = std::max(peak.frequency_hz - bin_hz, 0.25 * bin_hz);
  const double hi = peak.frequency_hz + bin_hz;
  constexpr int k_grid = 40;
  SineFit best = fit_sine(series, rate_hz, peak.frequency_hz, n_harmonics, trend_degree);
  for (int g = 0; g <= k_grid; ++g) {
    const SineFit fit = fit_sine(series, rate_hz, lo + (hi - lo) * g / k_grid, n_harmonics, trend_degree);
    if (fit.explained > best.explained) best = fit;
  }
  // Golden-section search on the grid cell around the best grid point.
  const double step = (hi - lo) / k_grid;
  double a = best.frequency_hz - step, b = best.frequency_hz + step;
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int it = 0; it < 40; ++it) {
    const double c = b - phi * (b - a), d = a + phi * (b - a);
    if (fit_sine(series, rate_hz, c, n_harmonics, trend_degree).explained >
        fit_sine(series, rate_hz, d, n_harmonics, trend_degree).explained) b = d;
    else a = c;
  }
  const SineFit polished = fit_sine(series, rate_hz, 0.5 * (a + b), n_harmonics, trend_degree);
  return polished.explained >= best.explained ? polished : best;
}

}  // namespace papilio::analyze
