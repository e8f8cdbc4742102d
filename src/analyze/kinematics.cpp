#include <papilio/analyze/kinematics.hpp>

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <fmt/core.h>

#include <papilio/analyze/polynomial.hpp>

namespace papilio::analyze {
namespace {

using Eigen::Vector3d;
const Vector3d k_up = Vector3d::UnitZ();
const Vector3d k_nan3 = Vector3d::Constant(k_nan);

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }
bool is_finite(const Vector3d& v) { return v.allFinite(); }

std::vector<Vector3d> positions(const Capture& capture, std::size_t marker) {
  std::vector<Vector3d> out(capture.n_frames());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = capture.position(i, marker);
  return out;
}

// Unit vector, or NaN when the vector is missing or (near) zero.
Vector3d unit(const Vector3d& v) {
  const double n = v.norm();
  return (std::isfinite(n) && n > 1e-12) ? Vector3d(v / n) : k_nan3;
}

std::vector<Vector3d> central_velocity(const std::vector<Vector3d>& p, double rate_hz) {
  const std::size_t n = p.size();
  std::vector<Vector3d> v(n, k_nan3);
  for (std::size_t i = 0; i < n; ++i) {
    const bool has_prev = i > 0 && is_finite(p[i - 1]);
    const bool has_next = i + 1 < n && is_finite(p[i + 1]);
    if (has_prev && has_next) v[i] = (p[i + 1] - p[i - 1]) * rate_hz / 2.0;
    else if (has_next && is_finite(p[i])) v[i] = (p[i + 1] - p[i]) * rate_hz;
    else if (has_prev && is_finite(p[i])) v[i] = (p[i] - p[i - 1]) * rate_hz;
  }
  return v;
}

std::vector<Vector3d> body_axes(const std::vector<Vector3d>& thorax, std::size_t m) {
  const std::size_t n = thorax.size();
  std::vector<Vector3d> axis(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i + m < n ? i : n - 1 - m;
    axis[i] = unit(thorax[a + m] - thorax[a]);
  }
  return axis;
}

// Elevations of the two wings about a horizontal-or-not axis `forward`: the angle of each wing
// vector above the lateral direction in the plane perpendicular to `forward`.
struct Elevations {
  double right_deg = k_nan;
  double left_deg = k_nan;
};
Elevations elevations(const Vector3d& forward, const Vector3d& w_right, const Vector3d& w_left) {
  const Vector3d right = unit(forward.cross(k_up));
  const Vector3d up = right.cross(forward);
  return {deg(std::atan2(w_right.dot(up), w_right.dot(right))),
          deg(std::atan2(w_left.dot(up), -w_left.dot(right)))};
}

// Signed angle from n_zero to n_actual about the body axis, n_actual taken on n_zero's side.
double roll_deg(const Vector3d& axis, const Vector3d& w_right, const Vector3d& w_left) {
  const Vector3d n_zero = unit(axis.cross(k_up));
  Vector3d n_actual = unit(axis.cross(0.5 * (w_right + w_left)));
  if (n_actual.dot(n_zero) < 0) n_actual = -n_actual;
  return deg(std::atan2(n_zero.cross(n_actual).dot(axis), n_zero.dot(n_actual)));
}

// Horizontal unit vector of the overall flight direction (first to last present thorax).
Vector3d flight_heading(const std::vector<Vector3d>& thorax) {
  std::size_t first = 0, last = thorax.size();
  while (first < thorax.size() && !is_finite(thorax[first])) ++first;
  while (last > first && !is_finite(thorax[last - 1])) --last;
  if (last <= first + 1) return k_nan3;
  Vector3d h = thorax[last - 1] - thorax[first];
  h.z() = 0.0;
  return unit(h);
}

void fill_body_series(Kinematics& k) {
  const std::size_t n_euler = k.n_frames - k.body_axis_step_frames;
  k.yaw_deg.assign(n_euler, k_nan);
  k.pitch_deg.assign(n_euler, k_nan);
  k.roll_deg.assign(n_euler, k_nan);
  double previous_yaw = k_nan;
  for (std::size_t i = 0; i < n_euler; ++i) {
    const Vector3d& b = k.body_axis[i];
    if (!is_finite(b)) continue;
    double yaw = deg(std::atan2(b.y(), b.x()));
    if (std::isfinite(previous_yaw)) yaw -= 360.0 * std::round((yaw - previous_yaw) / 360.0);
    k.yaw_deg[i] = previous_yaw = yaw;
    k.pitch_deg[i] = deg(std::atan2(b.z(), std::hypot(b.x(), b.y())));
    k.roll_deg[i] = roll_deg(b, k.right_wing_mm[i], k.left_wing_mm[i]);
  }
}

void fill_wing_series(Kinematics& k) {
  const Vector3d heading = flight_heading(k.thorax_mm);
  k.right_elevation_deg.assign(k.n_frames, k_nan);
  k.left_elevation_deg.assign(k.n_frames, k_nan);
  k.beta_deg.assign(k.n_frames, k_nan);
  k.beta_fixed_plane_deg.assign(k.n_frames, k_nan);
  for (std::size_t i = 0; i < k.n_frames; ++i) {
    const Elevations body = elevations(k.body_axis[i], k.right_wing_mm[i], k.left_wing_mm[i]);
    const Elevations fixed = elevations(heading, k.right_wing_mm[i], k.left_wing_mm[i]);
    k.right_elevation_deg[i] = body.right_deg;
    k.left_elevation_deg[i] = body.left_deg;
    k.beta_deg[i] = 180.0 - body.right_deg - body.left_deg;
    k.beta_fixed_plane_deg[i] = 180.0 - fixed.right_deg - fixed.left_deg;
  }
}

void fill_thorax_series(Kinematics& k, int trend_degree) {
  k.velocity_mm_s = central_velocity(k.thorax_mm, k.rate_hz);
  k.speed_m_s.resize(k.n_frames);
  k.vertical_mm.resize(k.n_frames);
  for (std::size_t i = 0; i < k.n_frames; ++i) {
    k.speed_m_s[i] = k.velocity_mm_s[i].norm() / 1000.0;
    k.vertical_mm[i] = k.thorax_mm[i].z();
  }
  k.vertical_trend_mm = polynomial_trend(k.vertical_mm, trend_degree);
  k.undulation_mm.resize(k.n_frames);
  for (std::size_t i = 0; i < k.n_frames; ++i)
    k.undulation_mm[i] = k.vertical_mm[i] - k.vertical_trend_mm[i];
}

}  // namespace

