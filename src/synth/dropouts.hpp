#pragma once
// Marker dropouts of papilio::synth (private to src/synth): phase-locked windows of each
// wingbeat plus random short gaps, scaled by one factor chosen so that a requested fraction of
// frames misses at least one marker.
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace papilio::synth::detail {

// How one marker disappears. phase_cycles == nullptr: no phase-locked windows (the thorax).
struct DropoutChannel {
  const std::vector<double>* phase_cycles = nullptr;  // stroke phase per frame, cycles
  double center_cycles = 0;   // where in the stroke the marker is hidden (0 = top of stroke)
  double width_cycles = 0;    // nominal window width at scale 1
  double gap_rate_hz = 0;     // random short gaps per second of capture
  int gap_min_frames = 1, gap_max_frames = 1;  // nominal gap lengths at scale 1
};

// The random part of the dropouts, drawn once; masks at any scale are derived from it.
class DropoutPlan {
 public:
  DropoutPlan(std::vector<DropoutChannel> channels, std::size_t n_frames, double rate_hz, std::mt19937_64& rng);

  // missing[channel][frame] at window scale `scale` (>= 0; random gaps grow with min(scale, 1)).
  // Monotone: a larger scale never un-hides a sample. Frames 0 and N-1 stay visible when
  // keep_ends is set.
  std::vector<std::vector<std::uint8_t>> mask(double scale, bool keep_ends) const;

  // Fraction of frames with at least one marker hidden.
  static double any_missing_fraction(const std::vector<std::vector<std::uint8_t>>& mask);

  // The scale whose mask comes closest to `target_fraction` (bisection; 0 when target is 0).
  double calibrate(double target_fraction, bool keep_ends) const;

 private:
  struct Window { double center_cycles, width_factor; };
  struct Gap { std::size_t first; int length_frames; };
  struct ChannelDraws { std::vector<Window> windows; long first_beat = 0; std::vector<Gap> gaps; };

  void mark_windows(std::size_t c, double scale, std::vector<std::uint8_t>& out) const;
  void mark_gaps(std::size_t c, double scale, std::vector<std::uint8_t>& out) const;

  std::vector<DropoutChannel> m_channels;
  std::vector<ChannelDraws> m_draws;
  std::size_t m_n_frames;
};

}  // namespace papilio::synth::detail
