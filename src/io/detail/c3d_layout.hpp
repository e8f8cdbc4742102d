#pragma once
// The C3D header record and the data-section layout resolved from header and parameters
// (C3D User Guide: "The header section", "POINT group", "TRIAL group").
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

#include "io/detail/c3d_bytes.hpp"
#include "io/detail/c3d_parameters.hpp"

namespace papilio::io::detail {

// Block 1 of the file. Word numbers of the User Guide are 1-based: word n is at byte 2(n-1).
struct C3dHeader {
  std::size_t parameter_block = 0;  // byte 1
  std::uint8_t format_key = 0;      // byte 2, 0x50
  std::size_t n_points = 0;         // word 2
  std::size_t analog_per_frame = 0; // word 3: analog words per 3D frame (channels x samples)
  std::size_t first_frame = 0;      // word 4
  std::size_t last_frame = 0;       // word 5
  double scale = 0.0;               // words 7-8
  std::size_t data_block = 0;       // word 9
  std::size_t analog_samples_per_frame = 0;  // word 10
  double rate_hz = 0.0;             // words 11-12
  std::vector<Event> events;        // words 150-234 (4-character labels, key 12345)
};

// Reads the header; `bytes` must hold at least 512 bytes.
C3dHeader parse_header(const C3dBytes& bytes);

// Where the points are and how to decode them.
struct C3dLayout {
  std::size_t n_points = 0;
  std::size_t analog_per_frame = 0;  // analog words after the points of each frame (skipped)
  double scale = 0.0;                // POINT:SCALE; negative = float storage
  bool is_float = false;
  std::size_t data_block = 0;        // 1-based
  std::size_t first_frame = 1;
  std::size_t n_frames_declared = 0;
  std::size_t n_frames = 0;          // frames whose bytes are all present
  double rate_hz = 0.0;

  std::size_t word_bytes() const { return is_float ? 4 : 2; }
  std::size_t point_bytes() const { return 4 * word_bytes(); }
  std::size_t frame_bytes() const { return (4 * n_points + analog_per_frame) * word_bytes(); }
  std::size_t data_offset() const { return (data_block - 1) * k_block_bytes; }
};

// Resolves the layout, preferring parameters over the header where the C3D guide says they are
// authoritative (POINT:USED, RATE, FRAMES, TRIAL), and the header for the data pointer (word 9,
// which the sample08 files rely on) and the scale (see resolve_scale). Disagreements and a data section shorter than announced are
// appended to `warnings`. Fails (message without the source prefix) when no usable rate, scale
// or data start exists.
Expected<C3dLayout> resolve_layout(const C3dBytes& bytes, const C3dHeader& header, const C3dParameters& params,
                                   std::vector<std::string>& warnings);

}  // namespace papilio::io::detail
