// papilio.analyze, papilio.table2, papilio.figures (the kinematics of `papilio analyze` and the
// report's Figures 8-11) and papilio.synth.
#include "bindings.hpp"

#include <pybind11/numpy.h>

#include <papilio/analyze/flight_set.hpp>
#include <papilio/analyze/paper_table2.hpp>
#include <papilio/report/flight_report.hpp>
#include <papilio/synth/synth.hpp>

namespace papilio::python {
namespace {

std::string source_of(const Capture& c) {
  const auto it = c.metadata.find("source");
  return it == c.metadata.end() ? std::string() : it->second;
}

// A Capture or a sequence of them; `file` a name or one per capture (None: each capture's source,
// which is the path given to papilio.read, as the CLI names a flight by the path it was given).
struct Flights {
  std::vector<const Capture*> captures;
  std::vector<std::string> files;
  bool is_one = false;
};

Flights flights_of(py::handle captures, py::handle file) {
  Flights f;
  f.is_one = py::isinstance<Capture>(captures);
  if (f.is_one) f.captures.push_back(&captures.cast<const Capture&>());
  else
    for (py::handle c : captures.cast<py::sequence>()) f.captures.push_back(&c.cast<const Capture&>());
  if (file.is_none())
    for (const Capture* c : f.captures) f.files.push_back(source_of(*c));
  else if (f.is_one) f.files.push_back(file.cast<std::string>());
  else f.files = file.cast<std::vector<std::string>>();
  if (f.files.size() != f.captures.size())
    throw py::value_error("analyze(): " + std::to_string(f.files.size()) + " file names for " +
                          std::to_string(f.captures.size()) + " captures");
  return f;
}

analyze::AnalyzeOptions analyze_options(std::optional<std::size_t> body_axis_step, std::optional<int> trend_degree,
                                        std::optional<double> min_wingbeats) {
  analyze::AnalyzeOptions o;
  if (body_axis_step) o.kinematics.body_axis_step_frames = *body_axis_step;
  if (trend_degree) o.kinematics.trend_degree = *trend_degree;
  if (min_wingbeats) o.min_wingbeats = *min_wingbeats;
  check(o.validate());
  return o;
}

std::vector<analyze::FlightMetrics> metrics_of(const Flights& f, const analyze::AnalyzeOptions& options) {
  std::vector<analyze::FlightMetrics> metrics;
  for (std::size_t i = 0; i < f.captures.size(); ++i)
    metrics.push_back(take(analyze::analyze_flight(*f.captures[i], f.files[i], options)).metrics);
  return metrics;
}

py::object analyze_flights(py::handle captures, py::handle file, std::optional<std::size_t> body_axis_step,
                           std::optional<int> trend_degree, std::optional<double> min_wingbeats) {
  const Flights f = flights_of(captures, file);
  const auto options = analyze_options(body_axis_step, trend_degree, min_wingbeats);
  const std::string json = without_gil([&] {
    const auto metrics = metrics_of(f, options);
    return f.is_one ? json_text(analyze::flight_json(metrics.front())) : analyze::flights_json(metrics);
  });
  return json_text_to_python(json);
}

std::string table2(py::handle captures, py::handle file) {
  const Flights f = flights_of(captures, file);
  return without_gil([&] { return analyze::format_table2(metrics_of(f, analyze::AnalyzeOptions{})); });
}

py::array numbers(const std::vector<double>& v) { return py::array_t<double>(py::ssize_t(v.size()), v.data()); }

py::dict panel_dict(const report::PlotPanel& p) {
  py::list series, peaks;
  for (const auto& s : p.series)
    series.append(py::dict(py::arg("name") = s.name, py::arg("values") = numbers(s.values),
                           py::arg("dashed") = s.is_dashed));
  for (const auto& k : p.peaks) peaks.append(py::dict(py::arg("x") = k.x, py::arg("y") = k.y, py::arg("label") = k.label));
  return py::dict(py::arg("title") = p.title, py::arg("x_label") = p.x_label, py::arg("y_label") = p.y_label,
                  py::arg("x") = numbers(p.x), py::arg("series") = series, py::arg("peaks") = peaks);
}

py::dict figures(const Capture& capture, std::optional<std::string> file) {
  const auto data = take(without_gil([&] { return report::make_report_data(capture, file.value_or(source_of(capture))); }));
  py::dict out;
  for (const report::Figure& fig : data.figures) {
    py::list panels;
    for (const auto& p : fig.panels) panels.append(panel_dict(p));
    out[py::str(fig.id)] = py::dict(py::arg("title") = fig.title, py::arg("note") = fig.note, py::arg("panels") = panels);
  }
  return out;
}

void set_asymmetry(synth::SynthOptions& o, py::handle v) { o.asymmetry = take(synth::asymmetry_from_string(v.cast<std::string>())); }

// Every option of synth::SynthOptions; a new field is one line here.
const std::vector<Keyword<synth::SynthOptions>>& synth_keywords() {
  using O = synth::SynthOptions;
  static const std::vector<Keyword<O>> table = {
      {"seed", "int", "random seed (default 1)", member(&O::seed)},
      {"duration_s", "float", "length in seconds (default 0.5)", member(&O::duration_s)},
      {"rate_hz", "float", "frame rate in Hz (default 500)", member(&O::rate_hz)},
      {"missing_fraction", "float", "fraction of frames missing >= 1 marker, 0..0.95 (default 0.79)", member(&O::missing_fraction)},
      {"asymmetry", "str", "none (exact mirrors), mild (default) or strong", &set_asymmetry},
      {"markers", "int", "3 (thorax, wings) or 5 (dorsal + ventral per wing)", member(&O::markers)},
      {"noise_mm", "float", "measurement noise, standard deviation per coordinate (default 0.3)", member(&O::noise_mm)},
      {"flap_frequency_hz", "float", "flapping frequency, used exactly (default 10)", member(&O::flap_frequency_hz)},
      {"flap_amplitude_deg", "float", "peak-to-peak flapping angle, (0, 200] (default 150)", member(&O::flap_amplitude_deg)},
      {"flap_mean_deg", "float", "time mean of the flapping angle (default 150)", member(&O::flap_mean_deg)},
      {"speed_m_s", "float", "forward speed of the thorax (default 1.2)", member(&O::speed_m_s)},
      {"undulation_amplitude_mm", "float", "vertical undulation, half peak-to-peak (default 3)", member(&O::undulation_amplitude_mm)},
      {"wing_distance_mm", "float", "thorax to forewing marker (default 40)", member(&O::wing_distance_mm)},
      {"dorsal_ventral_offset_mm", "float", "5 markers: distance of a wing's two markers (default 2.6)", member(&O::dorsal_ventral_offset_mm)},
      {"body_axis_step_frames", "int", "m of the body axis r_t(i+m) - r_t(i) (default 8)", member(&O::body_axis_step_frames)},
      {"is_ends_measured", "bool", "first and last frame keep every marker (default True)", member(&O::is_ends_measured)},
  };
  return table;
}

py::tuple synth_capture(const py::kwargs& kwargs) {
  synth::SynthOptions options;
  apply_keywords(options, kwargs, synth_keywords(), "synth");
  check(options.validate());
  synth::SynthResult result = take(without_gil([&] { return synth::generate(options); }));
  return py::make_tuple(std::move(result.observed), std::move(result.truth));
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def("analyze", &analyze_flights, py::arg("captures"), py::kw_only(), py::arg("file") = py::none(),
        py::arg("body_axis_step") = py::none(), py::arg("trend_degree") = py::none(),
        py::arg("min_wingbeats") = py::none(),
        "analyze(captures, *, file=None, body_axis_step=None, trend_degree=None, min_wingbeats=None) -> dict\n\n"
        "The kinematics of `papilio analyze --json`: for one Capture its entry of 'flights' (Table 2 columns, "
        "refined estimates, wingbeats, ...), for a list of captures the whole document ('flights', 'summary', "
        "'definitions'). file names each flight (default: the path it was read from; 'flightNN' in it picks the "
        "paper's Table 2 row). The other keywords are the CLI's --body-axis-step, --trend-degree, --min-wingbeats. "
        "Raises papilio.DataError when a capture lacks the thorax and both forewings.");
  m.def("table2", &table2, py::arg("captures"), py::kw_only(), py::arg("file") = py::none(),
        "The table `papilio analyze` prints: the paper's Table 2 per flight beside its published values, "
        "then mean +- sd (a str).");
  m.def("figures", &figures, py::arg("capture"), py::kw_only(), py::arg("file") = py::none(),
        "The series of the paper's Figures 8-11 as the HTML report draws them: {id: {'title', 'note', 'panels': "
        "[{'title', 'x_label', 'y_label', 'x': array, 'series': [{'name', 'values': array, 'dashed'}], "
        "'peaks': [...]}]}} for ids trajectories, velocity, undulation, flapping, euler, spectrum.");
  m.def("synth", &synth_capture,
        ("synth(**options) -> (Capture, Capture)\n\nA synthetic butterfly capture with gaps and noise, and its "
         "noise-free, gap-free truth, as `papilio synth`. Options:\n" +
         keyword_doc(synth_keywords()) + "Raises papilio.UsageError for an option out of range.")
            .c_str());
}

}  // namespace papilio::python
