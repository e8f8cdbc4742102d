#include <papilio/analyze/flight_metrics.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/core.h>

namespace papilio::analyze {
namespace {

struct RunSpan {
  std::size_t first = 0;
  std::size_t count = 0;
};

// The longest run of frames where every given series is finite.
RunSpan longest_run(std::initializer_list<const std::vector<double>*> series, std::size_t n) {
  RunSpan best, current;
  for (std::size_t i = 0; i < n; ++i) {
    const bool ok = std::all_of(series.begin(), series.end(),
                                [i](const std::vector<double>* s) { return std::isfinite((*s)[i]); });
    if (!ok) { current = {i + 1, 0}; continue; }
    if (++current.count > best.count) best = current;
  }
  return best;
}

std::size_t count_finite(const std::vector<double>& v) {
  return std::size_t(std::count_if(v.begin(), v.end(), [](double x) { return std::isfinite(x); }));
}

std::optional<double> mean_finite(const std::vector<double>& v, bool absolute = false) {
  double sum = 0.0;
  std::size_t n = 0;
  for (double x : v)
    if (std::isfinite(x)) { sum += absolute ? std::abs(x) : x; ++n; }
  if (n == 0) return std::nullopt;
  return sum / double(n);
}

std::optional<Range> range_finite(const std::vector<double>& v) {
  std::optional<Range> r;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    if (!r) r = Range{x, x};
    r->first = std::min(r->first, x);
    r->second = std::max(r->second, x);
  }
  return r;
}

// Spectrum, raw peak and sub-bin fit of the longest gap-free run of one series.
struct Estimate {
  Spectrum spectrum;
  RunSpan run;
  std::optional<Peak> peak;
  std::optional<SineFit> fit;
  double cycles() const {
    if (!peak || !fit) return 0.0;
    return std::min(double(peak->bin), double(run.count) / spectrum.rate_hz * fit->frequency_hz);
  }
};

Estimate estimate(const std::vector<double>& series, double rate_hz, double min_hz) {
  Estimate e;
  e.run = longest_run({&series}, series.size());
  const std::span<const double> run = std::span<const double>(series).subspan(e.run.first, e.run.count);
  e.spectrum = amplitude_spectrum(run, rate_hz);
  e.peak = find_peak(e.spectrum, min_hz);
  if (e.peak) e.fit = refine_peak(run, rate_hz, *e.peak);
  return e;
}

double wrap_deg(double a) { return a - 360.0 * std::round(a / 360.0); }

class Analyzer {
 public:
  Analyzer(FlightAnalysis& out, const AnalyzeOptions& options)
      : m_out(out), m_m(out.metrics), m_k(out.kinematics), m_options(options) {}
  void run();

 private:
  void note(const std::string& text) { m_m.messages.push_back(m_m.file + ": " + text); }
  void table2_means();
  void frequencies();
  bool resolvable(const char* what, const Estimate& e);
  void euler(const char* what, const std::vector<double>& series, Spectrum& spectrum,
             std::optional<double>& raw, std::optional<double>& refined);
  void refine_undulation(Estimate& und);
  void wingbeats();
  void asymmetry();
  void usage_notes();

