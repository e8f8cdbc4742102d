#pragma once
// Rows that carry their own frame number (Motive's Frame column, a layout's frame column): the
// first row is frame 0 of the capture, a later row with number n is frame n - first, and the
// frames it skips stay missing, so every row keeps its place in time.
#include <cstddef>
#include <optional>
#include <string>

#include <papilio/core/expected.hpp>

#include "io/detail/capture_builder.hpp"

namespace papilio::io::detail {

class FramePlacer {
 public:
  // Adds the frames skipped before `number` (all missing) and the row's own frame to `builder`;
  // returns the row's values (as CaptureBuilder::add_frame). Fails (bad_data naming source and
  // line) when the numbers do not increase, or when the skipped frames would outnumber the rows
  // read so far by far (100000 + 100 per row, and 16 M marker-frames: a corrupt column, not a
  // capture).
  Expected<double*> place(std::size_t number, CaptureBuilder& builder, const std::string& source, std::size_t line);
  std::optional<std::size_t> first_number() const { return m_first; }
  std::size_t n_skipped() const { return m_skipped; }  // missing frames inserted
  std::size_t n_rows() const { return m_rows; }
  // "SOURCE: frame numbers jump (first after frame F): N missing frames inserted ..." or "".
  std::string warning(const std::string& source) const;

 private:
  std::optional<std::size_t> m_first, m_last, m_first_jump_after;
  std::size_t m_skipped = 0, m_rows = 0, m_jumps = 0;
};

}  // namespace papilio::io::detail
