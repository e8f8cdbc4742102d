#pragma once
// Five-marker wing setup (paper Section 3: one dorsal and one ventral marker at the same spot of
// each forewing, "so that they substitute for each other"): the two markers of a wing merge into
// the one wing trajectory the fill works on. docs/synth.md measures the two offset models.
#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::fill {

// How the constant dorsal-minus-ventral offset is modelled.
//   wing:  constant in a frame attached to the wing: u1 = thorax->wing, u2 = u1 x body axis
//          (body axis = thorax(i + m) - thorax(i), the chord of the paper's fill), u3 = u1 x u2.
//          It follows the wing's rotation during the stroke. Frames where that frame cannot be
//          built (no thorax near, wing along the body axis) use the world mean instead.
//   world: one constant world-frame vector, the mean over the frames with both markers seen
//          (ignores the wing's rotation; kept as the fallback and for comparison).
enum class OffsetFrame { wing, world };

struct MergeOptions {
  OffsetFrame offset_frame = OffsetFrame::wing;
  int axis_step_frames = 8;  // m of the body axis chord, frames (>= 1)

  // Fails (usage) naming the option.
  Status validate() const;
};

// Merges dorsal/ventral marker pairs (roles right_wing_dorsal + right_wing_ventral, left_...)
// into one wing marker each (role right_wing / left_wing, named after the pair's common name
// prefix, e.g. "RWD" + "RWV" -> "RW"; placed where the first of the pair was; other markers pass
// through unchanged). Per frame:
//   both seen     -> their mean                                   (FillMethod::dorsal_ventral)
//   dorsal only   -> dorsal - offset / 2                          (FillMethod::dorsal_only)
//   ventral only  -> ventral + offset / 2                         (FillMethod::ventral_only)
//   neither       -> NaN                                          (FillMethod::missing)
// where offset = dorsal - ventral, estimated from the frames with both seen. Shifted samples get
// as error_mm half the RMS scatter of the measured offsets around the model.
// The estimated offset is reported in metadata as "merge.<wing>.offset_mm" (length, mm),
// "merge.<wing>.offset_wing_frame_mm" (u1 u2 u3 components), "merge.<wing>.offset_world_mm",
// plus frame counts per case and "merge.offset_frame".
// A capture without dorsal/ventral roles comes back unchanged. A wing with only one of its pair
// passes through under the wing role, unshifted, with a warning; a pair never seen together is
// merged with a zero offset and a warning. Fails (bad_data) when a role appears twice or a wing
// has both a plain wing marker and dorsal/ventral markers.
Expected<Capture> merge_dorsal_ventral(const Capture& five, const MergeOptions& options = {});

}  // namespace papilio::fill
