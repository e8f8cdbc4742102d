#pragma once
// Collects frames row by row while a text reader parses, then builds the series-major Capture.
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
  // Appends a frame of 3 * n_markers values (x, y, z per marker, mm), all NaN; returns them for
  // the reader to fill. The pointer is valid until the next add_frame.
  double* add_frame();
  // Scales every value (unit conversion to mm).
  void scale(double factor);
  // Builds the capture: NaN samples get fill `missing`, the rest `measured`. A sample with only
  // some coordinates NaN becomes wholly missing, and a warning naming `source` says how many.
  Capture finish(double rate_hz, const std::string& source) const;

 private:
  std::vector<Marker> m_markers;
  std::vector<double> m_rows;
  std::size_t m_n_frames = 0;
};

}  // namespace papilio::io::detail
