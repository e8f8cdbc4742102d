// papilio._papilio: the extension module behind `import papilio` (python/papilio/__init__.py).
#include "bindings.hpp"

#include <fmt/format.h>

namespace papilio::python {
namespace {

PyObject* new_exception(py::module_& m, const char* name, const char* doc, py::handle bases) {
  PyObject* type = PyErr_NewExceptionWithDoc((std::string("papilio.") + name).c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  m.attr(name) = py::handle(type);
  return type;
}

}  // namespace

void bind_errors(py::module_& m) {
  // Module-lifetime references: the translator below may run at any time the module is loaded.
  static PyObject* base = new_exception(m, "Error", "Any error papilio reports; the message is the CLI's.",
                                        py::handle(PyExc_Exception));
  static PyObject* data = new_exception(m, "DataError", "The input's content is wrong (a ValueError).",
                                        py::make_tuple(py::handle(base), py::handle(PyExc_ValueError)));
  static PyObject* usage = new_exception(m, "UsageError", "An option or argument is invalid (a ValueError).",
                                         py::make_tuple(py::handle(base), py::handle(PyExc_ValueError)));
  static PyObject* file = new_exception(m, "FileError", "A file could not be opened, read or written (an OSError).",
                                        py::make_tuple(py::handle(base), py::handle(PyExc_OSError)));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ErrorException& e) {
      PyObject* type = e.error.code == ErrorCode::io ? file : e.error.code == ErrorCode::usage ? usage : data;
      PyErr_SetString(type, e.error.message.c_str());
    }
  });
}

py::object json_text_to_python(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

void raise_keyword_type_error(std::string_view function, const char* name, const char* type, py::handle value) {
  throw py::type_error(fmt::format("{}(): {}= must be {}, not {}", function, name, type,
                                   std::string(py::str(py::type::of(value).attr("__name__")))));
}

void raise_unknown_keyword(std::string_view function, const std::string& name, const std::vector<std::string>& known) {
  throw py::type_error(fmt::format("{}() got an unexpected keyword argument '{}' (known: {})", function, name,
                                   fmt::join(known, ", ")));
}

}  // namespace papilio::python

PYBIND11_MODULE(_papilio, m) {
  namespace python = papilio::python;
  m.doc() = "papilio's C++ library for Python: read, fill, smooth, measure and report butterfly captures.";
  m.attr("__version__") = PAPILIO_VERSION;
  python::bind_errors(m);
  python::bind_capture(m);
  python::bind_clean(m);
  python::bind_io(m);
  python::bind_process(m);
  python::bind_analysis(m);
  python::bind_tuning(m);
  python::bind_output(m);
}
