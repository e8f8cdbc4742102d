#include "support/fill_eval.hpp"

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#include <papilio/fill/registry.hpp>
#include <papilio/synth/synth.hpp>

namespace papilio::test {
namespace {

constexpr std::size_t k_margin = 5;

// Random non-touching runs of [min_len, max_len] frames until `target` frames are removed.
std::vector<bool> random_runs(std::size_t n, std::size_t min_len, std::size_t max_len, double fraction,
                              std::uint64_t seed) {
  std::vector<bool> removed(n, false);
  std::mt19937_64 rng(seed);
  const auto target = std::size_t(std::ceil(fraction * double(n)));
  std::size_t count = 0;
  for (int attempt = 0; attempt < 20000 && count < target; ++attempt) {
    std::size_t len = std::uniform_int_distribution<std::size_t>(min_len, max_len)(rng);
    len = std::max(min_len, std::min(len, target - count));
    if (n < 2 * k_margin + len + 2) break;
    const std::size_t start = std::uniform_int_distribution<std::size_t>(k_margin, n - k_margin - len)(rng);
    bool free = true;
    for (std::size_t f = start - 1; f <= start + len && free; ++f) free = !removed[f];
    if (!free) continue;
    for (std::size_t f = start; f < start + len; ++f) removed[f] = true;
    count += len;
  }
  return removed;
}

std::vector<bool> phase_frames(const Capture& truth, const WingSet& ws) {
  const std::size_t n = truth.n_frames();
  std::vector<double> height(n);
  for (std::size_t f = 0; f < n; ++f)
    height[f] = truth.series(ws.right, 2)[f] + truth.series(ws.left, 2)[f] - 2 * truth.series(ws.thorax, 2)[f];
  std::vector<std::size_t> order(n - 2 * k_margin);
  std::iota(order.begin(), order.end(), k_margin);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return height[a] > height[b]; });
  std::vector<bool> removed(n, false);
  for (std::size_t i = 0; i < std::size_t(0.3 * double(n)) && i < order.size(); ++i) removed[order[i]] = true;
  return removed;
}

}  // namespace

const char* to_string(GapKind kind) {
  switch (kind) {
    case GapKind::random30: return "random30";
    case GapKind::random60: return "random60";
    case GapKind::phase: return "phase";
    case GapKind::both_wings: return "both-wings";
  }
  return "?";
}

GapLayout make_gap_layout(const Capture& truth, const WingSet& ws, GapKind kind, std::uint64_t seed) {
  const std::size_t n = truth.n_frames();
  GapLayout layout{std::vector<bool>(n, false), std::vector<bool>(n, false)};
  switch (kind) {
    case GapKind::random30: layout.left = random_runs(n, 10, 60, 0.3, seed); break;
    case GapKind::random60: layout.left = random_runs(n, 10, 60, 0.6, seed); break;
    case GapKind::phase: layout.left = phase_frames(truth, ws); break;
    case GapKind::both_wings: layout.left = layout.right = random_runs(n, 10, 30, 0.3, seed); break;
  }
  return layout;
}

Capture apply_gap_layout(const Capture& input, const WingSet& ws, const GapLayout& layout) {
  Capture out = input;
  for (std::size_t f = 0; f < out.n_frames(); ++f) {
    if (layout.left[f]) out.clear(f, ws.left);
    if (layout.right[f]) out.clear(f, ws.right);
  }
  return out;
}

GapScore score_fill(const Capture& input, const Capture& truth, GapKind kind, std::uint64_t seed,
                    const std::string& method) {
  const WingSet ws = require_wing_set(truth).value();
  const GapLayout layout = make_gap_layout(truth, ws, kind, seed);
  Capture filled = apply_gap_layout(input, ws, layout);
  fill::FillOptions options;
  options.method = method;
  auto report = fill::run_fill(filled, options);
  if (!report) throw std::runtime_error(report.error().message);
  GapScore score;
  for (std::size_t f = 0; f < truth.n_frames(); ++f) {
    for (std::size_t wing : {ws.left, ws.right}) {
      if (!(wing == ws.left ? layout.left[f] : layout.right[f])) continue;
      const double e = (filled.position(f, wing) - truth.position(f, wing)).norm();
      score.error_sum_mm += e;
      ++score.removed;
      score.samples.push_back({filled.error_mm(f, wing), e});
    }
  }
  return score;
}

std::pair<Capture, Capture> synthetic_pair(std::uint64_t seed, const std::string& asymmetry, double duration_s) {
  synth::SynthOptions o;
  o.seed = seed;
  o.missing_fraction = 0.0;
  o.duration_s = duration_s;
  o.asymmetry = synth::asymmetry_from_string(asymmetry).value();
  synth::SynthResult r = synth::generate(o).value();
  return {std::move(r.observed), std::move(r.truth)};
}

}  // namespace papilio::test
