#pragma once
// Synthetic flights built in code for fill tests: a thorax on a curved, pitching path with the left
// wing the exact mirror image of the right through the body plane of the paper's Section 4.1 (the
// plane containing the body axis r_t(i+m) - r_t(i), rotated from the vertical by a roll angle that
// varies as a cubic of time, so the paper's spline of phi reproduces it exactly).
#include <cstddef>
#include <vector>

#include <papilio/core/capture.hpp>

namespace papilio::test {

struct MirrorFlightSpec {
  std::size_t n_frames = 300;
  std::size_t step_m = 8;       // the m the mirror plane is built with
  double rate_hz = 500.0;
  double flap_hz = 10.0;
  double roll_span_deg = 30.0;  // the roll sweeps about this much over the flight
};

// Markers "thorax", "rwing", "lwing" with roles; every sample measured, no noise.
Capture mirrored_flight(const MirrorFlightSpec& spec = {});

// Removes `marker` in frames [first, first + count) (fill record `missing`).
void cut(Capture& capture, std::size_t marker, std::size_t first, std::size_t count);

// Mean distance (mm) between `a` and `b` for `marker` over the frames where `mask` is missing.
double mean_error_mm(const Capture& a, const Capture& b, std::size_t marker, const Capture& mask);

}  // namespace papilio::test
