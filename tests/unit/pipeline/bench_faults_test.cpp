// bench-fill --protocol faults on synthetic complete flights: the targets, pinned.
#include <papilio/pipeline/bench_faults.hpp>

#include <gtest/gtest.h>

#include <papilio/synth/synth.hpp>

namespace papilio::pipeline {
namespace {

std::vector<tune::TruthFlight> synthetic_flights() {
  std::vector<tune::TruthFlight> flights;
  for (std::uint64_t seed : {301u, 302u, 303u, 304u}) {
    synth::SynthOptions options;
    options.seed = seed;
    options.duration_s = 0.6;
    options.asymmetry = seed % 2 ? synth::Asymmetry::mild : synth::Asymmetry::strong;
    auto flight = synth::generate(options);
    EXPECT_TRUE(flight);
    flights.push_back({"synth" + std::to_string(seed), flight->truth});
  }
  return flights;
}

TEST(BenchFaults, SyntheticFlightsMeetTheTargets) {
  FaultBenchOptions options;
  options.seeds = {1, 2, 3, 4, 5, 6};
  auto result = run_fault_bench(synthetic_flights(), options);
  ASSERT_TRUE(result) << result.error().message;
  const FaultScore total = result->total();
  ASSERT_GT(total.swap_frames, 200u);
  ASSERT_GT(total.spike_samples, 30u);
  ASSERT_GT(total.fragment_samples, 100u);
  EXPECT_GE(total.swap_restored_share(), 0.97);
  EXPECT_GE(total.spike_recall(), 0.95);
  EXPECT_GE(total.spike_precision(), 0.90);
  EXPECT_GE(total.fragment_right_share(), 0.90);
  EXPECT_LE(total.error_faults_mm(), 1.2 * total.error_reference_mm());
  EXPECT_LE(total.untouched_faults_mm(), 1.5 * total.untouched_reference_mm() + 0.05);
}

TEST(BenchFaults, TheSameSeedsGiveTheSameScores) {
  FaultBenchOptions options;
  options.seeds = {7};
  auto flights = synthetic_flights();
  flights.resize(1);  // determinism needs one case, not statistics (and stays quick under ASan)
  auto a = run_fault_bench(flights, options), b = run_fault_bench(flights, options);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(fault_bench_json(*a)["pooled"]["error"], fault_bench_json(*b)["pooled"]["error"]);
  EXPECT_EQ(a->total().swap_restored, b->total().swap_restored);
}

}  // namespace
}  // namespace papilio::pipeline
