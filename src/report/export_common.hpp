#pragma once
// Shared by the glTF and BVH writers. Private to src/report.
#include <papilio/report/animation_export.hpp>

namespace papilio::report::detail {

// The rig at the requested frame rate (resampled with anti-alias filtering when fps > 0).
Expected<Rig> rig_for_export(const Capture& capture, const AnimationOptions& options);

// Forewing mesh span: 1.25 x the median marker distance, so the marker lies on the wing.
inline double forewing_span_mm(const Rig& rig) { return 1.25 * rig.forewing_length_mm; }
// Body length: 0.55 x the median marker distance (Papilio polytes: ~25 mm body, ~45 mm forewing).
inline double body_length_mm(const Rig& rig) { return 0.55 * rig.forewing_length_mm; }

AnimationSummary summarize(const Rig& rig, std::size_t bytes);

}  // namespace papilio::report::detail
