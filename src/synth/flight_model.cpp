#include "synth/flight_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace papilio::synth::detail {
namespace {

constexpr double k_pi = std::numbers::pi;
constexpr double k_deg = k_pi / 180.0;

// Centre of the flapping angle range: [92.5 - A/2, 92.5 + A/2] stays inside (0, 180) for A <= 170.
constexpr double k_flap_mid_deg = 92.5;
constexpr double k_chi_mid_deg = 100;          // in-body-plane direction of the wing (fitted by eye
constexpr double k_chi_cos_deg = 45;           // to flights 5, 7 and 11: 145 deg at the top, 55 at
constexpr double k_chi_sin_deg = -25;          // the bottom, 75 mid-downstroke, 125 mid-upstroke)
constexpr double k_bending_fraction = 0.0375;  // thorax-to-wing distance varies +-3.75 % at 2f
constexpr double k_pitch_mean_deg = 6.8;       // paper: pitch between -19.1 and 32.7 deg
constexpr double k_pitch_amplitude_deg = 25.9;
constexpr double k_pitch_phase_rad = 0.6;      // pitch leads the stroke slightly
constexpr double k_undulation_phase_rad = 0.3; // body rises during the downstroke
constexpr double k_speed_modulation = 0.15;    // forward speed varies +-15 % within a beat

struct Asym {
  double amplitude_ratio, lag_deg, roll_deg;
};

Asym asymmetry_of(Asymmetry a) {
  switch (a) {
    case Asymmetry::none: return {0.0, 0.0, 0.0};
    case Asymmetry::mild: return {0.05, 5.0, 8.0};
    case Asymmetry::strong: return {0.15, 15.0, 20.0};
  }
  return {0.0, 0.0, 0.0};
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// R_world_body for yaw psi about +Z, pitch theta nose-up, roll phi about the body axis.
Eigen::Matrix3d body_rotation(double psi, double theta, double phi) {
  return (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX())).toRotationMatrix();
}

// Wing vector in the body frame (x forward, y left, z up); side = +1 left, -1 right. The wing
// leaves the body plane at gamma, which makes the flapping angle exactly 2 gamma for mirrored
// wings; within the body plane it points at chi from the forward axis towards up: back and up at
// the top of the stroke, lateral at the bottom, further back on the upstroke than on the
// downstroke (the loop of the real flights).
Eigen::Vector3d wing_in_body(const SynthOptions& o, const WingStroke& w, double phase_cycles, double side) {
  const double alpha = 2 * k_pi * phase_cycles;
  const double gamma = (k_flap_mid_deg / 2 - w.amplitude_deg / 4 * std::cos(alpha)) * k_deg;
  const double chi = (k_chi_mid_deg + k_chi_cos_deg * std::cos(alpha) + k_chi_sin_deg * std::sin(alpha)) * k_deg;
  const double radius = o.wing_distance_mm * (1 + k_bending_fraction * std::sin(2 * alpha));
  return radius * Eigen::Vector3d(std::cos(gamma) * std::cos(chi), side * std::sin(gamma),
                                  std::cos(gamma) * std::sin(chi));
}

// Dorsal normal: perpendicular to the wing vector and the body axis, pointing up at mid-stroke.
Eigen::Vector3d dorsal_normal_in_body(const Eigen::Vector3d& wing, double side) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  return (side > 0 ? x.cross(wing) : wing.cross(x)).normalized();
}

Eigen::Vector3d reflect_point(const Eigen::Vector3d& p, const Eigen::Vector3d& origin, const Eigen::Vector3d& n) {
  return p - 2 * (p - origin).dot(n) * n;
}

void mirror_left_from_right(FlightTruth& f, std::size_t m) {
  for (std::size_t i = 0; i < f.thorax.size(); ++i) {
    const Eigen::Vector3d n = body_plane_normal(f.thorax, i, m);
    f.left[i] = reflect_point(f.right[i], f.thorax[i], n);
    f.left_normal[i] = f.right_normal[i] - 2 * f.right_normal[i].dot(n) * n;
  }
  f.left_phase_cycles = f.right_phase_cycles;
}

}  // namespace

