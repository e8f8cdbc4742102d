#pragma once
// Scores of a filled (and possibly smoothed) flight against its ground truth (paper Eq. 5-6).
#include <cstddef>

#include <papilio/core/capture.hpp>
#include <papilio/tune/protocol.hpp>

namespace papilio::tune {

// Sums over one flight, so flights pool frame-weighted by adding them.
struct FlightScore {
  double gap_error_sum_mm = 0.0;  // sum over removed left-wing frames of |r_l - r_l_hat|
  std::size_t gap_frames = 0;     // number of removed left-wing frames
  double eps_sum_mm = 0.0;        // sum over all frames of eps_i (Eq. 5)
  std::size_t n_frames = 0;

  // Mean left-wing error over the removed frames (mm); NaN when nothing was removed.
  double gap_error_mm() const;
  // Mean eps over all frames (mm), the denominator of Eq. 6; NaN for an empty flight.
  double eps_mm() const;
  // q = 1 / mean eps (Eq. 6, 1/mm); +inf for a perfect estimate, NaN for an empty flight.
  double q() const;
  FlightScore& operator+=(const FlightScore& other);
};

// Eq. 5 for one frame: sum over both wings of |r - r_hat| (mm). A missing (NaN) estimate yields NaN.
double eps_frame_mm(const Capture& truth, const Capture& estimate, const WingSet& wings, std::size_t frame);

// Scores `estimate` against `truth` (same frames and markers). Removed frames are those of
// mask.left. NaN estimates propagate into the sums (a method that leaves a gap scores NaN).
FlightScore score_flight(const Capture& truth, const Capture& estimate, const WingSet& wings, const GapMask& mask);

}  // namespace papilio::tune
