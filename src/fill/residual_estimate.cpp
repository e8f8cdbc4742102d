#include <papilio/fill/residual_estimate.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <complex>
#include <iterator>
#include <optional>
#include <utility>

#include <papilio/core/capture.hpp>
#include <papilio/core/spline.hpp>

#include <Eigen/Cholesky>

namespace papilio::fill {
namespace {

const Eigen::Vector3d k_nan3 = Eigen::Vector3d::Constant(k_nan);
constexpr std::size_t k_none = std::size_t(-1);

// Nearest known frame at or before / at or after each wanted frame (k_none when there is none).
struct KnownNeighbours {
  std::vector<std::size_t> prev, next;
};

// One sweep over the wanted frames' range (ascending) and out to the known frames either side,
// instead of the whole series.
KnownNeighbours known_neighbours(const ResidualSeries& s, const std::vector<std::size_t>& wanted) {
  const std::size_t n = wanted.size();
  KnownNeighbours kn{std::vector<std::size_t>(n, k_none), std::vector<std::size_t>(n, k_none)};
  if (n == 0) return kn;
  std::size_t f = wanted.front(), last = k_none;
  for (std::size_t g = f + 1; g-- > 0;)
    if (s.known(g)) {
      last = g;
      break;
    }
  for (std::size_t i = 0; i < n; ++i) {
    while (f < wanted[i]) last = s.known(++f) ? f : last;
    kn.prev[i] = last;
  }
  f = wanted.back(), last = k_none;
  for (std::size_t g = f; g < s.size(); ++g)
    if (s.known(g)) {
      last = g;
      break;
    }
  for (std::size_t i = n; i-- > 0;) {
    while (f > wanted[i]) last = s.known(--f) ? f : last;
    kn.next[i] = last;
  }
  return kn;
}

// d at fractional frame g, linear between the two neighbouring frames; NaN unless both known.
Eigen::Vector3d value_at(const ResidualSeries& s, double g) {
  if (!(g >= 0.0)) return k_nan3;
  const auto i = std::size_t(std::floor(g));
  const double t = g - double(i);
  if (i >= s.size() || !s.known(i)) return k_nan3;
  if (t < 1e-9) return s.d(i);
  if (i + 1 >= s.size() || !s.known(i + 1)) return k_nan3;
  return (1.0 - t) * s.d(i) + t * s.d(i + 1);
}

// Weighted mean of d one and two periods away (weights 1 and 1/2); NaN when none is known.
Eigen::Vector3d periodic_raw(const ResidualSeries& s, double f, double period) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double weight = 0.0;
  for (const double k : {-1.0, 1.0, -2.0, 2.0}) {
    const Eigen::Vector3d v = value_at(s, f + k * period);
    if (!v.allFinite()) continue;
    const double w = std::abs(k) == 1.0 ? 1.0 : 0.5;
    sum += w * v;
    weight += w;
  }
  return weight > 0.0 ? Eigen::Vector3d(sum / weight) : k_nan3;
}

// PCHIP of each coordinate through the known frames.
struct Interpolants {
  std::array<PiecewiseCubic, 3> axis;
  double first = 0, last = 0;
};

// A line plus the first k_harmonics harmonics of the wingbeat, fitted to d by least squares over
// the known frames within k_harmonic_reach_beats of a run (estimate_residual's contract).
constexpr int k_harmonics = 2;
constexpr int k_harmonic_terms = 2 + 2 * k_harmonics;
constexpr double k_harmonic_reach_beats = 1.0;
constexpr double k_harmonic_max_run_beats = 0.5;
constexpr double k_harmonic_min_explained = 0.9;
// Across fewer frames the fit's swing and PCHIP's differ by little, and skipping them saves most
// of the fits on a capture of many short gaps.
constexpr std::size_t k_harmonic_min_run_frames = 5;
// Every second frame enters the fit: at 25 or more frames a wingbeat, plenty for six terms, at
// half the cost (each frame read is a mirror of the other wing).
constexpr std::size_t k_harmonic_stride = 2;
// Ridge on the normal equations, relative to the number of frames (the basis is O(1)): keeps the
// fit defined when the known frames cover few phases of the stroke.
constexpr double k_harmonic_ridge = 1e-3;

class HarmonicFit {
 public:
  HarmonicFit() = default;
  // Chosen on the benchmarks (docs/algorithms.md): two harmonics, not one (synthetic strong `phase`
  // 2.17 mm with one, 1.68 with two, 2.19 without); runs up to half a wingbeat, 90% explained
  // (longer runs or 80% made shared flight 9 worse under random30).
  HarmonicFit(const ResidualSeries& s, std::size_t front, std::size_t back, double period) {
    const std::size_t run_frames = back - front + 1;
    if (!(period >= 4.0) || run_frames < k_harmonic_min_run_frames ||
        double(run_frames) > k_harmonic_max_run_beats * period)
      return;
    m_omega = 2.0 * M_PI / period, m_center = 0.5 * double(front + back), m_scale = period;
    const double reach = k_harmonic_reach_beats * period;
    const auto lo = std::size_t(std::max(0.0, double(front) - reach));
    const auto hi = std::min(s.size() - 1, std::size_t(double(back) + reach));
    Normal normal = Normal::Zero();
    Coefficients rhs = Coefficients::Zero();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double sum_sq = 0.0;
    std::size_t n = 0;
    // cos and sin of w (f - centre) by rotation from frame to frame (~1e-14 after a wingbeat's
    // steps), not a cos and sin per frame.
    const double step_c = std::cos(k_harmonic_stride * m_omega), step_s = std::sin(k_harmonic_stride * m_omega);
    double c = std::cos(m_omega * (double(lo) - m_center)), sn = std::sin(m_omega * (double(lo) - m_center));
    for (std::size_t f = lo; f <= hi; f += k_harmonic_stride) {
      if (s.known(f)) {
        const Basis b = basis(double(f), c, sn);
        const Eigen::Vector3d& d = s.d(f);
        normal.selfadjointView<Eigen::Lower>().rankUpdate(b);
        rhs.noalias() += b * d.transpose();
        sum += d, sum_sq += d.squaredNorm(), ++n;
      }
      const double next_c = c * step_c - sn * step_s;
      sn = sn * step_c + c * step_s, c = next_c;
    }
    // Enough frames for the six terms, and known on at least a quarter of the reach.
    if (n < std::size_t(3 * k_harmonic_terms) || double(n * k_harmonic_stride) < 0.5 * period) return;
    const double variance_sum = sum_sq - sum.squaredNorm() / double(n);  // about the mean, mm^2
    if (!(variance_sum > 0.0)) return;  // a constant residual (an exact mirror): nothing to follow
    normal.triangularView<Eigen::StrictlyUpper>() = normal.transpose();
    Normal ridged = normal;
    ridged.diagonal().array() += k_harmonic_ridge * double(n);
    m_coef = ridged.ldlt().solve(rhs);
    if (!m_coef.allFinite()) return;
    // sum |d - C'b|^2 = sum |d|^2 - 2 tr(C' rhs) + tr(C' N C), from the sums already taken.
    const double unexplained = sum_sq - 2.0 * (m_coef.cwiseProduct(rhs)).sum() + (m_coef.cwiseProduct(normal * m_coef)).sum();
    m_ok = unexplained <= (1.0 - k_harmonic_min_explained) * variance_sum;
  }
  bool empty() const { return !m_ok; }
  Eigen::Vector3d at(double frame) const {
    const double t = frame - m_center;
    return m_coef.transpose() * basis(frame, std::cos(m_omega * t), std::sin(m_omega * t));
  }