Status KinematicsOptions::validate() const {
  if (body_axis_step_frames < 1) return usage_error("body axis step must be at least 1 frame");
  if (trend_degree < 0 || trend_degree > 10)
    return usage_error(fmt::format("trend degree must be 0..10, got {}", trend_degree));
  return {};
}

Expected<Kinematics> compute_kinematics(const Capture& capture, const KinematicsOptions& options) {
  PAPILIO_CHECK(options.validate());
  PAPILIO_CHECK(validate_rate(capture.rate_hz(), "capture"));
  PAPILIO_TRY(const WingSet set, require_wing_set(capture));
  const std::size_t m = options.body_axis_step_frames;
  if (capture.n_frames() <= m + 1)
    return bad_data(fmt::format("{} frames: the analysis needs at least {} (the body axis spans {} frames)",
                                capture.n_frames(), m + 2, m));
  Kinematics k;
  k.rate_hz = capture.rate_hz();
  k.n_frames = capture.n_frames();
  k.body_axis_step_frames = m;
  k.thorax_mm = positions(capture, set.thorax);
  k.right_wing_mm = positions(capture, set.right);
  k.left_wing_mm = positions(capture, set.left);
  for (std::size_t i = 0; i < k.n_frames; ++i) {
    k.right_wing_mm[i] -= k.thorax_mm[i];
    k.left_wing_mm[i] -= k.thorax_mm[i];
  }
  k.body_axis = body_axes(k.thorax_mm, m);
  fill_thorax_series(k, options.trend_degree);
  fill_wing_series(k);
  fill_body_series(k);
  return k;
}

}  // namespace papilio::analyze
