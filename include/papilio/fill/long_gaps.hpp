#pragma once
// The long-gap policy of every fill (issue 7): gaps longer than FillOptions::max_gap_frames stay
// missing; every filled gap longer than one wingbeat is flagged in the fill notes.
#include <cstddef>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/fill/registry.hpp>

namespace papilio::fill {

// A run of missing samples of one marker, frames [first, last].
struct GapRun {
  std::size_t marker = 0;
  std::size_t first = 0;
  std::size_t last = 0;
  std::size_t length() const { return last - first + 1; }
};

// Every maximal run of missing samples of every marker (ends included), by marker then frame.
std::vector<GapRun> missing_runs(const Capture& capture);

// One wingbeat in frames: rate / flap frequency, the frequency from the wing's autocorrelation
// (flap_period_frames), else 10 Hz. 0 when the rate is unknown.
double wingbeat_frames(const Capture& capture);

// After a fill: clears (missing) every sample of the `gaps` (runs of the capture before the fill)
// longer than `max_gap_frames` (0 = none), noting each; notes every other filled run longer than
// `wingbeat` frames (0 = no flag). Samples that were measured are never touched.
void apply_long_gap_policy(Capture& filled, const std::vector<GapRun>& gaps, std::size_t max_gap_frames,
                           double wingbeat, FillReport& report);

}  // namespace papilio::fill
