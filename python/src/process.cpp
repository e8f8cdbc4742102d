// papilio.process: the fill and smoothing of `papilio process`, its summary as the CLI's --json.
#include "bindings.hpp"
#include "clean_options.hpp"

#include <papilio/pipeline/process.hpp>

namespace papilio::python {
namespace {

// What papilio.process returns.
struct ProcessOutput {
  py::object capture;               // papilio.Capture, the processed capture
  py::object summary;               // dict: `papilio process --json`
  std::vector<std::string> notes;   // end gaps left missing, runs too short to smooth, ...
  std::string text;                 // the table `papilio process` prints
};

ProcessOutput process(const Capture& capture, const pipeline::ProcessOverrides& overrides,
                      const std::optional<std::filesystem::path>& params) {
  const pipeline::ProcessOptions options = take(pipeline::resolve_process_options(params, overrides));
  auto [result, summary, text] = without_gil([&] {
    auto processed = take(pipeline::process(capture, options));
    const std::string summary_text = json_text(pipeline::summary_json(processed, options));
    std::string table = pipeline::format_summary(processed);
    return std::make_tuple(std::move(processed), summary_text, std::move(table));
  });
  return {py::cast(std::move(result.capture)), json_text_to_python(summary), std::move(result.notes), std::move(text)};
}

}  // namespace

void bind_process(py::module_& m) {
  py::class_<ProcessOutput>(m, "ProcessResult", "What papilio.process returns: the processed capture, the --json summary, the notes and the printed table.")
      .def_readonly("capture", &ProcessOutput::capture, "the processed papilio.Capture")
      .def_readonly("summary", &ProcessOutput::summary,
                    "dict: the summary `papilio process --json` writes (parameters, frames, markers, notes)")
      .def_readonly("notes", &ProcessOutput::notes, "notes of the processing (end gaps, long gaps, fallbacks)")
      .def_readonly("text", &ProcessOutput::text, "the table `papilio process` prints")
      .def("__repr__", [](const ProcessOutput& r) { return "<papilio.ProcessResult\n" + r.text + ">"; });
  const pipeline::ProcessOptions defaults;
  m.def(
      "process",
      [](const Capture& capture, std::optional<std::string> method, std::optional<std::size_t> step_m,
         std::optional<std::size_t> sg_window, std::optional<std::size_t> sg_order,
         std::optional<std::size_t> max_gap_frames, py::object clean, bool smooth, bool extrapolate,
         std::optional<std::filesystem::path> params, std::size_t threads, std::optional<bool> hankel) {
        pipeline::ProcessOverrides overrides{.method = method, .step_m = step_m, .max_gap_frames = max_gap_frames,
                                             .sg_window = sg_window, .sg_order = sg_order, .n_threads = threads,
                                             .smooth = smooth, .extrapolate = extrapolate, .fill = std::nullopt,
                                             .clean = std::nullopt,
                                             .clean_options = std::nullopt, .hankel = hankel};
        if (py::isinstance<py::dict>(clean)) {
          overrides.clean_options = clean_options(clean.cast<py::dict>(), "process");
        } else if (!clean.is_none()) {
          if (!py::isinstance<py::bool_>(clean)) throw py::type_error("process(): clean= must be bool or dict");
          overrides.clean = clean.cast<bool>();
        }
        return process(capture, overrides, params);
      },
      py::arg("capture"), py::kw_only(), py::arg("method") = py::none(), py::arg("step_m") = py::none(),
      py::arg("sg_window") = py::none(), py::arg("sg_order") = py::none(), py::arg("max_gap_frames") = py::none(),
      py::arg("clean") = py::none(), py::arg("smooth") = defaults.smooth_enabled, py::arg("extrapolate") = defaults.fill.extrapolate,
      py::arg("params") = py::none(), py::arg("threads") = defaults.n_threads, py::arg("hankel") = py::none(),
      ("process(capture, *, method=None, step_m=None, sg_window=None, sg_order=None, max_gap_frames=None, "
       "clean=None, smooth=True, extrapolate=False, params=None, threads=0, hankel=None) -> ProcessResult\n\n"
       "Cleans, fills the gaps and smooths, as `papilio process` (the input capture is not changed). None keeps "
       "the default, or the value in the params file (the --params JSON of `papilio tune --params-out`):\n"
       "    clean: True / False runs or skips the clean stage (--no-clean; default on), a dict runs it with "
       "those options (papilio.clean's keywords)\n"
       "    method: fill method, default '" + defaults.fill.method + "' (papilio, paper, spline, xgboost)\n"
       "    step_m: m, the body axis r_t(i+m) - r_t(i) in frames (default " + std::to_string(defaults.fill.step_m) + ")\n"
       "    sg_window, sg_order: Savitzky-Golay window n (odd) and order k < n (default " +
       std::to_string(defaults.smooth.window_frames) + ", " + std::to_string(defaults.smooth.order) + ")\n"
       "    max_gap_frames: leave longer gaps missing (0 = fill all)\n"
       "    smooth: False skips the smoothing (--no-smooth); extrapolate: also fill the ends (--extrapolate)\n"
       "    hankel: False leaves out the periodic low-rank predictor of method papilio (--no-hankel; faster; default on)\n"
       "    threads: worker threads of the fill and smoothing (0 = every core; 1 when running captures in "
       "parallel threads yourself: the GIL is released during the call)\n"
       "Raises papilio.UsageError for bad options, papilio.DataError for a capture that cannot be processed.")
          .c_str());
}

}  // namespace papilio::python
