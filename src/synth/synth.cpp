#include <papilio/synth/synth.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>
#include <fmt/core.h>

#include "synth/dropouts.hpp"
#include "synth/flight_model.hpp"

namespace papilio::synth {
namespace {

using detail::DropoutChannel;
using detail::FlightTruth;

// Independent random streams per concern, so e.g. the truth does not change with missing_fraction.
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);  // splitmix64 finaliser
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::vector<Marker> marker_set(int markers) {
  if (markers == 5)
    return {{"T", Role::thorax}, {"RWD", Role::right_wing_dorsal}, {"RWV", Role::right_wing_ventral},
            {"LWD", Role::left_wing_dorsal}, {"LWV", Role::left_wing_ventral}};
  return {{"T", Role::thorax}, {"RW", Role::right_wing}, {"LW", Role::left_wing}};
}

// Truth positions per marker of marker_set(markers), frame by frame.
std::vector<std::vector<Eigen::Vector3d>> marker_paths(const SynthOptions& o, const FlightTruth& f) {
  if (o.markers != 5) return {f.thorax, f.right, f.left};
  const double half_mm = 0.5 * o.dorsal_ventral_offset_mm;
  std::vector<std::vector<Eigen::Vector3d>> paths(5, std::vector<Eigen::Vector3d>(f.thorax.size()));
  for (std::size_t i = 0; i < f.thorax.size(); ++i) {
    paths[0][i] = f.thorax[i];
    paths[1][i] = f.right[i] + half_mm * f.right_normal[i];
    paths[2][i] = f.right[i] - half_mm * f.right_normal[i];
    paths[3][i] = f.left[i] + half_mm * f.left_normal[i];
    paths[4][i] = f.left[i] - half_mm * f.left_normal[i];
  }
  return paths;
}

// Where each marker hides. Three markers: the right wing around mid-downstroke, the left around
// mid-upstroke (edge-on to the cameras at different phases), so both rarely vanish together.
// Five markers: a wing hides its own dorsal marker near the top of the stroke (dorsal sides face
// each other) and its ventral marker near the bottom.
std::vector<DropoutChannel> dropout_channels(const SynthOptions& o, const FlightTruth& f) {
  const DropoutChannel thorax{nullptr, 0, 0, 2.0, 1, 4};
  auto wing = [](const std::vector<double>& phase, double center) {
    return DropoutChannel{&phase, center, 0.33, 5.0, 2, 10};
  };
  if (o.markers == 5)
    return {thorax, wing(f.right_phase_cycles, 0.0), wing(f.right_phase_cycles, 0.5),
            wing(f.left_phase_cycles, 0.05), wing(f.left_phase_cycles, 0.55)};
  return {thorax, wing(f.right_phase_cycles, 0.25), wing(f.left_phase_cycles, 0.75)};
}

Capture make_truth(const SynthOptions& o, const std::vector<std::vector<Eigen::Vector3d>>& paths) {
  Capture truth(paths.front().size(), marker_set(o.markers), o.rate_hz);
  for (std::size_t m = 0; m < paths.size(); ++m)
    for (std::size_t i = 0; i < paths[m].size(); ++i) truth.set_position(i, m, paths[m][i], FillMethod::measured);
  return truth;
}

Capture make_observed(const SynthOptions& o, const Capture& truth, const std::vector<std::vector<std::uint8_t>>& mask) {
  std::mt19937_64 rng(stream_seed(o.seed, 3));
  std::normal_distribution<double> noise(0.0, 1.0);
  Capture observed = truth;
  for (std::size_t m = 0; m < truth.n_markers(); ++m)
    for (std::size_t i = 0; i < truth.n_frames(); ++i) {
      // Drawn for every sample, hidden or not, so the noise does not depend on the dropouts.
      // Drawn one by one, z first: the order of a call's arguments is unspecified (g++, which
      // made every published figure, draws them right to left; clang left to right).
      const double z = noise(rng), y = noise(rng), x = noise(rng);
      const Eigen::Vector3d e(x, y, z);
      if (mask[m][i]) observed.clear(i, m);
      else observed.set_position(i, m, truth.position(i, m) + o.noise_mm * e, FillMethod::measured);
    }
  return observed;
}

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// Flapping angle 180 - e_R - e_L, the elevations taken about the body axis chord: each wing's
// angle above the lateral direction in the plane perpendicular to the chord.
double flapping_angle_deg(const Eigen::Vector3d& axis, const Eigen::Vector3d& w_right, const Eigen::Vector3d& w_left) {
  const Eigen::Vector3d lateral = axis.cross(Eigen::Vector3d::UnitZ()).normalized();  // to the right
  const Eigen::Vector3d up = lateral.cross(axis.normalized());
  return 180.0 - deg(std::atan2(w_right.dot(up), w_right.dot(lateral))) -
         deg(std::atan2(w_left.dot(up), -w_left.dot(lateral)));
}

void measure_truth(const SynthOptions& o, const FlightTruth& f, SynthResult& r) {
  const std::size_t n = f.thorax.size(), m = std::size_t(o.body_axis_step_frames);
  double path_mm = 0, distance_mm = 0;
  r.flapping_angle_min_deg = r.pitch_min_deg = 360;
  r.flapping_angle_max_deg = r.pitch_max_deg = -360;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) path_mm += (f.thorax[i] - f.thorax[i - 1]).norm();
    distance_mm += (f.right[i] - f.thorax[i]).norm() + (f.left[i] - f.thorax[i]).norm();
    const Eigen::Vector3d axis = i + m < n ? f.thorax[i + m] - f.thorax[i] : f.thorax[n - 1] - f.thorax[n - 1 - m];
    const double beta = flapping_angle_deg(axis, f.right[i] - f.thorax[i], f.left[i] - f.thorax[i]);
    r.flapping_angle_min_deg = std::min(r.flapping_angle_min_deg, beta);
    r.flapping_angle_max_deg = std::max(r.flapping_angle_max_deg, beta);
    if (i + m >= n) continue;
    const double pitch = deg(std::atan2(axis.z(), std::hypot(axis.x(), axis.y())));
    r.pitch_min_deg = std::min(r.pitch_min_deg, pitch);
    r.pitch_max_deg = std::max(r.pitch_max_deg, pitch);
  }
  r.mean_speed_m_s = path_mm / 1000.0 / (double(n - 1) / o.rate_hz);
  r.wing_distance_mm = distance_mm / double(2 * n);
}

