#include <papilio/analyze/series_csv.hpp>

#include <cmath>
#include <system_error>

#include <fmt/core.h>

#include <papilio/core/atomic_file.hpp>

namespace papilio::analyze {
namespace {

void cell(std::string& out, double v) {
  out += ',';
  if (std::isfinite(v)) out += fmt::format("{:.9g}", v);
}

void vector_cells(std::string& out, const Eigen::Vector3d& v, double scale) {
  for (int a = 0; a < 3; ++a) cell(out, v[a] * scale);
}

double at(const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : k_nan; }

}  // namespace

std::string series_csv(const FlightAnalysis& analysis) {
  const Kinematics& k = analysis.kinematics;
  std::string out =
      "frame,time_s,thorax_x_mm,thorax_y_mm,thorax_z_mm,velocity_x_m_s,velocity_y_m_s,velocity_z_m_s,"
      "speed_m_s,vertical_mm,vertical_trend_mm,undulation_mm,undulation_refined_mm,"
      "right_elevation_deg,left_elevation_deg,beta_deg,beta_fixed_plane_deg,yaw_deg,pitch_deg,roll_deg\n";
  for (std::size_t i = 0; i < k.n_frames; ++i) {
    out += fmt::format("{}", i);
    cell(out, double(i) / k.rate_hz);
    vector_cells(out, k.thorax_mm[i], 1.0);
    vector_cells(out, k.velocity_mm_s[i], 1e-3);
    for (const auto* series : {&k.speed_m_s, &k.vertical_mm, &k.vertical_trend_mm, &k.undulation_mm,
                               &analysis.undulation_refined_mm, &k.right_elevation_deg,
                               &k.left_elevation_deg, &k.beta_deg, &k.beta_fixed_plane_deg,
                               &k.yaw_deg, &k.pitch_deg, &k.roll_deg})
      cell(out, at(*series, i));
    out += '\n';
  }
  return out;
}

std::string spectrum_csv(const Spectrum& spectrum, const std::string& unit) {
  std::string out = "frequency_hz,amplitude_" + unit + "\n";
  for (std::size_t b = 0; b < spectrum.amplitude.size(); ++b)
    out += fmt::format("{:.9g},{:.9g}\n", spectrum.frequency_hz[b], spectrum.amplitude[b]);
  return out;
}

Expected<std::vector<std::filesystem::path>> write_series(const FlightAnalysis& analysis,
                                                          const std::filesystem::path& dir,
                                                          const std::string& stem) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return io_error(fmt::format("{}: cannot create the series folder: {}", dir.string(), ec.message()));
  const FlightSpectra& s = analysis.spectra;
  const std::pair<std::string, std::string> files[] = {
      {stem + ".series.csv", series_csv(analysis)},
      {stem + ".spectrum_beta.csv", spectrum_csv(s.beta, "deg")},
      {stem + ".spectrum_undulation.csv", spectrum_csv(s.undulation, "mm")},
      {stem + ".spectrum_yaw.csv", spectrum_csv(s.yaw, "deg")},
      {stem + ".spectrum_pitch.csv", spectrum_csv(s.pitch, "deg")},
      {stem + ".spectrum_roll.csv", spectrum_csv(s.roll, "deg")}};
  std::vector<std::filesystem::path> written;
  for (const auto& [name, content] : files) {
    const std::filesystem::path path = dir / name;
    PAPILIO_CHECK(write_file_atomic(path, content));
    written.push_back(path);
  }
  return written;
}

}  // namespace papilio::analyze
