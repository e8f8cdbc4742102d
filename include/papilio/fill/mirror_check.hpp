#pragma once
// Is the left wing an exact mirror image of the right? The released butterfly flights were gap-filled
// with the paper's symmetric fill (Eq. 1-4), which reflects the right wing through a plane that
// contains the thorax r_t(i) and the body axis r_t(i+m) - r_t(i) (rolled by phi about that axis).
// Such a frame has both wing markers at equal distance from r_t(i) and from r_t(i+m); a genuinely
// measured pair practically never does. A symmetric fill method looks perfect on mirrored frames, so
// benchmarks report mirrored and non-mirrored flights separately.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::fill {

struct MirrorOptions {
  double tolerance_mm = 1e-6;      // equal distances to within this (the release holds to ~1e-13 mm)
  int max_step_m = 30;             // steps m tested: 1..max_step_m (forward, r_t(i+m))
  double mirrored_fraction = 0.5;  // a flight is "mirrored" when at least this share of frames is
  Status validate() const;
};

// A run of consecutive frames with the same verdict.
struct MirrorRange {
  std::size_t first_frame = 0;
  std::size_t n_frames = 0;
  bool has_markers = true;      // false: thorax or a wing missing (not checked)
  bool is_mirrored = false;     // |r_l - r_t(i)| == |r_r - r_t(i)| to tolerance
  std::vector<int> steps_m;     // the m for which r_t(i+m) is equidistant too; empty = none found
};

struct MirrorReport {
  std::vector<MirrorRange> ranges;
  std::size_t checked_frames = 0;   // frames with thorax and both wings present
  std::size_t mirrored_frames = 0;
  bool is_mirrored = false;         // mirrored_frames >= mirrored_fraction * checked_frames (and > 0)
  int dominant_step_m = 0;          // the m matching most mirrored frames; 0 when none matches

  double mirrored_share() const;
};

// Per-frame verdicts grouped into ranges. Frames where any of the three markers is missing form
// ranges with has_markers false and are not counted as checked. Fails (bad_data) when the capture lacks a
// thorax or wing role, (usage) on invalid options.
Expected<MirrorReport> check_mirror(const Capture& capture, const MirrorOptions& options = {});

// One line per range, e.g. "frames 0-131: mirror (m = 8)".
std::string describe(const MirrorReport& report);

// {"mirrored", "mirrored_share", "step_m", "checked_frames", "mirrored_frames", "ranges": [{"first_frame",
// "last_frame", "has_markers", "mirrored", "steps_m"}]} (step_m 0 = none).
nlohmann::json mirror_to_json(const MirrorReport& report);

}  // namespace papilio::fill
