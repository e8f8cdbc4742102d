#pragma once
// The clean stage's options as Python keywords (papilio.clean and process(clean={...})).
#include <string>
#include <string_view>

#include <papilio/clean/clean.hpp>

#include "bindings.hpp"

namespace papilio::python {

// clean::CleanOptions from keywords, validated; TypeError on an unknown keyword or wrong type.
clean::CleanOptions clean_options(const py::dict& kwargs, std::string_view function);
std::string clean_options_doc();

}  // namespace papilio::python