 private:
  using Basis = Eigen::Matrix<double, k_harmonic_terms, 1>;
  using Normal = Eigen::Matrix<double, k_harmonic_terms, k_harmonic_terms>;
  using Coefficients = Eigen::Matrix<double, k_harmonic_terms, 3>;
  // (1, t / period, cos w t, sin w t, cos 2w t, sin 2w t, ...), t = frame - centre, from cos w t
  // and sin w t.
  Basis basis(double frame, double c1, double s1) const {
    Basis b;
    b[0] = 1.0, b[1] = (frame - m_center) / m_scale;
    double c = c1, sn = s1;
    for (int h = 1; h <= k_harmonics; ++h) {
      b[2 * h] = c, b[2 * h + 1] = sn;
      const double next_c = c * c1 - sn * s1;  // cos and sin of (h + 1) w t
      sn = sn * c1 + c * s1, c = next_c;
    }
    return b;
  }
  Coefficients m_coef = Coefficients::Zero();
  double m_omega = 0.0, m_center = 0.0, m_scale = 1.0;
  bool m_ok = false;
};

// PCHIP through the known frames in [lo, hi] (frame indices of the series), of d minus `fit`
// when there is one.
Interpolants build_interpolants(const ResidualSeries& s, std::size_t lo, std::size_t hi, const HarmonicFit& fit) {
  std::vector<double> x;
  std::array<std::vector<double>, 3> y;
  const std::size_t most = std::min(hi + 1, s.size()) - std::min(lo, s.size());
  x.reserve(most);
  for (auto& axis : y) axis.reserve(most);
  for (std::size_t f = lo; f <= hi && f < s.size(); ++f) {
    if (!s.known(f)) continue;
    x.push_back(double(f));
    const Eigen::Vector3d d = fit.empty() ? s.d(f) : Eigen::Vector3d(s.d(f) - fit.at(double(f)));
    for (int a = 0; a < 3; ++a) y[a].push_back(d[a]);
  }
  Interpolants in;
  if (x.empty()) return in;
  for (int a = 0; a < 3; ++a) in.axis[a] = make_pchip(x, y[a]);
  in.first = x.front();
  in.last = x.back();
  return in;
}

// The frames whose knots decide the PCHIP at every frame of [front, back]: from three known frames
// before `front` to three after `back` (or the series' ends). PCHIP's piece between two knots
// depends only on them and one neighbour each side (slopes, end slopes at the series' ends), so
// the PCHIP through these knots equals the one through all known frames there, at a cost that
// follows the gap instead of the series.
std::pair<std::size_t, std::size_t> knot_window(const ResidualSeries& s, std::size_t front, std::size_t back) {
  const std::size_t n = s.size();
  std::size_t lo = front, hi = back;
  for (int k = 0; k < 3 && lo > 0; ++k) {
    do --lo;
    while (lo > 0 && !s.known(lo));  // a known frame, or 0
  }
  for (int k = 0; k < 3 && hi + 1 < n; ++k) {
    do ++hi;
    while (hi + 1 < n && !s.known(hi));  // a known frame, or the last
  }
  return {lo, hi};
}

// The interpolants at the frames `wanted` (held beyond the known range); one pass over the pieces
// when `wanted` ascends, as every caller's does.
std::vector<Eigen::Vector3d> interpolate(const Interpolants& in, const std::vector<std::size_t>& wanted) {
  std::vector<Eigen::Vector3d> out(wanted.size(), k_nan3);
  if (in.axis[0].empty()) return out;
  std::vector<double> t(wanted.size()), v(wanted.size());
  for (std::size_t i = 0; i < wanted.size(); ++i) t[i] = std::clamp(double(wanted[i]), in.first, in.last);
  const bool ascending = std::is_sorted(t.begin(), t.end());
  for (int a = 0; a < 3; ++a) {
    if (ascending) in.axis[a].evaluate_sorted(t, v);
    else for (std::size_t i = 0; i < t.size(); ++i) v[i] = in.axis[a](t[i]);
    for (std::size_t i = 0; i < t.size(); ++i) out[i][a] = v[i];
  }
  return out;
}

// d(edge) - periodic(edge) at a gap's edges: what the periodic estimate misses there (NaN at no
// edge). The wanted frames of one gap share their edges, so the last pair is kept.
class EdgeMismatch {
 public:
  EdgeMismatch(const ResidualSeries& s, double period) : m_s(s), m_period(period) {}
  std::pair<Eigen::Vector3d, Eigen::Vector3d> at(std::size_t prev, std::size_t next) {
    if (!m_valid || prev != m_prev || next != m_next)
      m_value = {mismatch(prev), mismatch(next)}, m_prev = prev, m_next = next, m_valid = true;
    return m_value;
  }

