#include <papilio/pipeline/bench_faults.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <set>

#include <fmt/format.h>

#include <papilio/core/parallel.hpp>
#include <papilio/fill/registry.hpp>
#include <papilio/tune/protocol.hpp>

namespace papilio::pipeline {
namespace {

using Eigen::Vector3d;
using Sample = std::pair<std::size_t, std::size_t>;  // (marker, frame)

constexpr double k_same_mm = 1e-6;

double share(std::size_t part, std::size_t whole) { return whole ? double(part) / double(whole) : k_nan; }
double mean(double sum, std::size_t n) { return n ? sum / double(n) : k_nan; }

bool same(const Capture& a, std::size_t fa, std::size_t ma, const Capture& b, std::size_t fb, std::size_t mb) {
  const Vector3d pa = a.position(fa, ma), pb = b.position(fb, mb);
  return pa.allFinite() && pb.allFinite() && (pa - pb).norm() < k_same_mm;
}

// The gaps of one run: random30 on each wing, drawn independently.
Expected<tune::GapMask> both_wing_gaps(const Capture& truth, std::uint64_t seed) {
  tune::GapOptions gaps;
  gaps.seed = 2 * seed + 1;
  PAPILIO_TRY(tune::GapMask left, tune::make_gaps(truth.n_frames(), {}, gaps));
  gaps.seed = 2 * seed + 2;
  PAPILIO_TRY(const tune::GapMask right, tune::make_gaps(truth.n_frames(), {}, gaps));
  left.right = right.left;
  return left;
}

// Every sample a fault touched, by marker of the truth (the fragment's source).
std::set<Sample> faulty_samples(const synth::FaultLog& log, const Capture& truth, const WingSet& w) {
  std::set<Sample> out;
  for (const auto& s : log.swaps)
    for (std::size_t f = s.first_frame; f < s.first_frame + s.n_frames; ++f) out.insert({w.right, f}), out.insert({w.left, f});
  for (const auto& s : log.spikes)
    for (std::size_t f = s.first_frame; f < s.first_frame + s.n_frames; ++f) out.insert({*truth.find_name(s.marker), f});
  for (const auto& s : log.fragments)
    for (std::size_t f = s.first_frame; f < s.first_frame + s.n_frames; ++f) out.insert({*truth.find_name(s.source), f});
  return out;
}

void score_swaps(const synth::FaultLog& log, const Capture& faulty, const Capture& cleaned, const Capture& truth,
                 const WingSet& w, FaultScore& s) {
  std::vector<char> swapped(truth.n_frames(), 0);
  for (const auto& swap : log.swaps) std::fill_n(swapped.begin() + std::ptrdiff_t(swap.first_frame), swap.n_frames, 1);
  for (std::size_t f = 0; f < truth.n_frames(); ++f) {
    const bool both_seen = !faulty.is_missing(f, w.right) && !faulty.is_missing(f, w.left);
    const bool relabelled = [&] {
      const auto* e = cleaned.clean.find(f, w.right);
      return e && e->kind == CleanKind::relabelled;
    }();
    if (swapped[f] && both_seen) {
      ++s.swap_frames;
      if (same(cleaned, f, w.right, truth, f, w.right) && same(cleaned, f, w.left, truth, f, w.left)) ++s.swap_restored;
    } else if (!swapped[f] && both_seen && relabelled) {
      ++s.swap_false_frames;
    }
  }
}

void score_spikes(const synth::FaultLog& log, const Capture& cleaned, const Capture& truth, FaultScore& s) {
  std::set<Sample> injected;
  for (const auto& spike : log.spikes)
    for (std::size_t f = spike.first_frame; f < spike.first_frame + spike.n_frames; ++f)
      injected.insert({*truth.find_name(spike.marker), f});
  s.spike_samples += injected.size();
  for (std::size_t m = 0; m < truth.n_markers(); ++m)
    for (const auto& [frame, entry] : cleaned.clean.marker_entries(m)) {
      if (entry.kind != CleanKind::rejected) continue;
      ++s.rejected;
      if (injected.count({m, frame})) ++s.rejected_injected, ++s.spike_detected;
    }
}

void score_fragments(const synth::FaultLog& log, const Capture& cleaned, const Capture& truth, FaultScore& s) {
  for (const auto& frag : log.fragments) {
    const std::size_t source = *truth.find_name(frag.source);
    for (std::size_t f = frag.first_frame; f < frag.first_frame + frag.n_frames; ++f) {
      ++s.fragment_samples;
      if (same(cleaned, f, source, truth, f, source)) {
        ++s.fragment_right;
        continue;
      }
      for (std::size_t m = 0; m < truth.n_markers(); ++m)
        if (m != source && same(cleaned, f, m, truth, f, source)) ++s.fragment_wrong;
    }
  }
}

// Wing errors of both runs over the gaps and faulty samples, and over the untouched measured ones.
void score_errors(const tune::GapMask& mask, const std::set<Sample>& faulty, const Capture& with_faults,
                  const Capture& reference, const Capture& truth, const WingSet& w, FaultScore& s) {
  for (std::size_t wing : {w.right, w.left})
    for (std::size_t f = 0; f < truth.n_frames(); ++f) {
      const bool gap = wing == w.left ? mask.left[f] : mask.right[f];
      const Vector3d t = truth.position(f, wing);
      const double a = (with_faults.position(f, wing) - t).norm(), b = (reference.position(f, wing) - t).norm();
      if (!std::isfinite(a) || !std::isfinite(b)) continue;
      if (gap || faulty.count({wing, f})) {
        s.error_faults_sum_mm += a, s.error_reference_sum_mm += b, ++s.error_samples;
      } else {
        s.untouched_faults_sum_mm += a, s.untouched_reference_sum_mm += b, ++s.untouched_samples;
      }
    }
}

Expected<Capture> filled(Capture capture, const fill::FillOptions& options) {
  PAPILIO_TRY(const fill::FillReport report, fill::run_fill(capture, options));
  (void)report;
  return capture;
}

Expected<FaultScore> run_one(const tune::TruthFlight& flight, std::uint64_t seed, const FaultBenchOptions& options) {
  const Capture& truth = flight.truth;
  PAPILIO_TRY(const WingSet w, require_wing_set(truth));
  PAPILIO_TRY(const tune::GapMask mask, both_wing_gaps(truth, seed));
  const Capture gapped = tune::apply_gaps(truth, w, mask);
  Capture faulty = gapped;
  synth::FaultOptions faults = options.faults;
  faults.seed = seed;
  PAPILIO_TRY(const synth::FaultLog log, synth::inject_faults(faulty, faults));
  Capture cleaned = faulty;
  const auto start = std::chrono::steady_clock::now();
  PAPILIO_TRY(const clean::CleanReport report, clean::clean_capture(cleaned, options.clean));
  FaultScore s;
  s.runs = 1;
  s.clean_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  (void)report;
  score_swaps(log, faulty, cleaned, truth, w, s);
  score_spikes(log, cleaned, truth, s);
  score_fragments(log, cleaned, truth, s);
  PAPILIO_TRY(const Capture a, filled(cleaned, options.fill));
  PAPILIO_TRY(const Capture b, filled(gapped, options.fill));
  score_errors(mask, faulty_samples(log, truth, w), a, b, truth, w, s);
  return s;
}

nlohmann::json score_json(const FaultScore& s) {
  const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"runs", s.runs},
          {"swaps", {{"frames", s.swap_frames}, {"restored", s.swap_restored}, {"restored_share", num(s.swap_restored_share())},
                     {"false_frames", s.swap_false_frames}, {"recall", num(s.swap_restored_share())},
                     {"precision", num(share(s.swap_restored, s.swap_restored + s.swap_false_frames))}}},
          {"spikes", {{"samples", s.spike_samples}, {"detected", s.spike_detected}, {"rejected", s.rejected},
                      {"recall", num(s.spike_recall())}, {"precision", num(s.spike_precision())}}},
          {"fragments", {{"samples", s.fragment_samples}, {"right", s.fragment_right}, {"wrong", s.fragment_wrong},
                         {"right_share", num(s.fragment_right_share())}, {"recall", num(s.fragment_right_share())},
                         {"precision", num(share(s.fragment_right, s.fragment_right + s.fragment_wrong))}}},
          {"error", {{"with_faults_mm", num(s.error_faults_mm())}, {"without_faults_mm", num(s.error_reference_mm())},
                     {"samples", s.error_samples}}},
          {"untouched", {{"with_faults_mm", num(s.untouched_faults_mm())}, {"without_faults_mm", num(s.untouched_reference_mm())},
                         {"samples", s.untouched_samples}}},
          {"clean_s", s.clean_s}};
}

