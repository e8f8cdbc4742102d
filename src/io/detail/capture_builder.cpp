#include "io/detail/capture_builder.hpp"

#include <cmath>

namespace papilio::io::detail {

CaptureBuilder::CaptureBuilder(std::vector<Marker> markers) : m_markers(std::move(markers)) {}

double* CaptureBuilder::add_frame() {
  const std::size_t width = 3 * m_markers.size();
  m_rows.resize(m_rows.size() + width, k_nan);
  ++m_n_frames;
  return m_rows.data() + m_rows.size() - width;
}

void CaptureBuilder::scale(double factor) {
  for (double& v : m_rows) v *= factor;
}

Capture CaptureBuilder::finish(double rate_hz, const std::string& source) const {
  Capture capture(m_n_frames, m_markers, rate_hz);
  const std::size_t width = 3 * m_markers.size();
  std::size_t n_partial = 0;
  for (std::size_t m = 0; m < m_markers.size(); ++m) {
    auto x = capture.series(m, 0), y = capture.series(m, 1), z = capture.series(m, 2);
    for (std::size_t f = 0; f < m_n_frames; ++f) {
      const double* p = m_rows.data() + f * width + 3 * m;
      const int n_nan = int(std::isnan(p[0])) + int(std::isnan(p[1])) + int(std::isnan(p[2]));
      if (n_nan == 0) {
        x[f] = p[0], y[f] = p[1], z[f] = p[2];
        capture.set_fill(f, m, FillMethod::measured);
      } else if (n_nan < 3) {
        ++n_partial;
      }
    }
  }
  if (n_partial > 0)
    capture.warnings.push_back(source + ": " + std::to_string(n_partial) +
                               " samples had only some of x, y, z; treated as missing");
  return capture;
}

}  // namespace papilio::io::detail
