#pragma once
// The kinematic time series of one flight (paper Sections 4.1 and 6, Figures 8-10); the
// definitions, with their equations, are in docs/kinematics.md.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::analyze {

struct KinematicsOptions {
  std::size_t body_axis_step_frames = 8;  // m: body axis r_t(i+m) - r_t(i) (paper's optimum m = 8)
  int trend_degree = 5;                   // polynomial degree of the vertical mean trend
  Status validate() const;                // m >= 1, degree in 0..10
};

// Every series is indexed by frame; NaN where a marker it needs is missing (or the geometry is
// degenerate, e.g. a vertical body axis). Angles in degrees, positions in mm, speed in m/s.
struct Kinematics {
  double rate_hz = 0.0;
  std::size_t n_frames = 0;
  std::size_t body_axis_step_frames = 8;

  // N frames.
  std::vector<Eigen::Vector3d> thorax_mm;      // r_t
  std::vector<Eigen::Vector3d> velocity_mm_s;  // central difference (one-sided at ends and gaps)
  std::vector<double> speed_m_s;               // |velocity| / 1000
  std::vector<double> vertical_mm;             // r_t . z
  std::vector<double> vertical_trend_mm;       // polynomial_trend(vertical, trend_degree)
  std::vector<double> undulation_mm;           // vertical - trend
  std::vector<Eigen::Vector3d> body_axis;      // unit r_t(i+m) - r_t(i); last m frames clamped to
                                               // r_t(N-1) - r_t(N-1-m) (as the fill does)
  std::vector<Eigen::Vector3d> right_wing_mm;  // w_R = right wing - thorax
  std::vector<Eigen::Vector3d> left_wing_mm;   // w_L = left wing - thorax
  std::vector<double> right_elevation_deg;     // e_R about the body axis
  std::vector<double> left_elevation_deg;      // e_L about the body axis
  std::vector<double> beta_deg;                // flapping angle 180 - e_R - e_L
  std::vector<double> beta_fixed_plane_deg;    // the same in the fixed vertical plane (Table 2)

  // N - m frames (where the forward difference exists; no clamping).
  std::vector<double> yaw_deg;    // heading of the body axis, unwrapped
  std::vector<double> pitch_deg;  // elevation of the body axis above horizontal
  std::vector<double> roll_deg;   // phi of Section 4.1, signed, in (-90, 90)
};

// Computes every series. Needs the thorax and both forewings (require_wing_set) and more than m
// frames. Fails (bad_data) naming the missing role, the frame count, or a bad rate.
Expected<Kinematics> compute_kinematics(const Capture& capture, const KinematicsOptions& options = {});

}  // namespace papilio::analyze
