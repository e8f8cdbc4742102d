#include <papilio/fill/model_fill.hpp>

#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include <papilio/fill/gap_select.hpp>
#include <papilio/fill/registry.hpp>
#include <papilio/fill/symmetric.hpp>
#include <papilio/fill/wing_predictors.hpp>
#include <papilio/synth/synth.hpp>

#include "support/fill_eval.hpp"
#include "support/mirror_flight.hpp"

namespace papilio::fill {
namespace {

using test::GapKind;

// Mean gap error of `fill` over seeds 1..3 of synthetic flights 11..14 (none of them calibration data).
double mean_error_mm(const std::string& asymmetry, GapKind kind, const std::function<bool(Capture&)>& fill) {
  double sum = 0;
  std::size_t n = 0;
  for (std::uint64_t flight = 11; flight <= 14; ++flight) {
    const auto [observed, truth] = test::synthetic_pair(flight, asymmetry);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const test::GapScore s = test::score_fill_with(observed, truth, kind, seed, fill);
      sum += s.error_sum_mm, n += s.removed;
    }
  }
  return sum / double(n);
}

// The same for a fill method by name.
double synthetic_error_mm(const std::string& asymmetry, GapKind kind, const std::string& method) {
  return mean_error_mm(asymmetry, kind,
                       [&](Capture& c) { return run_fill(c, FillOptions{.method = method}).has_value(); });
}

// The same for model_fill with one predictor alone (`only`) or the cross-check (nullopt).
double ablation_error_mm(const std::string& asymmetry, GapKind kind, std::optional<WingPredictor> only) {
  return mean_error_mm(asymmetry, kind,
                       [&](Capture& c) { return model_fill(c, FillOptions{}, ModelFillConfig{only, std::nullopt}).has_value(); });
}

TEST(ModelFill, RollFromWingVectorRecoversTheMirrorPlane) {
  const Eigen::Vector3d axis(3, 1, 0.5), r_t(0, 0, 0);
  const Eigen::Vector3d n_zero = reference_normal(axis, 10.0);
  const double phi = 25.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d n = actual_normal(axis, n_zero, phi);
  const Eigen::Vector3d r_r = Eigen::Vector3d(4, -2, 30) + 20.0 * n;
  const Eigen::Vector3d r_l = mirror_point(r_r, r_t, n);
  EXPECT_NEAR(roll_from_wing_vector(axis, n_zero, r_r, r_l), phi, 1e-12);
  EXPECT_NEAR(roll_from_wing_vector(axis, n_zero, r_l, r_r), phi, 1e-12);
  EXPECT_TRUE(std::isnan(roll_from_wing_vector(axis, n_zero, r_r, r_r)));
}

TEST(ModelFill, FlapPeriodOfATenHertzFlightIsFiftyFrames) {
  const auto [observed, truth] = test::synthetic_pair(3, "mild");
  const WingSet ws = require_wing_set(observed).value();
  EXPECT_NEAR(flap_period_frames(observed, ws), 50.0, 1.0);
}

// The period scales with the rate (lags rate/25..rate/5 frames, the sinusoid's blocks 5 x rate/5):
// a 10 Hz wingbeat at 100, 200, 1000 and 2000 Hz, four seconds (four blocks at every rate), with
// the synthetic dropouts (79% of frames miss a marker).
TEST(ModelFill, FlapPeriodFollowsTheCaptureRate) {
  for (double rate_hz : {100.0, 200.0, 1000.0, 2000.0}) {
    synth::SynthOptions o;
    o.seed = 5;
    o.rate_hz = rate_hz;
    o.duration_s = 4.0;
    o.asymmetry = synth::Asymmetry::strong;
    const Capture c = synth::generate(o).value().observed;
    EXPECT_NEAR(flap_period_frames(c, require_wing_set(c).value()), rate_hz / 10.0, 0.03 * rate_hz / 10.0) << rate_hz;
  }
}

// Strong asymmetry rolls the body 20 deg at 3.5-4.5 Hz, near half the wingbeat: one wing's height
// then correlates better two wingbeats on than one, and the autocorrelation's first peak at 0.8 of
// the highest read 100 frames on seeds 323, 327, 338 and 340 (with `phase` gaps as well).
TEST(ModelFill, FlapPeriodIsOneWingbeatWhereTheRollRepeatsEveryTwo) {
  for (std::uint64_t seed = 321; seed <= 340; ++seed) {
    const auto [observed, truth] = test::synthetic_pair(seed, "strong");
    const WingSet ws = require_wing_set(observed).value();
    const Capture gapped = test::apply_gap_layout(observed, ws, test::make_gap_layout(truth, ws, test::GapKind::phase, 1));
    EXPECT_NEAR(flap_period_frames(observed, ws), 50.0, 2.0) << "seed " << seed;  // not 100
    EXPECT_NEAR(flap_period_frames(gapped, ws), 50.0, 2.0) << "seed " << seed << ", phase gaps";
  }
}

TEST(ModelFill, NeverChangesAMeasuredSampleAndEstimatesEveryFilledOne) {
  const auto [observed, truth] = test::synthetic_pair(5, "strong");
  const WingSet ws = require_wing_set(observed).value();
  const Capture gapped = test::apply_gap_layout(observed, ws, test::make_gap_layout(truth, ws, GapKind::random60, 2));
  Capture filled = gapped;
  ASSERT_TRUE(model_fill(filled, FillOptions{}));
  for (std::size_t m = 0; m < filled.n_markers(); ++m)
    for (std::size_t f = 0; f < filled.n_frames(); ++f) {
      ASSERT_FALSE(filled.is_missing(f, m));
      if (gapped.is_missing(f, m)) {
        EXPECT_EQ(filled.fill(f, m), FillMethod::model);
        EXPECT_GT(filled.error_mm(f, m), 0.0);
      } else {
        EXPECT_EQ(filled.position(f, m), gapped.position(f, m));
        EXPECT_EQ(filled.fill(f, m), FillMethod::measured);
      }
    }
}

// Two 3-frame gaps (one wing, then both): every cross-check window scores fewer samples than the
// calibration needs (5 per window), so it cannot be fitted; every filled sample still gets an
// estimate, the synthetic-flight model's (computed only on this path), and a note says so. The same with one predictor alone,
// where the calibration is not run at all. The estimates of the default fill are pinned to the
// values the fill gave when it computed them for every run (0f396f2): the one-wing run's from the
// mirror residual, the both-wing run's from thorax + residual.
TEST(ModelFill, WithTooFewWindowsTheEstimateComesFromTheSyntheticModel) {
  const std::map<std::size_t, double> pinned_mm = {{100, 0.598749757}, {101, 0.670906961}, {102, 0.598749757},
                                                   {200, 1.0393647},   {201, 1.19455159},  {202, 0.962822855}};
  for (const std::optional<WingPredictor> only : {std::optional<WingPredictor>(), std::optional(WingPredictor::spline)}) {
    Capture c = test::mirrored_flight();
    const WingSet ws = require_wing_set(c).value();
    test::cut(c, ws.left, 100, 3);
    test::cut(c, ws.left, 200, 3), test::cut(c, ws.right, 200, 3);
    const Expected<FillReport> report = model_fill(c, FillOptions{}, ModelFillConfig{only, std::nullopt});
    ASSERT_TRUE(report);
    bool noted = false;
    for (const std::string& note : report->notes) noted = noted || note.find("synthetic-flight model") != std::string::npos;
    EXPECT_EQ(noted, !only.has_value());
    EXPECT_EQ(c.metadata.count("fill.error_model"), 0u);
    for (const std::size_t first : {100, 200})
      for (std::size_t f = first; f < first + 3; ++f) {
        EXPECT_EQ(c.fill(f, ws.left), FillMethod::model) << f;
        EXPECT_TRUE(std::isfinite(c.error_mm(f, ws.left)) && c.error_mm(f, ws.left) > 0.0) << f;
        if (!only) {
          EXPECT_NEAR(c.error_mm(f, ws.left), pinned_mm.at(f), 1e-6 * pinned_mm.at(f)) << f;
        }
      }
  }
}

TEST(ModelFill, ExactOnAMirroredFlightWithAOneWingGap) {
  Capture c = test::mirrored_flight();
  const Capture truth = c;
  test::cut(c, 2, 100, 40);
  FillOptions options;
  options.method = "papilio";
  ASSERT_TRUE(run_fill(c, options));
  EXPECT_LT(test::mean_error_mm(c, truth, 2, [&] { Capture m = truth; test::cut(m, 2, 100, 40); return m; }()), 0.05);
}

// Pinned margins: papilio's error is at most this fraction of the better of paper and spline, on
// every protocol (measured, mild / strong: random30 0.19 / 0.31, random60 0.20 / 0.35, phase
// 0.78 / 0.89, both-wings 0.38 / 0.61, both-wings-long 0.21 / 0.49; with the paper's body axis on
// these noisy thoraxes, before body_axis.hpp's fit: 0.19 / 0.32, 0.22 / 0.40, 1.04 / 1.19 -- the
// spline better --, 0.44 / 0.68, 0.23 / 0.54; the phase and both-wing margins fail without the fit).
struct MarginCase {
  const char* asymmetry;
  GapKind kind;
  double max_ratio;
};

void PrintTo(const MarginCase& c, std::ostream* os) { *os << c.asymmetry << " " << test::to_string(c.kind); }

class ModelFillMargin : public ::testing::TestWithParam<MarginCase> {};

TEST_P(ModelFillMargin, BeatsPaperAndSplineOnAsymmetricSyntheticFlights) {
  const MarginCase c = GetParam();
  const double paper = synthetic_error_mm(c.asymmetry, c.kind, "paper");
  const double spline = synthetic_error_mm(c.asymmetry, c.kind, "spline");
  const double model = synthetic_error_mm(c.asymmetry, c.kind, "papilio");
  RecordProperty("ratio", std::to_string(model / std::min(paper, spline)));
  EXPECT_LT(model, c.max_ratio * std::min(paper, spline)) << "paper " << paper << " spline " << spline;
}

INSTANTIATE_TEST_SUITE_P(Protocols, ModelFillMargin,
                         ::testing::Values(MarginCase{"mild", GapKind::random30, 0.23},
                                           MarginCase{"strong", GapKind::random30, 0.35},
                                           MarginCase{"mild", GapKind::random60, 0.24},
                                           MarginCase{"strong", GapKind::random60, 0.39},
                                           MarginCase{"mild", GapKind::phase, 0.86},
                                           MarginCase{"strong", GapKind::phase, 0.97},
                                           MarginCase{"mild", GapKind::both_wings, 0.43},
                                           MarginCase{"strong", GapKind::both_wings, 0.67},
                                           MarginCase{"mild", GapKind::both_wings_long, 0.23},
                                           MarginCase{"strong", GapKind::both_wings_long, 0.53}));

// The `phase` gaps of noise-free strongly asymmetric flights (the truths of flights 11..14): the
// mirror's residual swings with the stroke and peaks in the gap, which the harmonic residual
// follows (residual_estimate.hpp). Measured 0.65 x the spline (1.78 / 2.74 mm); 0.89 x (2.44 mm)
// with PCHIP alone. With the synthetic noise (the margins above) 0.89 x, with the fitted body axis.
TEST(ModelFill, FollowsTheResidualSwingAtTheStrokeReversalOfANoiseFreeAsymmetricFlight) {
  double papilio = 0, spline = 0;
  for (std::uint64_t flight = 11; flight <= 14; ++flight) {
    const Capture truth = test::synthetic_pair(flight, "strong").second;
    papilio += test::score_fill(truth, truth, GapKind::phase, 1, "papilio").error_sum_mm;
    spline += test::score_fill(truth, truth, GapKind::phase, 1, "spline").error_sum_mm;
  }
  EXPECT_LT(papilio, 0.75 * spline) << papilio << " against " << spline;
}

// Each predictor alone, on random30 gaps: at most max_ratio x the better of paper and spline
// (measured: mirror residual 0.30 / 0.54, mirror periodic 0.30 / 0.45, template 0.20 / 0.40,
// two-line mirror 0.25 / 0.50 for mild / strong, 0.56 strong since it reads the denoised view;
// the flap spline, alone about the spline on these flights, is tested on the shared flights:
// shared_fill_test.cpp).
struct PredictorCase {
  const char* asymmetry;
  WingPredictor predictor;
  double max_ratio;
};

void PrintTo(const PredictorCase& c, std::ostream* os) { *os << c.asymmetry << " predictor " << int(c.predictor); }

class PredictorMargin : public ::testing::TestWithParam<PredictorCase> {};

TEST_P(PredictorMargin, EachPredictorAloneBeatsPaperAndSpline) {
  const PredictorCase c = GetParam();
  const double paper = synthetic_error_mm(c.asymmetry, GapKind::random30, "paper");
  const double spline = synthetic_error_mm(c.asymmetry, GapKind::random30, "spline");
  const double alone = ablation_error_mm(c.asymmetry, GapKind::random30, c.predictor);
  EXPECT_LT(alone, c.max_ratio * std::min(paper, spline)) << "paper " << paper << " spline " << spline;
}

using enum WingPredictor;
INSTANTIATE_TEST_SUITE_P(Predictors, PredictorMargin,
                         ::testing::Values(PredictorCase{"mild", mirror_residual, 0.35},
                                           PredictorCase{"strong", mirror_residual, 0.62},
                                           PredictorCase{"mild", mirror_periodic, 0.35},
                                           PredictorCase{"strong", mirror_periodic, 0.52},
                                           PredictorCase{"mild", template_beat, 0.25},
                                           PredictorCase{"strong", template_beat, 0.46},
                                           PredictorCase{"mild", mirror_two_line, 0.29},
                                           PredictorCase{"strong", mirror_two_line, 0.58}));

// The cross-check's weighting against the previous default, the mirror residual alone.
TEST(ModelFill, CrossCheckWeightingBeatsTheMirrorResidualAlone) {
  for (const char* asymmetry : {"mild", "strong"}) {
    const double alone = ablation_error_mm(asymmetry, GapKind::random30, mirror_residual);
    const double weighted = ablation_error_mm(asymmetry, GapKind::random30, std::nullopt);
    EXPECT_LT(weighted, 0.8 * alone) << asymmetry;  // measured 0.69 (mild), 0.71 (strong)
  }
}

// A flight whose left wing is a cubic of time (the spline is exact) and whose right wing flaps
// (its mirror says nothing about the left): the cross-check must find the spline.
Capture spline_friendly_flight() {
  Capture c = test::mirrored_flight();
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    const double t = double(f) / 100.0;
    const Eigen::Vector3d p = c.position(0, 0) + Eigen::Vector3d(30 + 5 * t, 20 - 3 * t * t, 10 + t * t * t);
    c.set_position(f, 2, p, FillMethod::measured);
  }
  return c;
}

