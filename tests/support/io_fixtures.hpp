#pragma once
// Small captures for the io tests: a straight flight with flapping wings, and comparisons.
#include <cstddef>
#include <string>

#include <papilio/core/capture.hpp>

namespace papilio::test {

// A 3-marker capture (thorax, right_wing, left_wing, named "T", "RW", "LW") flying along +X at
// 1 m/s with +Z up, wings flapping at 10 Hz ~40 mm from the thorax; right wing on -Y (z x f = +Y
// is left). Values have many digits, so text round trips are really tested.
Capture flapping_capture(std::size_t n_frames = 50, double rate_hz = 500.0);

// The same with the right and left wing markers each doubled into dorsal (+1.5 mm z) and ventral
// (-1.5 mm z): markers "T", "RD", "RV", "LD", "LV" (roles other; names decide).
Capture five_marker_capture(std::size_t n_frames = 50, double rate_hz = 500.0);

// Max |a - b| over all samples (NaN where exactly one side is NaN); checks names, sizes equal.
double max_abs_difference(const Capture& a, const Capture& b);
// Same missing pattern and same fill record everywhere.
bool same_missing_and_fill(const Capture& a, const Capture& b);

}  // namespace papilio::test
