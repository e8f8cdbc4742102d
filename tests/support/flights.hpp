#pragma once
// Test flights for the analyze stage: a synthetic butterfly with known kinematics, and the public
// dataset's flightNN.txt files read through the io stage.
#include <filesystem>

#include <papilio/core/capture.hpp>

namespace papilio::test {

// A straight, level flight along `heading_deg` (in the horizontal plane) with a sinusoidal
// vertical undulation and flapping wings. Each wing's elevation is
//   e(s) = mean + A cos(pi s / d)              for the cycle fraction s in [0, d] (downstroke)
//   e(s) = mean - A cos(pi (s - d) / (1 - d))  for s in [d, 1] (upstroke)
// with d = downstroke_fraction, so beta = 180 - e_R - e_L has peak-to-trough 2 (A_R + A_L).
// The wing moves in the plane spanned by the lateral axis and q = -cos(g) h + sin(g) z, where g is
// the stroke plane angle (90 = vertical strokes).
struct SyntheticFlight {
  std::size_t n_frames = 240;
  double rate_hz = 500.0;
  double heading_deg = 30.0;
  double speed_m_s = 1.2;
  double climb_m_s = 0.0;              // constant vertical speed (removed by the trend)
  double flapping_hz = 10.0;
  double mean_elevation_deg = 10.0;
  double right_amplitude_deg = 70.0;   // A_R (half peak-to-trough of e_R)
  double left_amplitude_deg = 70.0;    // A_L
  double left_phase_lag_deg = 0.0;     // left wing's cycle lags the right one by this much
  double left_elevation_offset_deg = 0.0;  // left mean elevation = mean + offset
  double roll_deg = 0.0;               // both wings rotated about the heading by this angle
  double downstroke_fraction = 0.5;
  double stroke_plane_deg = 90.0;
  double wing_length_mm = 40.0;
  double undulation_mm = 3.0;          // amplitude of the vertical sine
  double undulation_hz = 10.0;
  double undulation_phase_deg = 0.0;

  Capture build() const;
};

// Reads a capture with io::read_capture (txt: 500 Hz); throws with the reader's message on failure.
Capture load_flight_txt(const std::filesystem::path& path);

// The shared dataset's flightNN.txt.
std::filesystem::path flight_path(int number);

}  // namespace papilio::test
