#pragma once
// Collects frames row by row while a text reader parses, straight into the series-major layout of
// Capture (no row-major copy), then hands the storage to the Capture without copying it.
#include <cstddef>
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>

namespace papilio::io::detail {

class CaptureBuilder {
 public:
  explicit CaptureBuilder(std::vector<Marker> markers);
  std::size_t n_markers() const { return m_markers.size(); }
  std::size_t n_frames() const { return m_n_frames; }
  // Room for `n_frames` before the storage has to grow (a hint: more frames still work).
  void reserve_frames(std::size_t n_frames);
  // Appends a frame of 3 * n_markers values (x, y, z per marker, mm), all NaN; returns them for
  // the reader to fill. The pointer is valid until the next add_frame, scale or finish.
  double* add_frame();
  // Appends `count` frames at once, all NaN, and returns the first one's index: writers then fill
  // the frames through series() (several threads may write disjoint frames).
  std::size_t append_frames(std::size_t count);
  // Coordinate series s = marker * 3 + axis; valid until the next add_frame, append_frames, scale
  // or finish.
  double* series(std::size_t s) { return m_series.data() + s * m_stride; }
  // Scales every value (unit conversion to mm).
  void scale(double factor);
  // Builds the capture: NaN samples get fill `missing`, the rest `measured`. A sample with only
  // some coordinates NaN becomes wholly missing, and a warning naming `source` says how many.
  // The builder is empty afterwards.
  Capture finish(double rate_hz, const std::string& source);

 private:
  void flush_row();
  void grow(std::size_t stride_frames);

  std::vector<Marker> m_markers;
  std::vector<double> m_series;  // [(marker * 3 + axis) * m_stride + frame]
  std::vector<double> m_row;     // the frame being parsed (frame m_n_frames - 1) until flushed
  std::size_t m_stride = 0;
  std::size_t m_n_frames = 0;
  bool m_row_pending = false;
};

}  // namespace papilio::io::detail
