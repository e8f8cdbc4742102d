#pragma once
// What the clean stage's checks share: the thorax as a reference path, the body's sagittal plane
// per frame (paper Section 4.1: thorax, body axis r_t(i + m) - r_t(i) and the vertical, +Z up) and
// robust statistics.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <papilio/core/capture.hpp>

namespace papilio::clean::detail {

// Per frame: the thorax (linearly interpolated across its gaps; NaN before its first and after its
// last sample) and the unit vector to the body's right (horizontal, perpendicular to the body axis;
// NaN where the thorax moves less than `min_axis_mm` horizontally over the axis chord).
class BodyFrame {
 public:
  BodyFrame() = default;
  BodyFrame(const Capture& capture, std::size_t thorax, std::size_t axis_step_frames, double min_axis_mm = 2.0);

  std::size_t n_frames() const { return m_thorax.size(); }
  const Eigen::Vector3d& thorax(std::size_t frame) const { return m_thorax[frame]; }
  const Eigen::Vector3d& right(std::size_t frame) const { return m_right[frame]; }
  // (p - thorax) . right: > 0 on the body's right, mm; NaN when p or the frame is unknown.
  double lateral_mm(std::size_t frame, const Eigen::Vector3d& p_mm) const;
  // |p - thorax|, mm; NaN when unknown.
  double distance_mm(std::size_t frame, const Eigen::Vector3d& p_mm) const;

 private:
  std::vector<Eigen::Vector3d> m_thorax;
  std::vector<Eigen::Vector3d> m_right;
};

// 1.4826 x the median absolute deviation from the median (a Gaussian's sigma); NaN values are
// ignored; 0 for fewer than two values. Reorders `values`.
double robust_sigma(std::vector<double>& values);
// The median of the finite values (NaN when none). Reorders `values`.
double median(std::vector<double>& values);

// Robust per-track scales of the motion: the median length of the velocity-prediction residual
// |x(f) - 2 x(f-1) + x(f-2)| and of the step |x(f) - x(f-1)| over frames where they are known, mm,
// each at least `floor_mm`.
struct MotionScale {
  double accel_mm = 1.0;
  double step_mm = 1.0;
};
MotionScale motion_scale(const Capture& capture, std::size_t marker, double floor_mm);

}  // namespace papilio::clean::detail
