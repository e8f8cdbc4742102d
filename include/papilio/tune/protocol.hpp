#pragma once
// Gap protocols for the fill benchmark (paper Section 5.1): which samples of a complete flight are
// wiped out before a fill method is asked to restore them. Every protocol is seeded.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::tune {

enum class Protocol : std::uint8_t {
  random30,    // left wing: gaps of 10..60 frames until ~30% of its frames are removed
  random60,    // the same to ~60%
  phase,       // left wing removed on the 30% of frames with the largest sum of wing elevations
  both_wings,  // both wings removed together in 10..30-frame stretches until ~30% are removed
  both_wings_long,  // the same with stretches of 10..60 frames (longer than a wingbeat)
};

std::string_view to_string(Protocol protocol);
std::optional<Protocol> protocol_from_string(std::string_view name);
// "random30, random60, phase, both-wings, both-wings-long" (for help and error messages).
std::string_view protocol_names();

struct GapOptions {
  Protocol protocol = Protocol::random30;
  std::uint64_t seed = 1;          // mt19937_64 seed; `phase` is deterministic and ignores it
  std::size_t margin_frames = 5;   // no sample is removed in the first or last margin_frames
  Status validate() const;
};

// Which samples the protocol removes: one flag per frame for each wing.
struct GapMask {
  std::vector<bool> left;
  std::vector<bool> right;
  std::size_t removed_left() const;
  std::size_t removed_right() const;
};

// A protocol's gap layout for a flight of `n_frames` frames. `phase` needs the wings' elevations
// (radians, one per frame, summed over both wings; NaN frames are never removed); the random
// protocols ignore them. Random gaps never overlap or touch (one measured frame at least between
// two gaps), so each gap's length is in the protocol's range; the last gap is clipped to what is
// still needed (never below the minimum), so the removed count lands in [target, target + 9].
// Fails (bad_data) when the flight is too short to hold one gap inside the margins.
Expected<GapMask> make_gaps(std::size_t n_frames, const std::vector<double>& elevation_sum_rad,
                            const GapOptions& options);

// Per frame, the sum over both wings of the elevation angle (radians) of thorax->wing above the
// horizontal plane (+Z up); the largest sums are the wings near the top of the stroke (small
// flapping angle beta). NaN where a marker is missing.
std::vector<double> wing_elevation_sum_rad(const Capture& capture, const WingSet& wings);

// The protocol applied: a copy of `truth` with the masked wing samples cleared (NaN, `missing`).
Capture apply_gaps(const Capture& truth, const WingSet& wings, const GapMask& mask);

}  // namespace papilio::tune
