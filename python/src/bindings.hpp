#pragma once
// Shared pieces of papilio's Python bindings (the extension module papilio._papilio): errors as
// Python exceptions, keyword tables for option structs, JSON handed over as Python objects.
// The bindings are a thin layer: every computation is a call into the library's public headers.
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <papilio/core/expected.hpp>
#include <papilio/core/json_text.hpp>

namespace papilio::python {

namespace py = pybind11;

// A papilio Error on its way to Python: translated to papilio.DataError (bad data, a ValueError),
// papilio.UsageError (bad options, a ValueError) or papilio.FileError (I/O, an OSError), all
// subclasses of papilio.Error, with the message the CLI prints.
struct ErrorException : std::exception {
  explicit ErrorException(Error e) : error(std::move(e)) {}
  const char* what() const noexcept override { return error.message.c_str(); }
  Error error;
};

// Creates papilio.Error and its subclasses in `m` and registers the translation.
void bind_errors(py::module_& m);

template <class T>
T take(Expected<T>&& result) {
  if (!result) throw ErrorException(result.error());
  return std::move(*result);
}
inline void check(const Status& status) {
  if (!status) throw ErrorException(status.error());
}

// Runs `work` with the GIL released (library calls that touch no Python object), so other Python
// threads run meanwhile; its result (often an Expected) is returned as it is.
template <class F>
auto without_gil(F&& work) {
  py::gil_scoped_release release;
  return work();
}

// A JSON document of the library (nlohmann::json or ordered_json) as Python objects, through
// json.loads of the very text the CLI writes: the same keys, order and numbers; NaN is None.
template <class Json>
py::object to_python(const Json& doc) {
  return py::module_::import("json").attr("loads")(json_text(doc));
}
py::object json_text_to_python(const std::string& text);

// One keyword argument of a table-driven options struct: `set` converts the Python value into the
// struct; a value of the wrong type raises TypeError naming the keyword and `type`.
template <class Options>
struct Keyword {
  const char* name;
  const char* type;  // the Python type, for messages and docstrings
  const char* doc;
  std::function<void(Options&, py::handle)> set;
};

// The setter of a plain struct member: the value is cast to the member's type (std::optional
// members take None).
template <class Options, class T>
std::function<void(Options&, py::handle)> member(T Options::*field) {
  return [field](Options& o, py::handle value) { o.*field = value.cast<T>(); };
}

// Applies every keyword of `kwargs` through `table`; an unknown keyword raises TypeError listing
// the known ones, as Python does for a function's parameters.
template <class Options>
void apply_keywords(Options& options, const py::dict& kwargs, const std::vector<Keyword<Options>>& table,
                    std::string_view function);

// "name (type): doc" lines of a table, for docstrings.
template <class Options>
std::string keyword_doc(const std::vector<Keyword<Options>>& table) {
  std::string out;
  for (const auto& k : table) out += std::string("    ") + k.name + " (" + k.type + "): " + k.doc + "\n";
  return out;
}

[[noreturn]] void raise_keyword_type_error(std::string_view function, const char* name, const char* type,
                                           py::handle value);
[[noreturn]] void raise_unknown_keyword(std::string_view function, const std::string& name,
                                        const std::vector<std::string>& known);

template <class Options>
void apply_keywords(Options& options, const py::dict& kwargs, const std::vector<Keyword<Options>>& table,
                    std::string_view function) {
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key);
    const Keyword<Options>* found = nullptr;
    for (const auto& k : table) found = name == k.name ? &k : found;
    if (!found) {
      std::vector<std::string> known;
      for (const auto& k : table) known.emplace_back(k.name);
      raise_unknown_keyword(function, name, known);
    }
    try {
      found->set(options, value);
    } catch (const py::cast_error&) {
      raise_keyword_type_error(function, found->name, found->type, value);
    }
  }
}

// The parts of the module, each in its own file.
void bind_capture(py::module_& m);
void bind_clean(py::module_& m);
void bind_io(py::module_& m);
void bind_process(py::module_& m);
void bind_analysis(py::module_& m);
void bind_tuning(py::module_& m);
void bind_output(py::module_& m);

}  // namespace papilio::python
