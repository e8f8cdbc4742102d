#pragma once
// The flight-level numbers of one capture: the paper's Table 2 columns under their
// paper-compatible definitions, papilio's refined estimates beside them (`_refined`), and the
// numbers beyond the paper (wingbeats, wing asymmetry, stroke plane). docs/kinematics.md has
// every definition with its equation.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <papilio/analyze/kinematics.hpp>
#include <papilio/analyze/spectrum.hpp>
#include <papilio/analyze/wingbeats.hpp>

namespace papilio::analyze {

struct AnalyzeOptions {
  KinematicsOptions kinematics;
  double flapping_min_hz = 3.0;  // beta and undulation peaks are searched above this
  double euler_min_hz = 0.5;     // yaw, pitch and roll peaks are searched above this
  double min_wingbeats = 2.0;    // fewer cycles in the capture: frequencies "not resolvable"
  Status validate() const;
};

// One frequency per analysed series; nullopt = not resolvable (see FlightMetrics::messages).
struct FrequencySet {
  std::optional<double> flapping, undulation, yaw, pitch, roll;
};

using Range = std::pair<double, double>;  // [min, max]

struct FlightMetrics {
  std::string file;
  std::optional<int> flight_number;  // NN of "flightNN" in the file name
  std::size_t n_frames = 0;
  double rate_hz = 0.0;
  double frequency_resolution_hz = 0.0;  // rate / N, the bin width of the N-frame spectra

  // Table 2 (paper-compatible definitions).
  double length_s = 0.0;                            // N / rate
  std::optional<double> flapping_frequency_hz;      // raw FFT bin of beta above 3 Hz
  std::optional<double> flapping_amplitude_deg;     // time mean of the fixed-plane inter-wing angle
  std::optional<double> undulation_frequency_hz;    // raw FFT bin of the undulation above 3 Hz
  std::optional<double> undulation_amplitude_mm;    // mean |vertical - degree-5 trend|
  std::optional<double> velocity_m_s;               // mean |central-difference thorax velocity|
  // papilio's estimates of the same quantities.
  std::optional<double> flapping_frequency_refined_hz;    // least-squares sine fit, sub-bin
  std::optional<double> flapping_amplitude_refined_deg;   // mean per-wingbeat peak-to-trough of beta
  std::optional<double> undulation_frequency_refined_hz;  // sub-bin, sine and trend fitted jointly
  std::optional<double> undulation_amplitude_refined_mm;  // mean per-wingbeat half peak-to-trough
                                                          // about the jointly fitted trend

  std::optional<Range> pitch_range_deg, yaw_range_deg, roll_range_deg;
  FrequencySet dominant_frequency_hz;          // raw bins (Figure 11)
  FrequencySet dominant_frequency_refined_hz;  // sub-bin

  // Beyond the paper.
  std::vector<Wingbeat> wingbeats;
  std::map<std::string, Spread> wingbeat_spread;  // uncertainty of the flight-level numbers
  std::optional<double> stroke_plane_angle_deg;   // mean over wingbeats
  std::optional<double> right_elevation_mean_deg, left_elevation_mean_deg;
  std::optional<double> elevation_asymmetry_deg;  // mean of e_R - e_L
  std::optional<double> amplitude_asymmetry_deg;  // mean over beats of right - left amplitude
  std::optional<double> wing_phase_lag_deg;       // phase of e_L minus e_R at the flapping frequency
                                                  // (> 0: the left wing lags the right)

  // How much of the capture each estimate used (frames without a missing marker it needs).
  std::map<std::string, std::size_t> frames_used;  // thorax, beta, euler (of N, N, N - m)
  std::vector<std::string> messages;               // not resolvable, gaps, resolution
};

// Spectra of the analysed series (the runs the frequencies came from), for plotting.
struct FlightSpectra {
  Spectrum beta, undulation, yaw, pitch, roll;
};

struct FlightAnalysis {
  FlightMetrics metrics;
  Kinematics kinematics;
  FlightSpectra spectra;
  // Vertical position minus the trend fitted jointly with the undulation sine (N frames; NaN
  // outside the run used, or all NaN when the frequency is not resolvable).
  std::vector<double> undulation_refined_mm;
};

// Analyses one capture. `file` is recorded (and its "flightNN" number parsed) and prefixes the
// messages. Missing samples are skipped: means use every frame where the series exists, spectra
// and wingbeats use the longest run of frames without a gap. Fails (bad_data) as
// compute_kinematics, or (usage) on invalid options.
Expected<FlightAnalysis> analyze_flight(const Capture& capture, const std::string& file,
                                        const AnalyzeOptions& options = {});

// The flight number in a file name: the digits after "flight" (case-insensitive), e.g.
// "data/flight05.txt" -> 5; none when the name has no such part.
std::optional<int> flight_number_from_path(const std::string& path);

}  // namespace papilio::analyze
