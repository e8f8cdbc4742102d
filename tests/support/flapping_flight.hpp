#pragma once
// A synthetic flapping flight with known kinematics, for the export and report tests: the thorax
// flies along capture +X at speed_mm_s, undulating vertically; both forewing markers sit
// wing_mm from the thorax in the body's cross plane, raised by elevation_deg(t) = mean + amp sin.
#include <cstddef>

#include <papilio/core/capture.hpp>

namespace papilio::test {

struct FlappingFlight {
  std::size_t n_frames = 250;
  double rate_hz = 500.0;
  double speed_mm_s = 1200.0;
  double flap_hz = 10.5;
  double elevation_mean_deg = 40.0;
  double elevation_amp_deg = 38.0;  // beta stays in (0, 180): 180 - 2 e
  double undulation_mm = 3.0;
  double wing_mm = 40.0;
  double sweep_mm = 6.0;  // markers behind the thorax along -X (so the wing chord matters)
};

// Wing elevation above the body's horizontal plane at frame i, degrees.
double elevation_deg(const FlappingFlight& f, std::size_t i);

// Markers thorax, RWing, LWing with roles thorax / right_wing / left_wing; every sample measured.
Capture make_flapping_flight(const FlappingFlight& f = {});

// Angle between the two forewing vectors (marker - thorax) at frame i, degrees.
double flapping_angle_deg(const Capture& capture, std::size_t frame);

}  // namespace papilio::test

namespace papilio::test {

// The flapping angle beta = 180 - e_R - e_L (analyze::Kinematics) from the forewing span
// directions in body axes (+X left, +Y up, +Z forward): e = elevation above the lateral axis.
double beta_from_body_spans_deg(const Eigen::Vector3d& right_span, const Eigen::Vector3d& left_span);

}  // namespace papilio::test
