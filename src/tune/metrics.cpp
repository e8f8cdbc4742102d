#include <papilio/tune/metrics.hpp>

#include <cmath>
#include <limits>

namespace papilio::tune {

double FlightScore::gap_error_mm() const {
  return gap_frames > 0 ? gap_error_sum_mm / double(gap_frames) : k_nan;
}

double FlightScore::eps_mm() const { return n_frames > 0 ? eps_sum_mm / double(n_frames) : k_nan; }

double FlightScore::q() const {
  const double eps = eps_mm();
  if (std::isnan(eps)) return k_nan;
  return eps > 0.0 ? 1.0 / eps : std::numeric_limits<double>::infinity();
}

FlightScore& FlightScore::operator+=(const FlightScore& other) {
  gap_error_sum_mm += other.gap_error_sum_mm;
  gap_frames += other.gap_frames;
  eps_sum_mm += other.eps_sum_mm;
  n_frames += other.n_frames;
  return *this;
}

double eps_frame_mm(const Capture& truth, const Capture& estimate, const WingSet& wings, std::size_t frame) {
  return (truth.position(frame, wings.left) - estimate.position(frame, wings.left)).norm() +
         (truth.position(frame, wings.right) - estimate.position(frame, wings.right)).norm();
}

FlightScore score_flight(const Capture& truth, const Capture& estimate, const WingSet& wings, const GapMask& mask) {
  FlightScore score;
  score.n_frames = truth.n_frames();
  for (std::size_t f = 0; f < truth.n_frames(); ++f) {
    score.eps_sum_mm += eps_frame_mm(truth, estimate, wings, f);
    if (f < mask.left.size() && mask.left[f]) {
      score.gap_error_sum_mm += (truth.position(f, wings.left) - estimate.position(f, wings.left)).norm();
      ++score.gap_frames;
    }
  }
  return score;
}

}  // namespace papilio::tune