  FlightAnalysis& m_out;
  FlightMetrics& m_m;
  const Kinematics& m_k;
  const AnalyzeOptions& m_options;
  bool m_is_short = false;
};

void Analyzer::run() {
  m_m.n_frames = m_k.n_frames;
  m_m.rate_hz = m_k.rate_hz;
  m_m.length_s = double(m_k.n_frames) / m_k.rate_hz;
  m_m.frequency_resolution_hz = m_k.rate_hz / double(m_k.n_frames);
  table2_means();
  frequencies();
  if (!m_is_short) wingbeats();
  asymmetry();
  usage_notes();
}

void Analyzer::table2_means() {
  m_m.velocity_m_s = mean_finite(m_k.speed_m_s);
  m_m.flapping_amplitude_deg = mean_finite(m_k.beta_fixed_plane_deg);
  m_m.undulation_amplitude_mm = mean_finite(m_k.undulation_mm, true);
  m_m.pitch_range_deg = range_finite(m_k.pitch_deg);
  m_m.yaw_range_deg = range_finite(m_k.yaw_deg);
  m_m.roll_range_deg = range_finite(m_k.roll_deg);
}

bool Analyzer::resolvable(const char* what, const Estimate& e) {
  if (e.peak && !(e.peak->amplitude > 1e-9)) {
    note(fmt::format("{} frequency not resolvable: the series does not oscillate", what));
    return false;
  }
  if (e.peak && e.fit && e.cycles() >= m_options.min_wingbeats) return true;
  const double seconds = double(e.run.count) / m_k.rate_hz;
  if (e.fit)
    note(fmt::format("{} frequency not resolvable: {:.3f} s holds {:.1f} cycles at ~{:.1f} Hz (needs {:g})",
                     what, seconds, e.cycles(), e.fit->frequency_hz, m_options.min_wingbeats));
  else
    note(fmt::format("{} frequency not resolvable: {:.3f} s has no spectrum bin above {:g} Hz", what,
                     seconds, m_options.flapping_min_hz));
  return false;
}

void Analyzer::frequencies() {
  const Estimate beta = estimate(m_k.beta_deg, m_k.rate_hz, m_options.flapping_min_hz);
  Estimate und = estimate(m_k.undulation_mm, m_k.rate_hz, m_options.flapping_min_hz);
  refine_undulation(und);
  m_out.spectra.beta = beta.spectrum;
  m_out.spectra.undulation = und.spectrum;
  if (resolvable("flapping", beta)) {
    m_m.flapping_frequency_hz = beta.peak->frequency_hz;
    m_m.flapping_frequency_refined_hz = beta.fit->frequency_hz;
  } else {
    m_is_short = true;
  }
  if (!m_is_short && resolvable("undulation", und)) {
    m_m.undulation_frequency_hz = und.peak->frequency_hz;
    m_m.undulation_frequency_refined_hz = und.fit->frequency_hz;
  }
  FrequencySet& raw = m_m.dominant_frequency_hz;
  FrequencySet& refined = m_m.dominant_frequency_refined_hz;
  raw.flapping = m_m.flapping_frequency_hz;
  raw.undulation = m_m.undulation_frequency_hz;
  refined.flapping = m_m.flapping_frequency_refined_hz;
  refined.undulation = m_m.undulation_frequency_refined_hz;
  euler("yaw", m_k.yaw_deg, m_out.spectra.yaw, raw.yaw, refined.yaw);
  euler("pitch", m_k.pitch_deg, m_out.spectra.pitch, raw.pitch, refined.pitch);
  euler("roll", m_k.roll_deg, m_out.spectra.roll, raw.roll, refined.roll);
}

// Refits the undulation on the raw vertical position with the polynomial trend and the sine
// together, so the trend cannot absorb part of the oscillation.
void Analyzer::refine_undulation(Estimate& und) {
  m_out.undulation_refined_mm.assign(m_k.n_frames, k_nan);
  if (!und.peak) return;
  const auto vertical = std::span<const double>(m_k.vertical_mm).subspan(und.run.first, und.run.count);
  und.fit = refine_peak(vertical, m_k.rate_hz, *und.peak, 2, m_options.kinematics.trend_degree);
  for (std::size_t i = 0; i < und.run.count; ++i)
    m_out.undulation_refined_mm[und.run.first + i] = vertical[i] - und.fit->baseline[i];
}

void Analyzer::euler(const char* what, const std::vector<double>& series, Spectrum& spectrum,
                     std::optional<double>& raw, std::optional<double>& refined) {
  const Estimate e = estimate(series, m_k.rate_hz, m_options.euler_min_hz);
  spectrum = e.spectrum;
  if (m_is_short || !e.peak || !e.fit) return;
  raw = e.peak->frequency_hz;
  refined = e.fit->frequency_hz;
  if (e.cycles() < m_options.min_wingbeats)
    note(fmt::format("{} peak at {:.2f} Hz is only {:.1f} cycles in {:.3f} s: a trend more than an "
                     "oscillation", what, *raw, e.cycles(), double(e.run.count) / m_k.rate_hz));
}

void Analyzer::wingbeats() {
  const std::vector<double>& undulation = m_out.undulation_refined_mm;
  const RunSpan run = longest_run({&m_k.beta_deg, &m_k.speed_m_s, &undulation}, m_k.n_frames);
  m_m.wingbeats = segment_wingbeats(m_k, run.first, run.count, *m_m.flapping_frequency_refined_hz,
                                    undulation);
  if (m_m.wingbeats.empty()) {
    note("no complete wingbeat found: per-wingbeat numbers not available");
    return;
  }
  m_m.wingbeat_spread = wingbeat_spread(m_m.wingbeats);
  m_m.flapping_amplitude_refined_deg = m_m.wingbeat_spread["amplitude_deg"].mean;
  m_m.undulation_amplitude_refined_mm = m_m.wingbeat_spread["undulation_amplitude_mm"].mean;
  m_m.stroke_plane_angle_deg = m_m.wingbeat_spread["stroke_plane_angle_deg"].mean;
  m_m.amplitude_asymmetry_deg =
      m_m.wingbeat_spread["right_amplitude_deg"].mean - m_m.wingbeat_spread["left_amplitude_deg"].mean;
}

void Analyzer::asymmetry() {
  m_m.right_elevation_mean_deg = mean_finite(m_k.right_elevation_deg);
  m_m.left_elevation_mean_deg = mean_finite(m_k.left_elevation_deg);
  if (m_m.right_elevation_mean_deg && m_m.left_elevation_mean_deg)
    m_m.elevation_asymmetry_deg = *m_m.right_elevation_mean_deg - *m_m.left_elevation_mean_deg;
  if (!m_m.flapping_frequency_refined_hz) return;
  const RunSpan run = longest_run({&m_k.right_elevation_deg, &m_k.left_elevation_deg}, m_k.n_frames);
  auto sub = [&](const std::vector<double>& v) { return std::span<const double>(v).subspan(run.first, run.count); };
  const double f = *m_m.flapping_frequency_refined_hz;
  const SineFit right = fit_sine(sub(m_k.right_elevation_deg), m_k.rate_hz, f);
  const SineFit left = fit_sine(sub(m_k.left_elevation_deg), m_k.rate_hz, f);
  m_m.wing_phase_lag_deg = wrap_deg((left.phase_rad - right.phase_rad) * 180.0 / std::numbers::pi);
}

void Analyzer::usage_notes() {
  const std::size_t n = m_k.n_frames, n_euler = n - m_k.body_axis_step_frames;
  m_m.frames_used["thorax"] = count_finite(m_k.speed_m_s);
  m_m.frames_used["beta"] = count_finite(m_k.beta_deg);
  m_m.frames_used["euler"] = count_finite(m_k.pitch_deg);
  const std::pair<const char*, std::size_t> totals[] = {{"thorax", n}, {"beta", n}, {"euler", n_euler}};
  for (const auto& [what, total] : totals) {
    const std::size_t used = m_m.frames_used[what];
    if (used < total)
      note(fmt::format("{}: {} of {} frames used ({} skipped for missing markers; spectra use the "
                       "longest run without a gap)", what, used, total, total - used));
  }
  note(fmt::format("spectrum resolution {:.2f} Hz (rate / N = {:g} / {}): the Table 2 frequencies "
                   "are bin centres, the _refined ones sub-bin", m_m.frequency_resolution_hz,
                   m_k.rate_hz, n));
}

}  // namespace