GapWeights weights_for_cut(Capture c, std::size_t first, std::size_t count) {
  test::cut(c, 2, first, count);
  const BodyPlanes planes = body_planes(c, 0, FillOptions{});
  const WingContext context{c, planes, 0, 2, 1, flap_period_frames(c, require_wing_set(c).value())};
  return cross_check_weights(context, first, first + count - 1,
                             CrossCheckSpec{k_all_predictors, context.default_predictor(), true});
}

TEST(GapSelect, PicksTheSplineWhereTheMirrorIsWrong) {
  const GapWeights w = weights_for_cut(spline_friendly_flight(), 130, 40);
  EXPECT_GT(w.n_scored, 100u);
  EXPECT_LT(w.rms_mm[std::size_t(spline)], 1e-3);
  EXPECT_GT(w.rms_mm[std::size_t(mirror_residual)], 1.0);
  EXPECT_GT(w.weight[std::size_t(spline)], 0.9);
}

TEST(GapSelect, KeepsTheMirrorOnAnExactMirror) {
  const GapWeights w = weights_for_cut(test::mirrored_flight(), 130, 40);
  EXPECT_GT(w.n_scored, 100u);
  // Either roll interpolant of the mirror (the flight's roll is smooth: both are exact).
  EXPECT_GT(w.weight[std::size_t(mirror_residual)] + w.weight[std::size_t(mirror_two_line)], 0.9);
  EXPECT_LT(w.weight[std::size_t(spline)], 0.01);
}

