#include "io/detail/frame_placer.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace papilio::io::detail {
namespace {

// Missing marker-frames a jump may insert in all (16 M: ~0.5 GB with the fill record), so that a
// corrupt frame column cannot ask for more memory than the rows could ever describe.
constexpr std::size_t k_max_skipped_samples = std::size_t(16) << 20;

}  // namespace

Expected<double*> FramePlacer::place(std::size_t number, CaptureBuilder& builder, const std::string& source,
                                     std::size_t line) {
  ++m_rows;
  if (!m_first) {
    m_first = m_last = number;
    return builder.add_frame();
  }
  if (number <= *m_last)
    return bad_data(fmt::format("{}: line {}: frame number {} does not follow frame {} (numbers must increase)",
                                source, line, number, *m_last));
  const std::size_t gap = number - *m_last - 1;
  const std::size_t skipped = m_skipped + std::min<std::size_t>(gap, k_max_skipped_samples);
  const std::size_t n_markers = std::max<std::size_t>(1, builder.n_markers());
  if (skipped > 100000 + 100 * m_rows || skipped * n_markers > k_max_skipped_samples)
    return bad_data(fmt::format("{}: line {}: frame number {} jumps {} frames after frame {}: the frame column "
                                "looks corrupt", source, line, number, gap, *m_last));
  if (gap > 0) {
    if (!m_first_jump_after) m_first_jump_after = *m_last;
    ++m_jumps;
    m_skipped += gap;
    for (std::size_t i = 0; i < gap; ++i) builder.add_frame();
  }
  m_last = number;
  return builder.add_frame();
}

std::string FramePlacer::warning(const std::string& source) const {
  if (m_skipped == 0) return "";
  return fmt::format("{}: frame numbers jump {} time{} (first after frame {}): {} missing frame{} inserted so every "
                     "row keeps its place in time", source, m_jumps, m_jumps == 1 ? "" : "s", *m_first_jump_after,
                     m_skipped, m_skipped == 1 ? "" : "s");
}

}  // namespace papilio::io::detail
