#pragma once
// Fragments (docs/clean.md, "Fragments"): unlabelled trajectories joined into the gaps of the
// labelled markers.
#include <string>
#include <vector>

#include <papilio/clean/clean.hpp>
#include <papilio/core/capture.hpp>

#include "clean/body_frame.hpp"
#include "clean/markers.hpp"

namespace papilio::clean::detail {

// Each maximal run of a fragment's samples is a candidate for every labelled marker missing over
// all its frames. A candidate is scored (nats) by
//   the ends: where the marker is seen within 60 frames before (after) the run, its position
//     extrapolated with its velocity to the run's first (last) frame, against a tolerance of
//     3 mm + the marker's median |acceleration| x gap^2;
//   the body, every frame: a wing must be on its side of the sagittal plane (|lateral| / 3 mm
//     nats on the wrong side) and within its own range of thorax distances (1st-99th percentile;
//     beyond it, 0.5 (excess / 5 mm)^2); the thorax near the thorax path bridged across the run.
// A candidate is refused when an end disagrees by more than 4 tolerances or the body cost averages
// more than 3 nats a frame; runs shorter than 5 frames with no end to compare are refused. Runs
// are placed best first; a run whose second-best marker is within 5 nats of its best is left out
// as ambiguous. What is left out is named in a warning. Returns the fragments wholly placed.
std::vector<std::size_t> join_fragments(Capture& capture, const RoleSet& roles, const BodyFrame& body,
                                        CleanReport& report);

}  // namespace papilio::clean::detail