std::string score_line(const std::string& name, const FaultScore& s) {
  return fmt::format("{:<16} {:>8.1f}% {:>8.1f}% {:>9.1f}% {:>9.1f}% {:>8.2f} {:>8.2f} {:>7.3f} {:>7.3f}\n", name,
                     100 * s.swap_restored_share(), 100 * s.spike_recall(), 100 * s.spike_precision(),
                     100 * s.fragment_right_share(), s.error_faults_mm(), s.error_reference_mm(),
                     s.untouched_faults_mm(), s.untouched_reference_mm());
}

}  // namespace

FaultBenchOptions::FaultBenchOptions() : seeds(20) {
  std::iota(seeds.begin(), seeds.end(), std::uint64_t(1));
  faults.swaps = 2;
  faults.wing_spike_rate = 0.01;
  faults.thorax_spike_rate = 0.003;
  faults.fragments = 2;
}

Status FaultBenchOptions::validate() const {
  if (seeds.empty()) return usage_error("--seeds must be at least 1");
  PAPILIO_CHECK(faults.validate());
  PAPILIO_CHECK(clean.validate());
  return fill.validate();
}

FaultScore& FaultScore::operator+=(const FaultScore& o) {
  runs += o.runs;
  swap_frames += o.swap_frames, swap_restored += o.swap_restored, swap_false_frames += o.swap_false_frames;
  spike_samples += o.spike_samples, spike_detected += o.spike_detected, rejected += o.rejected;
  rejected_injected += o.rejected_injected;
  fragment_samples += o.fragment_samples, fragment_right += o.fragment_right, fragment_wrong += o.fragment_wrong;
  error_faults_sum_mm += o.error_faults_sum_mm, error_reference_sum_mm += o.error_reference_sum_mm;
  error_samples += o.error_samples;
  untouched_faults_sum_mm += o.untouched_faults_sum_mm, untouched_reference_sum_mm += o.untouched_reference_sum_mm;
  untouched_samples += o.untouched_samples;
  clean_s += o.clean_s;
  return *this;
}

