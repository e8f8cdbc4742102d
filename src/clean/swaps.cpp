#include "clean/swaps.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "clean/permutation_viterbi.hpp"

namespace papilio::clean::detail {
namespace {

using Eigen::Vector3d;

constexpr double k_norm_median = 1.538;   // median |r| of a 3-D Gaussian residual, in sigmas
constexpr double k_side_scale_mm = 3.0;   // lateral offset that costs one nat on the wrong side
constexpr double k_side_cap = 15.0;       // nats per track and frame
constexpr double k_distance_cap = 4.0;
constexpr double k_accel_floor_mm = 0.2;  // noise floor of the velocity-prediction residual

double softplus(double u) { return u > 0 ? u + std::log1p(std::exp(-u)) : std::log1p(std::exp(u)); }

// A robust centre and spread of the thorax distance of one marker as labelled.
struct DistanceModel {
  double centre_mm = k_nan;
  double sigma_mm = 2.0;
  double cost(double d_mm) const {
    if (!std::isfinite(d_mm) || !std::isfinite(centre_mm)) return 0.0;
    const double z = (d_mm - centre_mm) / sigma_mm;
    return std::min(0.5 * z * z, k_distance_cap);
  }
};

DistanceModel distance_model(const Capture& capture, std::size_t marker, const BodyFrame& body) {
  std::vector<double> d;
  for (std::size_t f = 0; f < capture.n_frames(); f += stat_stride(capture.n_frames()))
    d.push_back(body.distance_mm(f, capture.position(f, marker)));
  std::vector<double> copy = d;
  DistanceModel model;
  model.centre_mm = median(copy);
  model.sigma_mm = std::max(2.0, robust_sigma(d));
  return model;
}

LabelProblem base_problem(const Capture& capture, const std::vector<std::size_t>& columns, const CleanOptions& options) {
  LabelProblem problem;
  problem.columns = columns;
  problem.switch_cost = options.switch_cost;
  for (std::size_t c : columns) {
    const MotionScale scale = motion_scale(capture, c, k_accel_floor_mm);
    problem.accel_mm.push_back(scale.accel_mm / k_norm_median);
    problem.step_mm.push_back(scale.step_mm / k_norm_median);
  }
  return problem;
}

// Emission of a right/left pair: track 0 = right (lateral > 0), track 1 = left.
void side_emission(const Capture& capture, const MarkerPair& pair, const BodyFrame& body, LabelProblem& problem) {
  const DistanceModel models[2] = {distance_model(capture, pair.first, body), distance_model(capture, pair.second, body)};
  const std::size_t columns[2] = {pair.first, pair.second};
  for (std::size_t f = 0; f < capture.n_frames(); ++f)
    for (std::size_t c = 0; c < 2; ++c) {
      const Vector3d p = capture.position(f, columns[c]);
      if (!p.allFinite()) continue;
      const double lateral = body.lateral_mm(f, p), distance = body.distance_mm(f, p);
      for (std::size_t k = 0; k < 2; ++k) {
        const double sign = k == 0 ? 1.0 : -1.0;
        const double side = std::isfinite(lateral) ? std::min(softplus(-sign * lateral / k_side_scale_mm), k_side_cap) : 0.0;
        problem.emission[f * 4 + k * 2 + c] = float(side + models[k].cost(distance));
      }
    }
}

// Frames where the decoded state is not the identity and a sample changes, as runs for the report.
struct Run {
  std::size_t first = 0, end = 0;
  int state = 0;
};

std::vector<Run> state_runs(const std::vector<std::uint8_t>& states) {
  std::vector<Run> runs;
  for (std::size_t f = 0; f < states.size();) {
    std::size_t e = f + 1;
    while (e < states.size() && states[e] == states[f]) ++e;
    if (states[f] != 0) runs.push_back({f, e, states[f]});
    f = e;
  }
  return runs;
}

std::string pair_evidence(const Capture& capture, const MarkerPair& pair, const BodyFrame& body,
                          const LabelProblem& problem, const std::vector<std::uint8_t>& states, const Run& run) {
  std::vector<double> lateral;
  for (std::size_t f = run.first; f < run.end; ++f) lateral.push_back(body.lateral_mm(f, capture.position(f, pair.first)));
  const std::size_t n_seen = std::size_t(std::count_if(lateral.begin(), lateral.end(), [](double v) { return std::isfinite(v); }));
  const double as_labelled = path_emission(problem, states, run.first, run.end, 0);
  const double decoded = path_emission(problem, states, run.first, run.end);
  return fmt::format("as labelled, '{}' lies {:.1f} mm {} of the body (median of {} frames); side and distance cost "
                     "{:.1f} nats as labelled against {:.1f} exchanged",
                     capture.marker(pair.first).name, std::abs(median(lateral)),
                     median(lateral) < 0 ? "left" : "right", n_seen, as_labelled, decoded);
}

// Exchanges a pair over each run and reports it.
void apply_pair_runs(Capture& capture, const MarkerPair& pair, const std::vector<Run>& runs,
                     const std::vector<std::string>& evidence, CleanReport& report) {
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::vector<std::size_t> frames;
    for (std::size_t f = runs[r].first; f < runs[r].end; ++f)
      if (exchange_samples(capture, f, pair.first, pair.second) > 0) frames.push_back(f);
    add_runs(report, capture.marker(pair.first).name, frames, CleanKind::relabelled, capture.marker(pair.second).name,
             evidence[r]);
    add_runs(report, capture.marker(pair.second).name, frames, CleanKind::relabelled, capture.marker(pair.first).name,
             evidence[r]);
  }
}

// The dorsal-minus-ventral offset of a pair at a frame in the wing's frame (u1 = thorax->wing,
// u2 = u1 x forward, u3 = u1 x u2); NaN when a sample or the body frame is unknown.
Vector3d wing_frame_offset(const Capture& capture, const MarkerPair& pair, const BodyFrame& body, std::size_t f) {
  const Vector3d d = capture.position(f, pair.first), v = capture.position(f, pair.second);
  const Vector3d forward = Vector3d::UnitZ().cross(body.right(f));
  const Vector3d u1 = (0.5 * (d + v) - body.thorax(f)).normalized();
  const Vector3d u2 = u1.cross(forward).normalized();
  const Vector3d o = d - v;
  return {o.dot(u1), o.dot(u2), o.dot(u1.cross(u2))};
}

void offset_emission(const Capture& capture, const MarkerPair& pair, const BodyFrame& body, LabelProblem& problem) {
  std::vector<Vector3d> offsets(capture.n_frames());
  std::vector<double> component[3];
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    offsets[f] = wing_frame_offset(capture, pair, body, f);
    for (int a = 0; a < 3; ++a) component[a].push_back(offsets[f][a]);
  }
  const Vector3d centre(median(component[0]), median(component[1]), median(component[2]));
  std::vector<double> spread;
  for (const Vector3d& o : offsets) spread.push_back((o - centre).norm());
  const double sigma = std::max(0.3, median(spread) / k_norm_median);
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    if (!offsets[f].allFinite() || !centre.allFinite()) continue;
    const double as_is = (offsets[f] - centre).norm() / sigma, flipped = (-offsets[f] - centre).norm() / sigma;
    problem.emission[f * 4 + 0] = float(std::min(0.5 * as_is * as_is, 30.0));
    problem.emission[f * 4 + 1] = float(std::min(0.5 * flipped * flipped, 30.0));
  }
}

