#include "clean/body_frame.hpp"

#include <papilio/core/median.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace papilio::clean::detail {
namespace {

using Eigen::Vector3d;

const Vector3d k_unknown = Vector3d::Constant(k_nan);
constexpr std::size_t k_median_sample = std::size_t(1) << 17;

// The thorax with its inner gaps bridged by straight lines.
std::vector<Vector3d> bridged_thorax(const Capture& capture, std::size_t thorax) {
  const std::size_t n = capture.n_frames();
  std::vector<Vector3d> out(n, k_unknown);
  std::optional<std::size_t> last;
  for (std::size_t f = 0; f < n; ++f) {
    if (capture.is_missing(f, thorax)) continue;
    out[f] = capture.position(f, thorax);
    if (last && f > *last + 1)
      for (std::size_t g = *last + 1; g < f; ++g) {
        const double t = double(g - *last) / double(f - *last);
        out[g] = (1 - t) * out[*last] + t * out[f];
      }
    last = f;
  }
  return out;
}

}  // namespace

BodyFrame::BodyFrame(const Capture& capture, std::size_t thorax, std::size_t axis_step_frames, double min_axis_mm)
    : m_thorax(bridged_thorax(capture, thorax)), m_right(capture.n_frames(), k_unknown) {
  const std::size_t n = m_thorax.size();
  const std::size_t half = std::max<std::size_t>(1, axis_step_frames / 2);
  for (std::size_t f = 0; f < n; ++f) {
    // A chord centred on the frame where it fits, clamped at the ends.
    const std::size_t a = f >= half ? f - half : 0, b = std::min(n - 1, a + 2 * half);
    Vector3d axis = m_thorax[b] - m_thorax[std::min(a, b >= 2 * half ? b - 2 * half : 0)];
    axis.z() = 0;
    const double length = axis.norm();
    if (!(length >= min_axis_mm)) continue;
    m_right[f] = axis.cross(Vector3d::UnitZ()) / length;  // forward x up = right (right-handed, +Z up)
  }
}

double BodyFrame::lateral_mm(std::size_t frame, const Vector3d& p_mm) const {
  return (p_mm - m_thorax[frame]).dot(m_right[frame]);
}

double BodyFrame::distance_mm(std::size_t frame, const Vector3d& p_mm) const { return (p_mm - m_thorax[frame]).norm(); }

double median(std::vector<double>& values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  if (values.empty()) return k_nan;
  if (values.size() > k_median_sample) {  // a robust scale needs no million values: every k-th
    const std::size_t stride = values.size() / k_median_sample;
    for (std::size_t i = 0; i < k_median_sample; ++i) values[i] = values[i * stride];
    values.resize(k_median_sample);
  }
  return median_in_place(values);
}

double robust_sigma(std::vector<double>& values) {
  const double centre = median(values);
  if (values.size() < 2) return 0.0;
  for (double& v : values) v = std::abs(v - centre);
  return 1.4826 * median(values);
}

MotionScale motion_scale(const Capture& capture, std::size_t marker, double floor_mm) {
  std::vector<double> accel, step;
  for (std::size_t f = 2; f < capture.n_frames(); f += stat_stride(capture.n_frames())) {
    const Vector3d x0 = capture.position(f, marker), x1 = capture.position(f - 1, marker);
    if (!x0.allFinite() || !x1.allFinite()) continue;
    step.push_back((x0 - x1).norm());
    const Vector3d x2 = capture.position(f - 2, marker);
    if (x2.allFinite()) accel.push_back((x0 - 2 * x1 + x2).norm());
  }
  const double a = median(accel), s = median(step);
  return {std::isfinite(a) ? std::max(a, floor_mm) : floor_mm, std::isfinite(s) ? std::max(s, floor_mm) : floor_mm};
}

}  // namespace papilio::clean::detail
