// papilio.report (the HTML page as a str) and papilio.export (glTF / BVH).
#include "bindings.hpp"

#include <papilio/pipeline/report_input.hpp>
#include <papilio/report/animation_export.hpp>
#include <papilio/report/flight_report.hpp>

namespace papilio::python {
namespace {

std::string source_or(const Capture& c, const std::optional<std::string>& file) {
  if (file) return *file;
  const auto it = c.metadata.find("source");
  return it == c.metadata.end() ? std::string() : it->second;
}

// report --process / --raw: the capture drawn, and the one before the fill.
pipeline::ReportCaptures report_captures(const Capture& capture, const Capture* raw, bool process) {
  std::vector<std::string> notes;
  std::optional<Capture> before;
  if (raw) before = *raw;
  return take(pipeline::prepare_report_captures(capture, std::move(before), process, pipeline::ProcessOptions{}, notes));
}

std::string report_html(const Capture& capture, const Capture* raw, bool process, const std::optional<std::string>& file) {
  return without_gil([&] {
    const auto captures = report_captures(capture, raw, process);
    const Capture* before = captures.raw ? &*captures.raw : nullptr;
    return report::render_flight_report(captures.processed, before, source_or(capture, file)).html;
  });
}

py::dict export_animation(const Capture& capture, const std::filesystem::path& path, double fps,
                          std::size_t step_frames, bool process) {
  report::AnimationOptions options;
  options.fps = fps;
  options.rig.step_frames = step_frames;
  check(options.validate());
  const report::AnimationSummary s = without_gil([&] {
    const auto captures = report_captures(capture, nullptr, process);
    return take(report::export_animation(captures.processed, path, options));
  });
  return py::dict(py::arg("n_frames") = s.n_frames, py::arg("rate_hz") = s.rate_hz, py::arg("duration_s") = s.duration_s,
                  py::arg("bridged_samples") = s.bridged_samples, py::arg("bytes") = s.bytes);
}

}  // namespace

void bind_output(py::module_& m) {
  m.def("report", &report_html, py::arg("capture"), py::kw_only(), py::arg("raw") = py::none(),
        py::arg("process") = false, py::arg("file") = py::none(),
        "The self-contained HTML report of `papilio report` as a str (3D trajectories coloured by fill method, the "
        "animated butterfly, Figures 8-11, the Table 2 row); in a notebook: IPython.display.HTML(...). raw: the "
        "capture before the fill, drawn against it; process=True fills and smooths first (the paper's defaults), "
        "the capture then being the raw one.");
  const report::AnimationOptions defaults;
  m.def("export", &export_animation, py::arg("capture"), py::arg("path"), py::kw_only(), py::arg("fps") = defaults.fps,
        py::arg("step_frames") = defaults.rig.step_frames, py::arg("process") = false,
        "Writes the animated butterfly of `papilio export`: glTF 2.0 binary (.glb, metres, +Y up) or BVH by the "
        "extension; fps 24, 30 or 60 resamples (0 keeps the capture's rate). Returns {'n_frames', 'rate_hz', "
        "'duration_s', 'bridged_samples', 'bytes'}.");
}

}  // namespace papilio::python
