#include "clean/fragments.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

namespace papilio::clean::detail {
namespace {

using Eigen::Vector3d;

constexpr std::size_t k_max_end_gap = 60;
constexpr double k_end_floor_mm = 3.0;
constexpr double k_max_end_z = 4.0;
constexpr double k_max_body_cost = 3.0;
constexpr double k_ambiguity_nats = 5.0;
constexpr std::size_t k_min_run_without_ends = 5;
constexpr double k_side_scale_mm = 3.0;
constexpr double k_distance_margin_mm = 5.0;

struct Target {
  std::size_t marker = 0;
  double side = 0.0;  // +1 right, -1 left, 0 thorax
  bool is_thorax = false;
  double accel_mm = 1.0;
  double distance_low_mm = k_nan, distance_high_mm = k_nan;  // the marker's 1st and 99th percentiles
};

struct FragmentRun {
  std::size_t marker = 0, first = 0, last = 0;  // inclusive
};

struct Candidate {
  std::size_t run = 0, target = 0;
  double cost = 0.0;
  std::string evidence;
};

double side_of(Role role) {
  switch (role) {
    case Role::right_wing: case Role::right_wing_dorsal: case Role::right_wing_ventral: return 1.0;
    case Role::left_wing: case Role::left_wing_dorsal: case Role::left_wing_ventral: return -1.0;
    default: return 0.0;
  }
}

std::vector<Target> make_targets(const Capture& capture, const RoleSet& roles, const BodyFrame& body) {
  std::vector<Target> targets;
  for (std::size_t m : roles.labelled) {
    Target t{m, side_of(capture.marker(m).role), roles.thorax && *roles.thorax == m};
    t.accel_mm = motion_scale(capture, m, 0.2).accel_mm;
    std::vector<double> d;
    for (std::size_t f = 0; f < capture.n_frames(); ++f) {
      const double distance = body.distance_mm(f, capture.position(f, m));
      if (std::isfinite(distance)) d.push_back(distance);
    }
    std::sort(d.begin(), d.end());
    if (!d.empty()) {
      t.distance_low_mm = d[d.size() / 100];
      t.distance_high_mm = d[d.size() - 1 - d.size() / 100];
    }
    targets.push_back(t);
  }
  return targets;
}

std::vector<FragmentRun> fragment_runs(const Capture& capture, const std::vector<std::size_t>& fragments) {
  std::vector<FragmentRun> runs;
  for (std::size_t m : fragments)
    for (std::size_t f = 0; f < capture.n_frames();) {
      if (capture.is_missing(f, m)) {
        ++f;
        continue;
      }
      std::size_t e = f;
      while (e + 1 < capture.n_frames() && !capture.is_missing(e + 1, m)) ++e;
      runs.push_back({m, f, e});
      f = e + 1;
    }
  return runs;
}

// The end test: the target seen within k_max_end_gap frames on one side of `edge` (step -1:
// before it), extrapolated to it. nullopt when the target is not seen there.
std::optional<double> end_z(const Capture& capture, const Target& t, std::size_t edge, const Vector3d& at_edge, int step) {
  for (std::size_t g = 1; g <= k_max_end_gap; ++g) {
    const auto p = std::ptrdiff_t(edge) + step * std::ptrdiff_t(g);
    if (p < 0 || std::size_t(p) >= capture.n_frames()) return std::nullopt;
    const Vector3d x = capture.position(std::size_t(p), t.marker);
    if (!x.allFinite()) continue;
    const auto p2 = p + step;
    Vector3d velocity = Vector3d::Zero();  // per frame, in the direction of `step`
    if (p2 >= 0 && std::size_t(p2) < capture.n_frames() && capture.position(std::size_t(p2), t.marker).allFinite())
      velocity = x - capture.position(std::size_t(p2), t.marker);
    const Vector3d predicted = x + double(g) * velocity;
    const double tolerance = k_end_floor_mm + t.accel_mm * double(g * g);
    return (at_edge - predicted).norm() / tolerance;
  }
  return std::nullopt;
}

double body_cost(const BodyFrame& body, const Target& t, std::size_t f, const Vector3d& x) {
  const double d = body.distance_mm(f, x);
  if (!std::isfinite(d)) return 0.0;
  if (t.is_thorax) return std::min(0.5 * std::pow(d / 5.0, 2), 20.0);  // within ~5 mm of the bridged thorax path
  // Anywhere in the marker's own range of distances is free; beyond it, 5 mm costs half a nat.
  const double outside = std::max({0.0, t.distance_low_mm - d, d - t.distance_high_mm});
  double cost = std::isfinite(outside) ? std::min(0.5 * std::pow(outside / k_distance_margin_mm, 2), 10.0) : 0.0;
  const double lateral = body.lateral_mm(f, x);
  if (std::isfinite(lateral) && t.side != 0.0) cost += std::min(std::max(0.0, -t.side * lateral) / k_side_scale_mm, 15.0);
  return cost;
}

bool target_free(const Capture& capture, const Target& t, const FragmentRun& run) {
  for (std::size_t f = run.first; f <= run.last; ++f)
    if (!capture.is_missing(f, t.marker)) return false;
  return true;
}

std::optional<Candidate> score(const Capture& capture, const BodyFrame& body, const std::vector<Target>& targets,
                               const FragmentRun& run, std::size_t r, std::size_t ti) {
  const Target& t = targets[ti];
  if (!target_free(capture, t, run)) return std::nullopt;
  const auto pre = end_z(capture, t, run.first, capture.position(run.first, run.marker), -1);
  const auto post = end_z(capture, t, run.last, capture.position(run.last, run.marker), +1);
  const std::size_t length = run.last - run.first + 1;
  if ((pre && *pre > k_max_end_z) || (post && *post > k_max_end_z)) return std::nullopt;
  if (!pre && !post && length < k_min_run_without_ends) return std::nullopt;
  double body_sum = 0.0;
  for (std::size_t f = run.first; f <= run.last; ++f) body_sum += body_cost(body, t, f, capture.position(f, run.marker));
  if (body_sum / double(length) > k_max_body_cost) return std::nullopt;
  const auto end_cost = [](const std::optional<double>& z) { return z ? 0.5 * *z * *z : 0.0; };
  Candidate c{r, ti, body_sum + end_cost(pre) + end_cost(post), {}};
  c.evidence = fmt::format("ends {} / {} tolerances off the marker's extrapolation; body cost {:.2f} nats a frame",
                           pre ? fmt::format("{:.2f}", *pre) : "-", post ? fmt::format("{:.2f}", *post) : "-",
                           body_sum / double(length));
  return c;
}

void place(Capture& capture, const FragmentRun& run, std::size_t target, const std::string& evidence,
           CleanReport& report) {
  const std::string& name = capture.marker(run.marker).name;
  for (std::size_t f = run.first; f <= run.last; ++f) {
    const Vector3d x = capture.position(f, run.marker);
    capture.set_position(f, target, x, capture.fill(f, run.marker), capture.error_mm(f, run.marker));
    if (capture.has_quality()) capture.set_quality(f, target, capture.residual(f, run.marker), capture.camera_mask(f, run.marker));
    capture.clean.set(f, target, CleanKind::fragment, name, Vector3d::Constant(k_nan));
    capture.clean.set(f, run.marker, CleanKind::moved, capture.marker(target).name, x);
    capture.clear(f, run.marker);
  }
  report.changes.push_back({capture.marker(target).name, run.first, run.last, CleanKind::fragment, name, evidence});
  report.changes.push_back({name, run.first, run.last, CleanKind::moved, capture.marker(target).name, evidence});
}

}  // namespace

std::vector<std::size_t> join_fragments(Capture& capture, const RoleSet& roles, const BodyFrame& body,
                                        CleanReport& report) {
  if (roles.fragments.empty()) return {};
  const std::vector<Target> targets = make_targets(capture, roles, body);
  const std::vector<FragmentRun> runs = fragment_runs(capture, roles.fragments);
  std::vector<Candidate> candidates;
  for (std::size_t r = 0; r < runs.size(); ++r)
    for (std::size_t t = 0; t < targets.size(); ++t)
      if (auto c = score(capture, body, targets, runs[r], r, t)) candidates.push_back(std::move(*c));
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  std::vector<char> done(runs.size(), 0);
  std::vector<std::string> why(runs.size(), "no labelled marker is missing there with matching ends and body position");
  for (const Candidate& c : candidates) {
    if (done[c.run]) continue;
    const auto rival = std::find_if(candidates.begin(), candidates.end(), [&](const Candidate& o) {
      return o.run == c.run && o.target != c.target && o.cost - c.cost < k_ambiguity_nats;
    });
    if (rival != candidates.end()) {
      why[c.run] = fmt::format("it fits '{}' and '{}' about equally", capture.marker(targets[c.target].marker).name,
                               capture.marker(targets[rival->target].marker).name);
      done[c.run] = 2;
      continue;
    }
    if (!target_free(capture, targets[c.target], runs[c.run])) continue;
    place(capture, runs[c.run], targets[c.target].marker, c.evidence, report);
    done[c.run] = 1;
  }
  std::vector<std::size_t> wholly;
  for (std::size_t m : roles.fragments) {
    bool all_placed = true, any = false;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (runs[r].marker != m) continue;
      any = true;
      if (done[r] == 1) continue;
      all_placed = false;
      report.warnings.push_back(fmt::format("fragment '{}', frames {}-{}: not joined ({})", capture.marker(m).name,
                                            runs[r].first, runs[r].last, why[r]));
    }
    if (any && all_placed) wholly.push_back(m);
  }
  return wholly;
}

}  // namespace papilio::clean::detail
