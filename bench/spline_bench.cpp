// Cubic-spline construction, the fill's largest kernel: x, y, z of a wing through the same
// state.range(0) knots, as three separate splines (the reference) and through make_cubic_splines,
// which eliminates the shared tridiagonal system once. Compare the two rows of one run. 128 knots
// is the wing predictor's window (32 each side of a gap, plus the gap's neighbourhood); beyond a few
// thousand knots the rows measure glibc returning and refaulting the working memory (a page fault
// costs ~14 us on this VM), not the solve.
#include <cmath>
#include <span>
#include <vector>

#include <benchmark/benchmark.h>

#include <papilio/core/spline.hpp>

namespace {

struct Knots {
  std::vector<double> x;
  std::vector<std::vector<double>> y;
};

// Knots 1-3 frames apart (a wing measured on most frames), three smooth series.
Knots knots(std::size_t n) {
  Knots k{std::vector<double>(n), std::vector<std::vector<double>>(3, std::vector<double>(n))};
  for (std::size_t i = 0; i < n; ++i) {
    k.x[i] = double(i * 2 + i % 3);
    for (std::size_t a = 0; a < 3; ++a) k.y[a][i] = 40.0 * std::sin(0.126 * k.x[i] + double(a));
  }
  return k;
}

void BM_spline_xyz_separate(benchmark::State& state) {
  const Knots k = knots(std::size_t(state.range(0)));
  for (auto _ : state)
    for (const auto& y : k.y) benchmark::DoNotOptimize(papilio::make_cubic_spline(k.x, y));
  state.SetItemsProcessed(std::int64_t(state.iterations()) * state.range(0) * 3);  // knot-series/s
}
BENCHMARK(BM_spline_xyz_separate)->Arg(128)->Arg(1024);

void BM_spline_xyz_shared(benchmark::State& state) {
  const Knots k = knots(std::size_t(state.range(0)));
  const std::vector<std::span<const double>> ys(k.y.begin(), k.y.end());
  for (auto _ : state) benchmark::DoNotOptimize(papilio::make_cubic_splines(k.x, ys));
  state.SetItemsProcessed(std::int64_t(state.iterations()) * state.range(0) * 3);
}
BENCHMARK(BM_spline_xyz_shared)->Arg(128)->Arg(1024);

}  // namespace
