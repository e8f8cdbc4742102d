// papilio::fill::merge_dorsal_ventral: five markers -> thorax + two wing trajectories.
#include <papilio/fill/merge_wings.hpp>

#include <cmath>

#include <gtest/gtest.h>

#include <papilio/synth/synth.hpp>

namespace papilio::fill {
namespace {

synth::SynthResult five_marker_flight(double noise_mm, std::uint64_t seed = 1) {
  synth::SynthOptions o;
  o.markers = 5;
  o.noise_mm = noise_mm;
  o.seed = seed;
  return *synth::generate(o);
}

// RMS distance between the merged wing and the true spot (mean of the true dorsal and ventral
// markers) over the samples with fill record `how`.
double rms_error_mm(const Capture& merged, const Capture& truth, FillMethod how) {
  double sum_sq = 0;
  std::size_t n = 0;
  for (std::size_t w = 0; w < 2; ++w)
    for (std::size_t f = 0; f < merged.n_frames(); ++f) {
      if (merged.fill(f, 1 + w) != how) continue;
      const Eigen::Vector3d spot = 0.5 * (truth.position(f, 1 + 2 * w) + truth.position(f, 2 + 2 * w));
      sum_sq += (merged.position(f, 1 + w) - spot).squaredNorm();
      ++n;
    }
  EXPECT_GT(n, 50u);
  return std::sqrt(sum_sq / double(n));
}

TEST(MergeWings, RecoversTheWingPathWellBelowTheMarkerOffset) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const synth::SynthResult r = five_marker_flight(0.3, seed);
    const Capture merged = *merge_dorsal_ventral(r.observed);
    // Half the dorsal-ventral offset (1.3 mm) is the error of using a marker unshifted; noise
    // alone gives sqrt(3) * 0.3 = 0.52 mm for one marker and 0.37 mm for the mean of two.
    EXPECT_LT(rms_error_mm(merged, r.truth, FillMethod::dorsal_only), 0.65) << "seed " << seed;
    EXPECT_LT(rms_error_mm(merged, r.truth, FillMethod::ventral_only), 0.65) << "seed " << seed;
    EXPECT_LT(rms_error_mm(merged, r.truth, FillMethod::dorsal_ventral), 0.45) << "seed " << seed;
  }
}

TEST(MergeWings, WingFrameOffsetBeatsWorldMeanOffset) {
  const synth::SynthResult r = five_marker_flight(0.0);
  MergeOptions world;
  world.offset_frame = OffsetFrame::world;
  const Capture by_wing = *merge_dorsal_ventral(r.observed);
  const Capture by_world = *merge_dorsal_ventral(r.observed, world);
  const double wing_mm = rms_error_mm(by_wing, r.truth, FillMethod::dorsal_only);
  EXPECT_LT(wing_mm, 0.3);   // the wing feathers +-15 deg about its long axis
  EXPECT_GT(rms_error_mm(by_world, r.truth, FillMethod::dorsal_only), 2 * wing_mm);
  EXPECT_EQ(by_world.metadata.at("merge.offset_frame"), "world");
}

TEST(MergeWings, BothSeenGivesTheirExactMean) {
  const synth::SynthResult r = five_marker_flight(0.3);
  const Capture merged = *merge_dorsal_ventral(r.observed);
  std::size_t n_both = 0;
  for (std::size_t f = 0; f < merged.n_frames(); ++f) {
    const bool both = !r.observed.is_missing(f, 1) && !r.observed.is_missing(f, 2);
    EXPECT_EQ(merged.fill(f, 1) == FillMethod::dorsal_ventral, both);
    if (!both) continue;
    ++n_both;
    const Eigen::Vector3d mean = 0.5 * (r.observed.position(f, 1) + r.observed.position(f, 2));
    EXPECT_EQ((merged.position(f, 1) - mean).norm(), 0.0);
  }
  EXPECT_EQ(merged.metadata.at("merge.right_wing.both_frames"), std::to_string(n_both));
}

TEST(MergeWings, FillRecordSaysWhichMarkerWasUsed) {
  const synth::SynthResult r = five_marker_flight(0.3);
  const Capture merged = *merge_dorsal_ventral(r.observed);
  for (std::size_t f = 0; f < merged.n_frames(); ++f) {
    const bool d = !r.observed.is_missing(f, 3), v = !r.observed.is_missing(f, 4);
    const FillMethod expected = d && v ? FillMethod::dorsal_ventral
                                : d    ? FillMethod::dorsal_only
                                : v    ? FillMethod::ventral_only
                                       : FillMethod::missing;
    EXPECT_EQ(merged.fill(f, 2), expected) << "frame " << f;
    EXPECT_EQ(merged.is_missing(f, 2), !d && !v);
  }
}

TEST(MergeWings, OutputHasThoraxAndTwoWings) {
  const Capture merged = *merge_dorsal_ventral(five_marker_flight(0.3).observed);
  ASSERT_EQ(merged.n_markers(), 3u);
  EXPECT_EQ(merged.marker(0).role, Role::thorax);
  EXPECT_EQ(merged.marker(1).role, Role::right_wing);
  EXPECT_EQ(merged.marker(1).name, "RW");
  EXPECT_EQ(merged.marker(2).role, Role::left_wing);
  EXPECT_EQ(merged.marker(2).name, "LW");
  EXPECT_TRUE(require_wing_set(merged).has_value());
  EXPECT_EQ(merged.metadata.at("synth.seed"), "1");  // provenance is kept
}

