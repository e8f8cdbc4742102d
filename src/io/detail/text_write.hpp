#pragma once
// Shared helpers of the text writers: shortest round-trip doubles (fmt "{}"), so a written file
// reads back bit-identical.
#include <cmath>
#include <iterator>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace papilio::io::detail {

// Appends `value` in its shortest exact form; NaN as `nan_text` ("nan", or "" for blank fields).
inline void append_number(fmt::memory_buffer& out, double value, std::string_view nan_text = "nan") {
  if (std::isnan(value)) {
    out.append(nan_text);
    return;
  }
  fmt::format_to(std::back_inserter(out), "{}", value);
}

inline std::string to_string(const fmt::memory_buffer& out) { return std::string(out.data(), out.size()); }

}  // namespace papilio::io::detail
