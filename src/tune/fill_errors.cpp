#include <papilio/tune/fill_errors.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace papilio::tune {
namespace {

// Removed runs [first, last] of one wing's mask.
std::vector<std::pair<std::size_t, std::size_t>> removed_runs(const std::vector<bool>& removed) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t f = 0; f < removed.size();) {
    if (!removed[f]) {
      ++f;
      continue;
    }
    std::size_t last = f;
    while (last + 1 < removed.size() && removed[last + 1]) ++last;
    runs.emplace_back(f, last);
    f = last + 1;
  }
  return runs;
}

// |p(e) - 2 p(e + d) + p(e + 2d)| of `c`'s marker; NaN when a frame is outside the capture.
double second_difference(const Capture& c, std::size_t marker, std::size_t e, long d) {
  const long a = long(e) + d, b = long(e) + 2 * d;
  if (a < 0 || b < 0 || b >= long(c.n_frames()) || a >= long(c.n_frames())) return k_nan;
  return (c.position(e, marker) - 2.0 * c.position(std::size_t(a), marker) + c.position(std::size_t(b), marker)).norm();
}

void add_wing(const Capture& truth, const Capture& estimate, std::size_t marker, const std::vector<bool>& removed,
              bool is_left, double period_frames, CaseErrors& out) {
  for (const auto& [first, last] : removed_runs(removed)) {
    const auto length = std::uint32_t(last - first + 1);
    const float beats = std::isfinite(period_frames) ? float(double(length) / period_frames) : float(k_nan);
    for (std::size_t f = first; f <= last; ++f)
      out.samples.push_back({float((truth.position(f, marker) - estimate.position(f, marker)).norm()),
                             float(estimate.error_mm(f, marker)), length, beats, is_left});
    for (const auto& [e, d] : {std::pair{first, -1L}, std::pair{last, 1L}}) {
      const double jump = second_difference(estimate, marker, e, d), base = second_difference(truth, marker, e, d);
      if (std::isfinite(base)) out.edges.push_back({float(jump), float(base), is_left});
    }
  }
}

std::vector<double> ranks(std::span<const double> v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * double(i + j);
    i = j + 1;
  }
  return r;
}

double quantile_sorted(const std::vector<double>& sorted, double q) {
  const double pos = q * double(sorted.size() - 1);
  const auto lo = std::size_t(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - double(lo)) * (sorted[hi] - sorted[lo]);
}

template <class Keep>
std::vector<double> errors_where(std::span<const CaseErrors* const> cases, WingFilter filter, Keep keep) {
  std::vector<double> out;
  for (const CaseErrors* c : cases)
    for (const RemovedSample& s : c->samples)
      if (selected(s.is_left, filter) && keep(s)) out.push_back(s.error_mm);
  return out;
}

}  // namespace

CaseErrors case_errors(const Capture& truth, const Capture& estimate, const WingSet& wings, const GapMask& mask,
                       double period_frames) {
  CaseErrors out;
  add_wing(truth, estimate, wings.left, mask.left, true, period_frames, out);
  add_wing(truth, estimate, wings.right, mask.right, false, period_frames, out);
  return out;
}

ErrorStats error_stats(std::vector<double> errors_mm) {
  ErrorStats s;
  const auto missing = std::partition(errors_mm.begin(), errors_mm.end(), [](double e) { return std::isfinite(e); });
  s.n_missing = std::size_t(errors_mm.end() - missing);
  errors_mm.erase(missing, errors_mm.end());
  s.n = errors_mm.size();
  if (errors_mm.empty()) return s;
  std::sort(errors_mm.begin(), errors_mm.end());
  s.mean_mm = std::accumulate(errors_mm.begin(), errors_mm.end(), 0.0) / double(s.n);
  s.median_mm = quantile_sorted(errors_mm, 0.5);
  s.p95_mm = quantile_sorted(errors_mm, 0.95);
  s.max_mm = errors_mm.back();
  return s;
}

std::array<std::string_view, k_n_length_bins> frame_bin_names() { return {"<=10", "11-25", "26-50", "51-100", ">100"}; }
std::array<std::string_view, k_n_length_bins> wingbeat_bin_names() {
  return {"<=0.25", "0.25-0.5", "0.5-1", "1-2", ">2"};
}

