// papilio::synth::generate: the truth is a plausible butterfly flight with the stated kinematics.
#include <papilio/synth/synth.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "support/synth_checks.hpp"

namespace papilio::synth {
namespace {

SynthResult make(SynthOptions o) {
  auto r = generate(o);
  EXPECT_TRUE(r.has_value()) << (r ? "" : r.error().message);
  return std::move(*r);
}

// Body axis chord r_t(f + 8) - r_t(f), clamped to the last 8 frames.
Eigen::Vector3d chord(const Capture& c, std::size_t f) {
  const std::size_t a = std::min(f, c.n_frames() - 9);
  return c.position(a + 8, 0) - c.position(a, 0);
}

// 180 - e_R - e_L: the wings' elevations seen along the body axis, computed from the dihedral
// between each wing's half-plane and the body's horizontal half-plane.
double flapping_angle_deg(const Capture& c, std::size_t f) {
  const Eigen::Vector3d x = chord(c, f).normalized();
  auto seen_along_axis = [&](std::size_t m) {
    const Eigen::Vector3d w = c.position(f, m) - c.position(f, 0);
    return Eigen::Vector3d(w - w.dot(x) * x);
  };
  const Eigen::Vector3d horizontal_right = x.cross(Eigen::Vector3d::UnitZ()).normalized();
  auto elevation_deg = [&](const Eigen::Vector3d& w, double side) {
    const double c_angle = std::clamp(side * w.normalized().dot(horizontal_right), -1.0, 1.0);
    const double sign = w.dot(Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(x) * x) >= 0 ? 1 : -1;
    return sign * std::acos(c_angle) * 180 / std::numbers::pi;
  };
  return 180 - elevation_deg(seen_along_axis(1), 1) - elevation_deg(seen_along_axis(2), -1);
}

std::vector<double> thorax_z(const Capture& c) {
  auto z = c.series(0, 2);
  return {z.begin(), z.end()};
}

TEST(SynthKinematics, ThoraxMovesAtAboutOnePointTwoMetresPerSecond) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SynthOptions o;
    o.seed = seed;
    const SynthResult r = make(o);
    double path_mm = 0;
    for (std::size_t f = 1; f < r.truth.n_frames(); ++f)
      path_mm += (r.truth.position(f, 0) - r.truth.position(f - 1, 0)).norm();
    const double speed_m_s = path_mm / 1000 / (double(r.truth.n_frames() - 1) / 500);
    EXPECT_NEAR(speed_m_s, 1.2, 0.05) << "seed " << seed;
    EXPECT_NEAR(r.mean_speed_m_s, speed_m_s, 1e-9);
  }
}

TEST(SynthKinematics, WingMarkersStayAboutFortyMillimetresFromTheThorax) {
  const SynthResult r = make(SynthOptions{});
  double sum_mm = 0;
  for (std::size_t f = 0; f < r.truth.n_frames(); ++f)
    for (std::size_t w : {1u, 2u}) {
      const double d = (r.truth.position(f, w) - r.truth.position(f, 0)).norm();
      EXPECT_GT(d, 38.0);
      EXPECT_LT(d, 42.0);
      sum_mm += d;
    }
  EXPECT_NEAR(sum_mm / double(2 * r.truth.n_frames()), 40.0, 0.3);
}

TEST(SynthKinematics, FlappingAngleNeverClosesAndSpansTheAmplitude) {
  for (Asymmetry a : {Asymmetry::none, Asymmetry::mild, Asymmetry::strong}) {
    SynthOptions o;
    o.asymmetry = a;
    const SynthResult r = make(o);
    double lo = 180, hi = 0;
    for (std::size_t f = 0; f < r.truth.n_frames(); ++f) {
      lo = std::min(lo, flapping_angle_deg(r.truth, f));
      hi = std::max(hi, flapping_angle_deg(r.truth, f));
    }
    EXPECT_GT(lo, 60.0) << to_string(a);  // the wings never touch
    EXPECT_NEAR(0.5 * (lo + hi), 150.0, 3.0) << to_string(a);
    EXPECT_NEAR(hi - lo, 150.0, 6.0) << to_string(a);
    EXPECT_NEAR(r.flapping_angle_min_deg, lo, 1e-9);
    EXPECT_NEAR(r.flapping_angle_max_deg, hi, 1e-9);
  }
}

TEST(SynthKinematics, NoneIsAnExactMirrorThroughTheBodyPlane) {
  SynthOptions o;
  o.asymmetry = Asymmetry::none;
  const SynthResult r = make(o);
  double worst_mm = 0;
  for (std::size_t f = 0; f < r.truth.n_frames(); ++f) {
    const Eigen::Vector3d mirrored = test::mirror_through_body_plane(r.truth, 0, f, 8, r.truth.position(f, 1));
    worst_mm = std::max(worst_mm, (mirrored - r.truth.position(f, 2)).norm());
  }
  EXPECT_LT(worst_mm, 1e-9);
}