std::string offset_evidence(const Capture& capture, const MarkerPair& pair, const LabelProblem& problem,
                            const std::vector<std::uint8_t>& states, const Run& run) {
  return fmt::format("the '{}' minus '{}' offset points against its median in the wing's frame; offset cost {:.1f} "
                     "nats as labelled against {:.1f} exchanged over {} frames",
                     capture.marker(pair.first).name, capture.marker(pair.second).name,
                     path_emission(problem, states, run.first, run.end, 0), path_emission(problem, states, run.first, run.end),
                     run.end - run.first);
}

}  // namespace

namespace {

// Decodes one pair over the whole capture with the given emission and undoes what it finds.
template <class Emission, class Evidence>
void undo_pair_swaps(Capture& capture, const MarkerPair& pair, const CleanOptions& options, const Emission& emission,
                     const Evidence& evidence_of, CleanReport& report) {
  LabelProblem problem = base_problem(capture, {pair.first, pair.second}, options);
  problem.emission.assign(capture.n_frames() * 4, 0.0f);
  emission(problem);
  const std::vector<std::uint8_t> states = decode_labels(capture, problem, 0, capture.n_frames());
  const std::vector<Run> runs = state_runs(states);
  std::vector<std::string> evidence;
  for (const Run& run : runs) evidence.push_back(evidence_of(problem, states, run));
  apply_pair_runs(capture, pair, runs, evidence, report);
}

}  // namespace

void undo_dorsal_ventral_swaps(Capture& capture, const RoleSet& roles, const BodyFrame& body,
                               const CleanOptions& options, CleanReport& report) {
  if (!roles.thorax) return;
  for (const MarkerPair& pair : roles.dorsal_ventral)
    undo_pair_swaps(
        capture, pair, options, [&](LabelProblem& p) { offset_emission(capture, pair, body, p); },
        [&](const LabelProblem& p, const auto& states, const Run& run) {
          return offset_evidence(capture, pair, p, states, run);
        },
        report);
}

void undo_right_left_swaps(Capture& capture, const RoleSet& roles, const BodyFrame& body, const CleanOptions& options,
                           CleanReport& report) {
  if (roles.right_left.empty()) return;
  if (!roles.thorax) {
    report.warnings.push_back("swap check skipped: no thorax marker to tell the body's sides");
    return;
  }
  for (const MarkerPair& pair : roles.right_left)
    undo_pair_swaps(
        capture, pair, options, [&](LabelProblem& p) { side_emission(capture, pair, body, p); },
        [&](const LabelProblem& p, const auto& states, const Run& run) {
          return pair_evidence(capture, pair, body, p, states, run);
        },
        report);
}

}  // namespace papilio::clean::detail