double FaultScore::swap_restored_share() const { return share(swap_restored, swap_frames); }
double FaultScore::spike_recall() const { return share(spike_detected, spike_samples); }
double FaultScore::spike_precision() const { return share(rejected_injected, rejected); }
double FaultScore::fragment_right_share() const { return share(fragment_right, fragment_samples); }
double FaultScore::error_faults_mm() const { return mean(error_faults_sum_mm, error_samples); }
double FaultScore::error_reference_mm() const { return mean(error_reference_sum_mm, error_samples); }
double FaultScore::untouched_faults_mm() const { return mean(untouched_faults_sum_mm, untouched_samples); }
double FaultScore::untouched_reference_mm() const { return mean(untouched_reference_sum_mm, untouched_samples); }

FaultScore FaultBenchResult::flight_total(std::size_t flight) const {
  FaultScore total;
  for (const FaultScore& s : scores[flight]) total += s;
  return total;
}

FaultScore FaultBenchResult::total() const {
  FaultScore total;
  for (std::size_t f = 0; f < scores.size(); ++f) total += flight_total(f);
  return total;
}

Expected<FaultBenchResult> run_fault_bench(const std::vector<tune::TruthFlight>& flights,
                                           const FaultBenchOptions& options) {
  PAPILIO_CHECK(options.validate());
  FaultBenchResult result;
  result.seeds = options.seeds;
  const std::size_t n_seeds = options.seeds.size();
  std::vector<Expected<FaultScore>> runs(flights.size() * n_seeds, FaultScore{});
  parallel_for(runs.size(), options.n_threads, [&](std::size_t i) {
    runs[i] = run_one(flights[i / n_seeds], options.seeds[i % n_seeds], options);
  });
  for (std::size_t f = 0; f < flights.size(); ++f) {
    result.flights.push_back(flights[f].name);
    result.scores.emplace_back();
    for (std::size_t s = 0; s < n_seeds; ++s) {
      const auto& run = runs[f * n_seeds + s];
      if (!run) return bad_data(fmt::format("{}: seed {}: {}", flights[f].name, options.seeds[s], run.error().message));
      result.scores.back().push_back(*run);
    }
  }
  result.description = fmt::format(
      "gaps random30 on each wing; per flight {} swaps from a clap ({}-{} frames), spikes on {:.1f}% of wing and {:.1f}% "
      "of thorax samples ({:.0f}-{:.0f} mm, 1-{} frames), {} fragments; clean then fill '{}', against the same gaps "
      "filled without faults",
      options.faults.swaps, options.faults.min_swap_frames, options.faults.max_swap_frames,
      100 * options.faults.wing_spike_rate, 100 * options.faults.thorax_spike_rate, options.faults.min_spike_mm,
      options.faults.max_spike_mm, options.faults.max_spike_frames, options.faults.fragments, options.fill.method);
  return result;
}

