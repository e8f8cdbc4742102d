#include "clean/spikes.hpp"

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

constexpr int k_half = 5;                     // neighbours on each side in a fit
constexpr std::size_t k_scale_block = 64;     // frames per block of the local scale
constexpr int k_max_rounds = 12;
constexpr double k_one_sided_floor = 1.5;     // extrapolating fits need 1.5 x the floor
constexpr double k_step_tolerance_mm = 3.0;   // a run this close to one side's extrapolation is a step,
constexpr double k_step_ratio = 0.35;         // or this much closer to it than to the other side's
constexpr std::size_t k_side_points = 4;
constexpr std::size_t k_max_spike_frames = 3;  // a ghost lasts 1-3 frames; a longer run is something else

// Least-squares weights predicting the centre from the neighbours a mask selects: a quadratic
// through all of them when both sides have two or more, else a line through the nearest three.
struct Kernel {
  std::array<double, 2 * k_half> w{};
  double gain = 0.0;  // sqrt(1 + sum w^2): noise of the residual over the noise of one sample
  bool valid = false;
  bool one_sided = false;
};

constexpr int neighbour_offset(int bit) { return bit < k_half ? bit - k_half : bit - k_half + 1; }

// Weights of a degree-`degree` least-squares fit through the offsets `bits`, evaluated at 0.
Kernel fit_kernel(const std::vector<int>& bits, int degree) {
  Kernel k;
  Eigen::MatrixXd a(Eigen::Index(bits.size()), degree + 1);
  for (std::size_t i = 0; i < bits.size(); ++i)
    for (int p = 0; p <= degree; ++p) a(Eigen::Index(i), p) = std::pow(double(neighbour_offset(bits[i])), p);
  const Eigen::MatrixXd pinv = (a.transpose() * a).ldlt().solve(a.transpose());
  double sum2 = 0.0;
  for (std::size_t i = 0; i < bits.size(); ++i) {
    k.w[std::size_t(bits[i])] = pinv(0, Eigen::Index(i));
    sum2 += k.w[std::size_t(bits[i])] * k.w[std::size_t(bits[i])];
  }
  k.gain = std::sqrt(1.0 + sum2);
  k.valid = true;
  return k;
}

Kernel make_kernel(unsigned mask) {
  std::vector<int> bits;
  int n_left = 0;
  for (int b = 0; b < 2 * k_half; ++b)
    if (mask & (1u << b)) {
      bits.push_back(b);
      n_left += b < k_half;
    }
  const int n_right = int(bits.size()) - n_left;
  if (n_left >= 2 && n_right >= 2) return fit_kernel(bits, 2);
  std::sort(bits.begin(), bits.end(), [](int a, int b) { return std::abs(neighbour_offset(a)) < std::abs(neighbour_offset(b)); });
  if (bits.size() > 3) bits.resize(3);
  if (bits.size() < 2) return {};
  Kernel k = fit_kernel(bits, 1);
  k.one_sided = true;
  return k;
}

const std::vector<Kernel>& kernels() {
  static const std::vector<Kernel> table = [] {
    std::vector<Kernel> t(1u << (2 * k_half));
    for (unsigned m = 0; m < t.size(); ++m) t[m] = make_kernel(m);
    return t;
  }();
  return table;
}

// One marker's samples, frame-major, and the test's state.
struct Track {
  std::vector<Vector3d> x;
  std::vector<char> flagged;
  std::vector<double> residual_mm;  // NaN where not testable
  std::vector<double> gain;
  std::vector<char> one_sided;
  // The pair test: sample f and f + 1 each against a fit without both; the smaller of the two
  // residual / gain (both must be off), with the one-sidedness of the worse fit.
  std::vector<double> pair_z_mm, pair_gain;
  std::vector<char> pair_one_sided;
  bool seen(std::ptrdiff_t f) const { return f >= 0 && std::size_t(f) < x.size() && x[std::size_t(f)].allFinite(); }
};

Track load_track(const Capture& capture, std::size_t marker) {
  Track t;
  t.x.resize(capture.n_frames());
  for (std::size_t f = 0; f < capture.n_frames(); ++f) t.x[f] = capture.position(f, marker);
  t.flagged.assign(capture.n_frames(), 0);
  t.residual_mm.assign(capture.n_frames(), k_nan);
  t.gain.assign(capture.n_frames(), 1.0);
  t.one_sided.assign(capture.n_frames(), 0);
  t.pair_z_mm.assign(capture.n_frames(), k_nan);
  t.pair_gain.assign(capture.n_frames(), 1.0);
  t.pair_one_sided.assign(capture.n_frames(), 0);
  return t;
}

