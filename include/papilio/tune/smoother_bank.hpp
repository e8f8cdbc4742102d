#pragma once
// Every Savitzky-Golay filter of a search space as an explicit linear operator, computed once: the
// interior kernel and the edge rows of smooth::SavgolFilter (scipy 'interp' edges). The tuner
// applies them to sparse fill errors instead of re-smoothing whole flights per configuration.
#include <cstddef>
#include <vector>

#include <papilio/smooth/savgol.hpp>
#include <papilio/tune/search_space.hpp>

namespace papilio::tune {

// out = W x for a series of N >= window frames:
//   interior (h <= i < N - h, h = window / 2): out[i] = sum_j kernel[j] x[i - h + j];
//   head rows r < h: out[r] = sum_j head[j * h + r] x[j];
//   tail rows r < h: out[N - 1 - r] = sum_j tail[j * h + r] x[N - n + j].
// (Edge weights are stored input-major so one input's contribution to all edge rows is contiguous.)
struct SmootherOperator {
  smooth::SavgolOptions options;
  std::vector<double> kernel;
  std::vector<double> head;
  std::vector<double> tail;
  std::size_t kernel_group = 0;  // operators of one window with an identical kernel share a group
  smooth::SavgolFilter filter{smooth::SavgolOptions{}};  // the filter the rows were taken from
};

class SmootherBank {
 public:
  // One operator per (n, k) of `space` (precondition: space.validate() succeeded, orders within
  // smooth::k_savgol_max_order). The rows are read from SavgolFilter::apply on unit impulses, so
  // they match smooth::smooth_capture exactly.
  explicit SmootherBank(const SearchSpace& space);

  // Operators of window n, ordered by k = 1..max_order_for(n).
  const std::vector<SmootherOperator>& window(std::size_t window_frames) const;
  const SmootherOperator& get(std::size_t window_frames, std::size_t order) const;

 private:
  SearchSpace m_space;
  std::vector<std::vector<SmootherOperator>> m_windows;
};

}  // namespace papilio::tune