Status AnalyzeOptions::validate() const {
  PAPILIO_CHECK(kinematics.validate());
  if (!(flapping_min_hz >= 0.0) || !(euler_min_hz >= 0.0))
    return usage_error("peak search floors must be >= 0 Hz");
  if (!(min_wingbeats > 0.0)) return usage_error("minimum wingbeats must be above 0");
  return {};
}

std::optional<int> flight_number_from_path(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const std::size_t at = name.find("flight");
  if (at == std::string::npos) return std::nullopt;
  std::size_t i = at + 6;
  int number = 0, digits = 0;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i])) && digits < 6) {
    number = number * 10 + (name[i++] - '0');
    ++digits;
  }
  if (digits == 0) return std::nullopt;
  return number;
}

Expected<FlightAnalysis> analyze_flight(const Capture& capture, const std::string& file,
                                        const AnalyzeOptions& options) {
  PAPILIO_CHECK(options.validate());
  auto kinematics = compute_kinematics(capture, options.kinematics);
  if (!kinematics) return Error{kinematics.error().code, file + ": " + kinematics.error().message};
  FlightAnalysis out;
  out.kinematics = std::move(*kinematics);
  out.metrics.file = file;
  out.metrics.flight_number = flight_number_from_path(file);
  Analyzer(out, options).run();
  return out;
}

}  // namespace papilio::analyze
