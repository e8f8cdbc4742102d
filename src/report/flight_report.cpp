#include <papilio/report/flight_report.hpp>

#include <cmath>

#include <fmt/format.h>

#include <papilio/analyze/flight_metrics.hpp>
#include <papilio/core/atomic_file.hpp>
#include <papilio/report/html_report.hpp>

#include "report/analysis_figures.hpp"

namespace papilio::report {
namespace {

const std::string k_time = "time [s]";

std::vector<double> times(const analyze::Kinematics& k, std::size_t n) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = double(i) / k.rate_hz;
  return t;
}

std::vector<double> component(const std::vector<Eigen::Vector3d>& v, int axis, double scale = 1.0) {
  std::vector<double> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = v[i][axis] * scale;
  return out;
}

// The series padded with NaN to n values (yaw/pitch/roll have N - m).
std::vector<double> padded(std::vector<double> v, std::size_t n) {
  v.resize(n, k_nan);
  return v;
}

double nan_mean(const std::vector<double>& v) {
  double sum = 0;
  std::size_t n = 0;
  for (double x : v)
    if (std::isfinite(x)) sum += x, ++n;
  return n ? sum / double(n) : k_nan;
}

Figure trajectories(const analyze::Kinematics& k) {
  const auto& p = k.thorax_mm;
  return {"trajectories", "Thorax position over time (Figure 8a)",
          {{"thorax XYZ", k_time, "position [mm]", times(k, k.n_frames),
            {{"x", component(p, 0)}, {"y", component(p, 1)}, {"z (up)", component(p, 2)}}, {}}}, ""};
}

Figure velocity(const analyze::Kinematics& k) {
  const auto& v = k.velocity_mm_s;
  const double mean = nan_mean(k.speed_m_s);
  return {"velocity", "Thorax velocity (Figure 8b)",
          {{"velocity components, speed v and its mean", k_time, "velocity [m/s]", times(k, k.n_frames),
            {{"v_x", component(v, 0, 1e-3)}, {"v_y", component(v, 1, 1e-3)}, {"v_z (up)", component(v, 2, 1e-3)},
             {"v", k.speed_m_s}, {fmt::format("mean v = {:.2f}", mean), std::vector<double>(k.n_frames, mean), true}}, {}}},
          ""};
}

Figure undulation(const analyze::Kinematics& k) {
  const auto t = times(k, k.n_frames);
  return {"undulation", "Body undulation (Figure 9)",
          {{"vertical position and its mean trend", k_time, "vertical position [mm]", t,
            {{"z", k.vertical_mm}, {"mean trend", k.vertical_trend_mm, true}}, {}},
           {"undulation about the mean trend", k_time, "undulation [mm]", t, {{"z - trend", k.undulation_mm}}, {}}},
          ""};
}

Figure flapping(const analyze::Kinematics& k) {
  return {"flapping", "Flapping angle (Figure 10a)",
          {{"flapping angle beta = 180 - e_R - e_L", k_time, "flapping angle [deg]", times(k, k.n_frames),
            {{"beta", k.beta_deg}}, {}}}, ""};
}

Figure euler(const analyze::Kinematics& k) {
  const std::size_t n = k.n_frames;
  return {"euler", "Body angles (Figure 10b)",
          {{"yaw psi, pitch theta, roll phi", k_time, "angle [deg]", times(k, n),
            {{"yaw", padded(k.yaw_deg, n)}, {"pitch", padded(k.pitch_deg, n)}, {"roll", padded(k.roll_deg, n)}}, {}}},
          "yaw, pitch and roll use the body axis r_t(i+m) - r_t(i): the last m frames have none."};
}

}  // namespace

Expected<ReportData> make_report_data(const Capture& processed, const std::string& file) {
  PAPILIO_TRY(const analyze::FlightAnalysis a, analyze::analyze_flight(processed, file));
  ReportData d;
  const analyze::Kinematics& k = a.kinematics;
  d.figures = {trajectories(k), velocity(k), undulation(k), flapping(k), euler(k), detail::spectrum_figure(a)};
  d.table2 = detail::table2_row(a.metrics);
  d.warnings = a.metrics.messages;
  return d;
}

FlightReportPage render_flight_report(const Capture& processed, const Capture* raw, const std::string& file) {
  FlightReportPage page;
  ReportData data;
  if (auto made = make_report_data(processed, file)) data = std::move(*made);
  else data.warnings.push_back("no figures: " + made.error().message);
  for (const Figure& f : data.figures) page.summary.n_panels += f.panels.size();
  page.html = render_html(processed, raw, data);
  page.summary.bytes = page.html.size();
  page.summary.warnings = data.warnings;
  return page;
}

Expected<ReportSummary> write_flight_report(const std::filesystem::path& path, const Capture& processed,
                                            const Capture* raw, const std::string& file) {
  FlightReportPage page = render_flight_report(processed, raw, file);
  PAPILIO_CHECK(write_file_atomic(path, page.html));
  return std::move(page.summary);
}

}  // namespace papilio::report
