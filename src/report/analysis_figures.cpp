#include "report/analysis_figures.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include <fmt/format.h>

namespace papilio::report::detail {
namespace {

// The spectrum's bins up to max_hz (the 0 Hz bin left out: the mean is removed).
PlotPanel spectrum_panel(const std::string& title, const std::string& unit, const analyze::Spectrum& s, double max_hz) {
  PlotPanel p{title, "frequency [Hz]", "amplitude [" + unit + "]", {}, {}, {}};
  for (std::size_t k = 1; k < s.frequency_hz.size() && s.frequency_hz[k] <= max_hz; ++k) p.x.push_back(s.frequency_hz[k]);
  return p;
}

void add_series(PlotPanel& p, const std::string& name, const analyze::Spectrum& s, std::optional<double> peak_hz) {
  PlotSeries series{name, {}};
  for (std::size_t k = 1; k <= p.x.size() && k < s.amplitude.size(); ++k) series.values.push_back(s.amplitude[k]);
  series.values.resize(p.x.size(), k_nan);
  if (peak_hz) {
    for (std::size_t k = 0; k < p.x.size(); ++k)
      if (std::abs(p.x[k] - *peak_hz) < 1e-9 * std::max(1.0, *peak_hz))
        p.peaks.push_back({p.x[k], series.values[k], fmt::format("{} {:.2f} Hz", name, *peak_hz)});
  }
  p.series.push_back(std::move(series));
}

bool same_bins(const analyze::Spectrum& a, const analyze::Spectrum& b) {
  return a.n_samples == b.n_samples && a.rate_hz == b.rate_hz;
}

std::string cell(const std::optional<double>& v) { return v ? fmt::format("{:.2f}", *v) : "n/a"; }

}  // namespace

Figure spectrum_figure(const analyze::FlightAnalysis& a, double max_hz) {
  const analyze::FlightSpectra& s = a.spectra;
  const analyze::FrequencySet& f = a.metrics.dominant_frequency_hz;
  Figure fig{"spectrum", "Amplitude spectra (Figure 11)", {}, ""};
  PlotPanel beta = spectrum_panel("flapping angle beta", "deg", s.beta, max_hz);
  add_series(beta, "beta", s.beta, f.flapping);
  PlotPanel und = spectrum_panel("body undulation", "mm", s.undulation, max_hz);
  add_series(und, "undulation", s.undulation, f.undulation);
  fig.panels = {beta, und};
  PlotPanel body = spectrum_panel("body angles", "deg", s.yaw, max_hz);
  add_series(body, "yaw", s.yaw, f.yaw);
  for (auto [name, spectrum, peak] : {std::tuple{"pitch", &s.pitch, f.pitch}, std::tuple{"roll", &s.roll, f.roll}}) {
    if (same_bins(s.yaw, *spectrum)) {
      add_series(body, name, *spectrum, peak);
      continue;
    }
    PlotPanel own = spectrum_panel(std::string("body angle ") + name, "deg", *spectrum, max_hz);
    add_series(own, name, *spectrum, peak);
    fig.panels.push_back(own);
  }
  fig.panels.insert(fig.panels.begin() + 2, body);
  fig.note = fmt::format("Bin width {:.2f} Hz (rate / frames); the marked peaks are analyze's dominant frequencies.",
                         a.metrics.frequency_resolution_hz);
  return fig;
}

TableRow table2_row(const analyze::FlightMetrics& m) {
  TableRow row;
  row.columns = {"Flight #", "Length [s]", "Flapping frequency [Hz]", "Flapping amplitude [deg]",
                 "Undulation frequency [Hz]", "Undulation amplitude [mm]", "Velocity [m/s]"};
  row.values = {m.flight_number ? std::to_string(*m.flight_number) : "-", fmt::format("{:.2f}", m.length_s),
                cell(m.flapping_frequency_hz), cell(m.flapping_amplitude_deg), cell(m.undulation_frequency_hz),
                cell(m.undulation_amplitude_mm), cell(m.velocity_m_s)};
  row.note = fmt::format("Paper definitions (Table 2). papilio's refined estimates: flapping {} Hz, amplitude {} deg; "
                         "undulation {} Hz, amplitude {} mm; {} complete wingbeats.",
                         cell(m.flapping_frequency_refined_hz), cell(m.flapping_amplitude_refined_deg),
                         cell(m.undulation_frequency_refined_hz), cell(m.undulation_amplitude_refined_mm), m.wingbeats.size());
  return row;
}

}  // namespace papilio::report::detail
