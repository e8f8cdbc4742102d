// papilio::synth::generate: determinism, dropouts, noise, markers and options.
#include <papilio/synth/synth.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include "support/synth_checks.hpp"

namespace papilio::synth {
namespace {

SynthResult make(SynthOptions o) {
  auto r = generate(o);
  EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
  return std::move(*r);
}

// Exact equality of every coordinate, NaN equal to NaN.
bool identical(const Capture& a, const Capture& b) {
  if (a.n_frames() != b.n_frames() || a.n_markers() != b.n_markers()) return false;
  for (std::size_t m = 0; m < a.n_markers(); ++m)
    for (int axis = 0; axis < 3; ++axis)
      for (std::size_t f = 0; f < a.n_frames(); ++f) {
        const double x = a.series(m, axis)[f], y = b.series(m, axis)[f];
        if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
      }
  return true;
}

TEST(SynthGenerate, SameSeedGivesIdenticalOutput) {
  SynthOptions o;
  o.seed = 42;
  const SynthResult a = make(o), b = make(o);
  EXPECT_TRUE(identical(a.observed, b.observed));
  EXPECT_TRUE(identical(a.truth, b.truth));
}

// A seed's capture is the same under every compiler: its first frame pinned to g++'s draws. The
// noise was once drawn inside one constructor call, whose argument order is unspecified, and the
// clang build made a different capture of the same seed (0.5 mm apart).
TEST(SynthGenerate, ASeedGivesTheSameCaptureUnderEveryCompiler) {
  SynthOptions o;
  o.seed = 4, o.duration_s = 4.0;
  const SynthResult r = make(o);
  const double pinned_mm[3][3] = {{232.09358863588477, -196.7610904095385, 289.03889369306205},
                                  {197.17487227054778, -195.55883303828276, 306.4511371690977},
                                  {210.3200856750153, -166.93897692137932, 302.4731606679393}};
  ASSERT_EQ(r.observed.n_markers(), 3u);
  for (std::size_t m = 0; m < 3; ++m)
    for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(r.observed.position(0, m)[axis], pinned_mm[m][axis], 1e-9) << m;
}

TEST(SynthGenerate, DifferentSeedGivesDifferentOutput) {
  SynthOptions o;
  const SynthResult a = make(o);
  o.seed = 2;
  const SynthResult b = make(o);
  EXPECT_FALSE(identical(a.observed, b.observed));
  EXPECT_FALSE(identical(a.truth, b.truth));
}

TEST(SynthGenerate, TruthDoesNotDependOnMissingFractionOrNoise) {
  SynthOptions o;
  const SynthResult a = make(o);
  o.missing_fraction = 0.3;
  o.noise_mm = 1.0;
  EXPECT_TRUE(identical(a.truth, make(o).truth));
}

TEST(SynthGenerate, HitsRequestedMissingFraction) {
  for (int markers : {3, 5})
    for (double target : {0.2, 0.5, 0.79, 0.9})
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        SynthOptions o;
        o.markers = markers;
        o.missing_fraction = target;
        o.seed = seed;
        const SynthResult r = make(o);
        const double measured = test::any_missing_fraction(r.observed);
        EXPECT_NEAR(measured, target, 0.03) << "markers " << markers << " seed " << seed;
        EXPECT_DOUBLE_EQ(measured, r.missing_fraction);
      }
}

TEST(SynthGenerate, ZeroMissingFractionLeavesNoGap) {
  SynthOptions o;
  o.missing_fraction = 0;
  EXPECT_EQ(test::any_missing_fraction(make(o).observed), 0.0);
}

TEST(SynthGenerate, DropoutsLookReal) {
  SynthOptions o;  // defaults: 79 % of frames miss a marker
  double thorax = 0, both_wings = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    o.seed = seed;
    const SynthResult r = make(o);
    thorax += double(r.observed.missing_count(0)) / double(r.observed.n_frames()) / 10;
    both_wings += test::both_missing_fraction(r.observed, 1, 2) / 10;
    for (std::size_t m = 0; m < 3; ++m) {
      EXPECT_FALSE(r.observed.is_missing(0, m));
      EXPECT_FALSE(r.observed.is_missing(r.observed.n_frames() - 1, m));
    }
  }
  EXPECT_LT(thorax, 0.03);      // "the thorax marker was seldom missing"
  EXPECT_LT(both_wings, 0.12);  // "markers on both wings missing ... rarely happened"
  EXPECT_GT(both_wings, 0.0);
}