std::string format_fault_bench(const FaultBenchResult& result) {
  std::string out = "protocol faults: " + result.description + fmt::format(", {} seeds\n", result.seeds.size());
  out += fmt::format("{:<16} {:>9} {:>9} {:>10} {:>10} {:>8} {:>8} {:>7} {:>7}\n", "flight", "swaps ok", "spike rec",
                     "spike prec", "frag right", "err mm", "ref mm", "meas mm", "ref");
  const FaultScore total = result.total();
  out += score_line("pooled", total);
  for (std::size_t f = 0; f < result.flights.size(); ++f) out += score_line(result.flights[f], result.flight_total(f));
  out += fmt::format("precision (pooled): swaps {:.1f}% of relabelled frames were swapped, fragments {:.1f}% of joined "
                     "samples on their own marker\n",
                     100 * share(total.swap_restored, total.swap_restored + total.swap_false_frames),
                     100 * share(total.fragment_right, total.fragment_right + total.fragment_wrong));
  out += fmt::format(
      "targets (pooled): swaps restored >= 97% ({:.1f}%), spike recall >= 95% ({:.1f}%), precision >= 90% ({:.1f}%), "
      "fragments >= 90% ({:.1f}%), error <= 1.2x without faults ({:.2f}x), untouched measured <= 1.5x + 0.05 mm "
      "({:.3f} vs {:.3f} mm)\n",
      100 * total.swap_restored_share(), 100 * total.spike_recall(), 100 * total.spike_precision(),
      100 * total.fragment_right_share(), total.error_faults_mm() / total.error_reference_mm(),
      total.untouched_faults_mm(), 1.5 * total.untouched_reference_mm() + 0.05);
  return out;
}

nlohmann::json fault_bench_json(const FaultBenchResult& result) {
  nlohmann::json flights = nlohmann::json::object();
  for (std::size_t f = 0; f < result.flights.size(); ++f) flights[result.flights[f]] = score_json(result.flight_total(f));
  return {{"protocol", "faults"}, {"seeds", result.seeds}, {"description", result.description},
          {"pooled", score_json(result.total())}, {"flights", flights}};
}

}  // namespace papilio::pipeline
