// The error estimates of the `papilio` fill on a held-out synthetic set (flight seeds 500-505):
// ~68% of samples with estimate e have a true error below e. The estimate is calibrated on each
// capture's own cross-check (error_calibration.hpp), so the set is noise-free, mild and strong
// asymmetry, under the protocols whose hidden windows are like the gaps (random30, both-wings: as
// bench-fill runs the shared flights); under random60 and phase the windows are easier than the
// gaps and the estimate covers less (docs/algorithms.md, "Error estimate").
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "support/fill_eval.hpp"

namespace papilio::fill {
namespace {

using test::FilledSample;
using test::GapKind;

std::vector<FilledSample> held_out_samples() {
  std::vector<FilledSample> all;
  for (const char* asymmetry : {"mild", "strong"})
    for (std::uint64_t flight = 500; flight <= 505; ++flight) {
      const auto [observed, truth] = test::synthetic_pair(flight, asymmetry);
      for (GapKind kind : {GapKind::random30, GapKind::both_wings}) {
        const test::GapScore s = test::score_fill(truth, truth, kind, 7, "papilio");
        all.insert(all.end(), s.samples.begin(), s.samples.end());
      }
    }
  std::sort(all.begin(), all.end(), [](const FilledSample& a, const FilledSample& b) { return a.estimate_mm < b.estimate_mm; });
  return all;
}

double coverage(std::span<const FilledSample> s) {
  const auto inside = std::count_if(s.begin(), s.end(), [](const FilledSample& x) { return x.error_mm < x.estimate_mm; });
  return double(inside) / double(s.size());
}

std::vector<double> ranks(std::vector<double> v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {  // ties share their mean rank
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * double(i + j);
    i = j + 1;
  }
  return r;
}

double spearman(const std::vector<FilledSample>& s) {
  std::vector<double> a, b;
  for (const FilledSample& x : s) a.push_back(x.estimate_mm), b.push_back(x.error_mm);
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double mean = double(s.size() - 1) / 2.0;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    sab += (ra[i] - mean) * (rb[i] - mean), saa += (ra[i] - mean) * (ra[i] - mean), sbb += (rb[i] - mean) * (rb[i] - mean);
  return sab / std::sqrt(saa * sbb);
}

TEST(ErrorCalibration, CoverageIsAbout68PercentOverallAndInEachThird) {
  const std::vector<FilledSample> s = held_out_samples();
  ASSERT_GT(s.size(), 2000u);
  const double all = coverage(s);
  EXPECT_GT(all, 0.6);
  EXPECT_LT(all, 0.76);
  const std::size_t third = s.size() / 3;
  // Within each third of the estimates the target is 0.60-0.76 too; the largest third is still
  // conservative (measured 0.81: the hidden windows beside a gap have one weak side, the gap has
  // none), so its upper bound pins today's figure rather than the target (issue 17 open).
  const std::array<double, 3> upper{0.76, 0.76, 0.84};
  for (int i = 0; i < 3; ++i) {
    const double c = coverage(std::span(s).subspan(i * third, third));
    EXPECT_GT(c, 0.6) << "third " << i << " overall " << all;
    EXPECT_LT(c, upper[std::size_t(i)]) << "third " << i << " overall " << all;
  }
}

TEST(ErrorCalibration, EstimateRanksTheTrueError) {
  EXPECT_GT(spearman(held_out_samples()), 0.5);
}

TEST(ErrorCalibration, AConstantEstimateFailsTheRankCheck) {
  std::vector<FilledSample> s = held_out_samples();
  for (FilledSample& x : s) x.estimate_mm = 5.0;
  EXPECT_FALSE(spearman(s) > 0.5);
}

}  // namespace
}  // namespace papilio::fill
