#include "clean/spikes.hpp"

#include "clean/local_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <fmt/format.h>

#include <papilio/core/parallel.hpp>

namespace papilio::clean::detail {
namespace {

using Eigen::Vector3d;

constexpr int k_max_rounds = 12;
constexpr double k_one_sided_floor = 1.5;     // extrapolating fits need 1.5 x the floor
constexpr double k_step_tolerance_mm = 3.0;   // a run this close to one side's extrapolation is a step,
constexpr double k_step_ratio = 0.35;         // or this much closer to it than to the other side's
constexpr std::size_t k_side_points = 4;
constexpr std::size_t k_max_spike_frames = 3;  // a ghost lasts 1-3 frames; a longer run is something else

Thresholds thresholds(const CleanOptions& options) {
  return {options.spike_floor_mm, k_one_sided_floor, options.spike_threshold};
}

// Whether a sample is flagged after this round: flags stay while still over; a new flag goes only
// to the sample furthest over within +-k_half frames, so one spike cannot condemn its neighbours.
char next_flag(const Track& t, std::size_t f) {
  const std::vector<float>& z = t.excess;
  if (t.flagged[f]) return z[f] > 0;  // untestable now (neighbours flagged or gone): the benefit of the doubt
  if (z[f] <= 0) return 0;
  for (std::size_t g = f > std::size_t(k_half) ? f - k_half : 0; g < std::min(t.n_frames(), f + k_half + 1); ++g)
    if (!t.flagged[g] && z[g] > z[f]) return 0;
  return 1;
}

// One round; the arrays are brought up to date around the flags that changed. False when none did.
bool flag_round(Track& t, const Thresholds& th) {
  std::vector<std::pair<std::size_t, char>> changes;
  for (std::size_t f = 0; f < t.n_frames(); ++f) {
    if (!t.flagged[f] && t.excess[f] <= 0) continue;
    const char next = next_flag(t, f);
    if (next != t.flagged[f]) changes.push_back({f, next});
  }
  for (const auto& [f, flag] : changes) t.flagged[f] = flag;
  // Every fit that saw a changed sample: +-k_half frames, one more for the pair test.
  for (std::size_t i = 0; i < changes.size();) {
    std::size_t first = changes[i].first > std::size_t(k_half) + 1 ? changes[i].first - k_half - 1 : 0;
    std::size_t last = changes[i].first + k_half + 2;
    while (++i < changes.size() && changes[i].first <= last + k_half + 1) last = changes[i].first + k_half + 2;
    update(t, first, last, th);
  }
  return !changes.empty();
}

// Up to k_side_points unflagged samples within k_half + 1 frames beyond `edge` (step -1: before).
std::vector<std::size_t> side_samples(const Track& t, std::size_t edge, int step) {
  std::vector<std::size_t> out;
  for (int d = 1; d <= k_half + 1 && out.size() < k_side_points; ++d) {
    const auto f = std::ptrdiff_t(edge) + step * d;
    if (t.usable(f)) out.push_back(std::size_t(f));
  }
  return out;
}

// A quadratic (line, with fewer than four samples) through `frames`, evaluated at `at`.
Vector3d side_fit(const Track& t, const std::vector<std::size_t>& frames, std::size_t at) {
  const int degree = frames.size() >= 4 ? 2 : 1;
  Eigen::MatrixXd a(Eigen::Index(frames.size()), degree + 1);
  Eigen::MatrixXd b(Eigen::Index(frames.size()), 3);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double u = double(frames[i]) - double(at);
    for (int p = 0; p <= degree; ++p) a(Eigen::Index(i), p) = std::pow(u, p);
    b.row(Eigen::Index(i)) = t.x(frames[i]).transpose();
  }
  const Eigen::MatrixXd coef = a.colPivHouseholderQr().solve(b);
  return coef.row(0).transpose();
}

// A run is a step when one of its samples is close to one side's extrapolation: within 3 mm, or
// within 0.35 of its distance to the other side's (a spike is far from both).
bool is_step(const Track& t, std::size_t first, std::size_t last, const std::vector<std::size_t>& left,
             const std::vector<std::size_t>& right) {
  for (std::size_t g = first; g <= last; ++g) {
    if (!t.seen[g]) continue;
    const double a = (t.x(g) - side_fit(t, left, g)).norm(), b = (t.x(g) - side_fit(t, right, g)).norm();
    if (std::min(a, b) < std::max(k_step_tolerance_mm, k_step_ratio * std::max(a, b))) return true;
  }
  return false;
}

// A spike disagrees with the extrapolation from each side; a step in the data (the trajectory
// continues elsewhere) agrees with one of them. Runs seen from one side only stay flagged when
// `trust_one_sided`, else they are cleared (a short run between a gap and a swap is not a spike),
// and so are runs of 3 frames (a short stretch between two swaps is not a spike either; after
// the swaps are undone, the pass that trusts one-sided runs takes 3-frame ghosts).
// Returns whether a run was cleared only for being one-sided or 3 frames long (the second pass
// must look again).
bool clear_steps(Track& t, bool trust_one_sided) {
  bool deferred = false;
  for (std::size_t f = 0; f < t.n_frames();) {
    if (!t.flagged[f]) {
      ++f;
      continue;
    }
    std::size_t e = f;
    while (e + 1 < t.n_frames() && t.flagged[e + 1]) ++e;
    const auto left = side_samples(t, f, -1), right = side_samples(t, e, +1);
    if (e - f + 1 > (trust_one_sided ? k_max_spike_frames : k_max_spike_frames - 1)) {
      std::fill(t.flagged.begin() + std::ptrdiff_t(f), t.flagged.begin() + std::ptrdiff_t(e + 1), 0);
      deferred |= !trust_one_sided && e - f + 1 == k_max_spike_frames;
    } else if (left.size() < 2 || right.size() < 2) {
      if (!trust_one_sided) std::fill(t.flagged.begin() + std::ptrdiff_t(f), t.flagged.begin() + std::ptrdiff_t(e + 1), 0);
      deferred |= !trust_one_sided;
    } else if (is_step(t, f, e, left, right)) {
      std::fill(t.flagged.begin() + std::ptrdiff_t(f), t.flagged.begin() + std::ptrdiff_t(e + 1), 0);
    }
    f = e + 1;
  }
  return deferred;
}

Track test_marker(const Capture& capture, std::size_t marker, const CleanOptions& options, bool trust_one_sided,
                  char& deferred) {
  const Thresholds th = thresholds(options);
  Track t = load_track(capture, marker);
  update(t, 0, t.n_frames(), th);
  for (int round = 0; round < k_max_rounds && flag_round(t, th); ++round) {
  }
  deferred = clear_steps(t, trust_one_sided);
  // The evidence: each flagged sample against its unflagged neighbours.
  for (std::size_t f = 0; f < t.n_frames(); ++f)
    if (t.flagged[f]) update(t, f, f + 1, th);
  return t;
}

// Rejects the flagged samples of a marker, one change per run with its worst residual as evidence.
void record_rejections(Capture& capture, std::size_t marker, const std::vector<char>& flagged,
                       const std::vector<float>& residual_mm, const std::string& reason,
                       const std::string& evidence_prefix, CleanReport& report) {
  std::vector<std::size_t> frames;
  for (std::size_t f = 0; f < flagged.size(); ++f)
    if (flagged[f]) frames.push_back(f);
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t j = i + 1;
    while (j < frames.size() && frames[j] == frames[j - 1] + 1) ++j;
    double run_worst = 0.0;
    for (std::size_t k = i; k < j; ++k)
      if (std::isfinite(residual_mm[frames[k]])) run_worst = std::max(run_worst, double(residual_mm[frames[k]]));
    report.changes.push_back({capture.marker(marker).name, frames[i], frames[j - 1], CleanKind::rejected, reason,
                              fmt::format("{} {:.1f} mm", evidence_prefix, run_worst)});
    i = j;
  }
  for (std::size_t f : frames) reject_sample(capture, f, marker, reason);
}

}  // namespace

