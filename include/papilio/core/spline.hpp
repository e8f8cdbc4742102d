#pragma once
// Piecewise-cubic interpolation of a scalar series y(t): cubic splines (not-a-knot or natural end
// conditions, as scipy.interpolate.CubicSpline) and PCHIP, the monotone Hermite interpolant (as
// scipy.interpolate.PchipInterpolator). Building is O(n) (one tridiagonal solve); evaluating many
// sorted points is O(n + points). Used by every gap fill (paper Section 4.1) and by the roll angle
// interpolation of Eq. 4.
#include <cstddef>
#include <span>
#include <vector>

namespace papilio {

// End conditions of a cubic spline with at least 4 knots.
enum class SplineEnd {
  not_a_knot,  // third derivative continuous at the second and second-to-last knots (scipy default)
  natural,     // zero second derivative at both ends
};

// A piecewise cubic: on [x[i], x[i+1]) the value is a[i] + b[i] t + c[i] t^2 + d[i] t^3, t = x - x[i].
// Outside [x.front(), x.back()] the end pieces are continued (extrapolation, as scipy's default).
class PiecewiseCubic {
 public:
  PiecewiseCubic() = default;

  bool empty() const { return m_knots == 0; }
  double x_min() const { return m_data.front(); }
  double x_max() const { return m_data[m_knots - 1]; }

  // Value at t. Precondition: !empty().
  double operator()(double t) const;
  // Values at ascending points `t` into `out` (same size); one pass over the pieces.
  void evaluate_sorted(std::span<const double> t, std::span<double> out) const;

 private:
  friend PiecewiseCubic make_cubic_spline(std::span<const double>, std::span<const double>, SplineEnd);
  friend std::vector<PiecewiseCubic> make_cubic_splines(std::span<const double>,
                                                        std::span<const std::span<const double>>, SplineEnd);
  friend PiecewiseCubic make_pchip(std::span<const double>, std::span<const double>);
  // The cubic splines through (x, ys[s]) into out[s], for at most k_shared_series series.
  static constexpr std::size_t k_shared_series = 4;
  static void build_cubic(std::span<const double> x, std::span<const std::span<const double>> ys, SplineEnd end,
                          PiecewiseCubic* out);
  explicit PiecewiseCubic(std::span<const double> x);  // the knots; coefficients to be set
  double* coefficients(int power) { return m_data.data() + m_knots + std::size_t(power) * m_pieces; }
  const double* coefficients(int power) const { return m_data.data() + m_knots + std::size_t(power) * m_pieces; }
  std::size_t piece(double t) const;
  double value(std::size_t i, double t) const;

  // One piece fewer than knots (one piece for a single knot). One buffer: the knots, then the
  // coefficients a, b, c, d of every piece (one allocation per interpolant).
  std::size_t m_knots = 0, m_pieces = 0;
  std::vector<double> m_data;
};

// Interpolating cubic spline through (x[i], y[i]). Preconditions: x strictly increasing, sizes
// equal, no NaN. Fewer than 4 knots degrade as scipy's CubicSpline does: 1 knot -> constant, 2 ->
// straight line, 3 with not-a-knot -> the parabola through them (natural ends apply from 3 knots).
// Empty input gives an empty PiecewiseCubic.
PiecewiseCubic make_cubic_spline(std::span<const double> x, std::span<const double> y,
                                 SplineEnd end = SplineEnd::not_a_knot);

// The cubic splines through the same knots x of several series ys[s] (x, y, z of a marker), one
// result per series, in order. The spline's tridiagonal system depends on x alone, so it is
// eliminated once for every four series and their right-hand sides are solved side by side: about
// three times faster for three series, and each result is bit for bit make_cubic_spline(x, ys[s], end).
std::vector<PiecewiseCubic> make_cubic_splines(std::span<const double> x, std::span<const std::span<const double>> ys,
                                               SplineEnd end = SplineEnd::not_a_knot);

// Monotone piecewise cubic Hermite interpolant (Fritsch-Carlson slopes, scipy's end slopes): no
// overshoot between knots, local flat spots at extrema. Same preconditions; 1 knot -> constant,
// 2 -> straight line.
PiecewiseCubic make_pchip(std::span<const double> x, std::span<const double> y);

// How to interpolate across the NaN gaps of a series.
enum class Interpolant { cubic_not_a_knot, cubic_natural, pchip };

// Fills the NaN samples of `series` (index = frame) by interpolating through all its finite samples.
// Only gaps with a finite sample on both sides are filled unless `extrapolate` (then the leading and
// trailing NaN runs are filled by the end pieces). Returns the number of samples filled; a series
// with no finite sample is left unchanged (returns 0).
std::size_t fill_gaps(std::span<double> series, bool extrapolate,
                      Interpolant how = Interpolant::cubic_not_a_knot);

// Index range [first, last] of the finite samples of `series`; {1, 0} (first > last) when none.
struct FiniteRange {
  std::size_t first = 1;
  std::size_t last = 0;
  bool empty() const { return first > last; }
};
FiniteRange finite_range(std::span<const double> series);

}  // namespace papilio
