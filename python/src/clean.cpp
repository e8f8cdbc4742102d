// papilio.clean (the clean stage of issue 14 alone, as `papilio clean`), papilio.CleanKind and the
// clean options as keywords (one table, shared with process(clean={...})).
#include "bindings.hpp"
#include "clean_options.hpp"

#include <pybind11/numpy.h>

#include <papilio/clean/clean.hpp>

namespace papilio::python {
namespace {

// Every option of clean::CleanOptions; a new field is one line here.
const std::vector<Keyword<clean::CleanOptions>>& clean_keywords() {
  using O = clean::CleanOptions;
  static const std::vector<Keyword<O>> table = {
      {"swaps", "bool", "look for swapped labels (default True); --no-swaps", member(&O::swaps)},
      {"spikes", "bool", "reject spikes (default True); --no-spikes", member(&O::spikes)},
      {"fragments", "bool", "join fragments (default True); --no-fragments", member(&O::fragments)},
      {"fragment_names", "list[str]", "markers to join as fragments besides vendor-unlabelled names; --fragments",
       member(&O::fragment_names)},
      {"axis_step_frames", "int", "m of the body axis for the sagittal plane (default 8)", member(&O::axis_step_frames)},
      {"spike_floor_mm", "float", "never reject a sample this close to its local fit (default 4); --spike-floor-mm",
       member(&O::spike_floor_mm)},
      {"spike_threshold", "float", "reject beyond this many local robust scales (default 5); --spike-threshold",
       member(&O::spike_threshold)},
      {"distance_floor_mm", "float", "wing-thorax distances this close to the median are kept (default 15)",
       member(&O::distance_floor_mm)},
      {"distance_threshold", "float", "in robust scales of the wing-thorax distance (default 8)",
       member(&O::distance_threshold)},
      {"switch_cost", "float", "swap decoder: cost of a label change between frames, nats (default 6)",
       member(&O::switch_cost)},
  };
  return table;
}

py::tuple clean_capture(const Capture& capture, const py::kwargs& kwargs) {
  const clean::CleanOptions options = clean_options(kwargs, "clean");
  auto [cleaned, report] = without_gil([&] {
    Capture copy = capture;
    clean::CleanReport r = take(clean::clean_capture(copy, options));
    return std::make_pair(std::move(copy), json_text(clean::report_json(r, options)));
  });
  return py::make_tuple(std::move(cleaned), json_text_to_python(report));
}

}  // namespace

clean::CleanOptions clean_options(const py::dict& kwargs, std::string_view function) {
  clean::CleanOptions options;
  apply_keywords(options, kwargs, clean_keywords(), function);
  check(options.validate());
  return options;
}

std::string clean_options_doc() { return keyword_doc(clean_keywords()); }

void bind_clean(py::module_& m) {
  py::list members;
  for (int i = 0; i < k_clean_kind_count; ++i) members.append(py::make_tuple(std::string(to_string(CleanKind(i))), i));
  py::object kind = py::module_::import("enum").attr("IntEnum")("CleanKind", members, py::arg("module") = "papilio");
  kind.attr("__doc__") = "What the clean stage did to a sample (Capture.clean_kind): none, relabelled, rejected, "
                         "fragment, moved.";
  m.attr("CleanKind") = kind;
  m.def("clean", &clean_capture, py::arg("capture"),
        ("clean(capture, **options) -> (Capture, dict)\n\nThe clean stage alone, as `papilio clean`: swapped wing "
         "labels undone, spikes rejected (made missing for the fill), fragments joined; the input is not changed. "
         "Returns the cleaned capture (its clean record in clean_kind / clean_record) and the report of "
         "`papilio clean --report` as a dict. Options:\n" +
         clean_options_doc() + "Raises papilio.UsageError for an option out of range.")
            .c_str());
}

}  // namespace papilio::python
