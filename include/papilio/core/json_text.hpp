#pragma once
// The JSON text of every papilio output (--json summaries, report data, glTF, tune and bench files).
// Marker and file names come from the input and need not be UTF-8 (a Latin-1 export, a C3D label
// of raw bytes): their invalid bytes are written as U+FFFD instead of nlohmann's type_error 316
// exception, which would abort the output (found by scripts/fuzz).
#include <string>

namespace papilio {

// `doc` (nlohmann::json or ordered_json) as text; indent < 0 gives one line, as dump().
template <class Json>
std::string json_text(const Json& doc, int indent = -1) {
  return doc.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace papilio
