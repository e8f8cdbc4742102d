#include <papilio/report/resample.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <papilio/report/rig.hpp>

namespace papilio::report {
namespace {

// Biquad coefficients of a Butterworth low-pass (Q = 1/sqrt 2), bilinear transform.
struct Biquad {
  double b0, b1, b2, a1, a2;
};

Biquad butterworth(double rate_hz, double cutoff_hz) {
  const double k = std::tan(std::numbers::pi * cutoff_hz / rate_hz);
  const double q = 1.0 / std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + k / q + k * k);
  const double b0 = k * k * norm;
  return {b0, 2 * b0, b0, 2 * (k * k - 1) * norm, (1 - k / q + k * k) * norm};
}

// One causal pass, the state started at the first sample (steady state for a constant input).
void run(const Biquad& f, std::vector<double>& x) {
  double x1 = x.front(), x2 = x.front(), y1 = x.front(), y2 = x.front();
  for (double& v : x) {
    const double y = f.b0 * v + f.b1 * x1 + f.b2 * x2 - f.a1 * y1 - f.a2 * y2;
    x2 = x1;
    x1 = v;
    y2 = y1;
    y1 = y;
    v = y;
  }
}

}  // namespace

void lowpass_zero_phase(std::span<double> series, double rate_hz, double cutoff_hz) {
  const std::size_t n = series.size();
  if (n < 2 || !(cutoff_hz < rate_hz / 2)) return;
  // Odd reflection about each end keeps level and slope there; three time constants of padding.
  const std::size_t pad = std::min(n - 1, std::size_t(std::ceil(3.0 * rate_hz / cutoff_hz)));
  std::vector<double> x;
  x.reserve(n + 2 * pad);
  for (std::size_t i = pad; i >= 1; --i) x.push_back(2 * series[0] - series[i]);
  x.insert(x.end(), series.begin(), series.end());
  for (std::size_t i = 1; i <= pad; ++i) x.push_back(2 * series[n - 1] - series[n - 1 - i]);
  const Biquad f = butterworth(rate_hz, cutoff_hz);
  run(f, x);
  std::reverse(x.begin(), x.end());
  run(f, x);
  std::reverse(x.begin(), x.end());
  std::copy(x.begin() + std::ptrdiff_t(pad), x.begin() + std::ptrdiff_t(pad + n), series.begin());
}

Expected<Capture> resample(const Capture& capture, double fps) {
  if (!std::isfinite(fps) || fps <= 0) return usage_error("--fps must be a finite number above 0");
  if (capture.n_frames() < 2) return bad_data("the capture needs at least 2 frames to resample");
  PAPILIO_CHECK(validate_rate(capture.rate_hz(), "capture"));
  Capture c = capture;
  std::vector<bool> has_samples(c.n_markers());
  for (std::size_t m = 0; m < c.n_markers(); ++m) {
    has_samples[m] = bool(bridge_gaps(c, m));
    if (!has_samples[m] || fps >= c.rate_hz()) continue;
    for (int axis = 0; axis < 3; ++axis) lowpass_zero_phase(c.series(m, axis), c.rate_hz(), anti_alias_cutoff_hz(fps));
  }
  const double last_s = double(c.n_frames() - 1) / c.rate_hz();
  const std::size_t n_out = std::size_t(std::floor(last_s * fps + 1e-9)) + 1;
  Capture out(n_out, c.markers(), fps);
  out.metadata = c.metadata;
  out.metadata["resampled_fps"] = std::to_string(fps);
  out.events = c.events;
  for (std::size_t k = 0; k < n_out; ++k) {
    const double u = double(k) / fps * c.rate_hz();
    const std::size_t i = std::min(c.n_frames() - 2, std::size_t(std::floor(u)));
    const double t = u - double(i);
    const std::size_t nearest = std::min(c.n_frames() - 1, std::size_t(std::lround(u)));
    for (std::size_t m = 0; m < c.n_markers(); ++m) {
      if (!has_samples[m]) continue;
      const Eigen::Vector3d p = (1 - t) * c.position(i, m) + t * c.position(i + 1, m);
      out.set_position(k, m, p, c.fill(nearest, m), c.error_mm(nearest, m));
    }
  }
  return out;
}

}  // namespace papilio::report
