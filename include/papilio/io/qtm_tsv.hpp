#pragma once
// Qualisys QTM TSV export: header lines "KEY<TAB>value" (NO_OF_FRAMES, NO_OF_CAMERAS,
// NO_OF_MARKERS, FREQUENCY, NO_OF_ANALOG, ANALOG_FREQUENCY, DESCRIPTION, TIME_STAMP,
// DATA_INCLUDED, MARKER_NAMES<TAB>name..., optional TRAJECTORY_TYPES), then either data rows
// directly (x y z per marker, optionally preceded by frame and time) or a column line
// "Frame<TAB>Time<TAB><name> X<TAB><name> Y<TAB><name> Z..." and rows. Millimetres.
// Missing: an empty field, NaN, or the exact triple 0 0 0 (QTM's way of writing a gap; so a
// measured marker at exactly the origin reads as missing).
#include <optional>
#include <string>
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/number_format.hpp>

namespace papilio::io {

// True when the buffer starts with a QTM header key (NO_OF_FRAMES...).
bool looks_like_qtm_tsv(std::string_view head);

// Rate: `rate_hz` if given, else FREQUENCY (an error when neither is valid). NO_OF_FRAMES or
// NO_OF_MARKERS disagreeing with the content: the content is read, with a warning. Fails
// (bad_data) naming `source` and the line: no MARKER_NAMES, a non-numeric field, a row too wide.
Expected<Capture> parse_qtm_tsv(std::string_view text, const std::string& source,
                                std::optional<double> rate_hz = std::nullopt);

// Header + column line + one row per frame (frame from 1, time in s); missing = empty fields.
Expected<std::string> format_qtm_tsv(const Capture& capture, const NumberFormat& numbers = {});

}  // namespace papilio::io
