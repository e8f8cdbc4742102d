#include <papilio/fill/hankel_predictor.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include <papilio/core/parallel.hpp>
#include <papilio/fill/hankel_ssa.hpp>

namespace papilio::fill {
namespace {

// Candidate windows (wingbeats) and ranks; the cross-check picks one pair per capture.
constexpr std::array<double, 2> k_window_beats = {1.0, 2.0};
constexpr std::array<std::size_t, 2> k_ranks = {8, 16};
// Outer iterations and conjugate-gradient steps of the completion: it starts from the local fill
// and is stopped early (measured: 12 x 5 beat the converged completion on synthetic flights,
// docs/algorithms.md).
constexpr std::size_t k_iterations = 8;
constexpr std::size_t k_solver_steps = 5;
// Longer captures are left to the local predictors: the completion costs about 0.15 ms per frame
// (seven of them: four candidates on two rounds, two more rounds, the fill).
constexpr std::size_t k_max_frames = 50000;
// Captures up to this many frames embed every window (column stride 1).
constexpr std::size_t k_full_hankel_frames = 1000;
// Below this fraction of the wings' entries measured the completion is left out: a low-rank
// completion of a mostly unknown trajectory matrix is not determined by the data (it returns its
// start, the local fill), and its cost grows with the unknowns (a 203-frame capture with one wing
// 1% measured took 64 s under the fuzzing build).
constexpr double k_min_measured_fraction = 0.5;
// A gap with fewer hidden samples than this keeps the local fill.
constexpr std::size_t k_min_samples = 5;
// The Hankel prediction is not the default: its rms counts as rms (1 + rel) + abs (gap_select.cpp).
constexpr double k_penalty_rel = 0.2;
constexpr double k_penalty_mm = 1.0;
constexpr double k_weight_power = 4.0;

constexpr std::size_t k_channels = 6;  // right wing xyz, left wing xyz

// The wings relative to the thorax in the heading frame, frames x 6, and which entries are measured.
struct BodySeries {
  Eigen::MatrixXd values;
  SsaMask known;
  std::vector<Eigen::Matrix3d> heading;  // NaN where undefined
};

// Channel block (0 right, 3 left) of a wing marker.
Eigen::Index block_of(const WingSet& ws, std::size_t wing) { return wing == ws.right ? 0 : 3; }

BodySeries body_series(const Capture& c, const BodyPlanes& planes, const WingSet& ws) {
  const auto n = Eigen::Index(c.n_frames());
  BodySeries s{Eigen::MatrixXd::Constant(n, k_channels, k_nan), SsaMask::Constant(n, k_channels, false), {}};
  s.heading.resize(c.n_frames());
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    s.heading[f] = heading_frame(planes.axes[f]);
    for (std::size_t wing : {ws.right, ws.left}) {
      const Eigen::Vector3d v = s.heading[f].transpose() * (c.position(f, wing) - c.position(f, ws.thorax));
      if (!v.allFinite()) continue;
      const Eigen::Index b = block_of(ws, wing);
      s.values.block(Eigen::Index(f), b, 1, 3) = v.transpose();
      const bool known = is_measured_sample(c, f, wing) && is_measured_sample(c, f, ws.thorax);
      for (Eigen::Index a = 0; a < 3; ++a) s.known(Eigen::Index(f), b + a) = known;
    }
  }
  // Entries still undefined (the ends of a wing's range, no thorax, no heading) hold the nearest
  // defined value: the completion needs finite numbers; they are never written back.
  for (Eigen::Index ch = 0; ch < s.values.cols(); ++ch) {
    double last = k_nan;
    for (Eigen::Index f = 0; f < n; ++f) last = std::isfinite(s.values(f, ch)) ? s.values(f, ch) : last, s.values(f, ch) = last;
    for (Eigen::Index f = n; f-- > 0;) last = std::isfinite(s.values(f, ch)) ? s.values(f, ch) : last, s.values(f, ch) = last;
    if (!std::isfinite(s.values(0, ch))) s.values.col(ch).setZero();
  }
  return s;
}

// One hidden sample of a round: its gap, frame, channel block and the local prediction (body frame).
struct RoundSample {
  std::size_t gap = 0, index = 0;  // gaps[gap].hidden[index]
  Eigen::Index frame = 0, block = 0;
  Eigen::Vector3d start;
};

// The samples of round `window`: every gap's hidden samples of that window.
std::vector<RoundSample> round_samples(const Capture& c, const WingSet& ws, const BodySeries& s,
                                       const std::vector<GapRecord>& gaps, std::uint8_t window) {
  std::vector<RoundSample> out;
  for (std::size_t g = 0; g < gaps.size(); ++g)
    for (std::size_t i = 0; i < gaps[g].hidden.size(); ++i) {
      const HiddenSample& h = gaps[g].hidden[i];
      if (h.window != window || !s.known(Eigen::Index(h.frame), block_of(ws, gaps[g].wing))) continue;
      const Eigen::Vector3d v = s.heading[h.frame].transpose() * (h.prediction - c.position(h.frame, ws.thorax));
      if (v.allFinite()) out.push_back({g, i, Eigen::Index(h.frame), block_of(ws, gaps[g].wing), v});
    }
  return out;
}

// Squared error sums of the Hankel prediction per gap (and the count), for one candidate.
struct GapSums {
  std::vector<double> squared_mm2;
  std::vector<std::size_t> count;
  double total_mm2 = 0.0;
  std::size_t total_count = 0;

