#pragma once
// The dataset text format (../shared/data/butterfly-flights): one frame per line, 9 numbers in mm
// separated by spaces or tabs (thorax x y z, right forewing x y z, left forewing x y z), no header,
// NaN/nan for missing, '#' lines are comments, the last line may lack its newline.
// papilio's own comments "# rate_hz: R" and "# thorax: NAME" (right_wing, left_wing) are read back.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/number_format.hpp>
#include <papilio/io/format_registry.hpp>

namespace papilio::io {

inline constexpr double k_txt_default_rate_hz = 500.0;

// Parses a txt buffer. Rate: `rate_hz` if given, else a "# rate_hz:" comment, else 500 Hz.
// Roles are fixed: thorax, right_wing, left_wing. Fails (bad_data) naming `source` and the line:
// wrong column count, a non-numeric field, no data rows.
Expected<Capture> parse_txt(std::string_view text, const std::string& source,
                            std::optional<double> rate_hz = std::nullopt);

// parse_txt on a file, read in blocks of 16 MB each parsed on every core (the file's bytes are
// never held whole); the same capture, warnings and errors as parse_txt on the file's text.
// Fails as parse_txt, or (io) when the file cannot be read.
Expected<Capture> read_txt_file(const std::filesystem::path& path, const std::string& source,
                                std::optional<double> rate_hz = std::nullopt);

// format_txt through `sink` in blocks of frames, formatted on several threads (same bytes).
Status write_txt(const Capture& capture, const ChunkSink& sink, const NumberFormat& numbers = {});

// Formats exactly 9 columns (numbers as `numbers` says: 0.001 mm by default, "nan" for missing) after '#' comment
// lines with the rate and marker names. Fails (bad_data) unless the capture has exactly three
// markers with the roles thorax, right_wing and left_wing.
Expected<std::string> format_txt(const Capture& capture, const NumberFormat& numbers = {});

}  // namespace papilio::io
