#include "synth/flight_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace papilio::synth::detail {
namespace {

constexpr double k_pi = std::numbers::pi;
constexpr double k_deg = k_pi / 180.0;

// Sweep of the wing out of the plane perpendicular to the body axis (negative = backwards),
// fitted by eye to flights 5, 7 and 11: -55 deg at the top of the stroke, +10 at the bottom, 0
// mid-downstroke and -45 mid-upstroke (the wing tip's loop).
constexpr double k_sweep_mid_deg = -22.5;
constexpr double k_sweep_cos_deg = -32.5;
constexpr double k_sweep_sin_deg = 22.5;
constexpr double k_feathering_deg = 15;        // wing rotation about its long axis (5 markers)
constexpr double k_bending_fraction = 0.0375;  // thorax-to-wing distance varies +-3.75 % at 2f
constexpr double k_undulation_phase_rad = 0.3; // body rises during the downstroke
constexpr double k_speed_modulation = 0.3;     // forward speed varies +-30 % within a beat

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

// R_world_body: body x along the body axis chord (so body pitch follows the undulation, at the
// flapping frequency, and the stroke is about the axis the paper's fill and the analysis use),
// y to the left and horizontal before the roll phi about x.
Eigen::Matrix3d body_rotation(const Eigen::Vector3d& axis, double phi) {
  const Eigen::Vector3d x = axis.normalized();
  const Eigen::Vector3d y0 = Eigen::Vector3d::UnitZ().cross(x).normalized();
  const Eigen::Vector3d z0 = x.cross(y0);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = std::cos(phi) * y0 + std::sin(phi) * z0;
  R.col(2) = -std::sin(phi) * y0 + std::cos(phi) * z0;
  return R;
}

// Wing vector in the body frame (x forward, y left, z up); side = +1 left, -1 right. Seen along
// the body axis the wing stands at elevation e above the body's horizontal, so the flapping angle
// 180 - e_R - e_L about the body axis is mean - A/2 cos(2 pi phase) for equal wings; the wing
// also sweeps fore and aft by s (the loop of the real flights).
Eigen::Vector3d wing_in_body(const SynthOptions& o, const WingStroke& w, double phase_cycles, double side) {
  const double alpha = 2 * k_pi * phase_cycles;
  const double elevation = (90 - o.flap_mean_deg / 2 + w.amplitude_deg / 4 * std::cos(alpha)) * k_deg;
  const double sweep = (k_sweep_mid_deg + k_sweep_cos_deg * std::cos(alpha) + k_sweep_sin_deg * std::sin(alpha)) * k_deg;
  const double radius = o.wing_distance_mm * (1 + k_bending_fraction * std::sin(2 * alpha));
  return radius * Eigen::Vector3d(std::sin(sweep), side * std::cos(sweep) * std::cos(elevation),
                                  std::cos(sweep) * std::sin(elevation));
}

// Dorsal normal: perpendicular to the wing vector and the body axis, pointing up at mid-stroke.
// The wing also feathers: it turns about its own long axis by +-k_feathering_deg, most at
// mid-stroke and with opposite signs on the down- and upstroke, so the normal does not stay in
// the plane perpendicular to the body axis.
Eigen::Vector3d dorsal_normal_in_body(const Eigen::Vector3d& wing, double side, double phase_cycles) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d flat = (side > 0 ? x.cross(wing) : wing.cross(x)).normalized();
  const double feathering = k_feathering_deg * k_deg * std::sin(2 * k_pi * phase_cycles);
  return Eigen::AngleAxisd(side * feathering, wing.normalized()) * flat;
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

// The thorax: a path at the nominal speed (modulated within each beat) along a slowly turning
// heading, plus the vertical undulation; and the stroke phase of each wing.
void build_thorax(const SynthOptions& o, const FlightParams& p, FlightTruth& f) {
  const double dt_s = 1.0 / o.rate_hz;
  Eigen::Vector3d path_mm = p.start_mm;
  for (std::size_t i = 0; i < f.thorax.size(); ++i) {
    const double t_s = double(i) * dt_s;
    const double phase = o.flap_frequency_hz * t_s + p.flap_phase0_cycles;
    const double alpha = 2 * k_pi * phase;
    const double psi = p.heading0_rad + p.turn_rate_rad_s * t_s +
                       p.yaw_amplitude_rad * std::sin(2 * k_pi * p.yaw_frequency_hz * t_s + p.yaw_phase_rad);
    const Eigen::Vector3d undulation(0, 0, -o.undulation_amplitude_mm * std::cos(alpha + k_undulation_phase_rad));
    f.thorax[i] = path_mm + undulation;
    f.right_phase_cycles[i] = phase - p.right.phase_lag_deg / 360;
    f.left_phase_cycles[i] = phase - p.left.phase_lag_deg / 360;
    const double speed_mm_s = o.speed_m_s * 1000 * (1 + k_speed_modulation * std::cos(alpha));
    path_mm += speed_mm_s * dt_s *
               Eigen::Vector3d(std::cos(p.climb_rad) * std::cos(psi), std::cos(p.climb_rad) * std::sin(psi),
                               std::sin(p.climb_rad));
  }
}

FlightTruth build_flight(const SynthOptions& o, const FlightParams& p, std::size_t n_frames) {
  FlightTruth f;
  for (auto* v : {&f.thorax, &f.right, &f.left, &f.right_normal, &f.left_normal}) v->resize(n_frames);
  f.right_phase_cycles.resize(n_frames);
  f.left_phase_cycles.resize(n_frames);
  build_thorax(o, p, f);
  const auto m = std::size_t(o.body_axis_step_frames);
  for (std::size_t i = 0; i < n_frames; ++i) {
    const double t_s = double(i) / o.rate_hz;
    const double phi = p.roll_amplitude_rad * std::sin(2 * k_pi * p.roll_frequency_hz * t_s + p.roll_phase_rad);
    const Eigen::Vector3d axis = i + m < n_frames ? f.thorax[i + m] - f.thorax[i] : f.thorax[n_frames - 1] - f.thorax[n_frames - 1 - m];
    const Eigen::Matrix3d R_world_body = body_rotation(axis, phi);
    const Eigen::Vector3d w_r = wing_in_body(o, p.right, f.right_phase_cycles[i], -1);
    const Eigen::Vector3d w_l = wing_in_body(o, p.left, f.left_phase_cycles[i], +1);
    f.right[i] = f.thorax[i] + R_world_body * w_r;
    f.left[i] = f.thorax[i] + R_world_body * w_l;
    f.right_normal[i] = R_world_body * dorsal_normal_in_body(w_r, -1, f.right_phase_cycles[i]);
    f.left_normal[i] = R_world_body * dorsal_normal_in_body(w_l, +1, f.left_phase_cycles[i]);
  }
  if (o.asymmetry == Asymmetry::none) mirror_left_from_right(f, m);
  return f;
}

Eigen::Vector3d body_plane_normal(const std::vector<Eigen::Vector3d>& thorax, std::size_t frame, std::size_t m) {
  const std::size_t n = thorax.size();
  const Eigen::Vector3d axis = frame + m < n ? thorax[frame + m] - thorax[frame] : thorax[n - 1] - thorax[n - 1 - m];
  return axis.cross(Eigen::Vector3d::UnitZ()).normalized();
}

}  // namespace papilio::synth::detail
