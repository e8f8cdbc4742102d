// Smoothing and fill kernels: Savitzky-Golay throughput (issue 8 asks >= 5x scipy's savgol_filter,
// about 5.5 M frames/s for n = 19, k = 13), spline gap fill and the paper's fill on one flight.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include <papilio/core/spline.hpp>
#include <papilio/fill/registry.hpp>
#include <papilio/smooth/savgol.hpp>

namespace {

std::vector<double> wave(std::size_t n) {
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = 40.0 * std::sin(0.126 * double(i)) + 0.3 * std::cos(2.7 * double(i));
  return y;
}

// One series of state.range(0) frames, smoothed with n = 19, k = 13.
void BM_savgol_19_13(benchmark::State& state) {
  const std::vector<double> in = wave(std::size_t(state.range(0)));
  std::vector<double> out(in.size());
  const papilio::smooth::SavgolFilter filter({19, 13});
  for (auto _ : state) {
    filter.apply(in, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * state.range(0));  // frames/s
}
BENCHMARK(BM_savgol_19_13)->Arg(250)->Arg(1 << 20);

void BM_savgol_coefficients(benchmark::State& state) {
  for (auto _ : state) {
    papilio::smooth::SavgolFilter filter({61, 15});
    benchmark::DoNotOptimize(filter.kernel().data());
  }
}
BENCHMARK(BM_savgol_coefficients);

// A 250-frame flapping flight, left wing removed in three 30-frame gaps, filled by each method.
papilio::Capture gappy_flight() {
  using papilio::Role;
  papilio::Capture c(250, {{"T", Role::thorax}, {"RW", Role::right_wing}, {"LW", Role::left_wing}}, 500.0);
  for (std::size_t f = 0; f < 250; ++f) {
    const double t = double(f) / 500.0, a = 1.2 * std::sin(2 * 3.14159265 * 10 * t);
    const Eigen::Vector3d p(1200 * t, 20 * t * t, 300 + 3 * std::sin(62.8 * t));
    c.set_position(f, 0, p, papilio::FillMethod::measured);
    c.set_position(f, 1, p + Eigen::Vector3d(-5, -40 * std::cos(a), 40 * std::sin(a)), papilio::FillMethod::measured);
    const bool gap = (f >= 30 && f < 60) || (f >= 110 && f < 140) || (f >= 190 && f < 220);
    if (!gap)
      c.set_position(f, 2, p + Eigen::Vector3d(-5, 40 * std::cos(a), 40 * std::sin(a)), papilio::FillMethod::measured);
  }
  return c;
}

void BM_fill(benchmark::State& state, const char* method) {
  const papilio::Capture input = gappy_flight();
  papilio::fill::FillOptions options;
  options.method = method;
  for (auto _ : state) {
    papilio::Capture c = input;
    auto report = papilio::fill::run_fill(c, options);
    benchmark::DoNotOptimize(report);
  }
}
BENCHMARK_CAPTURE(BM_fill, paper, "paper");
BENCHMARK_CAPTURE(BM_fill, spline, "spline");

}  // namespace
