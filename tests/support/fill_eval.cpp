#include "support/fill_eval.hpp"

#include <stdexcept>

#include <papilio/fill/registry.hpp>
#include <papilio/synth/synth.hpp>
#include <papilio/tune/grid.hpp>

namespace papilio::test {

GapLayout make_gap_layout(const Capture& truth, const WingSet& ws, GapKind kind, std::uint64_t seed) {
  auto mask = tune::case_gaps(truth, ws, kind, seed);
  if (!mask) throw std::runtime_error(mask.error().message);
  return *mask;
}

Capture apply_gap_layout(const Capture& input, const WingSet& ws, const GapLayout& layout) {
  return tune::apply_gaps(input, ws, layout);
}

GapScore score_fill(const Capture& input, const Capture& truth, GapKind kind, std::uint64_t seed,
                    const std::string& method) {
  fill::FillOptions options;
  options.method = method;
  return score_fill_with(input, truth, kind, seed, [&](Capture& c) {
    auto report = fill::run_fill(c, options);
    if (!report) throw std::runtime_error(report.error().message);
    return true;
  });
}

GapScore score_fill_with(const Capture& input, const Capture& truth, GapKind kind, std::uint64_t seed,
                         const std::function<bool(Capture&)>& fill) {
  const WingSet ws = require_wing_set(truth).value();
  const GapLayout layout = make_gap_layout(truth, ws, kind, seed);
  Capture filled = apply_gap_layout(input, ws, layout);
  if (!fill(filled)) throw std::runtime_error("fill failed");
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