void record_metadata(const SynthOptions& o, const SynthResult& r, Capture& c, const char* kind) {
  c.metadata["source"] = "papilio synth";
  c.metadata["synth.kind"] = kind;
  c.metadata["synth.seed"] = std::to_string(o.seed);
  c.metadata["synth.duration_s"] = fmt::format("{}", o.duration_s);
  c.metadata["synth.rate_hz"] = fmt::format("{}", o.rate_hz);
  c.metadata["synth.missing_fraction"] = fmt::format("{}", o.missing_fraction);
  c.metadata["synth.missing_fraction_achieved"] = fmt::format("{:.4f}", r.missing_fraction);
  c.metadata["synth.asymmetry"] = std::string(to_string(o.asymmetry));
  c.metadata["synth.markers"] = std::to_string(o.markers);
  c.metadata["synth.noise_mm"] = fmt::format("{}", o.noise_mm);
  c.metadata["synth.flap_frequency_hz"] = fmt::format("{}", o.flap_frequency_hz);
  c.metadata["synth.flap_amplitude_deg"] = fmt::format("{}", o.flap_amplitude_deg);
  c.metadata["synth.flap_mean_deg"] = fmt::format("{}", o.flap_mean_deg);
  c.metadata["synth.speed_m_s"] = fmt::format("{}", o.speed_m_s);
  c.metadata["synth.undulation_amplitude_mm"] = fmt::format("{}", o.undulation_amplitude_mm);
  c.metadata["synth.wing_distance_mm"] = fmt::format("{}", o.wing_distance_mm);
  c.metadata["synth.dorsal_ventral_offset_mm"] = fmt::format("{}", o.dorsal_ventral_offset_mm);
  c.metadata["synth.body_axis_step_frames"] = std::to_string(o.body_axis_step_frames);
  c.metadata["synth.is_ends_measured"] = o.is_ends_measured ? "true" : "false";
  c.metadata["synth.mean_speed_m_s"] = fmt::format("{:.4f}", r.mean_speed_m_s);
}

}  // namespace

Expected<SynthResult> generate(const SynthOptions& o) {
  PAPILIO_CHECK(o.validate());
  const auto n_frames = std::size_t(std::lround(o.duration_s * o.rate_hz));
  std::mt19937_64 kinematics_rng(stream_seed(o.seed, 1));
  const detail::FlightParams params = detail::draw_params(o, kinematics_rng);
  const FlightTruth flight = detail::build_flight(o, params, n_frames);

  SynthResult r;
  r.truth = make_truth(o, marker_paths(o, flight));
  std::mt19937_64 dropout_rng(stream_seed(o.seed, 2));
  const detail::DropoutPlan plan(dropout_channels(o, flight), n_frames, o.rate_hz, dropout_rng);
  const auto mask = plan.mask(plan.calibrate(o.missing_fraction, o.is_ends_measured), o.is_ends_measured);
  r.observed = make_observed(o, r.truth, mask);
  r.missing_fraction = detail::DropoutPlan::any_missing_fraction(mask);

  r.flap_frequency_hz = r.undulation_frequency_hz = o.flap_frequency_hz;
  r.flap_amplitude_deg = o.flap_amplitude_deg;
  r.right_amplitude_deg = params.right.amplitude_deg;
  r.left_amplitude_deg = params.left.amplitude_deg;
  r.phase_lag_deg = params.left.phase_lag_deg - params.right.phase_lag_deg;
  r.undulation_amplitude_mm = o.undulation_amplitude_mm;
  r.roll_amplitude_deg = params.roll_amplitude_rad * 180.0 / std::numbers::pi;
  measure_truth(o, flight, r);
  record_metadata(o, r, r.observed, "observed");
  record_metadata(o, r, r.truth, "truth");
  return r;
}

}  // namespace papilio::synth
