#pragma once
// Marker roles: the user's marker map first, then marker names, then geometry (paper Section 3:
// the thorax is the slowest, smoothest marker; left/right by the side of the flight direction,
// +Z up). Guesses and doubts are reported as warnings on the capture.
#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/capture_io.hpp>

namespace papilio::io {

// Sets Marker::role on `capture`. Explicit names in `map` must exist (usage error naming the
// marker and the names present). Roles already set by the reader are kept unless the map overrides
// them. With `guess`, unnamed roles are guessed from names, then (three- or five-marker captures)
// from geometry; a warning "guessed roles: thorax=..., right_wing=..." lists the guesses. Where a
// right/left pair is assigned, a warning says so when they look swapped against the flight direction.
Status assign_roles(Capture& capture, const MarkerMap& map, bool guess);

// False for a marker with solved samples (a Motive rigid body, bone or their solved markers):
// its position is the capture software's, so it is never given a role by guessing (the marker
// map may still name it).
bool is_guessable(const Capture& capture, std::size_t marker);

// For an error when a stage needs roles the capture lacks: every marker (the first 12) with its
// role ("none", or "none, solved: never guessed"), then how to name them. E.g. "markers: 'a'
// (thorax), 'Unlabeled 1000' (none); name them with --thorax NAME --right-wing NAME --left-wing
// NAME (or --markers-map FILE.json)".
std::string describe_roles(const Capture& capture);

// The role a marker name suggests, case-insensitive ("thorax", "body", "T", "RW", "right",
// "LWD", "left_wing_ventral", "Subject:R" ...); Role::other when it suggests none.
Role role_from_marker_name(std::string_view name);

// Fraction of frames (with all three seen) where `wing` lies left of the flight direction of
// `thorax`: left = z x forward with +Z up, forward the thorax motion over ~20 frames. NaN when
// there are no usable frames.
double left_side_fraction(const Capture& capture, std::size_t thorax, std::size_t wing);

}  // namespace papilio::io