TEST(MergeWings, ReportsTheEstimatedOffset) {
  const Capture merged = *merge_dorsal_ventral(five_marker_flight(0.3).observed);
  EXPECT_NEAR(std::stod(merged.metadata.at("merge.right_wing.offset_mm")), 2.6, 0.15);
  EXPECT_NEAR(std::stod(merged.metadata.at("merge.left_wing.offset_mm")), 2.6, 0.15);
  EXPECT_EQ(merged.metadata.at("merge.offset_frame"), "wing");
}

TEST(MergeWings, ThreeMarkerCapturePassesThroughUnchanged) {
  synth::SynthOptions o;
  const Capture three = synth::generate(o)->observed;
  const Capture out = *merge_dorsal_ventral(three);
  ASSERT_EQ(out.n_markers(), 3u);
  for (std::size_t m = 0; m < 3; ++m)
    for (std::size_t f = 0; f < three.n_frames(); ++f) {
      EXPECT_EQ(out.is_missing(f, m), three.is_missing(f, m));
      if (!three.is_missing(f, m)) {
        EXPECT_EQ(out.position(f, m), three.position(f, m));
      }
      EXPECT_EQ(out.fill(f, m), three.fill(f, m));
    }
  EXPECT_EQ(out.metadata.count("merge.offset_frame"), 0u);
}

// Thorax, RWD, RWV, LW and an extra marker, 20 frames, everything measured.
Capture small_capture(Role fourth = Role::left_wing) {
  Capture c(20, {{"T", Role::thorax}, {"RWD", Role::right_wing_dorsal}, {"RWV", Role::right_wing_ventral},
                 {"LW", fourth}, {"X", Role::other}}, 500);
  for (std::size_t f = 0; f < 20; ++f) {
    const Eigen::Vector3d t(2.4 * double(f), 0, 0);
    c.set_position(f, 0, t, FillMethod::measured);
    c.set_position(f, 1, t + Eigen::Vector3d(0, -40, 1.3), FillMethod::measured);
    c.set_position(f, 2, t + Eigen::Vector3d(0, -40, -1.3), FillMethod::measured);
    c.set_position(f, 3, t + Eigen::Vector3d(0, 40, 0), FillMethod::measured);
    c.set_position(f, 4, t + Eigen::Vector3d(5, 5, 5), FillMethod::measured);
  }
  return c;
}

TEST(MergeWings, OtherMarkersPassThroughInOrder) {
  const Capture out = *merge_dorsal_ventral(small_capture());
  ASSERT_EQ(out.n_markers(), 4u);
  EXPECT_EQ(out.marker(1).name, "RW");
  EXPECT_EQ(out.marker(2).name, "LW");
  EXPECT_EQ(out.marker(3).name, "X");
  EXPECT_EQ(out.position(7, 3), small_capture().position(7, 4));
}

TEST(MergeWings, ShiftsALoneMarkerByHalfTheOffset) {
  Capture c = small_capture();
  c.clear(10, 2);  // ventral hidden: dorsal shifted down by 1.3 mm in the wing frame
  const Capture out = *merge_dorsal_ventral(c);
  EXPECT_EQ(out.fill(10, 1), FillMethod::dorsal_only);
  EXPECT_NEAR((out.position(10, 1) - Eigen::Vector3d(24, -40, 0)).norm(), 0.0, 1e-9);
}

TEST(MergeWings, RejectsATwiceUsedRole) {
  const auto out = merge_dorsal_ventral(small_capture(Role::right_wing_dorsal));
  ASSERT_FALSE(out.has_value());
  EXPECT_EQ(out.error().code, ErrorCode::bad_data);
  EXPECT_NE(out.error().message.find("'RWD' and 'LW'"), std::string::npos);
}

TEST(MergeWings, RejectsAPlainWingBesideItsPair) {
  const auto out = merge_dorsal_ventral(small_capture(Role::right_wing));
  ASSERT_FALSE(out.has_value());
  EXPECT_NE(out.error().message.find("right_wing"), std::string::npos);
}

TEST(MergeWings, LoneHalfOfAPairIsUsedUnshiftedWithAWarning) {
  Capture c = small_capture();
  c.marker(2).role = Role::other;
  const Capture out = *merge_dorsal_ventral(c);
  EXPECT_EQ(out.marker(1).role, Role::right_wing);
  EXPECT_EQ(out.position(3, 1), c.position(3, 1));
  ASSERT_EQ(out.warnings.size(), 1u);
  EXPECT_NE(out.warnings[0].find("only marker 'RWD'"), std::string::npos);
}

TEST(MergeWings, PairNeverSeenTogetherWarns) {
  Capture c = small_capture();
  for (std::size_t f = 0; f < 20; ++f) c.clear(f, f % 2 ? 1 : 2);
  const Capture out = *merge_dorsal_ventral(c);
  ASSERT_EQ(out.warnings.size(), 1u);
  EXPECT_NE(out.warnings[0].find("never seen together"), std::string::npos);
  EXPECT_EQ(out.missing_count(1), 0u);
}

}  // namespace
}  // namespace papilio::fill
