#pragma once
// Synthetic butterfly captures with known ground truth (docs/synth.md describes the model).
//
// A flight is a body path (forward speed, slow turns, vertical undulation at the flapping
// frequency), a body orientation (along the thorax velocity, so yaw follows the turns and pitch
// oscillates with the undulation at the flapping frequency; a slow roll) and per forewing a
// sinusoidal stroke about the body axis with a fore-aft sweep. The observed capture
// adds Gaussian noise and drops markers in phase-locked windows of each wingbeat plus random short
// gaps, calibrated so the requested fraction of frames misses at least one marker.
#include <cstdint>
#include <string>
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::synth {

// How far the left wing departs from the mirror image of the right one.
//   none:   the left wing is the exact mirror of the right through the body plane (the plane
//           containing the thorax, the body axis r_t(i+m) - r_t(i) and the vertical; for the
//           last m frames the axis is r_t(N-1) - r_t(N-1-m)), so the paper's symmetric fill
//           (Eq. 1-4) is exact on the noise-free truth; no body roll.
//   mild:   stroke amplitudes differ by +-5 %, the left wing lags by 5 deg, body roll +-8 deg.
//   strong: +-15 %, 15 deg lag, body roll +-20 deg.
enum class Asymmetry { none, mild, strong };

std::string_view to_string(Asymmetry asymmetry);
// Parses "none" / "mild" / "strong"; fails (usage) naming the accepted values.
Expected<Asymmetry> asymmetry_from_string(std::string_view name);

struct SynthOptions {
  std::uint64_t seed = 1;         // every random draw comes from std::mt19937_64 streams of it
  double duration_s = 0.5;        // capture length; frames = round(duration_s * rate_hz)
  double rate_hz = 500;           // capture rate
  double missing_fraction = 0.79; // fraction of frames missing >= 1 marker, in [0, 0.95]
  Asymmetry asymmetry = Asymmetry::mild;
  int markers = 3;                // 3: thorax, right, left; 5: thorax + dorsal/ventral per wing
  double noise_mm = 0.3;          // std. deviation of the Gaussian noise per coordinate (observed)
  double flap_frequency_hz = 10;  // used exactly (no jitter), e.g. between two spectrum bins
  double flap_amplitude_deg = 150;     // peak-to-peak flapping angle beta, in (0, 200]
  double flap_mean_deg = 150;          // time mean of beta (180 = wings level on average); the
                                       // range mean +- amplitude / 2 must stay in [5, 355]
  double speed_m_s = 1.2;              // nominal forward speed of the thorax
  double undulation_amplitude_mm = 3;  // vertical body undulation, half peak-to-peak
  double wing_distance_mm = 40;        // thorax to forewing marker (mean; +-1.5 mm wing bending)
  double dorsal_ventral_offset_mm = 2.6;  // 5 markers: distance between the two markers of a wing
  int body_axis_step_frames = 8;       // m: the body axis is r_t(i+m) - r_t(i) (clamped at the end)
  bool is_ends_measured = true;        // first and last frame keep every marker (no end gaps)

  // Fails (usage) naming the offending option and its accepted range.
  Status validate() const;
};

// The generated capture, its ground truth and the kinematics it was built with.
struct SynthResult {
  Capture observed;  // noisy, with gaps (NaN, FillMethod::missing)
  Capture truth;     // noise-free, gap-free, same markers, every sample FillMethod::measured

  double flap_frequency_hz = 0;       // exactly the option
  // Flapping angle beta = 180 - e_R - e_L, e = a wing's elevation about the body axis (its angle
  // above the lateral direction in the plane perpendicular to r_t(i+m) - r_t(i)).
  double flap_amplitude_deg = 0;      // nominal peak-to-peak beta (mean of both wings)
  double right_amplitude_deg = 0;     // per-wing nominal amplitude (2 x the peak-to-peak of e_R)
  double left_amplitude_deg = 0;
  double phase_lag_deg = 0;           // left wing behind the right
  double flapping_angle_min_deg = 0;  // beta measured on the truth
  double flapping_angle_max_deg = 0;
  double undulation_frequency_hz = 0; // = flap frequency
  double undulation_amplitude_mm = 0; // nominal (half peak-to-peak of the vertical undulation)
  double mean_speed_m_s = 0;          // measured on the truth thorax: mean |dr/dt|
  double wing_distance_mm = 0;        // measured on the truth: mean thorax-to-wing distance
  double pitch_min_deg = 0;           // measured on the truth: elevation of r_t(i+m) - r_t(i)
  double pitch_max_deg = 0;
  double roll_amplitude_deg = 0;
  double missing_fraction = 0;        // achieved in `observed`
};

// Builds a synthetic flight. Deterministic for given options; the truth does not depend on
// missing_fraction or noise_mm. Fails (usage) when the options do not validate.
// Markers: 3 -> "T" (thorax), "RW" (right_wing), "LW" (left_wing);
//          5 -> "T", "RWD", "RWV", "LWD", "LWV" (right_wing_dorsal, ...).
// Every option and the seed are recorded in metadata as "synth.<name>".
Expected<SynthResult> generate(const SynthOptions& options);

}  // namespace papilio::synth
