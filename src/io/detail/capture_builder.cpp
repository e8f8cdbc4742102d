#include "io/detail/capture_builder.hpp"

#include <algorithm>
#include <cstring>

namespace papilio::io::detail {

CaptureBuilder::CaptureBuilder(std::vector<Marker> markers)
    : m_markers(std::move(markers)), m_row(3 * m_markers.size(), k_nan) {}

void CaptureBuilder::grow(std::size_t stride_frames) {
  const std::size_t width = m_row.size();
  std::vector<double> series(width * stride_frames, k_nan);
  for (std::size_t s = 0; s < width; ++s)
    std::copy_n(m_series.data() + s * m_stride, std::min(m_n_frames, m_stride), series.data() + s * stride_frames);
  m_series = std::move(series);
  m_stride = stride_frames;
}

void CaptureBuilder::reserve_frames(std::size_t n_frames) {
  if (n_frames > m_stride) grow(n_frames);
}

void CaptureBuilder::flush_row() {
  if (!m_row_pending) return;
  const std::size_t f = m_n_frames - 1;
  if (f >= m_stride) grow(std::max<std::size_t>(1024, m_stride + m_stride / 2));
  for (std::size_t s = 0; s < m_row.size(); ++s) m_series[s * m_stride + f] = m_row[s];
  m_row_pending = false;
}

double* CaptureBuilder::add_frame() {
  flush_row();
  std::fill(m_row.begin(), m_row.end(), k_nan);
  m_row_pending = true;
  ++m_n_frames;
  return m_row.data();
}

std::size_t CaptureBuilder::append_frames(std::size_t count) {
  flush_row();
  const std::size_t first = m_n_frames;
  if (first + count > m_stride) grow(std::max(first + count, m_stride + m_stride / 2));
  m_n_frames += count;
  return first;
}

void CaptureBuilder::scale(double factor) {
  flush_row();
  for (double& v : m_series) v *= factor;
}

Capture CaptureBuilder::finish(double rate_hz, const std::string& source) {
  flush_row();
  const std::size_t width = m_row.size(), n = m_n_frames;
  // Compact the series from stride m_stride to n in place; each moves down, so in order is safe.
  for (std::size_t s = 1; s < width && m_stride != n; ++s)
    std::memmove(m_series.data() + s * n, m_series.data() + s * m_stride, n * sizeof(double));
  m_series.resize(width * n);
  std::size_t n_partial = 0;
  Capture capture(n, m_markers, rate_hz, std::move(m_series), &n_partial);
  m_series = {};
  m_stride = m_n_frames = 0;
  if (n_partial > 0)
    capture.warnings.push_back(source + ": " + std::to_string(n_partial) +
                               " samples had only some of x, y, z; treated as missing");
  return capture;
}

}  // namespace papilio::io::detail