  static GapSums zeros(std::size_t n_gaps) { return {std::vector<double>(n_gaps, 0.0), std::vector<std::size_t>(n_gaps, 0)}; }
  double mean_square() const { return total_count ? total_mm2 / double(total_count) : std::numeric_limits<double>::infinity(); }
  void add(const GapSums& o) {
    for (std::size_t g = 0; g < squared_mm2.size(); ++g) squared_mm2[g] += o.squared_mm2[g], count[g] += o.count[g];
    total_mm2 += o.total_mm2, total_count += o.total_count;
  }
};

// Hides the round's samples (started at the local prediction), completes, and scores them;
// returns the completion at each sample (heading frame, relative to the thorax).
std::vector<Eigen::Vector3d> score_round(const BodySeries& s, const std::vector<RoundSample>& samples,
                                         const SsaOptions& options, GapSums& sums) {
  std::vector<Eigen::Vector3d> predicted;
  if (samples.empty()) return predicted;
  Eigen::MatrixXd start = s.values;
  SsaMask known = s.known;
  for (const RoundSample& r : samples) {
    start.block(r.frame, r.block, 1, 3) = r.start.transpose();
    known.block(r.frame, r.block, 1, 3).setConstant(false);
  }
  const SsaResult done = ssa_complete(start, known, options);
  predicted.reserve(samples.size());
  for (const RoundSample& r : samples) {
    predicted.push_back(done.series.block(r.frame, r.block, 1, 3).transpose());
    const double e2 = (predicted.back().transpose() - s.values.block(r.frame, r.block, 1, 3)).squaredNorm();
    sums.squared_mm2[r.gap] += e2, ++sums.count[r.gap];
    sums.total_mm2 += e2, ++sums.total_count;
  }
  return predicted;
}

struct Candidate {
  SsaOptions options;
  GapSums sums, second_round;  // rounds scored in parallel write apart
  std::array<std::vector<Eigen::Vector3d>, k_n_windows> predicted;  // per round, per sample
};

std::vector<Candidate> candidates(std::size_t n_frames, double period, std::size_t n_gaps) {
  std::vector<Candidate> out;
  for (const double beats : k_window_beats) {
    const auto window = std::size_t(std::lround(beats * period));
    if (window < 4 || 2 * window > n_frames) continue;
    for (const std::size_t rank : k_ranks) {
      Candidate c;
      c.options.window_frames = window, c.options.rank = rank;
      // Every window on a short capture; on a longer one every (W/4)-th, four per frame, so the
      // cost per frame stays that of a 1,000-frame capture (docs/performance.md).
      c.options.column_stride = n_frames <= k_full_hankel_frames ? 1 : std::max<std::size_t>(1, (window + 3) / 4);
      c.options.max_iterations = k_iterations, c.options.solver_steps = k_solver_steps;
      c.sums = GapSums::zeros(n_gaps), c.second_round = GapSums::zeros(n_gaps);
      out.push_back(std::move(c));
    }
  }
  return out;
}

// The local ensemble's squared error sums on each gap's hidden samples (its own fill's windows).
GapSums local_sums(const Capture& c, const std::vector<GapRecord>& gaps) {
  GapSums out = GapSums::zeros(gaps.size());
  for (std::size_t g = 0; g < gaps.size(); ++g)
    for (const HiddenSample& h : gaps[g].hidden) {
      const double e2 = (h.prediction - c.position(h.frame, gaps[g].wing)).squaredNorm();
      if (!std::isfinite(e2)) continue;
      out.squared_mm2[g] += e2, ++out.count[g];
      out.total_mm2 += e2, ++out.total_count;
    }
  return out;
}

// The weight of the Hankel prediction in gap g against the local ensemble, both scored on the
// gap's hidden samples.
double hankel_weight(const GapSums& hankel_sums, const GapSums& local, std::size_t g) {
  if (hankel_sums.count[g] < k_min_samples || local.count[g] < k_min_samples) return 0.0;
  const double rms_local = std::max(std::sqrt(local.squared_mm2[g] / double(local.count[g])), 0.01);
  const double rms_hankel =
      std::sqrt(hankel_sums.squared_mm2[g] / double(hankel_sums.count[g])) * (1.0 + k_penalty_rel) + k_penalty_mm;
  const double a = std::pow(rms_hankel, -k_weight_power), b = std::pow(rms_local, -k_weight_power);
  return a / (a + b);
}

}  // namespace

bool hankel_applicable(std::size_t n_frames, double period_frames) {
  return n_frames <= k_max_frames && std::isfinite(period_frames) && !candidates(n_frames, period_frames, 0).empty();
}