std::vector<std::size_t> reject_spikes(Capture& capture, const std::vector<std::size_t>& markers,
                                       const CleanOptions& options, bool trust_one_sided, CleanReport& report) {
  std::vector<Track> tracks(markers.size());
  std::vector<char> deferred(markers.size(), 0);
  parallel_for(markers.size(), 0, [&](std::size_t i) {
    tracks[i] = test_marker(capture, markers[i], options, trust_one_sided, deferred[i]);
  });
  for (std::size_t i = 0; i < markers.size(); ++i)
    record_rejections(capture, markers[i], tracks[i].flagged, tracks[i].residual_mm, "spike",
                      fmt::format("{}off the local fit of its neighbours (floor {:.1f} mm) by up to",
                                  trust_one_sided ? "seen from one side (a gap or an end on the other); " : "",
                                  options.spike_floor_mm),
                      report);
  std::vector<std::size_t> again;
  for (std::size_t i = 0; i < markers.size(); ++i)
    if (deferred[i]) again.push_back(markers[i]);
  return again;
}

void reject_far_samples(Capture& capture, const RoleSet& roles, const BodyFrame& body, const CleanOptions& options,
                        CleanReport& report) {
  if (!roles.thorax) return;
  for (std::size_t m : roles.labelled) {
    if (m == *roles.thorax) continue;
    std::vector<double> d;
    for (std::size_t f = 0; f < capture.n_frames(); f += stat_stride(capture.n_frames()))
      d.push_back(body.distance_mm(f, capture.position(f, m)));
    std::vector<double> copy = d;
    const double centre = median(copy);
    const double sigma = robust_sigma(d);
    if (!std::isfinite(centre)) continue;
    const double limit = std::max(options.distance_floor_mm, options.distance_threshold * sigma);
    std::vector<char> flagged(capture.n_frames(), 0);
    std::vector<float> off(capture.n_frames(), float(k_nan));
    for (std::size_t f = 0; f < capture.n_frames(); ++f) {
      const double distance = body.distance_mm(f, capture.position(f, m));
      if (std::isfinite(distance) && std::abs(distance - centre) > limit)
        flagged[f] = 1, off[f] = float(std::abs(distance - centre));
    }
    record_rejections(capture, m, flagged, off, "distance",
                      fmt::format("thorax distance (median {:.1f} mm, limit {:.1f} mm) off by up to", centre, limit),
                      report);
  }
}

}  // namespace papilio::clean::detail