 private:
  Eigen::Vector3d mismatch(std::size_t e) const {
    if (e == k_none) return k_nan3;
    const Eigen::Vector3d p = periodic_raw(m_s, double(e), m_period);
    return p.allFinite() ? Eigen::Vector3d(m_s.d(e) - p) : k_nan3;
  }
  const ResidualSeries& m_s;
  double m_period;
  bool m_valid = false;
  std::size_t m_prev = 0, m_next = 0;
  std::pair<Eigen::Vector3d, Eigen::Vector3d> m_value;
};

// The periodic estimate corrected by the edge mismatch (a at prev, b at next), linear across.
Eigen::Vector3d periodic_corrected(const ResidualSeries& s, std::size_t f, std::size_t prev, std::size_t next,
                                   double period, EdgeMismatch& edges) {
  const Eigen::Vector3d raw = periodic_raw(s, double(f), period);
  if (!raw.allFinite()) return k_nan3;
  const auto [a, b] = edges.at(prev, next);
  if (a.allFinite() && b.allFinite()) {
    const double t = double(f - prev) / double(next - prev);
    return raw + (1.0 - t) * a + t * b;
  }
  if (a.allFinite()) return raw + a;
  if (b.allFinite()) return raw + b;
  return raw;
}

// Running sums of d over the known frames, so the RMS over any frame range costs O(1) instead of
// the range's length (the range is the gap plus a wingbeat each side, for every wanted frame).
class KnownSums {
 public:
  explicit KnownSums(const ResidualSeries& s) : m_count(s.size() + 1, 0), m_sum(s.size() + 1), m_sq(s.size() + 1, 0.0) {
    m_sum[0].setZero();
    for (std::size_t f = 0; f < s.size(); ++f) {
      const bool k = s.known(f);
      m_count[f + 1] = m_count[f] + (k ? 1 : 0);
      m_sum[f + 1] = k ? Eigen::Vector3d(m_sum[f] + s.d(f)) : m_sum[f];
      m_sq[f + 1] = m_sq[f] + (k ? s.d(f).squaredNorm() : 0.0);
    }
  }