std::size_t frame_bin(std::uint32_t n) { return n <= 10 ? 0 : n <= 25 ? 1 : n <= 50 ? 2 : n <= 100 ? 3 : 4; }

std::size_t wingbeat_bin(float b) {
  if (!std::isfinite(b)) return k_n_length_bins;
  return b <= 0.25f ? 0 : b <= 0.5f ? 1 : b <= 1.0f ? 2 : b <= 2.0f ? 3 : 4;
}

bool selected(bool is_left, WingFilter filter) {
  return filter == WingFilter::both || (filter == WingFilter::left) == is_left;
}

ErrorStats sample_stats(std::span<const CaseErrors* const> cases, WingFilter filter) {
  return error_stats(errors_where(cases, filter, [](const RemovedSample&) { return true; }));
}

std::array<ErrorStats, k_n_length_bins> stats_by_frames(std::span<const CaseErrors* const> cases, WingFilter filter) {
  std::array<ErrorStats, k_n_length_bins> out;
  for (std::size_t b = 0; b < k_n_length_bins; ++b)
    out[b] = error_stats(errors_where(cases, filter, [b](const RemovedSample& s) { return frame_bin(s.gap_frames) == b; }));
  return out;
}

std::array<ErrorStats, k_n_length_bins> stats_by_wingbeats(std::span<const CaseErrors* const> cases,
                                                          WingFilter filter) {
  std::array<ErrorStats, k_n_length_bins> out;
  for (std::size_t b = 0; b < k_n_length_bins; ++b)
    out[b] = error_stats(
        errors_where(cases, filter, [b](const RemovedSample& s) { return wingbeat_bin(s.gap_wingbeats) == b; }));
  return out;
}

EdgeStats edge_stats(std::span<const CaseErrors* const> cases, WingFilter filter) {
  EdgeStats s;
  double sum = 0, truth_sum = 0;
  for (const CaseErrors* c : cases)
    for (const EdgeJump& e : c->edges) {
      if (!selected(e.is_left, filter) || !std::isfinite(e.jump_mm)) continue;
      ++s.n, sum += e.jump_mm, truth_sum += e.truth_mm;
      s.max_mm = s.n == 1 ? e.jump_mm : std::max(s.max_mm, double(e.jump_mm));
      s.truth_max_mm = s.n == 1 ? e.truth_mm : std::max(s.truth_max_mm, double(e.truth_mm));
    }
  if (s.n) s.mean_mm = sum / double(s.n), s.truth_mean_mm = truth_sum / double(s.n);
  return s;
}

double spearman(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size() || a.size() < 3) return k_nan;
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double mean = double(a.size() - 1) / 2.0;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    sab += (ra[i] - mean) * (rb[i] - mean), saa += (ra[i] - mean) * (ra[i] - mean), sbb += (rb[i] - mean) * (rb[i] - mean);
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : k_nan;
}

CalibrationStats calibration_stats(std::span<const CaseErrors* const> cases, WingFilter filter) {
  std::vector<std::pair<double, double>> pairs;  // (estimate, error)
  for (const CaseErrors* c : cases)
    for (const RemovedSample& s : c->samples)
      if (selected(s.is_left, filter) && std::isfinite(s.estimate_mm) && std::isfinite(s.error_mm))
        pairs.emplace_back(s.estimate_mm, s.error_mm);
  CalibrationStats out;
  out.n = pairs.size();
  if (pairs.empty()) return out;
  std::sort(pairs.begin(), pairs.end());
  auto covered = [&](std::size_t lo, std::size_t hi) {
    std::size_t inside = 0;
    for (std::size_t i = lo; i < hi; ++i) inside += pairs[i].second < pairs[i].first ? 1 : 0;
    return hi > lo ? double(inside) / double(hi - lo) : k_nan;
  };
  out.coverage = covered(0, pairs.size());
  for (std::size_t t = 0; t < 3; ++t) out.coverage_by_third[t] = covered(t * pairs.size() / 3, (t + 1) * pairs.size() / 3);
  std::vector<double> estimate(pairs.size()), error(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) estimate[i] = pairs[i].first, error[i] = pairs[i].second;
  out.spearman = spearman(estimate, error);
  return out;
}

}  // namespace papilio::tune