Vector3d predict(const Track& t, std::size_t f, const Kernel& k) {
  Vector3d prediction = Vector3d::Zero();
  for (int b = 0; b < 2 * k_half; ++b)
    if (k.w[std::size_t(b)] != 0.0) prediction += k.w[std::size_t(b)] * t.x[std::size_t(std::ptrdiff_t(f) + neighbour_offset(b))];
  return prediction;
}

unsigned neighbour_mask(const Track& t, std::size_t f) {
  unsigned mask = 0;
  for (int b = 0; b < 2 * k_half; ++b) {
    const auto g = std::ptrdiff_t(f) + neighbour_offset(b);
    if (t.seen(g) && !t.flagged[std::size_t(g)]) mask |= 1u << b;
  }
  return mask;
}

// Two adjacent samples off together (a 2-frame ghost) prop each other up in the one-sample fits;
// each is fitted here without the other. The pair's residual is the smaller of the two.
void compute_pair_residuals(Track& t) {
  constexpr unsigned next_bit = 1u << k_half, previous_bit = 1u << (k_half - 1);
  for (std::size_t f = 0; f + 1 < t.x.size(); ++f) {
    t.pair_z_mm[f] = k_nan;
    if (!t.x[f].allFinite() || !t.x[f + 1].allFinite() || t.flagged[f] || t.flagged[f + 1]) continue;
    const Kernel& a = kernels()[neighbour_mask(t, f) & ~next_bit];
    const Kernel& b = kernels()[neighbour_mask(t, f + 1) & ~previous_bit];
    if (!a.valid || !b.valid) continue;
    const double ra = (t.x[f] - predict(t, f, a)).norm(), rb = (t.x[f + 1] - predict(t, f + 1, b)).norm();
    const bool a_smaller = ra / a.gain < rb / b.gain;
    t.pair_z_mm[f] = a_smaller ? ra : rb;
    t.pair_gain[f] = a_smaller ? a.gain : b.gain;
    t.pair_one_sided[f] = a.one_sided || b.one_sided;
  }
}

// Each sample against its present, unflagged neighbours.
void compute_residuals(Track& t) {
  for (std::size_t f = 0; f < t.x.size(); ++f) {
    t.residual_mm[f] = k_nan;
    if (!t.x[f].allFinite()) continue;
    const Kernel& k = kernels()[neighbour_mask(t, f)];
    if (!k.valid) continue;
    t.residual_mm[f] = (t.x[f] - predict(t, f, k)).norm();
    t.gain[f] = k.gain;
    t.one_sided[f] = k.one_sided;
  }
  compute_pair_residuals(t);
}

// Median of residual / gain over the unflagged samples of each block.
std::vector<double> block_scales(const Track& t) {
  const std::size_t n_blocks = (t.x.size() + k_scale_block - 1) / k_scale_block;
  std::vector<double> scales(n_blocks, k_nan), values;
  for (std::size_t b = 0; b < n_blocks; ++b) {
    values.clear();
    for (std::size_t f = b * k_scale_block; f < std::min(t.x.size(), (b + 1) * k_scale_block); ++f)
      if (!t.flagged[f] && std::isfinite(t.residual_mm[f])) values.push_back(t.residual_mm[f] / t.gain[f]);
    scales[b] = median(values);
  }
  return scales;
}

// The local scale at a block: the median of its own and its two neighbours' (NaN ones skipped);
// 0 where none is known.
std::vector<double> local_scales(const std::vector<double>& scales) {
  std::vector<double> out(scales.size()), near;
  for (std::size_t b = 0; b < scales.size(); ++b) {
    near.assign(scales.begin() + std::ptrdiff_t(b > 0 ? b - 1 : 0), scales.begin() + std::ptrdiff_t(std::min(scales.size(), b + 2)));
    const double m = median(near);
    out[b] = std::isfinite(m) ? m : 0.0;
  }
  return out;
}

