#include <papilio/core/spline.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace papilio {
namespace {

std::vector<double> steps(std::span<const double> x) {
  std::vector<double> h(x.size() - 1);
  for (std::size_t i = 0; i + 1 < x.size(); ++i) h[i] = x[i + 1] - x[i];
  return h;
}

std::vector<double> slopes(std::span<const double> y, const std::vector<double>& h) {
  std::vector<double> delta(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) delta[i] = (y[i + 1] - y[i]) / h[i];
  return delta;
}

// Solves a tridiagonal system in place (Thomas algorithm); lower[0] and upper[n-1] are unused.
// The spline systems are diagonally dominant, so no pivoting is needed.
void solve_tridiagonal(std::vector<double>& lower, std::vector<double>& diag, std::vector<double>& upper,
                       std::vector<double>& rhs) {
  const std::size_t n = diag.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double w = lower[i] / diag[i - 1];
    diag[i] -= w * upper[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  rhs[n - 1] /= diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) rhs[i] = (rhs[i] - upper[i] * rhs[i + 1]) / diag[i];
}

// Second derivatives M at the knots of the interpolating cubic spline (n >= 3 knots).
std::vector<double> second_derivatives(const std::vector<double>& h, const std::vector<double>& delta,
                                       SplineEnd end) {
  const std::size_t n = h.size() + 1;
  std::vector<double> m(n, 0.0);
  if (n == 3 && end == SplineEnd::not_a_knot) {  // both conditions at the middle knot: one parabola
    std::fill(m.begin(), m.end(), 2.0 * (delta[1] - delta[0]) / (h[0] + h[1]));
    return m;
  }
  const std::size_t k = n - 2;  // unknowns M[1..n-2]
  std::vector<double> lower(k), diag(k), upper(k), rhs(k);
  for (std::size_t r = 0; r < k; ++r) {
    const std::size_t i = r + 1;
    lower[r] = h[i - 1];
    diag[r] = 2.0 * (h[i - 1] + h[i]);
    upper[r] = h[i];
    rhs[r] = 6.0 * (delta[i] - delta[i - 1]);
  }
  if (end == SplineEnd::not_a_knot) {
    // Eliminate M[0] = ((h0 + h1) M[1] - h0 M[2]) / h1 and the mirror image at the other end.
    const double h0 = h[0], h1 = h[1];
    diag[0] = (h0 + h1) * (h0 + 2.0 * h1) / h1;
    upper[0] = (h1 * h1 - h0 * h0) / h1;
    const double ha = h[n - 2], hb = h[n - 3];
    diag[k - 1] = (ha + hb) * (ha + 2.0 * hb) / hb;
    lower[k - 1] = (hb * hb - ha * ha) / hb;
  }
  solve_tridiagonal(lower, diag, upper, rhs);
  std::copy(rhs.begin(), rhs.end(), m.begin() + 1);
  if (end == SplineEnd::not_a_knot) {
    m[0] = ((h[0] + h[1]) * m[1] - h[0] * m[2]) / h[1];
    const double ha = h[n - 2], hb = h[n - 3];
    m[n - 1] = ((ha + hb) * m[n - 2] - ha * m[n - 3]) / hb;
  }
  return m;
}

int sign(double v) { return (v > 0.0) - (v < 0.0); }

// Endpoint slope of PCHIP (scipy's three-point formula, limited to keep the shape).
double pchip_end_slope(double h0, double h1, double d0, double d1) {
  const double s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
  if (sign(s) != sign(d0)) return 0.0;
  if (sign(d0) != sign(d1) && std::abs(s) > 3.0 * std::abs(d0)) return 3.0 * d0;
  return s;
}

std::vector<double> pchip_slopes(const std::vector<double>& h, const std::vector<double>& delta) {
  const std::size_t n = h.size() + 1;
  std::vector<double> s(n, 0.0);
  if (n == 2) {
    s[0] = s[1] = delta[0];
    return s;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double d0 = delta[i - 1], d1 = delta[i];
    if (sign(d0) == 0 || sign(d0) != sign(d1)) continue;
    const double w1 = 2.0 * h[i] + h[i - 1], w2 = h[i] + 2.0 * h[i - 1];
    s[i] = (w1 + w2) / (w1 / d0 + w2 / d1);
  }
  s[0] = pchip_end_slope(h[0], h[1], delta[0], delta[1]);
  s[n - 1] = pchip_end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
  return s;
}

}  // namespace

std::size_t PiecewiseCubic::piece(double t) const {
  const std::size_t n_pieces = m_a.size();
  const auto it = std::upper_bound(m_x.begin(), m_x.end(), t);
  const std::size_t i = it == m_x.begin() ? 0 : std::size_t(it - m_x.begin()) - 1;
  return std::min(i, n_pieces - 1);
}

double PiecewiseCubic::value(std::size_t i, double t) const {
  const double u = t - m_x[i];
  return m_a[i] + u * (m_b[i] + u * (m_c[i] + u * m_d[i]));
}

double PiecewiseCubic::operator()(double t) const {
  assert(!empty());
  return value(piece(t), t);
}

void PiecewiseCubic::evaluate_sorted(std::span<const double> t, std::span<double> out) const {
  assert(!empty() && t.size() == out.size());
  const std::size_t last_piece = m_a.size() - 1;
  std::size_t i = t.empty() ? 0 : piece(t[0]);
  for (std::size_t j = 0; j < t.size(); ++j) {
    while (i < last_piece && t[j] >= m_x[i + 1]) ++i;
    out[j] = value(i, t[j]);
  }
}

