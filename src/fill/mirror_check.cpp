#include <papilio/fill/mirror_check.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/core.h>
#include <fmt/ranges.h>

namespace papilio::fill {
namespace {

// Difference of the distances from `point` to the two wing markers (mm).
double distance_gap_mm(const Eigen::Vector3d& point, const Eigen::Vector3d& right, const Eigen::Vector3d& left) {
  return std::abs((left - point).norm() - (right - point).norm());
}

MirrorRange frame_verdict(const Capture& c, const WingSet& w, std::size_t f, const MirrorOptions& options) {
  MirrorRange v{f, 1, true, false, {}};
  if (c.is_missing(f, w.thorax) || c.is_missing(f, w.right) || c.is_missing(f, w.left)) {
    v.has_markers = false;
    return v;
  }
  const Eigen::Vector3d right = c.position(f, w.right);
  const Eigen::Vector3d left = c.position(f, w.left);
  v.is_mirrored = distance_gap_mm(c.position(f, w.thorax), right, left) <= options.tolerance_mm;
  if (!v.is_mirrored) return v;
  for (int m = 1; m <= options.max_step_m; ++m) {
    const std::size_t ahead = f + std::size_t(m);
    if (ahead >= c.n_frames() || c.is_missing(ahead, w.thorax)) break;
    if (distance_gap_mm(c.position(ahead, w.thorax), right, left) <= options.tolerance_mm) v.steps_m.push_back(m);
  }
  return v;
}

bool same_verdict(const MirrorRange& a, const MirrorRange& b) {
  return a.has_markers == b.has_markers && a.is_mirrored == b.is_mirrored && a.steps_m == b.steps_m;
}

int dominant_step(const std::vector<MirrorRange>& ranges) {
  std::map<int, std::size_t> votes;
  for (const auto& r : ranges)
    for (int m : r.steps_m) votes[m] += r.n_frames;
  int best = 0;
  std::size_t best_votes = 0;
  for (const auto& [m, n] : votes)
    if (n > best_votes) best = m, best_votes = n;
  return best;
}

}  // namespace

Status MirrorOptions::validate() const {
  if (!(tolerance_mm >= 0.0) || !std::isfinite(tolerance_mm))
    return usage_error(fmt::format("mirror tolerance must be a finite number >= 0 mm, got {}", tolerance_mm));
  if (max_step_m < 1 || max_step_m > 1000)
    return usage_error(fmt::format("mirror step range must be 1..1000 frames, got {}", max_step_m));
  if (!(mirrored_fraction >= 0.0 && mirrored_fraction <= 1.0))
    return usage_error(fmt::format("mirrored fraction must be in 0..1, got {}", mirrored_fraction));
  return {};
}

double MirrorReport::mirrored_share() const {
  return checked_frames > 0 ? double(mirrored_frames) / double(checked_frames) : 0.0;
}

Expected<MirrorReport> check_mirror(const Capture& capture, const MirrorOptions& options) {
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const WingSet wings, require_wing_set(capture));
  MirrorReport report;
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    MirrorRange v = frame_verdict(capture, wings, f, options);
    report.checked_frames += v.has_markers ? 1 : 0;
    report.mirrored_frames += v.is_mirrored ? 1 : 0;
    if (!report.ranges.empty() && same_verdict(report.ranges.back(), v))
      ++report.ranges.back().n_frames;
    else
      report.ranges.push_back(std::move(v));
  }
  report.is_mirrored = report.mirrored_frames > 0 &&
                       double(report.mirrored_frames) >= options.mirrored_fraction * double(report.checked_frames);
  report.dominant_step_m = dominant_step(report.ranges);
  return report;
}

std::string describe(const MirrorReport& report) {
  std::string out;
  for (const auto& r : report.ranges) {
    out += fmt::format("frames {}-{}: ", r.first_frame, r.first_frame + r.n_frames - 1);
    if (!r.has_markers)
      out += "markers missing";
    else if (!r.is_mirrored)
      out += "not mirrored";
    else if (r.steps_m.empty())
      out += "mirror (no step m matches)";
    else
      out += fmt::format("mirror (m = {})", fmt::join(r.steps_m, ", "));
    out += '\n';
  }
  return out;
}

nlohmann::json mirror_to_json(const MirrorReport& report) {
  nlohmann::json ranges = nlohmann::json::array();
  for (const auto& r : report.ranges)
    ranges.push_back({{"first_frame", r.first_frame}, {"last_frame", r.first_frame + r.n_frames - 1},
                      {"has_markers", r.has_markers}, {"mirrored", r.is_mirrored}, {"steps_m", r.steps_m}});
  return {{"mirrored", report.is_mirrored}, {"mirrored_share", report.mirrored_share()},
          {"step_m", report.dominant_step_m}, {"checked_frames", report.checked_frames},
          {"mirrored_frames", report.mirrored_frames}, {"ranges", std::move(ranges)}};
}

}  // namespace papilio::fill
