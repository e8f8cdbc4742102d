#pragma once
// TRC marker files (OpenSim, Motion Analysis; PathFileType 4): line 1 "PathFileType 4 (X/Y/Z)
// name", line 2 keys (DataRate CameraRate NumFrames NumMarkers Units OrigDataRate
// OrigDataStartFrame OrigNumFrames), line 3 their values, line 4 "Frame# Time name1 <empty>
// <empty> name2 ...", line 5 "X1 Y1 Z1 X2 ...", then rows "frame time x y z ...". Tab or comma
// separated; CRLF or LF. Units m / cm / mm, converted to mm.
// Quirks handled: blank / NaN / nan / NAN for missing, E-notation, padded numbers, an extra empty
// column in the name line, trailing empty columns, short rows (missing at the end), blank or
// separator-only lines (only commas/tabs) which are not frames.
#include <optional>
#include <string>
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/number_format.hpp>

namespace papilio::io {

bool looks_like_trc(std::string_view head);

// Markers: NumMarkers when given (names padded "M<k>" with a warning when the name line has fewer);
// with NumMarkers 0 and no names, as many as the widest row holds (warned). Values beyond the
// markers are ignored with a warning. NumFrames disagreeing with the rows: the rows are read,
// with a warning. Rate: `rate_hz`, else DataRate, else CameraRate. Fails (bad_data) naming
// `source` and the line: a header that ends early or lacks PathFileType, a non-numeric field,
// no rows, an unknown unit is a warning (mm assumed).
Expected<Capture> parse_trc(std::string_view text, const std::string& source,
                            std::optional<double> rate_hz = std::nullopt);

// Tab-separated, Units mm, frames numbered from 1, time in s, blanks for missing.
Expected<std::string> format_trc(const Capture& capture, const NumberFormat& numbers = {});

}  // namespace papilio::io