// How far past its threshold a sample is (residual / gain / scale), 0 when it is not.
std::vector<double> excess(const Track& t, const CleanOptions& options) {
  const std::vector<double> scales = local_scales(block_scales(t));
  std::vector<double> z(t.x.size(), 0.0);
  for (std::size_t f = 0; f < t.x.size(); ++f) {
    const double r = t.residual_mm[f], scale = scales[f / k_scale_block];
    const double floor = options.spike_floor_mm * (t.one_sided[f] ? k_one_sided_floor : 1.0);
    if (std::isfinite(r) && r > floor && r / t.gain[f] > options.spike_threshold * scale)
      z[f] = r / t.gain[f] / std::max(scale, 1e-9);
    // The pair test marks both samples of the pair.
    const double pr = t.pair_z_mm[f];
    const double pair_floor = options.spike_floor_mm * (t.pair_one_sided[f] ? k_one_sided_floor : 1.0);
    if (std::isfinite(pr) && pr > pair_floor && pr / t.pair_gain[f] > options.spike_threshold * scale) {
      const double pz = pr / t.pair_gain[f] / std::max(scale, 1e-9);
      z[f] = std::max(z[f], pz);
      if (f + 1 < z.size()) z[f + 1] = std::max(z[f + 1], pz);
    }
  }
  return z;
}

// One round: flags stay while still over; a new flag goes only to the sample
// furthest over within +-k_half frames, so one spike cannot condemn its neighbours.
bool flag_round(Track& t, const CleanOptions& options) {
  compute_residuals(t);
  const std::vector<double> z = excess(t, options);
  std::vector<char> next(t.x.size(), 0);
  for (std::size_t f = 0; f < t.x.size(); ++f) {
    if (t.flagged[f]) {
      next[f] = z[f] > 0;  // untestable now (its neighbours are flagged or gone): given the benefit of the doubt
      continue;
    }
    if (z[f] <= 0) continue;
    bool is_max = true;
    for (std::size_t g = f > std::size_t(k_half) ? f - k_half : 0; g < std::min(t.x.size(), f + k_half + 1) && is_max; ++g)
      is_max = t.flagged[g] || z[g] <= z[f];
    next[f] = is_max;
  }
  const bool changed = next != t.flagged;
  t.flagged = std::move(next);
  return changed;
}

// Up to k_side_points unflagged samples within k_half + 1 frames beyond `edge` (step -1: before).
std::vector<std::size_t> side_samples(const Track& t, std::size_t edge, int step) {
  std::vector<std::size_t> out;
  for (int d = 1; d <= k_half + 1 && out.size() < k_side_points; ++d) {
    const auto f = std::ptrdiff_t(edge) + step * d;
    if (t.seen(f) && !t.flagged[std::size_t(f)]) out.push_back(std::size_t(f));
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
    b.row(Eigen::Index(i)) = t.x[frames[i]].transpose();
  }
  const Eigen::MatrixXd coef = a.colPivHouseholderQr().solve(b);
  return coef.row(0).transpose();
}

// A run is a step when one of its samples is close to one side's extrapolation: within 3 mm, or
// within 0.35 of its distance to the other side's (a spike is far from both).
bool is_step(const Track& t, std::size_t first, std::size_t last, const std::vector<std::size_t>& left,
             const std::vector<std::size_t>& right) {
  for (std::size_t g = first; g <= last; ++g) {
    if (!t.x[g].allFinite()) continue;
    const double a = (t.x[g] - side_fit(t, left, g)).norm(), b = (t.x[g] - side_fit(t, right, g)).norm();
    if (std::min(a, b) < std::max(k_step_tolerance_mm, k_step_ratio * std::max(a, b))) return true;
  }
  return false;
}

// A spike disagrees with the extrapolation from each side; a step in the data (the trajectory
// continues elsewhere) agrees with one of them. Runs seen from one side only stay flagged when
// `trust_one_sided`, else they are cleared (a short run between a gap and a swap is not a spike),
// and so are runs of 3 frames (a short stretch between two swaps is not a spike either; after
// the swaps are undone, the pass that trusts one-sided runs takes 3-frame ghosts).
void clear_steps(Track& t, bool trust_one_sided) {
  for (std::size_t f = 0; f < t.x.size();) {
    if (!t.flagged[f]) {
      ++f;
      continue;
    }
    std::size_t e = f;
    while (e + 1 < t.x.size() && t.flagged[e + 1]) ++e;
    const auto left = side_samples(t, f, -1), right = side_samples(t, e, +1);
    if (e - f + 1 > (trust_one_sided ? k_max_spike_frames : k_max_spike_frames - 1)) {
      std::fill(t.flagged.begin() + std::ptrdiff_t(f), t.flagged.begin() + std::ptrdiff_t(e + 1), 0);
    } else if (left.size() < 2 || right.size() < 2) {
      if (!trust_one_sided) std::fill(t.flagged.begin() + std::ptrdiff_t(f), t.flagged.begin() + std::ptrdiff_t(e + 1), 0);
    } else if (is_step(t, f, e, left, right)) {
      std::fill(t.flagged.begin() + std::ptrdiff_t(f), t.flagged.begin() + std::ptrdiff_t(e + 1), 0);
    }
    f = e + 1;
  }
}