FlightParams draw_params(const SynthOptions& o, std::mt19937_64& rng) {
  const Asym a = asymmetry_of(o.asymmetry);
  FlightParams p;
  const double sign = uniform(rng, 0, 1) < 0.5 ? -1.0 : 1.0;  // which wing beats wider
  p.right = {o.flap_amplitude_deg * (1 + sign * a.amplitude_ratio), 0.0};
  p.left = {o.flap_amplitude_deg * (1 - sign * a.amplitude_ratio), a.lag_deg};
  p.heading0_rad = uniform(rng, -k_pi, k_pi);
  p.turn_rate_rad_s = uniform(rng, -60, 60) * k_deg;  // a slow turn
  p.yaw_amplitude_rad = uniform(rng, 4, 10) * k_deg;
  p.yaw_frequency_hz = uniform(rng, 1.8, 2.6);          // paper: yaw peak at 2.22 Hz
  p.yaw_phase_rad = uniform(rng, -k_pi, k_pi);
  p.climb_rad = uniform(rng, -12, 4) * k_deg;
  p.roll_amplitude_rad = a.roll_deg * k_deg;
  p.roll_frequency_hz = uniform(rng, 3.5, 4.5);         // paper: roll peak at 4.16 Hz
  p.roll_phase_rad = uniform(rng, -k_pi, k_pi);
  p.flap_phase0_cycles = uniform(rng, 0, 1);
  p.start_mm = {uniform(rng, -300, 300), uniform(rng, -300, 300), uniform(rng, 150, 450)};
  return p;
}

FlightTruth build_flight(const SynthOptions& o, const FlightParams& p, std::size_t n_frames) {
  FlightTruth f;
  for (auto* v : {&f.thorax, &f.right, &f.left, &f.right_normal, &f.left_normal}) v->resize(n_frames);
  f.right_phase_cycles.resize(n_frames);
  f.left_phase_cycles.resize(n_frames);
  f.pitch_min_deg = k_pitch_mean_deg + k_pitch_amplitude_deg;
  f.pitch_max_deg = k_pitch_mean_deg - k_pitch_amplitude_deg;
  const double dt_s = 1.0 / o.rate_hz;
  Eigen::Vector3d path_mm = p.start_mm;
  for (std::size_t i = 0; i < n_frames; ++i) {
    const double t_s = double(i) * dt_s;
    const double phase = o.flap_frequency_hz * t_s + p.flap_phase0_cycles;
    const double alpha = 2 * k_pi * phase;
    const double psi = p.heading0_rad + p.turn_rate_rad_s * t_s +
                       p.yaw_amplitude_rad * std::sin(2 * k_pi * p.yaw_frequency_hz * t_s + p.yaw_phase_rad);
    const double pitch_deg = k_pitch_mean_deg + k_pitch_amplitude_deg * std::sin(alpha + k_pitch_phase_rad);
    const double phi = p.roll_amplitude_rad * std::sin(2 * k_pi * p.roll_frequency_hz * t_s + p.roll_phase_rad);
    f.pitch_min_deg = std::min(f.pitch_min_deg, pitch_deg);
    f.pitch_max_deg = std::max(f.pitch_max_deg, pitch_deg);
    const Eigen::Vector3d undulation(0, 0, -o.undulation_amplitude_mm * std::cos(alpha + k_undulation_phase_rad));
    f.thorax[i] = path_mm + undulation;
    const Eigen::Matrix3d R_world_body = body_rotation(psi, pitch_deg * k_deg, phi);
    f.right_phase_cycles[i] = phase - p.right.phase_lag_deg / 360;
    f.left_phase_cycles[i] = phase - p.left.phase_lag_deg / 360;
    const Eigen::Vector3d w_r = wing_in_body(o, p.right, f.right_phase_cycles[i], -1);
    const Eigen::Vector3d w_l = wing_in_body(o, p.left, f.left_phase_cycles[i], +1);
    f.right[i] = f.thorax[i] + R_world_body * w_r;
    f.left[i] = f.thorax[i] + R_world_body * w_l;
    f.right_normal[i] = R_world_body * dorsal_normal_in_body(w_r, -1);
    f.left_normal[i] = R_world_body * dorsal_normal_in_body(w_l, +1);
    const double speed_mm_s = o.speed_m_s * 1000 * (1 + k_speed_modulation * std::cos(alpha));
    const Eigen::Vector3d direction(std::cos(p.climb_rad) * std::cos(psi), std::cos(p.climb_rad) * std::sin(psi),
                                    std::sin(p.climb_rad));
    path_mm += speed_mm_s * dt_s * direction;
  }
  if (o.asymmetry == Asymmetry::none) mirror_left_from_right(f, std::size_t(o.mirror_step_frames));
  return f;
}

Eigen::Vector3d body_plane_normal(const std::vector<Eigen::Vector3d>& thorax, std::size_t frame, std::size_t m) {
  const std::size_t n = thorax.size();
  const Eigen::Vector3d axis = frame + m < n ? thorax[frame + m] - thorax[frame] : thorax[n - 1] - thorax[n - 1 - m];
  return axis.cross(Eigen::Vector3d::UnitZ()).normalized();
}

}  // namespace papilio::synth::detail
