#pragma once
// The reading options as Python keywords, shared by every function that reads files
// (papilio.read, bench_fill and tune on paths).
#include <string>
#include <string_view>

#include <papilio/io/capture_io.hpp>

#include "bindings.hpp"

namespace papilio::python {

// io::ReadOptions from keywords (format, rate_hz, guess_roles, markers_map, roles, thorax, ...),
// validated. Raises TypeError on an unknown keyword or wrong type, papilio.Error as the CLI fails.
io::ReadOptions read_options(const py::dict& kwargs, std::string_view function);

// The keywords' docstring lines.
std::string read_options_doc();

}  // namespace papilio::python
