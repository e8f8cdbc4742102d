#pragma once
// Label swaps (docs/clean.md, "Swaps"): right<->left forewing, dorsal<->ventral within a wing, and
// thorax<->wing, each decided over the whole capture by the permutation Viterbi.
#include <papilio/clean/clean.hpp>
#include <papilio/core/capture.hpp>

#include "clean/body_frame.hpp"
#include "clean/markers.hpp"

namespace papilio::clean::detail {

// Right/left pairs: the side of the sagittal plane (a wing on its own side costs ~0, on the other
// side |lateral| / 3 mm nats), the wing-thorax distance against each wing's robust range, and
// continuity. Needs the thorax; without it the check is skipped with a warning.
void undo_right_left_swaps(Capture& capture, const RoleSet& roles, const BodyFrame& body, const CleanOptions& options,
                           CleanReport& report);

// Dorsal/ventral pairs: the dorsal-minus-ventral offset in the wing's frame (u1 = thorax->wing,
// u2 = u1 x body axis, u3 = u1 x u2) against its median; a swap flips its sign.
void undo_dorsal_ventral_swaps(Capture& capture, const RoleSet& roles, const BodyFrame& body,
                               const CleanOptions& options, CleanReport& report);

// Thorax<->wing: only around frames where the thorax jumps by more than a wing could hide in
// (the check is free on a clean capture); the thorax must be the marker whose distances to the two
// others match the wings' robust distance, and continuity decides the rest.
void undo_thorax_swaps(Capture& capture, const RoleSet& roles, const CleanOptions& options, CleanReport& report);

}  // namespace papilio::clean::detail