  // RMS of d about its mean over the known frames in [first, last] (clamped); 0 when none.
  double local_scale_mm(double first, double last) const {
    const std::size_t n_frames = m_count.size() - 1;
    const auto a = std::size_t(std::max(0.0, first));
    const std::size_t b = std::min(n_frames - 1, std::size_t(std::max(0.0, last)));
    if (a > b) return 0.0;
    const std::size_t n = m_count[b + 1] - m_count[a];
    if (n == 0) return 0.0;
    const Eigen::Vector3d mean = (m_sum[b + 1] - m_sum[a]) / double(n);
    return std::sqrt(std::max(0.0, (m_sq[b + 1] - m_sq[a]) / double(n) - mean.squaredNorm()));
  }

 private:
  std::vector<std::size_t> m_count;
  std::vector<Eigen::Vector3d> m_sum;
  std::vector<double> m_sq;
};

}  // namespace

ResidualSeries::ResidualSeries(std::vector<bool> known, Value value)
    : m_known(std::move(known)), m_value(std::move(value)), m_d(m_known.size()), m_have(m_known.size(), false) {}

const Eigen::Vector3d& ResidualSeries::d(std::size_t f) const {
  if (!m_have[f]) m_d[f] = m_value(f), m_have[f] = true;
  return m_d[f];
}

double estimated_error_mm(const ResidualEstimate& e, double period_frames) {
  // log e = beta . features: the 68% quantile regression (pinball loss on log error) fitted on
  // synthetic training flights (seeds 1000-1009, asymmetry none/mild/strong, protocols random30,
  // random60, phase, both-wings; docs/algorithms.md); held-out flights are checked in
  // tests/unit/fill/error_calibration_test.cpp.
  static constexpr double beta[] = {-0.5297, 0.6510, 0.5105, 0.7313, 0.9447, 0.7717, 1.3768, -0.3705, -0.5492};
  const double phase = e.distance_frames / (std::isfinite(period_frames) ? period_frames : 50.0);
  const double spread = e.has_periodic ? (e.interpolated - e.periodic).norm() : 0.0;
  const double mirror = e.from_mirror ? 1.0 : 0.0;
  const double log_phase = std::log(0.02 + phase), log_scale = std::log(0.1 + e.residual_scale_mm);
  const double features[] = {1.0,
                             log_phase,
                             std::log1p(spread),
                             e.has_periodic ? 0.0 : 1.0,
                             std::log1p(std::min(e.gap_frames, 500.0) / 50.0),
                             log_scale,
                             mirror,
                             mirror * log_phase,
                             mirror * log_scale};
  double log_e = 0.0;
  for (std::size_t i = 0; i < std::size(beta); ++i) log_e += beta[i] * features[i];
  return std::exp(log_e);
}

