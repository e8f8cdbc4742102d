#pragma once
// papilio's CSV, for spreadsheets and pandas: a header row
// "frame,time,<m>_x,<m>_y,<m>_z,<m>_fill,<m>_error_mm,..." (five columns per marker m), then one
// row per frame: 0-based frame, time in s, x y z in mm (empty = missing), the FillMethod name,
// the estimated error in mm (empty = not estimated). The fill record is inline (no sidecar).
// When the clean stage changed anything, four more columns follow each marker's five:
// <m>_clean ("rejected:spike", empty = untouched) and <m>_raw_x, _raw_y, _raw_z (the input's
// coordinates of a changed sample); the reader takes them where the header has them.
#include <optional>
#include <string>
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::io {

// True when the first line starts "frame,time,".
bool looks_like_papilio_csv(std::string_view head);

// Rate: `rate_hz` if given, else from the time column ((n - 1) / (t_last - t_first), rounded to
// 1e-6 Hz); a one-frame file needs `rate_hz`. Fails (bad_data) naming `source` and the line: a
// header not of this form, a wrong column count, a non-numeric field, an unknown fill method.
Expected<Capture> parse_papilio_csv(std::string_view text, const std::string& source,
                                    std::optional<double> rate_hz = std::nullopt);

Expected<std::string> format_papilio_csv(const Capture& capture);

}  // namespace papilio::io
