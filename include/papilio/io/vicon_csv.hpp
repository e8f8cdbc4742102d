#pragma once
// Vicon Nexus CSV export, "Trajectories" section only: line 1 "Trajectories", line 2 the rate in Hz,
// line 3 marker names "Subject:Marker" at every third column from column 3, line 4
// "Frame,Sub Frame,X,Y,Z,...", line 5 units (mm, cm or m; converted to mm), then one row per frame
// until a blank line or the end (later sections such as "Model Outputs" are not read). Blank
// fields are missing; CRLF or LF; lines may be padded with commas.
#include <optional>
#include <string>
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/number_format.hpp>

namespace papilio::io {

// True when the first line's first field is "Trajectories".
bool looks_like_vicon_csv(std::string_view head);

// Rate: `rate_hz`, else line 2. Fails (bad_data) naming `source` and the line: a missing or
// malformed header line, a non-numeric field, no rows.
Expected<Capture> parse_vicon_csv(std::string_view text, const std::string& source,
                                  std::optional<double> rate_hz = std::nullopt);

// Writes the Trajectories section (Sub Frame 0, units mm, blanks for missing).
Expected<std::string> format_vicon_csv(const Capture& capture, const NumberFormat& numbers = {});

}  // namespace papilio::io
