#pragma once
// Small analytic flights for the tune and fill tests: a thorax on a curved path, a flapping right
// wing, and a left wing that is (or is not) its mirror image through the body plane.
#include <cstddef>

#include <papilio/core/capture.hpp>

namespace papilio::test {

struct ToyFlightOptions {
  std::size_t n_frames = 200;
  double rate_hz = 500.0;
  int mirror_step_m = 8;      // left = right reflected through the plane of r_t(i), r_t(i+m); 0 = not mirrored
  double roll_rad = 0.2;      // roll of that plane about the body axis
};

// Markers thorax, rwing, lwing with roles. With mirror_step_m > 0, frames whose i+m lies beyond the
// flight are mirrored with the axis r_t(i) - r_t(i-m).
Capture toy_flight(const ToyFlightOptions& options = {});

}  // namespace papilio::test
