// papilio.Capture: the library's Capture, its arrays as numpy views of its own storage (no copy),
// and papilio.FillMethod, an enum.IntEnum of the per-sample fill record.
#include "bindings.hpp"

#include <pybind11/numpy.h>

#include <papilio/core/capture.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/io/inspect.hpp>

namespace papilio::python {
namespace {

// A read-only numpy view of `data` kept alive by `owner` (the Python Capture). Read-only because
// the Capture keeps its record consistent (NaN <=> missing): change a copy and build a new Capture
// with Capture.from_array.
template <class T>
py::array view(const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides, py::handle owner) {
  py::ssize_t size = 1;
  for (py::ssize_t s : shape) size *= s;
  py::array array = size == 0 ? py::array(py::dtype::of<T>(), shape)
                              : py::array(py::dtype::of<T>(), shape, strides, data, owner);
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

py::array positions(py::handle self) {
  const Capture& c = self.cast<const Capture&>();
  const auto n = py::ssize_t(c.n_frames()), m = py::ssize_t(c.n_markers()), d = py::ssize_t(sizeof(double));
  return view(c.xyz_mm().data(), {n, m, 3}, {d, 3 * n * d, n * d}, self);
}

py::array fill_method(py::handle self) {
  const Capture& c = self.cast<const Capture&>();
  static_assert(sizeof(FillMethod) == 1);
  const auto n = py::ssize_t(c.n_frames()), m = py::ssize_t(c.n_markers());
  return view(reinterpret_cast<const std::uint8_t*>(c.fill_record().data()), {n, m}, {1, n}, self);
}

py::array error_mm(py::handle self) {
  const Capture& c = self.cast<const Capture&>();
  const auto n = py::ssize_t(c.n_frames()), m = py::ssize_t(c.n_markers()), d = py::ssize_t(sizeof(float));
  return view(c.error_record_mm().data(), {n, m}, {d, n * d}, self);
}

// One marker's frames x 3 view, by marker name or role name.
py::array trajectory(py::handle self, const std::string& name) {
  const Capture& c = self.cast<const Capture&>();
  auto index = c.find_name(name);
  if (!index)
    if (const auto role = role_from_string(name)) index = c.find_role(*role);
  if (!index) throw py::key_error("no marker or role named '" + name + "'");
  const auto n = py::ssize_t(c.n_frames()), d = py::ssize_t(sizeof(double));
  return view(c.series(*index, 0).data(), {n, 3}, {d, n * d}, self);
}

// The sparse clean record as a dense frames x markers array of CleanKind values (a new array).
py::array clean_kind(const Capture& c) {
  py::array_t<std::uint8_t> kinds({py::ssize_t(c.n_frames()), py::ssize_t(c.n_markers())});
  auto out = kinds.mutable_unchecked<2>();
  for (py::ssize_t f = 0; f < out.shape(0); ++f)
    for (py::ssize_t m = 0; m < out.shape(1); ++m) out(f, m) = 0;
  for (std::size_t m = 0; m < c.n_markers() && m < c.clean.n_marker_slots(); ++m)
    for (const auto& [frame, entry] : c.clean.marker_entries(m)) out(py::ssize_t(frame), py::ssize_t(m)) = std::uint8_t(entry.kind);
  return kinds;
}

py::list clean_record(const Capture& c) {
  py::list out;
  for (std::size_t m = 0; m < c.n_markers() && m < c.clean.n_marker_slots(); ++m)
    for (const auto& [frame, entry] : c.clean.marker_entries(m))
      out.append(py::dict(py::arg("frame") = frame, py::arg("marker") = c.marker(m).name,
                          py::arg("kind") = std::string(to_string(entry.kind)),
                          py::arg("detail") = std::string(c.clean.detail(entry)),
                          py::arg("raw_mm") = py::make_tuple(entry.raw_mm.x(), entry.raw_mm.y(), entry.raw_mm.z())));
  return out;
}

std::vector<std::string> roles(const Capture& c) {
  std::vector<std::string> out;
  for (const Marker& m : c.markers()) out.emplace_back(to_string(m.role));
  return out;
}

std::vector<std::string> names(const Capture& c) {
  std::vector<std::string> out;
  for (const Marker& m : c.markers()) out.push_back(m.name);
  return out;
}

py::array times_s(const Capture& c) {
  py::array_t<double> t(py::ssize_t(c.n_frames()));
  auto out = t.mutable_unchecked<1>();
  for (py::ssize_t f = 0; f < out.shape(0); ++f) out(f) = double(f) / c.rate_hz();
  return t;
}

// positions: anything numpy turns into a real-valued frames x markers x 3 array.
py::array_t<double, py::array::c_style | py::array::forcecast> frames_markers_xyz(py::handle positions) {
  py::array array = py::array::ensure(positions);
  if (!array) throw py::type_error("Capture.from_array(): positions must be an array (frames x markers x 3)");
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error("Capture.from_array(): positions must hold real numbers (mm), not dtype " +
                         std::string(py::str(array.dtype())));
  if (array.ndim() != 3 || array.shape(2) != 3)
    throw py::value_error("Capture.from_array(): positions must have shape (frames, markers, 3), not " +
                          std::string(py::str(positions.attr("shape"))));
  return array;
}

Capture from_array(py::handle positions, double rate_hz, std::optional<std::vector<std::string>> markers,
                   std::optional<std::vector<std::string>> roles, const std::string& source) {
  const auto array = frames_markers_xyz(positions);
  const std::span<const double> values(array.data(), std::size_t(array.size()));
  const auto n_frames = std::size_t(array.shape(0));
  return take(without_gil([&] {
    return io::capture_from_array(values, n_frames, markers.value_or(std::vector<std::string>{}),
                                  roles.value_or(std::vector<std::string>{}), rate_hz, source);
  }));
}

std::string repr(const Capture& c) { return "<papilio.Capture " + io::to_line(io::summarize(c)) + ">"; }

void bind_fill_method(py::module_& m) {
  py::list members;
  for (int i = 0; i < k_fill_method_count; ++i)
    members.append(py::make_tuple(std::string(to_string(FillMethod(i))), i));
  py::object fill = py::module_::import("enum").attr("IntEnum")("FillMethod", members, py::arg("module") = "papilio");
  fill.attr("__doc__") = "How each sample came to be (Capture.fill_method holds these values): measured, missing, "
                         "spline, symmetry (the paper's Eq. 1-4), extrapolated, dorsal_ventral, dorsal_only, "
                         "ventral_only, xgboost, model (papilio's own fill).";
  m.attr("FillMethod") = fill;
}

}  // namespace

void bind_capture(py::module_& m) {
  bind_fill_method(m);
  py::class_<Capture>(m, "Capture",
                      "A motion capture: frames x markers x xyz in mm (NaN missing), marker names and roles, rate, "
                      "the per-sample fill record and error estimate, metadata and warnings. Its arrays are "
                      "read-only views of the capture's own memory.")
      .def_property_readonly("positions", &positions,
                             "numpy float64 (frames, markers, 3), mm, NaN where missing; a view, no copy")
      .def_property_readonly("fill_method", &fill_method,
                             "numpy uint8 (frames, markers): papilio.FillMethod values; a view, no copy")
      .def_property_readonly("error_mm", &error_mm,
                             "numpy float32 (frames, markers): estimated error of each filled sample in mm, NaN "
                             "where none is known; a view, no copy")
      .def_property_readonly("clean_kind", &clean_kind,
                             "numpy uint8 (frames, markers): papilio.CleanKind of each sample (what the clean stage "
                             "did; a new array built from the sparse record)")
      .def_property_readonly("clean_record", &clean_record,
                             "every sample the clean stage changed: [{'frame', 'marker', 'kind', 'detail', "
                             "'raw_mm': the input's (x, y, z)}]")
      .def("trajectory", &trajectory, py::arg("name"),
           "numpy (frames, 3) view of one marker, by marker name or role name ('thorax', 'right_wing', ...)")
      .def_property_readonly("markers", &names, "marker names")
      .def_property_readonly("roles", &roles, "role of each marker: thorax, right_wing, left_wing, ..., other")
      .def_property_readonly("rate_hz", &Capture::rate_hz, "frame rate in Hz")
      .def_property_readonly("n_frames", &Capture::n_frames)
      .def_property_readonly("n_markers", &Capture::n_markers)
      .def_property_readonly("duration_s", &Capture::duration_s, "n_frames / rate_hz")
      .def_property_readonly("times_s", &times_s, "numpy float64 (frames,): frame / rate_hz")
      .def_readonly("metadata", &Capture::metadata, "provenance: source, format, units, each stage's parameters")
      .def_readonly("warnings", &Capture::warnings, "what the reader and stages warned about")
      .def("copy", [](const Capture& c) { return Capture(c); }, "an independent copy")
      .def("__len__", &Capture::n_frames)
      .def("__repr__", &repr)
      .def("_repr_html_", [](const Capture& c) { return io::to_html(io::summarize(c)); })
      .def_static("from_array", &from_array, py::arg("positions"), py::kw_only(), py::arg("rate_hz"),
                  py::arg("markers") = py::none(), py::arg("roles") = py::none(), py::arg("source") = "array",
                  "A capture from a (frames, markers, 3) array in mm (NaN missing; copied). markers: names "
                  "(default marker1, ...); roles: one role name per marker, else guessed from names and geometry "
                  "as papilio.read does. Raises TypeError / ValueError for a wrong dtype or shape, "
                  "papilio.UsageError for a bad rate_hz (NaN, <= 0), papilio.DataError for inf or duplicate names.");
}

}  // namespace papilio::python