TEST(SynthKinematics, MildAndStrongAreNotMirrors) {
  for (auto [a, at_least_mm] : {std::pair{Asymmetry::mild, 2.0}, std::pair{Asymmetry::strong, 6.0}}) {
    SynthOptions o;
    o.asymmetry = a;
    const SynthResult r = make(o);
    double sum_mm = 0;
    for (std::size_t f = 0; f < r.truth.n_frames(); ++f)
      sum_mm += (test::mirror_through_body_plane(r.truth, 0, f, 8, r.truth.position(f, 1)) - r.truth.position(f, 2)).norm();
    EXPECT_GT(sum_mm / double(r.truth.n_frames()), at_least_mm) << to_string(a);
  }
}

TEST(SynthKinematics, BodyUndulatesAtTheFlappingFrequency) {
  SynthOptions o;
  o.duration_s = 0.6;
  const SynthResult r = make(o);
  const double amplitude_mm = test::sine_amplitude(thorax_z(r.truth), 500, 10.0);
  EXPECT_NEAR(amplitude_mm, 3.0, 0.3);
  EXPECT_EQ(r.undulation_amplitude_mm, 3.0);
  EXPECT_EQ(r.undulation_frequency_hz, 10.0);
}

TEST(SynthKinematics, FlapFrequencyIsUsedExactly) {
  SynthOptions o;
  o.asymmetry = Asymmetry::none;  // flapping angle = 150 - A/2 cos(2 pi f t + c)
  o.flap_frequency_hz = 10.37;    // between two 2 Hz spectrum bins of a 0.5 s capture
  const SynthResult r = make(o);
  std::vector<double> beta;
  for (std::size_t f = 0; f < r.truth.n_frames(); ++f) beta.push_back(flapping_angle_deg(r.truth, f));
  double at_f = 0, near_f = 0;
  EXPECT_NEAR(test::sine_amplitude(beta, 500, 10.37, &at_f), 75.0, 1.0);
  test::sine_amplitude(beta, 500, 10.27, &near_f);
  EXPECT_LT(at_f, 0.5);           // degrees RMS: a sine at exactly 10.37 Hz explains the angle
  EXPECT_GT(near_f, 2 * at_f) << at_f;  // and one 0.1 Hz away does not
  EXPECT_EQ(r.flap_frequency_hz, 10.37);
}

TEST(SynthKinematics, AsymmetryChangesAmplitudesAndPhase) {
  SynthOptions o;
  o.asymmetry = Asymmetry::strong;
  const SynthResult r = make(o);
  EXPECT_NEAR(std::abs(r.right_amplitude_deg - r.left_amplitude_deg), 0.3 * 150, 1e-9);
  EXPECT_NEAR(0.5 * (r.right_amplitude_deg + r.left_amplitude_deg), 150, 1e-9);
  EXPECT_EQ(r.phase_lag_deg, 15.0);
  EXPECT_EQ(r.roll_amplitude_deg, 20.0);
  o.asymmetry = Asymmetry::none;
  EXPECT_EQ(make(o).roll_amplitude_deg, 0.0);
}

TEST(SynthKinematics, PitchOscillatesAtTheFlappingFrequency) {
  const SynthResult r = make(SynthOptions{});
  std::vector<double> pitch_deg;
  for (std::size_t f = 0; f + 8 < r.truth.n_frames(); ++f) {
    const Eigen::Vector3d a = chord(r.truth, f);
    pitch_deg.push_back(std::atan2(a.z(), std::hypot(a.x(), a.y())) * 180 / std::numbers::pi);
  }
  double residual_deg = 0;
  EXPECT_GT(test::sine_amplitude(pitch_deg, 500, 10.0, &residual_deg), 5.0);
  EXPECT_LT(residual_deg, 1.0);
  EXPECT_NEAR(r.pitch_min_deg, *std::min_element(pitch_deg.begin(), pitch_deg.end()), 1e-9);
  EXPECT_NEAR(r.pitch_max_deg, *std::max_element(pitch_deg.begin(), pitch_deg.end()), 1e-9);
}

TEST(SynthKinematics, FiveMarkersSitOneOffsetApartAlongTheWingNormal) {
  SynthOptions o;
  o.markers = 5;
  const SynthResult r = make(o);
  ASSERT_EQ(r.truth.n_markers(), 5u);
  EXPECT_EQ(r.truth.marker(1).name, "RWD");
  EXPECT_EQ(r.truth.marker(4).role, Role::left_wing_ventral);
  for (std::size_t f = 0; f < r.truth.n_frames(); ++f) {
    const Eigen::Vector3d d = r.truth.position(f, 1) - r.truth.position(f, 2);
    const Eigen::Vector3d mid = 0.5 * (r.truth.position(f, 1) + r.truth.position(f, 2));
    EXPECT_NEAR(d.norm(), 2.6, 1e-9);
    EXPECT_NEAR(d.normalized().dot((mid - r.truth.position(f, 0)).normalized()), 0.0, 1e-9);
  }
}

TEST(SynthKinematics, FiveMarkersHideDorsalAndVentralOnDifferentStrokes) {
  SynthOptions o;
  o.markers = 5;
  const SynthResult r = make(o);
  EXPECT_GT(double(r.observed.missing_count(1)) / 250, 0.2);
  EXPECT_GT(double(r.observed.missing_count(2)) / 250, 0.2);
  EXPECT_LT(test::both_missing_fraction(r.observed, 1, 2), 0.12);  // they substitute for each other
  EXPECT_LT(test::both_missing_fraction(r.observed, 3, 4), 0.12);
}

}  // namespace
}  // namespace papilio::synth
