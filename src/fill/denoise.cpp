#include <papilio/fill/denoise.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <papilio/fill/body_axis.hpp>
#include <papilio/smooth/savgol.hpp>

namespace papilio::fill {
namespace {

constexpr double k_window_beats = 0.3;
constexpr std::size_t k_min_window = 9, k_max_window = 31, k_unknown_period_window = 15;
// The shortest wingbeat the view is for is the one whose 0.3 is the shortest window.
static_assert(k_denoise_min_period_frames * k_window_beats > k_min_window - 1e-9 &&
                  k_denoise_min_period_frames * k_window_beats < k_min_window + 1e-9,
              "k_denoise_min_period_frames is k_min_window / k_window_beats");

}  // namespace

std::size_t denoise_window_frames(double period_frames) {
  if (!(period_frames > 0.0)) return k_unknown_period_window;
  const auto w = std::size_t(std::lround(k_window_beats * period_frames)) | 1u;
  return std::clamp(w, k_min_window, k_max_window);
}

Capture denoised_copy(const Capture& capture, std::span<const std::size_t> markers, std::size_t window_frames) {
  Capture out = capture;
  const smooth::SavgolFilter filter(smooth::SavgolOptions{window_frames, k_denoise_order});
  // Series-major storage: each coordinate is smoothed in place, NaN (missing) splitting the runs.
  for (std::size_t m : markers)
    for (int axis = 0; axis < 3; ++axis) smooth::smooth_series(out.series(m, axis), filter);
  return out;
}

std::optional<Capture> denoised_view(const Capture& capture, const WingSet& ws, double period_frames,
                                     std::optional<bool> force, bool allowed, DenoiseChoice& choice) {
  choice = DenoiseChoice{};
  const std::array<std::size_t, 3> markers{ws.thorax, ws.right, ws.left};
  for (std::size_t i = 0; i < markers.size(); ++i) {
    choice.noise_mm[i] = marker_noise_mm(capture, markers[i]);
    if (!(choice.noise_mm[i] > k_denoise_min_noise_mm)) continue;
    choice.whiteness[i] = marker_noise_mm(capture, markers[i], 5) / choice.noise_mm[i];
    choice.noisy = choice.noisy || choice.whiteness[i] >= k_denoise_min_whiteness;
  }
  choice.period_frames = period_frames;
  choice.short_wingbeat = period_frames < k_denoise_min_period_frames;  // false when NaN
  if (!force.value_or(choice.noisy && allowed && !choice.short_wingbeat)) return std::nullopt;
  choice.used = true;
  choice.window_frames = denoise_window_frames(period_frames);
  return denoised_copy(capture, markers, choice.window_frames);
}

}  // namespace papilio::fill
