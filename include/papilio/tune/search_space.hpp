#pragma once
// The parameters the tuner searches (paper Section 4.3): the fill's step m and the Savitzky-Golay
// window n and order k.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <papilio/core/expected.hpp>

namespace papilio::tune {

struct TuneConfig {
  std::size_t step_m = 8;          // m (frames)
  std::size_t window_frames = 19;  // n (odd)
  std::size_t order = 13;          // k (< n)
  friend bool operator==(const TuneConfig&, const TuneConfig&) = default;
};

std::string to_string(const TuneConfig& config);  // "m = 8, n = 19, k = 13"

// Integer genes m in 1..max_step_m, n odd in min_window..max_window, k in 1..min(n - 1, max_order).
// The defaults are the ranges (11,970 configurations).
struct SearchSpace {
  std::size_t max_step_m = 30;
  std::size_t min_window_frames = 5;
  std::size_t max_window_frames = 61;
  std::size_t max_order = 15;

  // Fails (usage): m range empty, even or out-of-order window bounds, window < 3, order 0.
  Status validate() const;
  std::size_t n_windows() const;  // odd windows in range
  std::size_t max_order_for(std::size_t window_frames) const;  // min(n - 1, max_order)
  bool contains(const TuneConfig& config) const;
  // Every configuration, ordered by m, then n, then k.
  std::vector<TuneConfig> configs() const;
};

// Index of `config` in space.configs() (precondition: space.contains(config)).
class ConfigIndex {
 public:
  explicit ConfigIndex(const SearchSpace& space);
  std::size_t size() const { return m_size; }
  std::size_t operator()(const TuneConfig& config) const;

 private:
  SearchSpace m_space;
  std::vector<std::size_t> m_window_offset;  // start of each window's k block within one m
  std::size_t m_per_step = 0;
  std::size_t m_size = 0;
};

}  // namespace papilio::tune
