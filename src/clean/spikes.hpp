#pragma once
// Spikes (docs/clean.md, "Spikes"): samples that disagree with their neighbours beyond what the
// marker's own motion allows, and wing samples whose distance to the thorax is far outside its range.
#include <papilio/clean/clean.hpp>
#include <papilio/core/capture.hpp>

#include "clean/body_frame.hpp"
#include "clean/markers.hpp"

namespace papilio::clean::detail {

// The leave-one-out test: each sample against a least-squares fit through its present, unflagged
// neighbours within 5 frames (not itself): a quadratic when both sides have two or more, else a
// line through the nearest three; residual r. r is compared with the local robust scale of the
// residuals (median over ~190 frames, each residual divided by the fit's noise gain
// sqrt(1 + sum w^2)): over when r > spike_floor_mm (1.5x for one-sided fits) and
// r / gain > spike_threshold x scale. Each round keeps the flags still over and flags only the
// sample furthest over within 5 frames; flagged samples leave their neighbours' fits; rounds repeat
// until nothing changes (at most 12), so 2-3-frame spikes neither hide each other nor condemn their
// neighbours. Last, a flagged run longer than 3 frames is not a ghost and is left alone (a stretch
// between two swaps looks like one), and a flagged run whose samples agree (within 3 mm) with the extrapolation of the
// four samples on either side is a step in the data, not a spike, and is left alone; a run seen
// from one side only (a gap or the capture's end on the other) is rejected only when
// `trust_one_sided`. Markers tested: every labelled marker and every fragment.
void reject_spikes(Capture& capture, const RoleSet& roles, const CleanOptions& options, bool trust_one_sided,
                   CleanReport& report);

// Wings (not the thorax, not fragments): |wing - thorax| further than max(distance_floor_mm,
// distance_threshold x robust sigma) from the marker's median distance.
void reject_far_samples(Capture& capture, const RoleSet& roles, const BodyFrame& body, const CleanOptions& options,
                        CleanReport& report);

}  // namespace papilio::clean::detail
