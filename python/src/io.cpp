// papilio.read, papilio.write, papilio.inspect; the reading options as keywords (one table).
#include "bindings.hpp"
#include "read_options.hpp"

#include <papilio/io/capture_io.hpp>
#include <papilio/pipeline/inspect.hpp>

namespace papilio::python {
namespace {

// What the keywords set: the options, plus a map file and explicit roles merged at the end (the
// explicit ones win, as the CLI's role flags win over --markers-map).
struct ReadRequest {
  io::ReadOptions options;
  std::optional<std::filesystem::path> markers_map;
  io::MarkerMap roles;
};

void set_roles(ReadRequest& r, py::handle value) {
  nlohmann::json roles = nlohmann::json::object();
  for (const auto& [key, name] : value.cast<py::dict>())
    roles[std::string(py::str(key))] = py::isinstance<py::str>(name) ? nlohmann::json(name.cast<std::string>()) : nullptr;
  r.roles = r.roles.overridden_by(take(io::MarkerMap::from_json(roles, "roles=")));
}

template <Role R>
void set_role(ReadRequest& r, py::handle value) {
  r.roles.get(R) = value.cast<std::string>();
}

// Every reading option of the CLI; a new io::ReadOptions field is one line here.
const std::vector<Keyword<ReadRequest>>& read_keywords() {
  static const std::vector<Keyword<ReadRequest>> table = {
      {"format", "str", "txt, tsv, csv, vicon, trc or c3d (default: by extension, else by content); --format",
       [](ReadRequest& r, py::handle v) { r.options.format = v.cast<std::optional<std::string>>(); }},
      {"rate_hz", "float", "capture rate in Hz, overriding the file's (txt default 500); --rate",
       [](ReadRequest& r, py::handle v) { r.options.rate_hz = v.cast<std::optional<double>>(); }},
      {"up_axis", "str", "the file's up axis: +x, -x, +y, -y, +z or -z (default: the format's own, else +z); --up-axis",
       [](ReadRequest& r, py::handle v) { r.options.up_axis = v.cast<std::optional<std::string>>(); }},
      {"units", "str", "the file's length unit: mm, cm or m (default: what the file states, else mm); --units",
       [](ReadRequest& r, py::handle v) { r.options.units = v.cast<std::optional<std::string>>(); }},
      {"layout", "str | os.PathLike", "JSON table layout: reads any delimited table (format 'layout'); --layout",
       [](ReadRequest& r, py::handle v) { r.options.layout = v.cast<std::optional<std::filesystem::path>>(); }},
      {"guess_roles", "bool", "guess the roles not named, from names then geometry (default True); --no-guess-roles",
       [](ReadRequest& r, py::handle v) { r.options.guess_roles = v.cast<bool>(); }},
      {"markers_map", "str | os.PathLike", "JSON file {role: marker name}; --markers-map",
       [](ReadRequest& r, py::handle v) { r.markers_map = v.cast<std::optional<std::filesystem::path>>(); }},
      {"roles", "dict[str, str]", "{role: marker name}, over markers_map", &set_roles},
      {"thorax", "str", "name of the thorax marker; --thorax", &set_role<Role::thorax>},
      {"right_wing", "str", "name of the right forewing marker; --right-wing", &set_role<Role::right_wing>},
      {"left_wing", "str", "name of the left forewing marker; --left-wing", &set_role<Role::left_wing>},
      {"right_wing_dorsal", "str", "--right-wing-dorsal", &set_role<Role::right_wing_dorsal>},
      {"right_wing_ventral", "str", "--right-wing-ventral", &set_role<Role::right_wing_ventral>},
      {"left_wing_dorsal", "str", "--left-wing-dorsal", &set_role<Role::left_wing_dorsal>},
      {"left_wing_ventral", "str", "--left-wing-ventral", &set_role<Role::left_wing_ventral>},
  };
  return table;
}

Capture read(const std::filesystem::path& path, const py::kwargs& kwargs) {
  const io::ReadOptions options = read_options(kwargs, "read");
  return take(without_gil([&] { return io::read_capture(path, options); }));
}

void write(const Capture& capture, const std::filesystem::path& path, std::optional<std::string> format, int decimals,
           bool exact) {
  io::WriteOptions options;
  options.format = std::move(format);
  options.numbers = io::NumberFormat{decimals, exact};
  check(options.validate());
  check(without_gil([&] { return io::write_capture(path, capture, options); }));
}

py::object inspect(const Capture& capture) {
  const nlohmann::json json = without_gil([&] { return pipeline::inspect_json(take(pipeline::inspect(capture))); });
  return to_python(json);
}

}  // namespace

io::ReadOptions read_options(const py::dict& kwargs, std::string_view function) {
  ReadRequest request;
  apply_keywords(request, kwargs, read_keywords(), function);
  if (request.markers_map) request.options.roles = take(io::MarkerMap::from_json_file(*request.markers_map));
  request.options.roles = request.options.roles.overridden_by(request.roles);
  check(request.options.validate());
  return request.options;
}

std::string read_options_doc() { return keyword_doc(read_keywords()); }

void bind_io(py::module_& m) {
  m.def("read", &read, py::arg("path"),
        ("read(path, **options) -> Capture\n\nReads a capture in any format papilio reads (as every CLI command "
         "does). Options, the CLI's reading flags:\n" +
         read_options_doc() +
         "Raises papilio.FileError (an OSError: missing or unreadable file), papilio.DataError (a ValueError: "
         "bad content, the message names file and line), papilio.UsageError (a ValueError: bad option), "
         "TypeError (unknown keyword, wrong type).")
            .c_str());
  m.def("write", &write, py::arg("capture"), py::arg("path"), py::kw_only(), py::arg("format") = py::none(),
        py::arg("decimals") = io::NumberFormat{}.decimals, py::arg("exact") = false,
        "Writes a capture atomically, format by extension (or format=), with its fill record (inline or the "
        ".fill.tsv sidecar), as `papilio process -o` does. Text formats round positions and error estimates "
        "to `decimals` decimals of a mm (the CLI's --decimals, default 3: 0.001 mm); exact=True writes every "
        "number in its shortest form that reads back bit-identical (--exact). Raises papilio.UsageError for "
        "decimals outside 0..9.");
  m.def("inspect", &inspect, py::arg("capture"),
        "What `papilio inspect --json` says of a capture, as a dict: format, source, rate, frames, markers with "
        "roles, missing frames and gaps, metadata, warnings, the mirror check and the clean stage's preview.");
}

}  // namespace papilio::python
