// The tuner's cost on the shared flights (issue 3 asks the whole `papilio tune` grid, 5 seeds, in
// under 2 s as a process): the exhaustive evaluation with 1 and 2 threads, and the search (grid
// optimum, 5 GA runs, leave-one-flight-out cross-validation) on an evaluated table.
// The flights are read from ../shared/data/butterfly-flights beside the source tree.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <papilio/pipeline/bench_fill.hpp>
#include <papilio/tune/groups.hpp>
#include <papilio/tune/tuner.hpp>

namespace {

namespace fs = std::filesystem;

const std::vector<papilio::tune::TruthFlight>& shared_flights() {
  static const std::vector<papilio::tune::TruthFlight> flights = [] {
    const fs::path dir = fs::path(__FILE__).parent_path().parent_path().parent_path() / "shared/data/butterfly-flights";
    std::vector<fs::path> paths;
    for (int i = 1; i <= 12; ++i) paths.push_back(dir / (std::string(i < 10 ? "flight0" : "flight") + std::to_string(i) + ".txt"));
    std::vector<std::string> warnings;
    auto loaded = papilio::pipeline::load_truth_flights(paths, {}, warnings);
    if (!loaded) throw std::runtime_error(loaded.error().message);
    return *loaded;
  }();
  return flights;
}

void BM_EvaluateGrid(benchmark::State& state) {
  const auto& flights = shared_flights();
  papilio::tune::GridOptions options;
  options.n_threads = std::size_t(state.range(0));
  for (auto _ : state) {
    auto table = papilio::tune::evaluate_grid(flights, options);
    if (!table) state.SkipWithError(table.error().message.c_str());
    benchmark::DoNotOptimize(table);
  }
  state.counters["configs"] = 11970;
}
BENCHMARK(BM_EvaluateGrid)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TuneWithCrossValidation(benchmark::State& state) {
  const auto& flights = shared_flights();
  std::vector<std::string> names;
  for (const auto& f : flights) names.push_back(f.name);
  const auto groups = papilio::tune::leave_one_out_groups(names);
  for (auto _ : state) {
    auto result = papilio::tune::tune(flights, groups, papilio::tune::TuneOptions{});
    if (!result) state.SkipWithError(result.error().message.c_str());
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_TuneWithCrossValidation)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