namespace papilio::clean::detail {
namespace {

constexpr double k_thorax_jump_mm = 12.0;      // a thorax step this long is a fault (it moves ~2.4 mm/frame)
constexpr std::size_t k_thorax_window = 150;   // frames decoded on each side of a jump
constexpr double k_thorax_missing_cost = 3.0;  // nats a frame for a thorax track without a sample

// Frame ranges around thorax jumps, merged.
std::vector<Run> jump_windows(const Capture& capture, std::size_t thorax) {
  std::vector<Run> windows;
  std::optional<std::size_t> last;
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    if (capture.is_missing(f, thorax)) continue;
    if (last && (capture.position(f, thorax) - capture.position(*last, thorax)).norm() > k_thorax_jump_mm * double(f - *last)) {
      const std::size_t first = f > k_thorax_window ? f - k_thorax_window : 0;
      const std::size_t end = std::min(capture.n_frames(), f + k_thorax_window);
      if (!windows.empty() && windows.back().end >= first)
        windows.back().end = end;
      else
        windows.push_back({first, end, 0});
    }
    last = f;
  }
  return windows;
}

// Track 0 (the thorax) at column c: its distances to the other columns against the wings'.
void thorax_emission(const Capture& capture, const std::vector<std::size_t>& columns, const Run& window,
                     const DistanceModel& wing, LabelProblem& problem) {
  problem.emission.assign((window.end - window.first) * 9, 0.0f);
  for (std::size_t f = window.first; f < window.end; ++f)
    for (std::size_t c = 0; c < 3; ++c) {
      const Vector3d p = capture.position(f, columns[c]);
      if (!p.allFinite()) {
        // The thorax is seldom lost: a labelling must not hide it in a column that is empty here.
        problem.emission[(f - window.first) * 9 + c] = float(k_thorax_missing_cost);
        continue;
      }
      double cost = 0.0;
      for (std::size_t o = 0; o < 3; ++o)
        if (o != c) cost += wing.cost((capture.position(f, columns[o]) - p).norm());
      problem.emission[(f - window.first) * 9 + c] = float(cost);
    }
}

DistanceModel wing_distances(const Capture& capture, std::size_t thorax, const MarkerPair& pair) {
  std::vector<double> d;
  for (std::size_t f = 0; f < capture.n_frames(); f += stat_stride(capture.n_frames()))
    for (std::size_t w : {pair.first, pair.second})
      d.push_back((capture.position(f, w) - capture.position(f, thorax)).norm());
  std::vector<double> copy = d;
  DistanceModel model;
  model.centre_mm = median(copy);
  model.sigma_mm = std::max(3.0, robust_sigma(d));
  return model;
}

}  // namespace

void undo_thorax_swaps(Capture& capture, const RoleSet& roles, const CleanOptions& options, CleanReport& report) {
  if (!roles.thorax || roles.right_left.empty()) return;
  const std::size_t thorax = *roles.thorax;
  const MarkerPair pair = roles.right_left.front();
  const std::vector<Run> windows = jump_windows(capture, thorax);
  if (windows.empty()) return;  // the common case: no thorax jump, nothing to decode
  const std::vector<std::size_t> columns{thorax, pair.first, pair.second};
  const DistanceModel wing = wing_distances(capture, thorax, pair);
  LabelProblem problem = base_problem(capture, columns, options);
  for (const Run& window : windows) {
    thorax_emission(capture, columns, window, wing, problem);
    const std::vector<std::uint8_t> states = decode_labels(capture, problem, window.first, window.end);
    for (const Run& run : state_runs(states)) {
      const std::size_t source = columns[permutation(run.state)[0]];
      if (source == thorax) continue;  // the thorax is where it should be; wings are the next check's
      std::vector<std::size_t> frames;
      for (std::size_t f = window.first + run.first; f < window.first + run.end; ++f)
        if (exchange_samples(capture, f, thorax, source) > 0) frames.push_back(f);
      const std::string evidence = fmt::format(
          "the thorax jumps by more than {:.0f} mm a frame; distances from '{}' to the others against the wings' "
          "distance cost {:.1f} nats as labelled, {:.1f} exchanged, over {} frames",
          k_thorax_jump_mm, capture.marker(thorax).name, path_emission(problem, states, run.first, run.end, 0),
          path_emission(problem, states, run.first, run.end), run.end - run.first);
      add_runs(report, capture.marker(thorax).name, frames, CleanKind::relabelled, capture.marker(source).name, evidence);
      add_runs(report, capture.marker(source).name, frames, CleanKind::relabelled, capture.marker(thorax).name, evidence);
    }
  }
}

}  // namespace papilio::clean::detail