HankelReport apply_hankel_predictor(Capture& capture, const BodyPlanes& planes, const WingSet& ws,
                                    double period_frames, std::vector<GapRecord>& gaps) {
  HankelReport report;
  if (gaps.empty()) return report;
  if (!std::isfinite(period_frames)) {
    report.notes.push_back("no wingbeat period: the Hankel predictor was not used");
    return report;
  }
  if (capture.n_frames() > k_max_frames) {
    report.notes.push_back(fmt::format("the capture ({} frames) is longer than {} frames: the Hankel predictor was not "
                                       "used (its cost; docs/performance.md)", capture.n_frames(), k_max_frames));
    return report;
  }
  std::vector<Candidate> cands = candidates(capture.n_frames(), period_frames, gaps.size());
  if (cands.empty()) {
    report.notes.push_back(fmt::format("the capture ({} frames) is shorter than two wingbeats ({:.0f} frames each): "
                                       "the Hankel predictor was not used", capture.n_frames(), period_frames));
    return report;
  }
  const BodySeries series = body_series(capture, planes, ws);
  const double measured = double(series.known.count()) / double(series.known.size());
  if (measured < k_min_measured_fraction) {
    report.notes.push_back(fmt::format("only {:.0f}% of the wings' samples are measured (below {:.0f}%): the Hankel "
                                       "predictor was not used", 100.0 * measured, 100.0 * k_min_measured_fraction));
    return report;
  }
  std::array<std::vector<RoundSample>, k_n_windows> rounds;
  for (std::size_t w = 0; w < k_n_windows; ++w) rounds[w] = round_samples(capture, ws, series, gaps, std::uint8_t(w));
  // The candidates are compared on the first two rounds (the windows one gap length plus three
  // frames either side); the chosen one then predicts the other two, for the per-gap weights.
  parallel_for(cands.size() * 2, 0, [&](std::size_t job) {  // each job writes its own candidate's sums
    Candidate& cand = cands[job / 2];
    cand.predicted[job % 2] = score_round(series, rounds[job % 2], cand.options, job % 2 == 0 ? cand.sums : cand.second_round);
  });
  for (Candidate& c : cands) c.sums.add(c.second_round);
  const auto best = std::min_element(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
    return a.sums.mean_square() < b.sums.mean_square();
  });
  parallel_for(k_n_windows - 2, 0, [&](std::size_t r) {
    GapSums& sums = r == 0 ? best->sums : best->second_round;
    if (r == 1) sums = GapSums::zeros(gaps.size());
    best->predicted[2 + r] = score_round(series, rounds[2 + r], best->options, sums);
  });
  best->sums.add(best->second_round);
  if (best->sums.total_count == 0) return report;
  report.used = true;
  report.window_frames = best->options.window_frames, report.rank = best->options.rank;
  report.cross_check_rms_mm = std::sqrt(best->sums.total_mm2 / double(best->sums.total_count));
  const GapSums local = local_sums(capture, gaps);
  report.local_rms_mm = std::sqrt(local.total_mm2 / double(std::max<std::size_t>(local.total_count, 1)));
  if (!(report.cross_check_rms_mm * (1.0 + k_penalty_rel) + k_penalty_mm < report.local_rms_mm)) {
    report.used = false;  // worse than the local predictors over the capture's windows: not blended in
    return report;
  }
  const SsaResult fill = ssa_complete(series.values, series.known, best->options);
  std::vector<double> weight(gaps.size());
  for (std::size_t g = 0; g < gaps.size(); ++g) weight[g] = hankel_weight(best->sums, local, g);
  // The hidden samples' predictions become the blend's, as the gap's fill.
  for (std::size_t w = 0; w < k_n_windows; ++w)
    for (std::size_t i = 0; i < rounds[w].size(); ++i) {
      const RoundSample& r = rounds[w][i];
      HiddenSample& h = gaps[r.gap].hidden[r.index];
      const Eigen::Vector3d hankel = capture.position(h.frame, ws.thorax) + series.heading[h.frame] * best->predicted[w][i];
      if (!(weight[r.gap] > 0.0) || !hankel.allFinite()) continue;
      h.prediction = (1.0 - weight[r.gap]) * h.prediction + weight[r.gap] * hankel;
      h.held_out_prediction = (1.0 - weight[r.gap]) * h.held_out_prediction + weight[r.gap] * hankel;
    }
  for (std::size_t g = 0; g < gaps.size(); ++g) {
    const double w = weight[g];
    report.n_gaps_blended += w > 0.01 ? 1 : 0;
    if (!(w > 0.0)) continue;
    const Eigen::Index b = block_of(ws, gaps[g].wing);
    for (std::size_t f = gaps[g].first; f <= gaps[g].last; ++f) {
      const Eigen::Vector3d local_fill = capture.position(f, gaps[g].wing);
      const Eigen::Vector3d hankel = capture.position(f, ws.thorax) +
                                     series.heading[f] * fill.series.block(Eigen::Index(f), b, 1, 3).transpose();
      if (!local_fill.allFinite() || !hankel.allFinite()) continue;
      capture.set_position(f, gaps[g].wing, (1.0 - w) * local_fill + w * hankel, capture.fill(f, gaps[g].wing),
                           capture.error_mm(f, gaps[g].wing));
    }
  }
  return report;
}

}  // namespace papilio::fill
