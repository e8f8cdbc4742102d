#pragma once
// A small gap benchmark for the fill tests and bench/fill_eval.cpp: wipe out wing samples of a
// complete flight by one of bench-fill's protocols (tune::make_gaps, docs/benchmark.md), refill by a
// named method, compare with the truth over the removed samples.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/tune/protocol.hpp>

namespace papilio::test {

using GapKind = tune::Protocol;
using GapLayout = tune::GapMask;
using tune::to_string;

// The protocol's removed frames per wing (tune::case_gaps: exactly what bench-fill removes).
GapLayout make_gap_layout(const Capture& truth, const WingSet& wings, GapKind kind, std::uint64_t seed);

// A copy of `input` with the layout's samples cleared.
Capture apply_gap_layout(const Capture& input, const WingSet& wings, const GapLayout& layout);

// One removed sample: the method's error estimate (NaN if none) and its true error, mm.
struct FilledSample {
  double estimate_mm = 0;
  double error_mm = 0;
};

struct GapScore {
  double error_sum_mm = 0;
  std::size_t removed = 0;
  std::vector<FilledSample> samples;
  double mean_mm() const { return removed ? error_sum_mm / double(removed) : 0.0; }
};

// Fills `input` with gaps by `method` (default FillOptions otherwise) and scores the removed wing
// samples against `truth` (same frames and markers). Throws on a fill failure.
GapScore score_fill(const Capture& input, const Capture& truth, GapKind kind, std::uint64_t seed,
                    const std::string& method);
// The same with any fill (e.g. an ablation of model_fill); `fill` returns false on failure.
GapScore score_fill_with(const Capture& input, const Capture& truth, GapKind kind, std::uint64_t seed,
                         const std::function<bool(Capture&)>& fill);

// Synthetic flight (seed, asymmetry "none"/"mild"/"strong") without gaps: {observed, truth}.
std::pair<Capture, Capture> synthetic_pair(std::uint64_t seed, const std::string& asymmetry, double duration_s = 0.5);

}  // namespace papilio::test
