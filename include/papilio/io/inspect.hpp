#pragma once
// `papilio inspect`: what a capture file holds (format, rate, frames, markers with roles, missing
// samples and gaps, warnings), as a struct, JSON and text.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <papilio/core/capture.hpp>
#include <papilio/io/capture_io.hpp>
#include <papilio/io/table_layout.hpp>

namespace papilio::io {

struct MarkerSummary {
  std::string name;
  Role role = Role::other;
  std::size_t missing_frames = 0;      // frames where the marker is NaN
  std::size_t gaps = 0;                // maximal runs of missing frames
  std::size_t longest_gap_frames = 0;  // 0 when there is no gap
  std::size_t solved_frames = 0;       // frames whose position the capture software solved
};

struct CaptureSummary {
  std::string format;  // metadata["format"]
  std::string source;
  std::string units;   // units in the file ("mm" when the format has no unit field); data are mm
  std::string up_axis; // the file's up axis, turned to +z on reading ("+z" when nothing turned it)
  double rate_hz = 0;
  std::size_t frames = 0;  // frames really present
  double duration_s = 0;
  std::vector<MarkerSummary> markers;
  std::map<std::string, std::string> metadata;  // everything else the reader recorded (C3D processor...)
  std::vector<std::string> warnings;
};

MarkerSummary summarize_marker(const Capture& capture, std::size_t marker);
CaptureSummary summarize(const Capture& capture);

// Keys: format, source, units, up_axis, rate_hz, frames, duration_s, markers [{name, role,
// missing_frames, gaps, longest_gap_frames, solved_frames}], metadata {...}, warnings [...].
nlohmann::json to_json(const CaptureSummary& summary);
// Human-readable, several lines (no warnings: the CLI prints those on stderr).
std::string to_text(const CaptureSummary& summary);
// One line: "flight05.txt: txt, 233 frames at 500 Hz (0.466 s), 3 markers, 0 missing samples".
std::string to_line(const CaptureSummary& summary);
// An HTML fragment (a heading line, the marker table, the warnings), text escaped: what a
// notebook shows for a capture.
std::string to_html(const CaptureSummary& summary);

// For `inspect` on a file that no format read (call it after read_capture failed; none when
// --format or --layout was given): a layout guessed from its first 64 KiB (io/table_layout.hpp)
// when no format's detection matched it, or when only its extension chose the format (.txt) and
// it has a header line; and only when the guess found markers. None otherwise.
std::optional<TableLayout> guess_unknown_table(const std::filesystem::path& path, const ReadOptions& options);

}  // namespace papilio::io