TEST(SynthGenerate, TruthIsGapFreeAndMeasured) {
  const SynthResult r = make(SynthOptions{});
  for (std::size_t m = 0; m < r.truth.n_markers(); ++m) {
    EXPECT_EQ(r.truth.missing_count(m), 0u);
    EXPECT_EQ(r.truth.count_fill(m, FillMethod::measured), r.truth.n_frames());
  }
  EXPECT_EQ(r.truth.n_frames(), 250u);
  EXPECT_EQ(r.truth.rate_hz(), 500.0);
}

TEST(SynthGenerate, NoiseHasRequestedDeviation) {
  const SynthResult r = make(SynthOptions{});
  double sum_sq = 0;
  std::size_t n = 0;
  for (std::size_t m = 0; m < 3; ++m)
    for (std::size_t f = 0; f < r.truth.n_frames(); ++f)
      if (!r.observed.is_missing(f, m)) {
        sum_sq += (r.observed.position(f, m) - r.truth.position(f, m)).squaredNorm();
        n += 3;
      }
  EXPECT_NEAR(std::sqrt(sum_sq / double(n)), 0.3, 0.03);
}

TEST(SynthGenerate, RecordsSeedAndOptionsInMetadata) {
  SynthOptions o;
  o.seed = 77;
  o.asymmetry = Asymmetry::strong;
  const SynthResult r = make(o);
  EXPECT_EQ(r.observed.metadata.at("synth.seed"), "77");
  EXPECT_EQ(r.truth.metadata.at("synth.seed"), "77");
  EXPECT_EQ(r.observed.metadata.at("synth.asymmetry"), "strong");
  EXPECT_EQ(r.observed.metadata.at("synth.missing_fraction"), "0.79");
  EXPECT_EQ(r.truth.metadata.at("synth.kind"), "truth");
}

TEST(SynthGenerate, ThreeMarkerRolesAndNames) {
  const SynthResult r = make(SynthOptions{});
  ASSERT_EQ(r.observed.n_markers(), 3u);
  EXPECT_EQ(r.observed.marker(0).role, Role::thorax);
  EXPECT_EQ(r.observed.marker(1).role, Role::right_wing);
  EXPECT_EQ(r.observed.marker(2).role, Role::left_wing);
  EXPECT_EQ(r.observed.marker(1).name, "RW");
}

TEST(SynthOptions, RejectsOutOfRangeValues) {
  auto rejects = [](auto change) {
    SynthOptions o;
    change(o);
    const Status s = o.validate();
    return !s && s.error().code == ErrorCode::usage;
  };
  EXPECT_TRUE(SynthOptions{}.validate());
  EXPECT_TRUE(rejects([](SynthOptions& o) { o.markers = 4; }));
  EXPECT_TRUE(rejects([](SynthOptions& o) { o.missing_fraction = 1.0; }));
  EXPECT_TRUE(rejects([](SynthOptions& o) { o.rate_hz = 0; }));
  EXPECT_TRUE(rejects([](SynthOptions& o) { o.duration_s = std::nan(""); }));
  EXPECT_TRUE(rejects([](SynthOptions& o) { o.duration_s = 0.01; }));
  EXPECT_TRUE(rejects([](SynthOptions& o) { o.flap_amplitude_deg = 250; }));
  EXPECT_TRUE(rejects([](SynthOptions& o) { o.noise_mm = -1; }));
  SynthOptions bad;
  bad.markers = 4;
  EXPECT_FALSE(generate(bad).has_value());
}

TEST(SynthOptions, AsymmetryNamesRoundTrip) {
  for (Asymmetry a : {Asymmetry::none, Asymmetry::mild, Asymmetry::strong})
    EXPECT_EQ(*asymmetry_from_string(to_string(a)), a);
  EXPECT_FALSE(asymmetry_from_string("medium").has_value());
}

}  // namespace
}  // namespace papilio::synth