std::vector<ResidualEstimate> estimate_residual(const ResidualSeries& series, const std::vector<std::size_t>& wanted,
                                                const ResidualOptions& options) {
  assert(std::is_sorted(wanted.begin(), wanted.end()));
  const double period_frames = options.period_frames;
  const bool has_period = std::isfinite(period_frames) && period_frames >= 4.0;
  const KnownNeighbours kn = known_neighbours(series, wanted);
  Interpolants in;
  HarmonicFit fit;
  if (!wanted.empty()) {
    if (options.harmonics) fit = HarmonicFit(series, wanted.front(), wanted.back(), period_frames);  // checks the period
    const auto [lo, hi] = knot_window(series, wanted.front(), wanted.back());
    in = build_interpolants(series, lo, hi, fit);
  }
  std::optional<KnownSums> sums;
  if (options.scale == LocalScale::compute) sums.emplace(series);
  const bool periodic_on = options.periodic && has_period;
  EdgeMismatch edges(series, period_frames);
  std::vector<ResidualEstimate> out(wanted.size());
  std::vector<Eigen::Vector3d> interpolated = interpolate(in, wanted);
  if (!fit.empty())
    for (std::size_t i = 0; i < wanted.size(); ++i) interpolated[i] += fit.at(double(wanted[i]));
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    const std::size_t f = wanted[i];
    ResidualEstimate& e = out[i];
    const std::size_t prev = kn.prev[i], next = kn.next[i];
    const double dp = prev == k_none ? 1e9 : double(f - prev), dn = next == k_none ? 1e9 : double(next - f);
    e.distance_frames = std::min(dp, dn);
    e.gap_frames = (prev == k_none || next == k_none) ? 1e9 : double(next - prev - 1);
    e.interpolated = interpolated[i];
    if (periodic_on) e.periodic = periodic_corrected(series, f, prev, next, period_frames, edges);
    e.has_periodic = e.periodic.allFinite();
    const double reach = std::isfinite(period_frames) ? period_frames : 50.0;
    e.residual_scale_mm = !sums ? k_nan
                                : sums->local_scale_mm((prev == k_none ? double(f) : double(prev)) - reach,
                                                       (next == k_none ? double(f) : double(next)) + reach);
    // Measured (docs/algorithms.md): averaging in the periodic estimate made the gap error worse
    // on the shared flights, so it only informs the error estimate through the disagreement.
    e.combined = e.interpolated;
  }
  return out;
}

namespace {

// Least squares of series[first, last) on [1, cos, sin] at `period` frames: {explained, total}
// sums of squares about the block's mean (0, 0 with fewer than 20 finite samples). The cosine and
// sine come by one rotation per frame rather than a call each.
std::pair<double, double> sinusoid_fit(const std::vector<double>& series, std::size_t first, std::size_t last,
                                       double period) {
  const std::complex<double> step = std::polar(1.0, 2.0 * M_PI / period);
  std::complex<double> z = 1.0;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  double sum = 0.0, sum_sq = 0.0;
  std::size_t n = 0;
  for (std::size_t t = first; t < last; ++t, z *= step) {
    const double v = series[t];
    if (!std::isfinite(v)) continue;
    const Eigen::Vector3d x(1.0, z.real(), z.imag());
    normal.selfadjointView<Eigen::Lower>().rankUpdate(x);
    rhs += x * v, sum += v, sum_sq += v * v, ++n;
  }
  if (n < 20) return {0.0, 0.0};
  normal = normal.selfadjointView<Eigen::Lower>();
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal);
  const double mean_part = sum * sum / double(n);
  if (ldlt.info() != Eigen::Success) return {0.0, sum_sq - mean_part};
  return {ldlt.solve(rhs).dot(rhs) - mean_part, sum_sq - mean_part};
}

}  // namespace

