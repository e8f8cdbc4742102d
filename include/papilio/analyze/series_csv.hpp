#pragma once
// Per-flight time series and spectra as CSV, for plotting (paper Figures 8-11). Column names carry
// their units; missing values are empty cells.
#include <filesystem>
#include <string>
#include <vector>

#include <papilio/analyze/flight_metrics.hpp>

namespace papilio::analyze {

// One row per frame: frame, time_s, thorax_{x,y,z}_mm, velocity_{x,y,z}_m_s, speed_m_s,
// vertical_mm, vertical_trend_mm, undulation_mm, undulation_refined_mm, right_elevation_deg,
// left_elevation_deg, beta_deg, beta_fixed_plane_deg, yaw_deg, pitch_deg, roll_deg (the last three
// empty for the last m frames, where the body axis has no forward difference).
std::string series_csv(const FlightAnalysis& analysis);

// One row per bin: frequency_hz, amplitude_<unit> (e.g. amplitude_deg).
std::string spectrum_csv(const Spectrum& spectrum, const std::string& unit);

// Writes DIR/STEM.series.csv and DIR/STEM.spectrum_{beta,undulation,yaw,pitch,roll}.csv
// atomically, creating DIR if needed; returns the paths written. Fails (io) naming the path.
Expected<std::vector<std::filesystem::path>> write_series(const FlightAnalysis& analysis,
                                                          const std::filesystem::path& dir,
                                                          const std::string& stem);

}  // namespace papilio::analyze
