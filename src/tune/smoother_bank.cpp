#include <papilio/tune/smoother_bank.hpp>

#include <algorithm>
#include <cmath>

namespace papilio::tune {
namespace {

SmootherOperator make_operator(std::size_t n, std::size_t k) {
  SmootherOperator op{smooth::SavgolOptions{n, k}, {}, {}, {}, 0, smooth::SavgolFilter(smooth::SavgolOptions{n, k})};
  const std::size_t h = n / 2;
  op.kernel.assign(op.filter.kernel().begin(), op.filter.kernel().end());
  op.head.assign(h * n, 0.0);
  op.tail.assign(h * n, 0.0);
  std::vector<double> impulse(n, 0.0), response(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    impulse[j] = 1.0;
    op.filter.apply(impulse, response);
    for (std::size_t r = 0; r < h; ++r) {
      op.head[j * h + r] = response[r];
      op.tail[j * h + r] = response[n - 1 - r];
    }
    impulse[j] = 0.0;
  }
  return op;
}

bool same_kernel(const std::vector<double>& a, const std::vector<double>& b) {
  for (std::size_t j = 0; j < a.size(); ++j)
    if (std::abs(a[j] - b[j]) > 1e-12) return false;
  return true;
}

}  // namespace

SmootherBank::SmootherBank(const SearchSpace& space) : m_space(space) {
  for (std::size_t n = space.min_window_frames; n <= space.max_window_frames; n += 2) {
    std::vector<SmootherOperator> ops;
    for (std::size_t k = 1; k <= space.max_order_for(n); ++k) {
      ops.push_back(make_operator(n, k));
      // SG orders 2j and 2j+1 have the same centre weights; share the interior work then.
      if (ops.size() > 1) {
        SmootherOperator& prev = ops[ops.size() - 2];
        ops.back().kernel_group = prev.kernel_group + (same_kernel(prev.kernel, ops.back().kernel) ? 0 : 1);
      }
    }
    m_windows.push_back(std::move(ops));
  }
}

const std::vector<SmootherOperator>& SmootherBank::window(std::size_t n) const {
  return m_windows[(n - m_space.min_window_frames) / 2];
}

const SmootherOperator& SmootherBank::get(std::size_t n, std::size_t k) const { return window(n)[k - 1]; }

}  // namespace papilio::tune
