#include <papilio/tune/search_space.hpp>

#include <algorithm>

#include <fmt/core.h>

namespace papilio::tune {

std::string to_string(const TuneConfig& c) {
  return fmt::format("m = {}, n = {}, k = {}", c.step_m, c.window_frames, c.order);
}

Status SearchSpace::validate() const {
  if (max_step_m < 1) return usage_error("search space: step m range 1..0 is empty");
  if (min_window_frames < 3 || min_window_frames % 2 == 0 || max_window_frames % 2 == 0 ||
      max_window_frames < min_window_frames)
    return usage_error(fmt::format("search space: window range {}..{} must be odd, >= 3 and ascending",
                                   min_window_frames, max_window_frames));
  if (max_order < 1) return usage_error("search space: order range 1..0 is empty");
  return {};
}

std::size_t SearchSpace::n_windows() const { return (max_window_frames - min_window_frames) / 2 + 1; }

std::size_t SearchSpace::max_order_for(std::size_t window_frames) const {
  return std::min(window_frames - 1, max_order);
}

bool SearchSpace::contains(const TuneConfig& c) const {
  return c.step_m >= 1 && c.step_m <= max_step_m && c.window_frames >= min_window_frames &&
         c.window_frames <= max_window_frames && c.window_frames % 2 == 1 && c.order >= 1 &&
         c.order <= max_order_for(c.window_frames);
}

std::vector<TuneConfig> SearchSpace::configs() const {
  std::vector<TuneConfig> out;
  for (std::size_t m = 1; m <= max_step_m; ++m)
    for (std::size_t n = min_window_frames; n <= max_window_frames; n += 2)
      for (std::size_t k = 1; k <= max_order_for(n); ++k) out.push_back({m, n, k});
  return out;
}

ConfigIndex::ConfigIndex(const SearchSpace& space) : m_space(space) {
  for (std::size_t n = space.min_window_frames; n <= space.max_window_frames; n += 2) {
    m_window_offset.push_back(m_per_step);
    m_per_step += space.max_order_for(n);
  }
  m_size = m_per_step * space.max_step_m;
}

std::size_t ConfigIndex::operator()(const TuneConfig& c) const {
  const std::size_t w = (c.window_frames - m_space.min_window_frames) / 2;
  return (c.step_m - 1) * m_per_step + m_window_offset[w] + (c.order - 1);
}

}  // namespace papilio::tune
