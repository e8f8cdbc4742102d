#include <papilio/fill/denoise.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <papilio/fill/body_axis.hpp>
#include <papilio/fill/wing_predictors.hpp>
#include <papilio/smooth/savgol.hpp>

namespace papilio::fill {
namespace {

constexpr double k_window_beats = 0.3;
constexpr std::size_t k_min_window = 9, k_max_window = 31, k_unknown_period_window = 15;
}  // namespace

std::size_t denoise_window_frames(double period_frames) {
  if (!(period_frames > 0.0)) return k_unknown_period_window;
  const auto w = std::size_t(std::lround(k_window_beats * period_frames)) | 1u;
  return std::clamp(w, k_min_window, k_max_window);
}

Capture denoised_copy(const Capture& capture, std::span<const std::size_t> markers, std::size_t window_frames) {
  Capture out = capture;
  const smooth::SavgolFilter filter(smooth::SavgolOptions{window_frames, k_denoise_order});
  std::vector<double> series(capture.n_frames());
  for (std::size_t m : markers)
    for (int axis = 0; axis < 3; ++axis) {
      for (std::size_t f = 0; f < series.size(); ++f)
        series[f] = capture.is_missing(f, m) ? k_nan : capture.position(f, m)[axis];
      smooth::smooth_series(series, filter);
      for (std::size_t f = 0; f < series.size(); ++f) {
        if (capture.is_missing(f, m)) continue;
        Eigen::Vector3d p = out.position(f, m);
        p[axis] = series[f];
        out.set_position(f, m, p, capture.fill(f, m), capture.error_mm(f, m));
      }
    }
  return out;
}



DenoiseChoice denoise_noise(const Capture& capture, const WingSet& ws) {
  DenoiseChoice choice;
  const std::array<std::size_t, 3> markers{ws.thorax, ws.right, ws.left};
  for (std::size_t i = 0; i < markers.size(); ++i) {
    choice.noise_mm[i] = marker_noise_mm(capture, markers[i]);
    choice.considered = choice.considered || choice.noise_mm[i] > k_denoise_min_noise_mm;
  }
  return choice;
}

HoldOut hold_out_windows(const Capture& capture, const WingSet& ws, std::size_t round) {
  HoldOut out{capture.slice(0, std::min(capture.n_frames(), k_hold_out_max_frames)), {}, {}};
  Capture& c = out.hidden;
  const std::size_t n = c.n_frames(), w = k_hold_out_window_frames;
  for (std::size_t side = 0; side < 2; ++side) {
    const std::size_t wing = side == 0 ? ws.left : ws.right;
    // The right wing's windows start half a stride later, so the two wings' seldom meet.
    std::size_t start = (side * k_hold_out_stride_frames / 2 + round * k_hold_out_stride_frames / k_hold_out_rounds) %
                        k_hold_out_stride_frames;
    while (start + w <= n) {
      bool whole = true;
      for (std::size_t f = start; f < start + w && whole; ++f) whole = is_measured_sample(c, f, wing);
      if (!whole) {
        ++start;
        continue;
      }
      for (std::size_t f = start; f < start + w; ++f) {
        out.samples.emplace_back(f, wing), out.truth_mm.push_back(c.position(f, wing));
        c.clear(f, wing);
      }
      start += k_hold_out_stride_frames;
    }
  }
  return out;
}

HoldOutScore score_hold_out(const Capture& a, const Capture& b, const HoldOut& hold_out) {
  HoldOutScore score;
  for (std::size_t i = 0; i < hold_out.samples.size(); ++i) {
    const auto [f, m] = hold_out.samples[i];
    const double ea = (a.position(f, m) - hold_out.truth_mm[i]).squaredNorm();
    const double eb = (b.position(f, m) - hold_out.truth_mm[i]).squaredNorm();
    if (!std::isfinite(ea) || !std::isfinite(eb)) continue;
    score.a_mm2 += ea, score.b_mm2 += eb, ++score.count;
  }
  if (score.count) score.a_mm2 /= double(score.count), score.b_mm2 /= double(score.count);
  return score;
}

}  // namespace papilio::fill
