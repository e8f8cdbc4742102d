#pragma once
// Shared helpers of the text writers: every number goes through write_number (block_writer.hpp),
// fixed decimals or the shortest round-trip form as the NumberFormat says.
#include <cmath>
#include <iterator>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include <papilio/io/number_format.hpp>

#include "io/detail/block_writer.hpp"

namespace papilio::io::detail {

// Appends `value` as `format` says; NaN as `nan_text` ("nan", or "" for blank fields).
template <class T>
void append_number(fmt::memory_buffer& out, T value, const NumberFormat& format, std::string_view nan_text = "nan") {
  char text[32];
  out.append(std::string_view(text, std::size_t(write_number(text, value, format, nan_text) - text)));
}

// Appends one tab-separated row per frame: frame number (1-based), time in s, then every marker's
// x, y, z; a missing coordinate is an empty field (QTM TSV and TRC data rows).
template <class CaptureT>
void append_tab_rows(fmt::memory_buffer& out, const CaptureT& capture, const NumberFormat& format) {
  auto it = std::back_inserter(out);
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    fmt::format_to(it, "{}\t{}", f + 1, double(f) / capture.rate_hz());
    for (std::size_t m = 0; m < capture.n_markers(); ++m)
      for (int axis = 0; axis < 3; ++axis) {
        out.push_back('\t');
        append_number(out, capture.series(m, axis)[f], format, "");
      }
    out.push_back('\n');
  }
}

inline std::string to_string(const fmt::memory_buffer& out) { return std::string(out.data(), out.size()); }

}  // namespace papilio::io::detail