PiecewiseCubic make_cubic_spline(std::span<const double> x, std::span<const double> y, SplineEnd end) {
  assert(x.size() == y.size());
  PiecewiseCubic s;
  const std::size_t n = x.size();
  if (n == 0) return s;
  s.m_x.assign(x.begin(), x.end());
  if (n == 1) {
    s.m_a = {y[0]};
    s.m_b = s.m_c = s.m_d = {0.0};
    return s;
  }
  const std::vector<double> h = steps(x), delta = slopes(y, h);
  const std::vector<double> m = n == 2 ? std::vector<double>(2, 0.0) : second_derivatives(h, delta, end);
  s.m_a.assign(y.begin(), y.end() - 1);
  s.m_b.resize(n - 1);
  s.m_c.resize(n - 1);
  s.m_d.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    s.m_b[i] = delta[i] - h[i] * (2.0 * m[i] + m[i + 1]) / 6.0;
    s.m_c[i] = m[i] / 2.0;
    s.m_d[i] = (m[i + 1] - m[i]) / (6.0 * h[i]);
  }
  return s;
}

PiecewiseCubic make_pchip(std::span<const double> x, std::span<const double> y) {
  assert(x.size() == y.size());
  if (x.size() < 2) return make_cubic_spline(x, y);
  PiecewiseCubic s;
  const std::size_t n = x.size();
  const std::vector<double> h = steps(x), delta = slopes(y, h), d = pchip_slopes(h, delta);
  s.m_x.assign(x.begin(), x.end());
  s.m_a.assign(y.begin(), y.end() - 1);
  s.m_b.assign(d.begin(), d.end() - 1);
  s.m_c.resize(n - 1);
  s.m_d.resize(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    s.m_c[i] = (3.0 * delta[i] - 2.0 * d[i] - d[i + 1]) / h[i];
    s.m_d[i] = (d[i] + d[i + 1] - 2.0 * delta[i]) / (h[i] * h[i]);
  }
  return s;
}

FiniteRange finite_range(std::span<const double> series) {
  FiniteRange r;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (std::isnan(series[i])) continue;
    if (r.empty()) r.first = i;
    r.last = i;
  }
  return r;
}

namespace {

// Knots each side of a gap in the local spline. A cubic spline's dependence on a knot decays by
// 2 - sqrt(3) ~ 0.27 per knot of distance, so 32 knots reproduce the spline through all knots to
// ~1e-18 of the data's scale (the test checks 1e-9 mm), and the cost follows the gaps, not the
// capture's length. PCHIP is local (one knot each side) and is exact with any window.
constexpr std::size_t k_window_knots = 32;

PiecewiseCubic make_interpolant(std::span<const double> x, std::span<const double> y, Interpolant how) {
  if (how == Interpolant::pchip) return make_pchip(x, y);
  return make_cubic_spline(x, y, how == Interpolant::cubic_natural ? SplineEnd::natural : SplineEnd::not_a_knot);
}

// Fills series[lo, hi] (all NaN) from the knots known[first, last) of the window around them.
void fill_run(std::span<double> series, const std::vector<std::size_t>& known, std::size_t first, std::size_t last,
              std::size_t lo, std::size_t hi, Interpolant how, std::vector<double>& x, std::vector<double>& y,
              std::vector<double>& query, std::vector<double>& values) {
  x.clear(), y.clear(), query.clear();
  for (std::size_t j = first; j < last; ++j) {
    x.push_back(double(known[j]));
    y.push_back(series[known[j]]);
  }
  for (std::size_t i = lo; i <= hi; ++i) query.push_back(double(i));
  values.resize(query.size());
  make_interpolant(x, y, how).evaluate_sorted(query, values);
  for (std::size_t j = 0; j < query.size(); ++j) series[lo + j] = values[j];
}

}  // namespace

std::size_t fill_gaps(std::span<double> series, bool extrapolate, Interpolant how) {
  std::vector<std::size_t> known;
  for (std::size_t i = 0; i < series.size(); ++i)
    if (!std::isnan(series[i])) known.push_back(i);
  if (known.empty() || known.size() == series.size()) return 0;
  std::vector<double> x, y, query, values;
  std::size_t filled = 0;
  const std::size_t n_known = known.size(), w = k_window_knots;
  auto window_fill = [&](std::size_t j_left, std::size_t lo, std::size_t hi) {  // knots known[.. j_left] left of lo
    const std::size_t first = j_left + 1 > w ? j_left + 1 - w : 0;
    const std::size_t last = std::min(n_known, j_left + 1 + w);
    fill_run(series, known, first, last, lo, hi, how, x, y, query, values);
    filled += hi - lo + 1;
  };
  if (extrapolate && known.front() > 0) {
    const std::size_t last = std::min(n_known, 2 * w);
    fill_run(series, known, 0, last, 0, known.front() - 1, how, x, y, query, values);
    filled += known.front();
  }
  for (std::size_t j = 0; j + 1 < n_known; ++j)
    if (known[j + 1] > known[j] + 1) window_fill(j, known[j] + 1, known[j + 1] - 1);
  if (extrapolate && known.back() + 1 < series.size()) {
    const std::size_t first = n_known > 2 * w ? n_known - 2 * w : 0;
    fill_run(series, known, first, n_known, known.back() + 1, series.size() - 1, how, x, y, query, values);
    filled += series.size() - 1 - known.back();
  }
  return filled;
}

}  // namespace papilio
