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

// Appends one tab-separated row per frame: frame number (1-based), time in s, then every marker's
// x, y, z; a missing coordinate is an empty field (QTM TSV and TRC data rows).
template <class CaptureT>
void append_tab_rows(fmt::memory_buffer& out, const CaptureT& capture) {
  auto it = std::back_inserter(out);
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    fmt::format_to(it, "{}\t{}", f + 1, double(f) / capture.rate_hz());
    for (std::size_t m = 0; m < capture.n_markers(); ++m)
      for (int axis = 0; axis < 3; ++axis) {
        out.push_back('\t');
        append_number(out, capture.series(m, axis)[f], "");
      }
    out.push_back('\n');
  }
}

inline std::string to_string(const fmt::memory_buffer& out) { return std::string(out.data(), out.size()); }

}  // namespace papilio::io::detail
