#pragma once
// Synthetic flights with injected faults for the clean stage's tests.
#include <papilio/clean/clean.hpp>
#include <papilio/synth/faults.hpp>
#include <papilio/synth/synth.hpp>

namespace papilio::test {

struct FaultyFlight {
  Capture truth;
  Capture clean;   // the observed capture before any fault
  Capture faulty;  // the same with the faults injected
  synth::FaultLog log;
};

// A synthetic flight (synth seed `seed`, `missing_fraction` of frames missing a marker, 0.3 mm
// noise, mild asymmetry, `duration_s` long) with the given faults (their seed = `seed`).
FaultyFlight faulty_flight(std::uint64_t seed, synth::FaultOptions faults, double missing_fraction = 0.5,
                           double duration_s = 1.0);

// True when the sample equals the same sample of `reference` (both seen, within 1e-9 mm).
bool same_sample(const Capture& a, const Capture& reference, std::size_t frame, std::size_t marker,
                 std::size_t reference_marker);

}  // namespace papilio::test
