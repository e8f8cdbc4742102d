// Text parsing throughput of the capture readers (issue 8 asks >= 200 MB/s for text parsing).
// Inputs are built in memory from a synthetic flapping capture, so no file I/O is timed.
#include <cmath>
#include <numbers>
#include <string>

#include <benchmark/benchmark.h>

#include <papilio/core/capture.hpp>
#include <papilio/io/papilio_csv.hpp>
#include <papilio/io/trc_format.hpp>
#include <papilio/io/txt_format.hpp>

namespace {

papilio::Capture big_capture(std::size_t n_frames) {
  using papilio::Role;
  papilio::Capture c(n_frames, {{"T", Role::thorax}, {"RW", Role::right_wing}, {"LW", Role::left_wing}}, 500.0);
  for (std::size_t f = 0; f < n_frames; ++f) {
    const double t = double(f) / 500.0, a = 1.2 * std::sin(2 * std::numbers::pi * 10 * t);
    const Eigen::Vector3d p(100 + 1000 * t, 20 + 0.1234567 * t, 300 + 3 * std::sin(62.8 * t));
    c.set_position(f, 0, p, papilio::FillMethod::measured);
    c.set_position(f, 1, p + Eigen::Vector3d(-5, -40 * std::cos(a), 40 * std::sin(a)), papilio::FillMethod::measured);
    c.set_position(f, 2, p + Eigen::Vector3d(-5, 40 * std::cos(a), 40 * std::sin(a)), papilio::FillMethod::measured);
  }
  return c;
}

template <class Format, class Parse>
void run(benchmark::State& state, Format format, Parse parse) {
  const std::string text = *format(big_capture(200000), papilio::io::k_exact_numbers);  // the longest text
  for (auto _ : state) {
    auto c = parse(text, "bench", std::nullopt);
    benchmark::DoNotOptimize(c);
  }
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(text.size()));
}

void BM_parse_txt(benchmark::State& state) { run(state, papilio::io::format_txt, papilio::io::parse_txt); }
void BM_parse_trc(benchmark::State& state) { run(state, papilio::io::format_trc, papilio::io::parse_trc); }
void BM_parse_papilio_csv(benchmark::State& state) {
  run(state, papilio::io::format_papilio_csv, papilio::io::parse_papilio_csv);
}
// Formatting at the default 0.001 mm (state.range(0) = 0) or exact (1).
void BM_format_txt(benchmark::State& state) {
  const papilio::Capture c = big_capture(200000);
  const papilio::io::NumberFormat numbers{3, state.range(0) == 1};
  std::size_t bytes = 0;
  for (auto _ : state) {
    auto text = papilio::io::format_txt(c, numbers);
    bytes = text->size();
    benchmark::DoNotOptimize(text);
  }
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(bytes));
}

BENCHMARK(BM_parse_txt)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_parse_trc)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_parse_papilio_csv)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_format_txt)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
