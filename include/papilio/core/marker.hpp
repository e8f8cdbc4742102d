#pragma once
// Marker roles and the per-sample fill record.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace papilio {

// What a marker is on the insect. The fill works on three trajectories: thorax, right and left
// forewing; dorsal/ventral markers of one wing merge into that wing's trajectory first.
enum class Role : std::uint8_t {
  other,  // not used by the fill (extra markers are carried through unchanged)
  thorax,
  right_wing,
  left_wing,
  right_wing_dorsal,
  right_wing_ventral,
  left_wing_dorsal,
  left_wing_ventral,
};

std::string_view to_string(Role role);
std::optional<Role> role_from_string(std::string_view name);

// How one sample (one marker in one frame) came to have its value. Carried through every stage
// and written by every writer (the .fill.tsv sidecar, a CSV column, the C3D PAPILIO group).
enum class FillMethod : std::uint8_t {
  measured = 0,        // as captured
  missing = 1,         // still missing (NaN)
  spline = 2,          // cubic spline across the gap (paper Section 4.1, thorax / both wings)
  symmetry = 3,        // mirrored from the other wing, paper Eq. 1-4
  extrapolated = 4,    // beyond the first/last measured frame, only with --extrapolate
  dorsal_ventral = 5,  // mean of the dorsal and ventral markers of one wing (both seen)
  dorsal_only = 6,     // dorsal marker shifted by the estimated dorsal-ventral offset
  ventral_only = 7,    // ventral marker shifted by the estimated dorsal-ventral offset
  xgboost = 8,         // gradient-boosted trees (baseline)
  model = 9,           // papilio's own fill (see docs/algorithms.md)
  solved = 10,         // computed by the capture software from other markers, not seen itself
                       // (OptiTrack Motive Rigid Body / Bone positions and their solved markers)
};
inline constexpr int k_fill_method_count = 11;

std::string_view to_string(FillMethod method);
std::optional<FillMethod> fill_method_from_string(std::string_view name);

// True for samples that come from the capture itself (a merged dorsal/ventral pair and a position
// the capture software solved count: no fill made them).
constexpr bool is_measured(FillMethod m) {
  return m == FillMethod::measured || m == FillMethod::dorsal_ventral ||
         m == FillMethod::dorsal_only || m == FillMethod::ventral_only || m == FillMethod::solved;
}

struct Marker {
  std::string name;
  Role role = Role::other;
};

}  // namespace papilio
