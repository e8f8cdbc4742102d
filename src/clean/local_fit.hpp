#pragma once
// The spike test's arithmetic (spikes.cpp): one marker's samples, each predicted from its present,
// unflagged neighbours within k_half frames by a least-squares fit whose weights depend only on
// which neighbours are there (1024 patterns, computed once), the robust local scale of the
// residuals, and how far past its threshold each sample is. Every array can be brought up to date
// over a range of frames, so a round of the test costs what changed, not the capture's length.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <papilio/core/capture.hpp>

namespace papilio::clean::detail {

inline constexpr int k_half = 5;                  // neighbours on each side in a fit
inline constexpr std::size_t k_scale_block = 64;  // frames per block of the local scale

// One marker's test state. The positions stay in the capture (read through its series); the
// per-frame arrays are floats and bytes (a 1M-frame marker costs ~22 MB, not ~70).
struct Track {
  std::array<const double*, 3> series{};  // x, y, z of the marker, mm
  std::size_t size = 0;
  std::vector<char> seen;     // x finite
  std::vector<char> flagged;  // taken out of its neighbours' fits
  // Leave-one-out: residual |x - fit| (NaN where not testable), the fit's noise gain
  // sqrt(1 + sum w^2), and whether the fit saw one side only (a gap or an end on the other).
  std::vector<float> residual_mm, gain;
  std::vector<char> one_sided;
  // The pair test of f and f + 1, each fitted without the other (a 2-frame ghost props itself up
  // in the one-sample fits): the smaller residual of the two, its gain, one-sidedness. Computed
  // only where either sample's own residual passes half the floor (NaN elsewhere).
  std::vector<float> pair_mm, pair_gain;
  std::vector<char> pair_one_sided;
  // Per block: the median of residual / gain over its unflagged samples, and the local scale (the
  // median of its own and its two neighbours'; 0 when none is known); per frame: how far past its
  // threshold (residual / gain / local scale; 0 when not past).
  std::vector<double> block_scale, block_local_scale;
  std::vector<float> excess;

  std::size_t n_frames() const { return size; }
  Eigen::Vector3d x(std::size_t f) const { return {series[0][f], series[1][f], series[2][f]}; }
  bool usable(std::ptrdiff_t f) const {
    return f >= 0 && std::size_t(f) < size && seen[std::size_t(f)] && !flagged[std::size_t(f)];
  }
};

// The track of one marker; it reads the capture's series, which must outlive it unchanged.
Track load_track(const Capture& capture, std::size_t marker);

struct Thresholds {
  double floor_mm = 4.0;       // residuals below this never count
  double one_sided_floor = 1.5;  // x floor for one-sided fits
  double scales = 5.0;         // residual / gain must pass this many local scales
};

// Residuals (and pair residuals) of frames [first, last), block scales of the blocks they touch,
// and the excess of the frames those blocks' local scales reach. `pair_prefilter_mm`: the pair
// test runs where either sample's own residual passes it.
void update(Track& t, std::size_t first, std::size_t last, const Thresholds& thresholds);

// The local scale at frame f.
inline double local_scale(const Track& t, std::size_t frame) { return t.block_local_scale[frame / k_scale_block]; }

}  // namespace papilio::clean::detail