double sinusoid_period(const std::vector<double>& series, std::size_t min_lag, std::size_t max_lag) {
  if (min_lag < 2 || max_lag <= min_lag) return k_nan;
  // Blocks of five longest periods, each fitted with its own phase: the fit's peak is then about
  // period^2 / block wide (a 0.5-frame grid finds it), and a long capture reads at most
  // k_max_blocks of them, evenly spread; a capture shorter than two blocks is one block.
  constexpr std::size_t k_max_blocks = 32;
  const std::size_t block = 5 * max_lag, n = series.size();
  std::vector<std::size_t> starts{0};
  std::size_t length = n;
  if (n >= 2 * block) {
    length = block;
    const std::size_t count = std::min(k_max_blocks, n / block);
    starts.clear();
    for (std::size_t i = 0; i < count; ++i) starts.push_back(i * (n - block) / std::max<std::size_t>(1, count - 1));
  }
  double best = k_nan, best_explained = 0.0;
  for (double period = double(min_lag); period <= double(max_lag); period += 0.5) {
    double explained = 0.0, total = 0.0;
    for (std::size_t s : starts) {
      const auto [e, t] = sinusoid_fit(series, s, s + length, period);
      explained += e, total += t;
    }
    if (total > 0.0 && explained / total > best_explained) best_explained = explained / total, best = period;
  }
  return best;
}

double autocorrelation_period(const std::vector<double>& series, std::size_t min_lag, std::size_t max_lag,
                              double guess_frames) {
  if (min_lag < 2 || max_lag <= min_lag || series.size() < max_lag + 10) return k_nan;
  // Pearson correlation of the series with itself shifted by `lag`, over the pairs both finite.
  // At most ~64k pairs per lag, evenly spread: a long capture has thousands of wingbeats, and all
  // of them would cost lags x frames (seconds on a 1M-frame capture) for the same period.
  const std::size_t stride = std::max<std::size_t>(1, series.size() / 65536);
  auto corr = [&](std::size_t lag) {
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i + lag < series.size(); i += stride) {
      const double a = series[i], b = series[i + lag];
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b, ++n;
    }
    if (n < 10) return k_nan;
    const double cov = sab - sa * sb / double(n), va = saa - sa * sa / double(n), vb = sbb - sb * sb / double(n);
    return va > 0 && vb > 0 ? cov / std::sqrt(va * vb) : k_nan;
  };
  std::vector<double> r(max_lag + 2, k_nan);
  for (std::size_t lag = min_lag - 1; lag <= max_lag + 1; ++lag) r[lag] = corr(lag);
  std::vector<std::size_t> peaks;
  double top = 0.0;
  for (std::size_t lag = min_lag; lag <= max_lag; ++lag)
    if (r[lag] > 0.0 && r[lag] > r[lag - 1] && r[lag] >= r[lag + 1]) peaks.push_back(lag), top = std::max(top, r[lag]);
  std::size_t best = 0;
  if (std::isfinite(guess_frames)) {
    // The peak nearest the guess, within a quarter of it.
    for (std::size_t lag : peaks)
      if (std::abs(double(lag) - guess_frames) <= 0.25 * guess_frames &&
          (best == 0 || std::abs(double(lag) - guess_frames) < std::abs(double(best) - guess_frames)))
        best = lag;
    if (best == 0) return guess_frames;
  } else {
    // The first peak nearly as high as the highest: the period, not a multiple of it.
    for (std::size_t lag : peaks)
      if (r[lag] >= 0.8 * top) {
        best = lag;
        break;
      }
    if (best == 0) return k_nan;
  }
  const double denom = r[best - 1] - 2.0 * r[best] + r[best + 1];
  const double shift = denom < 0.0 ? 0.5 * (r[best - 1] - r[best + 1]) / denom : 0.0;
  return double(best) + std::clamp(shift, -0.5, 0.5);
}

}  // namespace papilio::fill
