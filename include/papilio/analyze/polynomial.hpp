#pragma once
// Least-squares polynomial trends (the "mean trend" of the paper's Figure 9).
#include <cstddef>
#include <span>
#include <vector>

namespace papilio::analyze {

// Fits a polynomial of `degree` in the sample index to the finite samples of `series` (NaN samples
// are skipped) and returns its value at every index (NaN nowhere). The index is mapped to [-1, 1]
// internally for conditioning, which changes the coefficients, not the fitted curve. When fewer
// than degree + 1 samples are finite, the degree is lowered to fit what there is; with no finite
// sample the result is all NaN.
std::vector<double> polynomial_trend(std::span<const double> series, int degree);

}  // namespace papilio::analyze
