#pragma once
// The median of a set of values by selection (nth_element), not a sort: linear in their count.
#include <algorithm>
#include <cstddef>
#include <vector>

#include <papilio/core/capture.hpp>

namespace papilio {

// The median of `values`, which it reorders; with an even count the mean of the two middle values.
// NaN when empty. The values must not hold NaN (their order would be undefined).
inline double median_in_place(std::vector<double>& values) {
  if (values.empty()) return k_nan;
  const auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(values.begin(), mid));  // the lower middle: the lower half's largest
}

}  // namespace papilio
