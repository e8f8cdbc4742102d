#pragma once
// Per-wingbeat segmentation of the flapping angle (beyond the paper; docs/kinematics.md).
#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <papilio/analyze/kinematics.hpp>

namespace papilio::analyze {

// One wingbeat: from a minimum of beta (wings together above the body, start of the downstroke)
// to the next. Times are sub-frame (parabolic interpolation of the extrema), in s from frame 0.
struct Wingbeat {
  double start_s = 0.0;
  double end_s = 0.0;
  double period_s = 0.0;               // end_s - start_s
  double frequency_hz = 0.0;           // 1 / period_s
  double amplitude_deg = 0.0;          // beta maximum - mean of the two bounding minima
  double downstroke_fraction = 0.0;    // (time of the beta maximum - start_s) / period_s
  double right_amplitude_deg = 0.0;    // max - min of the right wing's elevation in the beat
  double left_amplitude_deg = 0.0;     // the same for the left wing
  double stroke_plane_angle_deg = 0.0; // see stroke_plane_angle_deg()
  double speed_m_s = 0.0;              // mean thorax speed over the beat
  double undulation_amplitude_mm = 0.0;  // half the peak-to-trough of the undulation in the beat
};

// Segments beta over frames [first, first + count), which must be free of NaN in beta, wing
// elevations, speed and `undulation_mm` (N values: the vertical oscillation to measure per beat).
// `frequency_hz` (the refined flapping frequency) sets the search window for the minima
// (+-0.3 period, which must lie inside the run). Returns the complete wingbeats only (none when
// fewer than two minima are found).
std::vector<Wingbeat> segment_wingbeats(const Kinematics& kinematics, std::size_t first,
                                        std::size_t count, double frequency_hz,
                                        std::span<const double> undulation_mm);

// Stroke plane angle of one downstroke, in degrees: d is the mean over both wings of the wing
// vector (wing - thorax) at the bottom of the stroke minus at its top, h the horizontal direction
// of travel; the angle is atan2(-d.z, d.h): 90 for a purely vertical downstroke, below 90 when
// the wings travel forward on the way down, above 90 when they travel backward (Ellington's
// stroke-plane angle measured from the horizontal, in the sagittal plane).
double stroke_plane_angle_deg(const Eigen::Vector3d& downstroke_chord_mm,
                              const Eigen::Vector3d& heading);

// Mean, sample standard deviation (n - 1; NaN for n < 2) and count of a set of values.
struct Spread {
  double mean = 0.0;
  double sd = 0.0;
  std::size_t n = 0;
};
Spread spread_of(const std::vector<double>& values);

// Spread over wingbeats of every per-wingbeat field, keyed by its name (period_s, frequency_hz,
// amplitude_deg, downstroke_fraction, right_amplitude_deg, left_amplitude_deg,
// stroke_plane_angle_deg, speed_m_s, undulation_amplitude_mm).
std::map<std::string, Spread> wingbeat_spread(const std::vector<Wingbeat>& beats);

}  // namespace papilio::analyze
