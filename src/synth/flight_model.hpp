#pragma once
// The noise-free kinematic model behind papilio::synth::generate (private to src/synth).
#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include <papilio/synth/synth.hpp>

namespace papilio::synth::detail {

// Per-wing stroke of the model, in degrees and cycles.
struct WingStroke {
  double amplitude_deg = 0;   // this wing's contribution to the flapping angle, x 2
  double phase_lag_deg = 0;   // behind the nominal stroke phase
};

// Values drawn once per seed (never depend on missing_fraction or noise).
struct FlightParams {
  WingStroke right, left;
  double heading0_rad = 0, turn_rate_rad_s = 0, yaw_amplitude_rad = 0, yaw_frequency_hz = 0, yaw_phase_rad = 0;
  double climb_rad = 0;
  double roll_amplitude_rad = 0, roll_frequency_hz = 0, roll_phase_rad = 0;
  double flap_phase0_cycles = 0;
  Eigen::Vector3d start_mm = Eigen::Vector3d::Zero();
};

// One generated flight, frame by frame, world frame, mm. Normals are unit dorsal wing normals.
struct FlightTruth {
  std::vector<Eigen::Vector3d> thorax, right, left, right_normal, left_normal;
  std::vector<double> right_phase_cycles, left_phase_cycles;  // stroke phase, 0 = top of stroke
};

FlightParams draw_params(const SynthOptions& options, std::mt19937_64& rng);

// Builds n_frames frames of the model. With Asymmetry::none the left wing (and its normal) is
// the mirror of the right one through the body plane (see mirror_through_body_plane).
FlightTruth build_flight(const SynthOptions& options, const FlightParams& params, std::size_t n_frames);

// Unit normal of the body plane at `frame`: the plane through thorax[frame] containing the body
// axis thorax[frame + m] - thorax[frame] (thorax[N-1] - thorax[N-1-m] for the last m frames) and
// +Z. Precondition: thorax.size() > m >= 1 and the axis is not vertical.
Eigen::Vector3d body_plane_normal(const std::vector<Eigen::Vector3d>& thorax, std::size_t frame, std::size_t m);

}  // namespace papilio::synth::detail
