#include <papilio/analyze/wingbeats.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <span>

namespace papilio::analyze {
namespace {

using Eigen::Vector3d;

// An extremum at a fractional index, from the parabola through the sample and its neighbours.
struct Extremum {
  double index = 0.0;
  double value = 0.0;
};
Extremum refine(std::span<const double> y, std::size_t i) {
  if (i == 0 || i + 1 >= y.size()) return {double(i), y[i]};
  const double a = y[i - 1], b = y[i], c = y[i + 1];
  const double curvature = a - 2.0 * b + c;
  if (curvature == 0.0) return {double(i), b};
  const double delta = std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
  return {double(i) + delta, b - 0.25 * (a - c) * delta};
}

// The whole window must lie inside the run: near an edge a dip cannot be told from a turning
// point beyond it (and the clamped body axis of the last m frames can make one).
bool is_window_minimum(std::span<const double> y, std::size_t i, std::size_t half) {
  if (i < half || i + half >= y.size() || !(y[i] < y[i - 1]) || !(y[i] <= y[i + 1])) return false;
  for (std::size_t j = i - half; j <= i + half; ++j)
    if (y[j] < y[i]) return false;
  return true;
}

std::vector<std::size_t> minima(std::span<const double> y, std::size_t half) {
  std::vector<std::size_t> out;
  for (std::size_t i = 1; i + 1 < y.size(); ++i)
    if (is_window_minimum(y, i, half) && (out.empty() || i - out.back() > half)) out.push_back(i);
  return out;
}

// max - min of y over [a, b], both extrema parabola-refined.
double range_in(std::span<const double> y, std::size_t a, std::size_t b) {
  const auto first = y.begin() + std::ptrdiff_t(a), last = y.begin() + std::ptrdiff_t(b) + 1;
  const std::size_t hi = std::size_t(std::max_element(first, last) - y.begin());
  const std::size_t lo = std::size_t(std::min_element(first, last) - y.begin());
  return refine(y, hi).value - refine(y, lo).value;
}

double mean_in(std::span<const double> y, std::size_t a, std::size_t b) {
  double sum = 0.0;
  for (std::size_t i = a; i < b; ++i) sum += y[i];
  return sum / double(b - a);
}

Vector3d horizontal_unit(Vector3d v) {
  v.z() = 0.0;
  const double n = v.norm();
  return n > 1e-12 ? Vector3d(v / n) : Vector3d::Constant(k_nan);
}

struct Run {
  std::span<const double> beta, right, left, speed, undulation;
};

Wingbeat make_beat(const Kinematics& k, const Run& run, std::size_t first, std::size_t a,
                   std::size_t b) {
  const auto top = std::max_element(run.beta.begin() + std::ptrdiff_t(a) + 1,
                                    run.beta.begin() + std::ptrdiff_t(b));
  const std::size_t peak = std::size_t(top - run.beta.begin());
  const Extremum start = refine(run.beta, a), end = refine(run.beta, b), max = refine(run.beta, peak);
  Wingbeat w;
  w.start_s = (double(first) + start.index) / k.rate_hz;
  w.end_s = (double(first) + end.index) / k.rate_hz;
  w.period_s = w.end_s - w.start_s;
  w.frequency_hz = 1.0 / w.period_s;
  w.amplitude_deg = max.value - 0.5 * (start.value + end.value);
  w.downstroke_fraction = (max.index - start.index) / (end.index - start.index);
  w.right_amplitude_deg = range_in(run.right, a, b);
  w.left_amplitude_deg = range_in(run.left, a, b);
  const Vector3d chord = 0.5 * (k.right_wing_mm[first + peak] - k.right_wing_mm[first + a] +
                                k.left_wing_mm[first + peak] - k.left_wing_mm[first + a]);
  w.stroke_plane_angle_deg =
      stroke_plane_angle_deg(chord, horizontal_unit(k.thorax_mm[first + b] - k.thorax_mm[first + a]));
  w.speed_m_s = mean_in(run.speed, a, b);
  w.undulation_amplitude_mm = 0.5 * range_in(run.undulation, a, b);
  return w;
}

}  // namespace

double stroke_plane_angle_deg(const Vector3d& downstroke_chord_mm, const Vector3d& heading) {
  return std::atan2(-downstroke_chord_mm.z(), downstroke_chord_mm.dot(heading)) * 180.0 /
         std::numbers::pi;
}

std::vector<Wingbeat> segment_wingbeats(const Kinematics& k, std::size_t first, std::size_t count,
                                        double frequency_hz, std::span<const double> undulation_mm) {
  std::vector<Wingbeat> beats;
  if (!(frequency_hz > 0.0) || first + count > k.n_frames || undulation_mm.size() != k.n_frames)
    return beats;
  auto sub = [&](const std::vector<double>& v) { return std::span<const double>(v).subspan(first, count); };
  const Run run{sub(k.beta_deg), sub(k.right_elevation_deg), sub(k.left_elevation_deg),
                sub(k.speed_m_s), undulation_mm.subspan(first, count)};
  const double period_frames = k.rate_hz / frequency_hz;
  const auto half = std::max<std::size_t>(1, std::size_t(0.3 * period_frames));
  const std::vector<std::size_t> lows = minima(run.beta, half);
  for (std::size_t j = 0; j + 1 < lows.size(); ++j)
    if (lows[j + 1] > lows[j] + 1) beats.push_back(make_beat(k, run, first, lows[j], lows[j + 1]));
  return beats;
}

Spread spread_of(const std::vector<double>& values) {
  Spread s;
  s.n = values.size();
  if (s.n == 0) return {k_nan, k_nan, 0};
  for (double v : values) s.mean += v;
  s.mean /= double(s.n);
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = s.n > 1 ? std::sqrt(ss / double(s.n - 1)) : k_nan;
  return s;
}

std::map<std::string, Spread> wingbeat_spread(const std::vector<Wingbeat>& beats) {
  const std::pair<const char*, double Wingbeat::*> fields[] = {
      {"period_s", &Wingbeat::period_s},
      {"frequency_hz", &Wingbeat::frequency_hz},
      {"amplitude_deg", &Wingbeat::amplitude_deg},
      {"downstroke_fraction", &Wingbeat::downstroke_fraction},
      {"right_amplitude_deg", &Wingbeat::right_amplitude_deg},
      {"left_amplitude_deg", &Wingbeat::left_amplitude_deg},
      {"stroke_plane_angle_deg", &Wingbeat::stroke_plane_angle_deg},
      {"speed_m_s", &Wingbeat::speed_m_s},
      {"undulation_amplitude_mm", &Wingbeat::undulation_amplitude_mm}};
  std::map<std::string, Spread> out;
  for (const auto& [name, member] : fields) {
    std::vector<double> values;
    for (const Wingbeat& w : beats) values.push_back(w.*member);
    out[name] = spread_of(values);
  }
  return out;
}

}  // namespace papilio::analyze
