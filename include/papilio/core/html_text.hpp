#pragma once
// Text from the input (marker names, file names, messages) placed in HTML: the report page and the
// capture summary a notebook shows.
#include <string>
#include <string_view>

namespace papilio {

// `text` with <, > and & written as entities, so it stays text inside an element.
std::string escape_html(std::string_view text);

}  // namespace papilio
