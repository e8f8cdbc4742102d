#pragma once
// C3D motion-capture files (https://www.c3d.org, "The C3D File Format User Guide"): a reader for
// the three processor formats (Intel, DEC/VAX, MIPS/SGI) in integer or float storage, and a
// writer of Intel float files that keeps papilio's fill record in a PAPILIO parameter group.
// Format details, quirks handled and the PAPILIO group layout: docs/c3d.md.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::io {

// What a C3D file said about itself, beside the Capture (for `papilio inspect`).
struct C3dInfo {
  std::string processor;        // "intel", "dec" or "mips"
  std::string storage;          // "integer" or "float" (sign of POINT:SCALE)
  double point_scale = 0.0;     // POINT:SCALE as used (negative for float storage)
  double rate_hz = 0.0;         // POINT:RATE (or the header rate when the parameter is missing)
  std::string units;            // POINT:UNITS as stored ("mm", "m", ...); data are converted to mm
  std::size_t first_frame = 0;  // frame number of the first frame (TRIAL:ACTUAL_START_FIELD or header)
  std::size_t last_frame = 0;   // frame number of the last frame really read
  std::size_t n_frames = 0;           // frames really read
  std::size_t n_frames_declared = 0;  // frames the parameters (or header) announce
  std::size_t n_points_used = 0;      // POINT:USED (or the header count)
  std::vector<std::string> point_descriptions;  // POINT:DESCRIPTIONS (+ DESCRIPTIONS2...), one per point
  std::size_t n_invalid = 0;          // point-frames whose residual word was negative (read as NaN)
  std::size_t analog_channels = 0;    // ANALOG:USED (analog data are skipped, not read)
  double analog_rate_hz = 0.0;
  std::size_t analog_samples_per_frame = 0;
  std::size_t parameter_block = 0;  // 1-based block numbers the header points to
  std::size_t data_block = 0;
  std::size_t n_parameters = 0;
  bool has_papilio_group = false;  // written by papilio: fill record restored from PAPILIO:FILL_RUNS
  std::vector<std::string> warnings;  // same as Capture::warnings
};

// Parses a whole C3D file held in memory. `source` names the file in messages.
// Points: xyz in mm (POINT:UNITS m/cm converted), a negative residual word -> NaN with fill record
// `missing`; valid points are `measured` with residual (mm) and camera mask kept via
// Capture::set_quality. Marker roles are left Role::other. Events come from the EVENT group, or
// the header when the group has none. metadata: format=c3d, units, processor, storage.
// Files whose header and parameters disagree, or that end early, are read as far as their bytes go
// with a warning (Capture::warnings). Fails (bad_data) with one line naming the source when the
// file is not C3D or its layout cannot be determined. Never reads outside `bytes`.
Expected<Capture> parse_c3d(std::span<const std::byte> bytes, const std::string& source, C3dInfo* info = nullptr);

// Encodes a capture as an Intel, float-storage C3D file (POINT, ANALOG (empty), FORCE_PLATFORM
// (empty), TRIAL, EVENT, MANUFACTURER and PAPILIO groups). Measured samples keep their residual
// and camera mask (0/0 when unknown); filled samples get camera mask 0 and residual = error_mm
// (0 when not estimated); missing samples residual -1 and xyz 0. Fails (bad_data) when the capture
// cannot be stored: more than 65535 markers, names over 255 characters, or a fill record with
// too many runs for the parameter section.
Expected<std::string> encode_c3d(const Capture& capture);

// Format-table adapters (io/format_registry.hpp): parse_c3d on a file's bytes with `rate_hz`
// overriding POINT:RATE; the sniffer accepts a first byte 1..31 (the parameter block) followed by
// the 0x50 key, which no text format starts with.
Expected<Capture> parse_c3d_file(std::string_view bytes, const std::string& source, std::optional<double> rate_hz);
bool sniff_c3d(std::string_view head);

}  // namespace papilio::io
