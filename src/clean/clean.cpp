#include <papilio/clean/clean.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numeric>
#include <optional>

#include <fmt/format.h>

#include "clean/body_frame.hpp"
#include "clean/fragments.hpp"
#include "clean/markers.hpp"
#include "clean/spikes.hpp"
#include "clean/swaps.hpp"

namespace papilio::clean {
namespace {

Status check_positive(double value, const char* option) {
  if (!(std::isfinite(value) && value > 0))
    return usage_error(fmt::format("{} must be a finite number above 0, got {}", option, value));
  return {};
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The capture without the markers in `drop` (their clean entries go with them).
Capture without_markers(const Capture& capture, const std::vector<std::size_t>& drop) {
  std::vector<Marker> markers;
  std::vector<std::optional<std::size_t>> new_index(capture.n_markers());
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    if (std::find(drop.begin(), drop.end(), m) == drop.end()) {
      new_index[m] = markers.size();
      markers.push_back(capture.marker(m));
    }
  Capture out(capture.n_frames(), markers, capture.rate_hz());
  if (capture.has_quality()) out.enable_quality();
  for (std::size_t m = 0; m < capture.n_markers(); ++m) {
    if (!new_index[m]) continue;
    for (std::size_t f = 0; f < capture.n_frames(); ++f) {
      out.set_position(f, *new_index[m], capture.position(f, m), capture.fill(f, m), capture.error_mm(f, m));
      if (capture.has_quality()) out.set_quality(f, *new_index[m], capture.residual(f, m), capture.camera_mask(f, m));
    }
  }
  out.metadata = capture.metadata;
  out.warnings = capture.warnings;
  out.events = capture.events;
  out.clean = capture.clean.remap_markers(new_index);
  return out;
}

// Samples by the kind of their last change in this run.
void count_samples(CleanReport& report, const CleanRecord& record) {
  report.samples.fill(0);
  for (std::size_t m = 0; m < record.n_marker_slots(); ++m)
    for (const auto& [frame, entry] : record.marker_entries(m)) ++report.samples[std::size_t(entry.kind)];
  std::stable_sort(report.changes.begin(), report.changes.end(), [](const CleanChange& a, const CleanChange& b) {
    return a.marker != b.marker ? a.marker < b.marker : a.first_frame < b.first_frame;
  });
}

// `later` laid over `earlier`: an entry of both keeps the earlier raw coordinates (the input's).
CleanRecord merged(CleanRecord earlier, const CleanRecord& later) {
  for (std::size_t m = 0; m < later.n_marker_slots(); ++m)
    for (const auto& [frame, entry] : later.marker_entries(m))
      earlier.set(frame, m, entry.kind, later.detail(entry), entry.raw_mm);
  return earlier;
}

void record_options(Capture& capture, const CleanOptions& options) {
  capture.metadata["clean"] = "on";
  capture.metadata["clean.checks"] = fmt::format("{}{}{}", options.swaps ? "swaps " : "", options.spikes ? "spikes " : "",
                                                 options.fragments ? "fragments" : "");
  capture.metadata["clean.spike_floor_mm"] = fmt::format("{}", options.spike_floor_mm);
  capture.metadata["clean.spike_threshold"] = fmt::format("{}", options.spike_threshold);
}

}  // namespace

Status CleanOptions::validate() const {
  if (axis_step_frames == 0) return usage_error("--step-m must be at least 1 frame");
  PAPILIO_CHECK(check_positive(spike_floor_mm, "--spike-floor-mm"));
  PAPILIO_CHECK(check_positive(spike_threshold, "--spike-threshold"));
  PAPILIO_CHECK(check_positive(distance_floor_mm, "--distance-floor-mm"));
  PAPILIO_CHECK(check_positive(distance_threshold, "--distance-threshold"));
  if (!(std::isfinite(switch_cost) && switch_cost >= 0)) return usage_error("the swap decoder's switch cost must be >= 0");
  return {};
}

std::size_t CleanReport::samples_changed() const { return std::accumulate(samples.begin(), samples.end(), std::size_t(0)); }

bool is_fragment_name(std::string_view name) {
  const std::string s = lower(name);
  std::size_t digits = 0;
  while (digits < s.size() && std::isdigit(static_cast<unsigned char>(s[s.size() - 1 - digits]))) ++digits;
  if (digits == 0) return false;
  std::string stem = s.substr(0, s.size() - digits);
  while (!stem.empty() && (stem.back() == ' ' || stem.back() == '_' || stem.back() == '-' || stem.back() == ':' ||
                           stem.back() == '#'))
    stem.pop_back();
  for (std::string_view known : {"unlabeled", "unlabelled", "unidentified", "unnamed", "unknown", "new", "fragment",
                                 "traj", "trajectory", "*"})
    if (stem == known) return true;
  return false;
}

Expected<CleanReport> clean_capture(Capture& capture, const CleanOptions& options) {
  PAPILIO_CHECK(options.validate());
  CleanReport report;
  record_options(capture, options);
  if (capture.n_frames() < 3) {
    report.warnings.push_back(fmt::format("clean skipped: {} frames are too few to judge", capture.n_frames()));
    capture.warnings.insert(capture.warnings.end(), report.warnings.begin(), report.warnings.end());
    return report;
  }
  // This run's changes are counted on a fresh record, then laid over what an earlier clean left.
  CleanRecord earlier = std::move(capture.clean);
  capture.clean = {};
  detail::RoleSet roles = detail::find_roles(capture, options.fragment_names);
  const bool can_place_fragments = detail::screen_roles(capture, roles, report.warnings);
  // The body frame follows the thorax as each check leaves it.
  const auto body = [&] {
    return roles.thorax ? detail::BodyFrame(capture, *roles.thorax, options.axis_step_frames) : detail::BodyFrame{};
  };
  // Spikes seen from both sides first: the swap decoder then sees clean tracks (a swapped stretch
  // is a step to that test, never a spike). Runs seen from one side only wait until the swaps are
  // undone: a short run between a gap and a swap's edge would look like one.
  std::vector<std::size_t> tested = roles.labelled;
  tested.insert(tested.end(), roles.fragments.begin(), roles.fragments.end());
  std::vector<std::size_t> again;
  if (options.spikes) again = detail::reject_spikes(capture, tested, options, false, report);
  std::optional<detail::BodyFrame> frame;
  if (options.swaps) {
    detail::undo_thorax_swaps(capture, roles, options, report);
    frame = body();
    detail::undo_right_left_swaps(capture, roles, *frame, options, report);
    detail::undo_dorsal_ventral_swaps(capture, roles, *frame, options, report);
  }
  if (options.spikes) {
    // The second pass: markers with runs seen from one side, and markers the swaps changed.
    for (std::size_t m : tested)
      if (!capture.clean.marker_entries(m).empty() && std::find(again.begin(), again.end(), m) == again.end())
        again.push_back(m);
    const std::size_t before = report.changes.size();
    detail::reject_spikes(capture, again, options, true, report);
    const bool thorax_changed = std::any_of(report.changes.begin() + std::ptrdiff_t(before), report.changes.end(),
                                            [&](const CleanChange& c) { return roles.thorax && c.marker == capture.marker(*roles.thorax).name; });
    if (!frame || thorax_changed) frame = body();
    if (roles.thorax) detail::reject_far_samples(capture, roles, *frame, options, report);
  }
  std::vector<std::size_t> placed;
  if (options.fragments && !roles.fragments.empty() && can_place_fragments) {
    if (!roles.thorax)
      report.warnings.push_back("fragments not joined: no thorax marker to place them against");
    else
      placed = detail::join_fragments(capture, roles, frame ? *frame : body(), report);
  }
  count_samples(report, capture.clean);
  capture.clean = merged(std::move(earlier), capture.clean);
  for (std::size_t m : placed) report.dropped_markers.push_back(capture.marker(m).name);
  if (!placed.empty()) capture = without_markers(capture, placed);
  capture.warnings.insert(capture.warnings.end(), report.warnings.begin(), report.warnings.end());
  return report;
}

}  // namespace papilio::clean