Track test_marker(const Capture& capture, std::size_t marker, const CleanOptions& options, bool trust_one_sided) {
  Track t = load_track(capture, marker);
  for (int round = 0; round < k_max_rounds && flag_round(t, options); ++round) {
  }
  clear_steps(t, trust_one_sided);
  compute_residuals(t);  // the evidence: each flagged sample against its unflagged neighbours
  return t;
}

void record_rejections(Capture& capture, std::size_t marker, const Track& t, const std::string& reason,
                       const std::string& evidence_prefix, CleanReport& report) {
  std::vector<std::size_t> frames;
  for (std::size_t f = 0; f < t.x.size(); ++f)
    if (t.flagged[f]) frames.push_back(f);
  // One change per run, each with its own worst residual.
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t j = i + 1;
    while (j < frames.size() && frames[j] == frames[j - 1] + 1) ++j;
    double run_worst = 0.0;
    for (std::size_t k = i; k < j; ++k)
      if (std::isfinite(t.residual_mm[frames[k]])) run_worst = std::max(run_worst, t.residual_mm[frames[k]]);
    report.changes.push_back({capture.marker(marker).name, frames[i], frames[j - 1], CleanKind::rejected, reason,
                              fmt::format("{} {:.1f} mm", evidence_prefix, run_worst)});
    i = j;
  }
  for (std::size_t f : frames) reject_sample(capture, f, marker, reason);
}

}  // namespace

void reject_spikes(Capture& capture, const RoleSet& roles, const CleanOptions& options, bool trust_one_sided,
                   CleanReport& report) {
  std::vector<std::size_t> markers = roles.labelled;
  markers.insert(markers.end(), roles.fragments.begin(), roles.fragments.end());
  std::vector<Track> tracks(markers.size());
  parallel_for(markers.size(), 0, [&](std::size_t i) { tracks[i] = test_marker(capture, markers[i], options, trust_one_sided); });
  for (std::size_t i = 0; i < markers.size(); ++i)
    record_rejections(capture, markers[i], tracks[i], "spike",
                      fmt::format("{}off the local fit of its neighbours (floor {:.1f} mm) by up to",
                                  trust_one_sided ? "seen from one side (a gap or an end on the other); " : "",
                                  options.spike_floor_mm),
                      report);
}

void reject_far_samples(Capture& capture, const RoleSet& roles, const BodyFrame& body, const CleanOptions& options,
                        CleanReport& report) {
  if (!roles.thorax) return;
  for (std::size_t m : roles.labelled) {
    if (m == *roles.thorax) continue;
    std::vector<double> d(capture.n_frames());
    for (std::size_t f = 0; f < capture.n_frames(); ++f) d[f] = body.distance_mm(f, capture.position(f, m));
    std::vector<double> a = d, b = d;
    const double centre = median(a), sigma = robust_sigma(b);
    if (!std::isfinite(centre)) continue;
    const double limit = std::max(options.distance_floor_mm, options.distance_threshold * sigma);
    Track t;
    t.x.assign(capture.n_frames(), Vector3d::Constant(k_nan));
    t.flagged.assign(capture.n_frames(), 0);
    t.residual_mm.assign(capture.n_frames(), k_nan);
    for (std::size_t f = 0; f < capture.n_frames(); ++f)
      if (std::isfinite(d[f]) && std::abs(d[f] - centre) > limit) {
        t.flagged[f] = 1;
        t.residual_mm[f] = std::abs(d[f] - centre);
      }
    record_rejections(capture, m, t, "distance",
                      fmt::format("thorax distance (median {:.1f} mm, limit {:.1f} mm) off by up to", centre, limit),
                      report);
  }
}

}  // namespace papilio::clean::detail
