// Gap benchmark of the fill methods with bench-fill's protocols, plus the error model's samples:
//   papilio_fill_eval [PROTOCOL...]        tables for the shared flights and synthetic flights
//   papilio_fill_eval --samples OUT.tsv    per-sample estimate / true error of `papilio` (synthetic
//                                          training set of the error model: flights 1000-1009)
//   papilio_fill_eval --held-out OUT.tsv   the same for the calibration test's set (flights 500-505)
#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <fmt/core.h>


#include "support/fill_eval.hpp"

using namespace papilio;
using namespace papilio::test;

namespace {

const std::vector<std::string> k_methods = {"paper", "spline", "xgboost", "papilio"};

struct Flight {
  std::string name;
  Capture input, truth;
  bool non_mirrored = false;
};

// The dataset's 9-column thorax/right/left text at 500 Hz (a reader of its own keeps this tool to
// the core, fill and synth stages).
Capture read_flight(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::array<double, 9>> rows;
  std::array<double, 9> row{};
  while (in >> row[0]) {
    for (int i = 1; i < 9; ++i) in >> row[i];
    rows.push_back(row);
  }
  Capture c(rows.size(), {{"T", Role::thorax}, {"RW", Role::right_wing}, {"LW", Role::left_wing}}, 500.0);
  for (std::size_t f = 0; f < rows.size(); ++f)
    for (std::size_t m = 0; m < 3; ++m) {
      const Eigen::Vector3d p(rows[f][3 * m], rows[f][3 * m + 1], rows[f][3 * m + 2]);
      if (p.allFinite()) c.set_position(f, m, p, FillMethod::measured);
    }
  return c;
}

std::vector<Flight> shared_flights() {
  std::vector<Flight> flights;
  for (int i = 1; i <= 12; ++i) {
    const std::string path = fmt::format("{}/data/butterfly-flights/flight{:02d}.txt", PAPILIO_SHARED_DIR, i);
    Capture c = read_flight(path);
    if (i == 6) c = c.slice(0, 168);
    flights.push_back({fmt::format("flight{:02d}", i), c, c, i == 6 || i == 8 || i == 9});
  }
  return flights;
}

std::vector<Flight> synthetic_flights(const std::string& asymmetry, std::uint64_t first_seed, int count) {
  std::vector<Flight> flights;
  for (int s = 0; s < count; ++s) {
    auto [obs, truth] = synthetic_pair(first_seed + s, asymmetry);
    flights.push_back({fmt::format("synth-{}-{}", asymmetry, first_seed + s), obs, truth, true});
  }
  return flights;
}

struct Tally {
  double sum = 0;
  std::size_t n = 0;
  void add(const GapScore& s) { sum += s.error_sum_mm, n += s.removed; }
  double mean() const { return n ? sum / double(n) : 0.0; }
};

void run_set(const std::string& title, const std::vector<Flight>& flights, GapKind kind, int seeds) {
  std::map<std::string, Tally> pooled, non_mirrored;
  std::size_t covered = 0, estimated = 0;
  fmt::print("== {} {} ({} seeds)\n{:<18}", title, to_string(kind), seeds, "flight");
  for (const auto& m : k_methods) fmt::print("{:>10}", m);
  fmt::print("\n");
  for (const Flight& fl : flights) {
    fmt::print("{:<18}", fl.name);
    for (const auto& m : k_methods) {
      Tally t;
      for (int s = 1; s <= seeds; ++s) {
        const GapScore score = score_fill(fl.input, fl.truth, kind, std::uint64_t(s), m);
        t.add(score);
        if (m != "papilio") continue;
        for (const FilledSample& x : score.samples) covered += x.error_mm < x.estimate_mm ? 1 : 0;
        estimated += score.samples.size();
      }
      pooled[m].sum += t.sum, pooled[m].n += t.n;
      if (fl.non_mirrored) non_mirrored[m].sum += t.sum, non_mirrored[m].n += t.n;
      fmt::print("{:>10.3f}", t.mean());
    }
    fmt::print("\n");
  }
  fmt::print("{:<18}", "POOLED");
  for (const auto& m : k_methods) fmt::print("{:>10.3f}", pooled[m].mean());
  fmt::print("\n{:<18}", "NON-MIRRORED");
  for (const auto& m : k_methods) fmt::print("{:>10.3f}", non_mirrored[m].mean());
  fmt::print("\npapilio error estimate coverage: {:.3f} of {} samples\n",
             estimated ? double(covered) / double(estimated) : 0.0, estimated);
}

// Samples of flights first_seed.. (count), gap seeds 1..n_gap_seeds, or only gap seed `only_gap_seed`.
void dump_samples(const std::string& out, std::uint64_t first_seed, int count, std::uint64_t only_gap_seed) {
  std::ofstream file(out);
  file << "asymmetry\tprotocol\tseed\testimate_mm\terror_mm\n";
  for (const char* asym : {"none", "mild", "strong"})
    for (const Flight& fl : synthetic_flights(asym, first_seed, count))
      for (GapKind kind : {GapKind::random30, GapKind::random60, GapKind::phase, GapKind::both_wings})
        for (std::uint64_t s = only_gap_seed ? only_gap_seed : 1; s <= (only_gap_seed ? only_gap_seed : 2); ++s)
          for (const FilledSample& x : score_fill(fl.input, fl.truth, kind, s, "papilio").samples)
            file << asym << '\t' << to_string(kind) << '\t' << s << '\t' << x.estimate_mm << '\t' << x.error_mm << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "--samples") {  // the calibration's training set
    dump_samples(args[1], 1000, 10, 0);
    return 0;
  }
  if (args.size() == 2 && args[0] == "--held-out") {  // tests/unit/fill/error_calibration_test.cpp's set
    dump_samples(args[1], 500, 6, 7);
    return 0;
  }
  std::vector<GapKind> kinds;
  for (const auto& a : args)
    for (GapKind k : {GapKind::random30, GapKind::random60, GapKind::phase, GapKind::both_wings})
      if (a == to_string(k)) kinds.push_back(k);
  if (kinds.empty()) kinds = {GapKind::random30};
  const auto shared = shared_flights();
  for (GapKind kind : kinds) {
    run_set("shared", shared, kind, 5);
    run_set("synthetic mild", synthetic_flights("mild", 101, 5), kind, 5);
    run_set("synthetic strong", synthetic_flights("strong", 101, 5), kind, 5);
  }
  return 0;
}
