#include "support/report_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "support/flapping_flight.hpp"

namespace papilio::test {
namespace {

using report::PlotPanel;

std::vector<double> times(const Capture& c) {
  std::vector<double> t(c.n_frames());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = double(i) / c.rate_hz();
  return t;
}

std::vector<double> coordinate(const Capture& c, std::size_t m, int axis, double scale = 1.0) {
  std::vector<double> v(c.series(m, axis).begin(), c.series(m, axis).end());
  for (double& x : v) x *= scale;
  return v;
}

// Central differences of a series, per second.
std::vector<double> derivative(const std::vector<double>& x, double rate_hz) {
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(x.size() - 1, i + 1);
    d[i] = (x[b] - x[a]) / double(b - a) * rate_hz;
  }
  return d;
}

// Single-sided DFT amplitude up to 50 Hz.
PlotPanel spectrum(const std::vector<double>& x, double rate_hz, const std::string& name) {
  PlotPanel p{"amplitude spectrum of " + name, "frequency [Hz]", "amplitude [deg]", {}, {{name, {}}}, {}};
  const std::size_t n = x.size();
  double mean = 0;
  for (double v : x) mean += v / double(n);
  for (std::size_t k = 1; double(k) * rate_hz / double(n) <= 50.0; ++k) {
    std::complex<double> s = 0;
    for (std::size_t i = 0; i < n; ++i) s += (x[i] - mean) * std::polar(1.0, -2 * std::numbers::pi * double(k * i) / double(n));
    p.x.push_back(double(k) * rate_hz / double(n));
    p.series[0].values.push_back(2 * std::abs(s) / double(n));
  }
  std::size_t best = 0;
  for (std::size_t k = 0; k < p.x.size(); ++k) if (p.series[0].values[k] > p.series[0].values[best]) best = k;
  p.peaks.push_back({p.x[best], p.series[0].values[best], std::to_string(p.x[best]).substr(0, 5) + " Hz"});
  return p;
}

report::ReportData figures(const Capture& c) {
  const auto t = times(c);
  report::ReportData d;
  d.title = "papilio report: synthetic flapping flight (test fixture)";
  std::vector<double> vx = derivative(coordinate(c, 0, 0, 1e-3), c.rate_hz()), vy = derivative(coordinate(c, 0, 1, 1e-3), c.rate_hz()),
                      vz = derivative(coordinate(c, 0, 2, 1e-3), c.rate_hz()), speed(t.size()), mean(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) speed[i] = std::sqrt(vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]);
  double avg = 0;
  for (double s : speed) avg += s / double(speed.size());
  std::fill(mean.begin(), mean.end(), avg);
  std::vector<double> z = coordinate(c, 0, 2), trend(t.size(), 300.0), und(t.size()), beta(t.size()), zero(t.size(), 0.0);
  for (std::size_t i = 0; i < t.size(); ++i) und[i] = z[i] - trend[i], beta[i] = flapping_angle_deg(c, i);
  d.figures = {
      {"trajectories", "Thorax position (Figure 8a)", {{"thorax XYZ", "time [s]", "position [mm]", t,
          {{"x", coordinate(c, 0, 0)}, {"y", coordinate(c, 0, 1)}, {"z", z}}, {}}}, ""},
      {"velocity", "Thorax velocity (Figure 8b)", {{"velocity", "time [s]", "velocity [m/s]", t,
          {{"v_x", vx}, {"v_y", vy}, {"v_z", vz}, {"v", speed}, {"mean v", mean, true}}, {}}}, ""},
      {"undulation", "Body undulation (Figure 9)", {{"vertical position and mean trend", "time [s]", "z [mm]", t, {{"z", z}, {"trend", trend, true}}, {}},
          {"undulation about the trend", "time [s]", "undulation [mm]", t, {{"z - trend", und}}, {}}}, ""},
      {"flapping", "Flapping angle (Figure 10a)", {{"flapping angle", "time [s]", "beta [deg]", t, {{"beta", beta}}, {}}}, ""},
      {"euler", "Body angles (Figure 10b)", {{"yaw, pitch, roll", "time [s]", "angle [deg]", t, {{"yaw", zero}, {"pitch", zero}, {"roll", zero}}, {}}}, ""},
      {"spectrum", "Amplitude spectra (Figure 11)", {spectrum(beta, c.rate_hz(), "beta")}, ""},
  };
  d.table2 = {{"Length [s]", "Flapping frequency [Hz]", "Velocity [m/s]"}, {"0.50", "10.50", "1.20"}, "fixture values"};
  return d;
}

}  // namespace

ReportFixture make_report_fixture() {
  ReportFixture f;
  f.processed = make_flapping_flight();
  f.raw = f.processed;
  for (std::size_t i = 100; i < 120; ++i) {
    f.raw.clear(i, 1);
    f.processed.set_fill(i, 1, FillMethod::symmetry);
    f.processed.set_error_mm(i, 1, 0.5 + 0.1 * double(i - 100));  // 0.5 .. 2.4 mm, the fill's confidence
  }
  for (std::size_t i = 180; i < 186; ++i) {
    f.raw.clear(i, 0);
    f.processed.set_fill(i, 0, FillMethod::spline);
  }
  f.extras = figures(f.processed);
  return f;
}

}  // namespace papilio::test