TEST(GapSelect, ModelFillFollowsTheCrossCheck) {
  const Capture truth = spline_friendly_flight();
  Capture c = truth;
  test::cut(c, 2, 130, 40);
  const Capture gapped = c;
  ASSERT_TRUE(model_fill(c, FillOptions{}));
  // 0.057 mm: the phase factor, read off the flapping right wing, lends the flap spline a little
  // weight beside the exact spline on this (unflapping, cubic) left wing; below 0.05 without it.
  EXPECT_LT(test::mean_error_mm(c, truth, 2, gapped), 0.1);
  Capture mirror_only = gapped;
  ASSERT_TRUE(model_fill(mirror_only, FillOptions{}, ModelFillConfig{mirror_residual, std::nullopt}));
  EXPECT_GT(test::mean_error_mm(mirror_only, truth, 2, gapped), 1.0);
}

// The right wing moves along a straight line over frames 120-180: its spline across the gap's own
// frames (130-169) is nearly exact, across the windows beside the gap it is not, so the phase
// factor scales the left wing's own interpolants down, to its bound (mean square / 2), and only them.
TEST(GapSelect, ThePhaseFactorScalesTheOwnWingInterpolantsByTheOtherWing) {
  Capture c = test::mirrored_flight();
  const Eigen::Vector3d a = c.position(120, 1), b = c.position(180, 1);
  for (std::size_t f = 120; f <= 180; ++f) c.set_position(f, 1, a + (b - a) * (double(f) - 120.0) / 60.0, FillMethod::measured);
  test::cut(c, 2, 130, 40);
  const BodyPlanes planes = body_planes(c, 0, FillOptions{});
  const double period = flap_period_frames(c, require_wing_set(c).value());
  const WingContext left{c, planes, 0, 2, 1, period}, right{c, planes, 0, 1, 2, period};
  CrossCheckSpec spec{k_all_predictors, left.default_predictor(), true};
  const GapWeights without = cross_check_weights(left, 130, 169, spec);
  spec.other_wing = &right;
  const GapWeights with = cross_check_weights(left, 130, 169, spec);
  EXPECT_NEAR(with.rms_mm[std::size_t(spline)], without.rms_mm[std::size_t(spline)] / std::sqrt(2.0), 1e-9);
  EXPECT_LT(with.rms_mm[std::size_t(flap_spline)], without.rms_mm[std::size_t(flap_spline)]);
  for (WingPredictor p : {mirror_residual, mirror_periodic, template_beat, mirror_two_line})
    EXPECT_EQ(with.rms_mm[std::size_t(p)], without.rms_mm[std::size_t(p)]) << int(p);
}

TEST(GapSelect, WeightedPredictionSkipsNaNAndRenormalises) {
  GapWeights w;
  w.weight = {0.5, 0.25, 0.25, 0.0, 0.0, 0.0};
  const Eigen::Vector3d nan3 = Eigen::Vector3d::Constant(k_nan);
  const Eigen::Vector3d p =
      weighted_prediction(w, {Eigen::Vector3d(2, 0, 0), nan3, Eigen::Vector3d(8, 0, 0), nan3, nan3, nan3});
  EXPECT_NEAR(p.x(), (0.5 * 2 + 0.25 * 8) / 0.75, 1e-12);
  EXPECT_TRUE(std::isnan(weighted_prediction(w, {nan3, nan3, nan3, Eigen::Vector3d::Zero(), nan3, nan3}).x()));
}

}  // namespace
}  // namespace papilio::fill
