#pragma once
// Options of the gap fill, shared by `papilio process`, bench-fill and the tuner (which searches
// step_m). One struct: the CLI fills it, validate() checks it, process() records it in metadata.
#include <cstddef>
#include <string>

#include <papilio/core/expected.hpp>

namespace papilio::fill {

struct FillOptions {
  std::string method = "papilio"; // a name from fill_methods() (CLI --method); "paper" = Section 4
  std::size_t step_m = 8;         // m of Section 4.1: body axis r_t(i+m) - r_t(i), >= 1 (CLI --step-m)
  double plane_height_mm = 10.0;  // h of Eq. 1: r_o = r_t + h * up, > 0
  std::size_t max_gap_frames = 0;  // gaps longer than this stay missing, 0 = fill all (CLI --max-gap-frames)
  bool extrapolate = false;       // fill before the first / after the last measured frame (CLI --extrapolate)
  bool hankel = true;             // method papilio: blend in the periodic low-rank predictor
                                  // (hankel_predictor.hpp), most of the fill's time on a short
                                  // capture: 0.94 of 1.0 s on 400 frames (CLI --no-hankel clears it)
  // Fails (usage) naming the CLI option: unknown method (listing the known ones), m = 0, h <= 0.
  Status validate() const;
};

}  // namespace papilio::fill
