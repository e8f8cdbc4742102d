#include <papilio/fill/error_calibration.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace papilio::fill {
namespace {

constexpr double k_quantile = 0.68;
// Errors and RMS below this (mm) count as this: an exact fill's error is rounding.
constexpr double k_floor_mm = 0.01;
constexpr std::size_t k_min_window_samples = 5;
// A gap whose windows the cross-check skips (CrossCheckSpec::skip_unscorable: fewer than
// k_min_scored_frames frames in all of them) must be one this calibration could not use anyway.
static_assert(k_min_scored_frames <= k_min_window_samples);
constexpr std::size_t k_min_fit_samples = 20;
constexpr std::size_t k_max_fit_samples = 5000;
// The shape exponents tried (the fit picks the one of least pinball loss).
constexpr int k_n_exponents = 16;
constexpr double k_exponent_step = 0.1;
constexpr int k_n_rho_exponents = 11;  // 0, 0.1, ..., 1
constexpr double k_rho_exponent_step = 0.1;

double pinball(double residual) { return residual >= 0.0 ? k_quantile * residual : (k_quantile - 1.0) * residual; }

double log_shape(double distance_frames, double length_frames) {
  return std::log((distance_frames + 1.0) / (length_frames + 1.0));
}

// The nearest frame at or beyond `from` (stepping by `step`) that the prediction of a hidden
// window could read: a measured sample of the wing outside the window and the gap. -1 when none.
long nearest_known(const WingContext& c, long from, long step, long w_first, long w_last, std::size_t first,
                   std::size_t last) {
  const long n = long(c.capture.n_frames());
  for (long f = from; f >= 0 && f < n; f += step) {
    const bool inside = (f >= w_first && f <= w_last) || (f >= long(first) && f <= long(last));
    if (!inside && c.has(std::size_t(f), WingContext::k_wing_measured)) return f;
  }
  return -1;
}

}  // namespace

double GapCalibration::rms_mm() const { return rms_without_mm(std::uint8_t(k_n_windows)); }

double GapCalibration::rms_without_mm(std::uint8_t except) const {
  // The geometric mean of the windows' RMS: one window that happens to hold a rare large error
  // (a kink of the roll, a turn) does not set the level of the gap's others.
  double sum_log = 0.0;
  std::size_t n = 0;
  for (std::size_t w = 0; w < k_n_windows; ++w)
    if (w != except && count[w] >= k_min_window_samples)
      sum_log += std::log(std::max(std::sqrt(squared_mm2[w] / double(count[w])), k_floor_mm)), ++n;
  return n > 0 ? std::exp(sum_log / double(n)) : k_nan;
}

GapCalibration gap_calibration(const WingContext& c, std::size_t first, std::size_t last,
                               const std::vector<HiddenSample>& hidden, bool keep_samples) {
  GapCalibration out;
  const std::array<long, k_n_windows> shifts = window_shifts(first, last);
  std::array<std::pair<long, long>, k_n_windows> known{};  // nearest usable frame before / after each window
  for (std::size_t w = 0; w < k_n_windows; ++w) {
    const long a = long(first) + shifts[w], b = long(last) + shifts[w];
    known[w] = {nearest_known(c, a - 1, -1, a, b, first, last), nearest_known(c, b + 1, 1, a, b, first, last)};
  }
  if (keep_samples) out.samples.reserve(hidden.size());
  for (const HiddenSample& h : hidden) {
    const double e = (h.held_out_prediction - c.capture.position(h.frame, c.wing)).norm();
    if (!std::isfinite(e)) continue;
    out.squared_mm2[h.window] += e * e, ++out.count[h.window];
    if (!keep_samples) continue;
    const auto [before, after] = known[h.window];
    long d = std::numeric_limits<long>::max();
    if (before >= 0) d = std::min(d, long(h.frame) - before);
    if (after >= 0) d = std::min(d, after - long(h.frame));
    if (d == std::numeric_limits<long>::max()) continue;
    out.samples.push_back({h.window, std::uint16_t(std::min(d, 65535L)), float(e)});
  }
  return out;
}

ErrorModel fit_error_model(const std::vector<const GapCalibration*>& gaps, const std::vector<std::size_t>& lengths) {
  std::vector<double> y, x, r;  // log error, log shape, log rho_other
  for (std::size_t g = 0; g < gaps.size(); ++g) {
    std::array<double, k_n_windows> rho{};
    for (std::size_t w = 0; w < k_n_windows; ++w) rho[w] = gaps[g]->rms_without_mm(std::uint8_t(w));
    for (const CalibrationSample& s : gaps[g]->samples) {
      if (!std::isfinite(rho[s.window])) continue;
      y.push_back(std::log(std::max(double(s.error_mm), k_floor_mm)));
      r.push_back(std::log(std::max(rho[s.window], k_floor_mm)));
      x.push_back(log_shape(s.distance_frames, double(lengths[g])));
    }
  }
  ErrorModel best;
  best.n_samples = y.size();
  if (y.size() < k_min_fit_samples) return best;
  if (y.size() > k_max_fit_samples) {  // an evenly spread subset: the fit has three parameters
    const std::size_t step = (y.size() + k_max_fit_samples - 1) / k_max_fit_samples;
    for (std::size_t i = 0, j = 0; i < y.size(); i += step, ++j) y[j] = y[i], r[j] = r[i], x[j] = x[i];
    const std::size_t kept = (y.size() + step - 1) / step;
    y.resize(kept), r.resize(kept), x.resize(kept);
  }
  double best_loss = std::numeric_limits<double>::infinity();
  std::vector<double> z(y.size()), sorted;
  for (int ka = 0; ka < k_n_rho_exponents; ++ka)
    for (int k = 0; k < k_n_exponents; ++k) {
      const double alpha = ka * k_rho_exponent_step, beta = k * k_exponent_step;
      for (std::size_t i = 0; i < y.size(); ++i) z[i] = y[i] - alpha * r[i] - beta * x[i];
      sorted = z;
      const auto q = sorted.begin() + std::ptrdiff_t(k_quantile * double(sorted.size() - 1));
      std::nth_element(sorted.begin(), q, sorted.end());
      double loss = 0.0;
      for (double v : z) loss += pinball(v - *q);
      if (loss < best_loss) best_loss = loss, best.log_scale = *q, best.rho_exponent = alpha, best.shape_exponent = beta;
    }
  best.fitted = true;
  return best;
}

double calibrated_error_mm(const ErrorModel& model, double rho_mm, double distance_frames, double length_frames) {
  return std::exp(model.log_scale + model.shape_exponent * log_shape(distance_frames, length_frames) +
                  model.rho_exponent * std::log(std::max(rho_mm, k_floor_mm)));
}

}  // namespace papilio::fill
