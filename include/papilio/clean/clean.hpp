#pragma once
// The clean stage: repairs what an optical tracker gets wrong on a flapping insect before the fill
// sees it (docs/clean.md):
//   swaps      right<->left forewing labels (and dorsal<->ventral within a wing, thorax<->wing),
//              decided over the whole capture at once by a permutation Viterbi on the side of the
//              body's sagittal plane, the wing-thorax distance and the continuity of position and
//              velocity;
//   spikes     samples that disagree with a leave-one-out local fit of their neighbours beyond a
//              local robust scale (with a floor in mm) and with the extrapolation from each side,
//              or whose wing-thorax distance is far outside its robust range; they become gaps;
//   fragments  unlabelled trajectories (vendor names such as "Unlabeled 1003", "*12", or listed by
//              the user) joined into the labelled markers' gaps where position and velocity agree
//              at the ends and the body frame agrees throughout.
// Every change is recorded per sample in Capture::clean (with the input's coordinates) and listed
// in the CleanReport.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::clean {

struct CleanOptions {
  bool swaps = true;      // CLI --no-swaps clears it
  bool spikes = true;     // CLI --no-spikes
  bool fragments = true;  // CLI --no-fragments
  // Markers to treat as fragments besides those whose names follow a vendor's unlabelled pattern.
  std::vector<std::string> fragment_names;  // CLI --fragments NAME...
  std::size_t axis_step_frames = 8;  // m of the body axis r_t(i + m) - r_t(i) for the sagittal plane, >= 1
  double spike_floor_mm = 4.0;       // a sample this close to its local fit is never a spike (1.5x for
                                     // fits from one side only), > 0
  double spike_threshold = 5.0;      // in local robust scales (median residual over the fit's gain), > 0
  double distance_floor_mm = 15.0;   // wing-thorax distances within this of the median are never rejected, > 0
  double distance_threshold = 8.0;   // in robust scales of the wing-thorax distance, > 0
  double switch_cost = 6.0;          // swap decoder: cost of a label change between frames (nats), >= 0
  // Fails (usage) naming the CLI option at fault.
  Status validate() const;
};

// One stretch of one marker the stage changed.
struct CleanChange {
  std::string marker;  // the marker whose samples changed
  std::size_t first_frame = 0;
  std::size_t last_frame = 0;  // inclusive
  CleanKind kind = CleanKind::none;
  std::string detail;    // relabelled: the marker the samples came from; rejected: the reason
                         // ("spike", "distance"); fragment: the fragment's name; moved: the target
  std::string evidence;  // what decided it, with numbers ("lateral offset -21.4 mm over 38 frames ...")
};

struct CleanReport {
  std::vector<CleanChange> changes;   // by marker, then frame
  std::vector<std::string> warnings;  // unplaced fragments, checks that could not run (naming why)
  std::array<std::size_t, k_clean_kind_count> samples{};  // changed samples by CleanKind
  std::vector<std::string> dropped_markers;  // fragments wholly joined into labelled markers
  std::size_t samples_changed() const;
};

// Cleans `capture` in place. Roles must be assigned (io::read_capture does it); a check whose
// markers are absent (no thorax, one wing) is skipped with a warning, never an error. Measured
// samples are only moved between markers (swaps, fragments) or made missing (rejected); nothing
// is invented. A fragment wholly joined is removed from the markers; one partly joined keeps its
// other samples. Records what it did in capture.metadata ("clean" = "on", and the options) and
// appends its warnings to capture.warnings. Fails: usage (options), never on the data.
Expected<CleanReport> clean_capture(Capture& capture, const CleanOptions& options = {});

// True when a marker name follows a vendor's pattern for unlabelled trajectories: Motive
// "Unlabeled 1003", QTM "Unidentified 12" / "New 0004", Vicon "*12", and the like
// (case-insensitive, a number at the end).
bool is_fragment_name(std::string_view name);

// {"samples_changed", "samples": {"relabelled": n, ...}, "changes": [{"marker", "first_frame",
// "last_frame", "kind", "detail", "evidence"}], "dropped_markers": [...], "warnings": [...],
// "options": {...}} -- what `papilio clean --report` writes.
nlohmann::json report_json(const CleanReport& report, const CleanOptions& options);

// A few lines for the terminal: counts per kind and marker, then one line per change (at most
// `max_changes`, then "... and N more").
std::string format_report(const CleanReport& report, std::size_t max_changes = 20);

}  // namespace papilio::clean
