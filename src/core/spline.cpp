#include <papilio/core/spline.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace papilio {
namespace {

// Scratch for building one interpolant. The fill's many small splines (several per gap and
// cross-check window) reuse a per-thread buffer instead of allocating their working arrays each
// time; a large one (a whole-capture spline) gets its own, freed on return, so that no thread keeps
// megabytes for the rest of the run.
class Scratch {
 public:
  explicit Scratch(std::size_t size) {
    constexpr std::size_t k_reused_doubles = 1 << 14;  // 128 KB
    if (size > k_reused_doubles) {
      m_own.resize(size);
      m_data = m_own.data();
      return;
    }
    thread_local std::vector<double> buffer(k_reused_doubles);
    m_data = buffer.data();
  }
  double* data() { return m_data; }

 private:
  std::vector<double> m_own;
  double* m_data = nullptr;
};

// h[i] = x[i+1] - x[i] (x.size() - 1 of them).
void steps(std::span<const double> x, double* h) {
  for (std::size_t i = 0; i + 1 < x.size(); ++i) h[i] = x[i + 1] - x[i];
}

// delta[i] = (y[i+1] - y[i]) / h[i] (y.size() - 1 of them), from the steps of steps().
void slopes(std::span<const double> y, const double* h, double* delta) {
  for (std::size_t i = 0; i + 1 < y.size(); ++i) delta[i] = (y[i + 1] - y[i]) / h[i];
}

// Second derivatives at the knots of the interpolating cubic splines through x (n >= 3 knots) of
// several series at once: m[s][0..n) from delta[s] (n - 1 each) and the shared steps h. The
// tridiagonal system depends on h alone, so its elimination (Thomas algorithm: diagonally dominant,
// no pivoting) is done once and applied to every series' right-hand side; each series gets the
// same operations, in the same order, as if it were solved alone. `work` holds 3 (n - 2) doubles.
void second_derivatives(std::size_t n, const double* h, std::span<const double* const> delta, SplineEnd end,
                        std::span<double* const> m, double* work) {
  const std::size_t n_series = m.size();
  for (double* ms : m) std::fill(ms, ms + n, 0.0);
  if (n == 3 && end == SplineEnd::not_a_knot) {  // both conditions at the middle knot: one parabola
    for (std::size_t s = 0; s < n_series; ++s)
      std::fill(m[s], m[s] + n, 2.0 * (delta[s][1] - delta[s][0]) / (h[0] + h[1]));
    return;
  }
  const std::size_t k = n - 2;  // unknowns M[1..n-2]; each series' right-hand side is m[s] + 1
  double *lower = work, *diag = work + k, *upper = work + 2 * k;
  for (std::size_t r = 0; r < k; ++r) {
    const std::size_t i = r + 1;
    lower[r] = h[i - 1];
    diag[r] = 2.0 * (h[i - 1] + h[i]);
    upper[r] = h[i];
    for (std::size_t s = 0; s < n_series; ++s) m[s][i] = 6.0 * (delta[s][i] - delta[s][i - 1]);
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
  for (std::size_t i = 1; i < k; ++i) {
    const double w = lower[i] / diag[i - 1];
    diag[i] -= w * upper[i - 1];
    for (std::size_t s = 0; s < n_series; ++s) m[s][i + 1] -= w * m[s][i];
  }
  for (std::size_t s = 0; s < n_series; ++s) m[s][k] /= diag[k - 1];
  for (std::size_t i = k - 1; i-- > 0;)
    for (std::size_t s = 0; s < n_series; ++s) m[s][i + 1] = (m[s][i + 1] - upper[i] * m[s][i + 2]) / diag[i];
  if (end == SplineEnd::not_a_knot) {
    const double ha = h[n - 2], hb = h[n - 3];
    for (double* ms : m) {
      ms[0] = ((h[0] + h[1]) * ms[1] - h[0] * ms[2]) / h[1];
      ms[n - 1] = ((ha + hb) * ms[n - 2] - ha * ms[n - 3]) / hb;
    }
  }
}

int sign(double v) { return (v > 0.0) - (v < 0.0); }

// Endpoint slope of PCHIP (scipy's three-point formula, limited to keep the shape).
double pchip_end_slope(double h0, double h1, double d0, double d1) {
  const double s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
  if (sign(s) != sign(d0)) return 0.0;
  if (sign(d0) != sign(d1) && std::abs(s) > 3.0 * std::abs(d0)) return 3.0 * d0;
  return s;
}

// PCHIP slopes s[0..n) at the n knots from h and delta (n - 1 each, n >= 2).
void pchip_slopes(std::size_t n, const double* h, const double* delta, double* s) {
  std::fill(s, s + n, 0.0);
  if (n == 2) {
    s[0] = s[1] = delta[0];
    return;
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double d0 = delta[i - 1], d1 = delta[i];
    if (sign(d0) == 0 || sign(d0) != sign(d1)) continue;
    const double w1 = 2.0 * h[i] + h[i - 1], w2 = h[i] + 2.0 * h[i - 1];
    s[i] = (w1 + w2) / (w1 / d0 + w2 / d1);
  }
  s[0] = pchip_end_slope(h[0], h[1], delta[0], delta[1]);
  s[n - 1] = pchip_end_slope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
}

}  // namespace

PiecewiseCubic::PiecewiseCubic(std::span<const double> x) : m_knots(x.size()), m_pieces(std::max<std::size_t>(1, x.size() - 1)) {
  m_data.resize(m_knots + 4 * m_pieces);
  std::copy(x.begin(), x.end(), m_data.begin());
}

std::size_t PiecewiseCubic::piece(double t) const {
  const double* x = m_data.data();
  const double* it = std::upper_bound(x, x + m_knots, t);
  const std::size_t i = it == x ? 0 : std::size_t(it - x) - 1;
  return std::min(i, m_pieces - 1);
}

double PiecewiseCubic::value(std::size_t i, double t) const {
  const double u = t - m_data[i];
  const double* a = coefficients(0);
  const double *b = coefficients(1), *c = coefficients(2), *d = coefficients(3);
  return a[i] + u * (b[i] + u * (c[i] + u * d[i]));
}

double PiecewiseCubic::operator()(double t) const {
  assert(!empty());
  return value(piece(t), t);
}

void PiecewiseCubic::evaluate_sorted(std::span<const double> t, std::span<double> out) const {
  assert(!empty() && t.size() == out.size());
  const std::size_t last_piece = m_pieces - 1;
  const double* x = m_data.data();
  std::size_t i = t.empty() ? 0 : piece(t[0]);
  for (std::size_t j = 0; j < t.size(); ++j) {
    while (i < last_piece && t[j] >= x[i + 1]) ++i;
    out[j] = value(i, t[j]);
  }
}

void PiecewiseCubic::build_cubic(std::span<const double> x, std::span<const std::span<const double>> ys,
                                 SplineEnd end, PiecewiseCubic* out) {
  const std::size_t n = x.size(), n_series = ys.size();
  assert(n_series <= k_shared_series);
  for (std::size_t s = 0; s < n_series; ++s) {
    assert(ys[s].size() == n);
    out[s] = n == 0 ? PiecewiseCubic() : PiecewiseCubic(x);
  }
  if (n == 0) return;
  if (n == 1) {
    for (std::size_t s = 0; s < n_series; ++s) {
      out[s].coefficients(0)[0] = ys[s][0];
      out[s].coefficients(1)[0] = out[s].coefficients(2)[0] = out[s].coefficients(3)[0] = 0.0;
    }
    return;
  }
  const std::size_t rows = n >= 3 ? n - 2 : 0;
  Scratch work((n - 1) + 3 * rows + n_series * (2 * n - 1));
  double* h = work.data();
  double* solve = h + (n - 1);
  double* per_series = solve + 3 * rows;  // each series: delta (n - 1), then m (n)
  std::array<const double*, k_shared_series> delta{};
  std::array<double*, k_shared_series> m{};
  steps(x, h);
  for (std::size_t s = 0; s < n_series; ++s) {
    double* d = per_series + s * (2 * n - 1);
    slopes(ys[s], h, d);
    delta[s] = d;
    m[s] = d + (n - 1);
  }
  if (n == 2)
    for (std::size_t s = 0; s < n_series; ++s) std::fill(m[s], m[s] + 2, 0.0);
  else
    second_derivatives(n, h, std::span(delta.data(), n_series), end, std::span(m.data(), n_series), solve);
  for (std::size_t s = 0; s < n_series; ++s) {
    double *a = out[s].coefficients(0), *b = out[s].coefficients(1), *c = out[s].coefficients(2),
           *d = out[s].coefficients(3);
    const double* ms = m[s];
    std::copy(ys[s].begin(), ys[s].end() - 1, a);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      b[i] = delta[s][i] - h[i] * (2.0 * ms[i] + ms[i + 1]) / 6.0;
      c[i] = ms[i] / 2.0;
      d[i] = (ms[i + 1] - ms[i]) / (6.0 * h[i]);
    }
  }
}

PiecewiseCubic make_cubic_spline(std::span<const double> x, std::span<const double> y, SplineEnd end) {
  assert(x.size() == y.size());
  PiecewiseCubic s;
  PiecewiseCubic::build_cubic(x, std::span(&y, 1), end, &s);
  return s;
}

std::vector<PiecewiseCubic> make_cubic_splines(std::span<const double> x,
                                               std::span<const std::span<const double>> ys, SplineEnd end) {
  std::vector<PiecewiseCubic> out(ys.size());
  for (std::size_t s = 0; s < ys.size(); s += PiecewiseCubic::k_shared_series) {
    const std::size_t count = std::min(PiecewiseCubic::k_shared_series, ys.size() - s);
    PiecewiseCubic::build_cubic(x, ys.subspan(s, count), end, out.data() + s);
  }
  return out;
}

PiecewiseCubic make_pchip(std::span<const double> x, std::span<const double> y) {
  assert(x.size() == y.size());
  if (x.size() < 2) return make_cubic_spline(x, y);
  const std::size_t n = x.size();
  PiecewiseCubic s(x);
  double *a = s.coefficients(0), *b = s.coefficients(1), *c = s.coefficients(2), *d = s.coefficients(3);
  Scratch work(2 * (n - 1) + n);
  double *h = work.data(), *delta = h + (n - 1), *slope = delta + (n - 1);
  steps(x, h);
  slopes(y, h, delta);
  pchip_slopes(n, h, delta, slope);
  std::copy(y.begin(), y.end() - 1, a);
  std::copy(slope, slope + n - 1, b);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    c[i] = (3.0 * delta[i] - 2.0 * slope[i] - slope[i + 1]) / h[i];
    d[i] = (slope[i] + slope[i + 1] - 2.0 * delta[i]) / (h[i] * h[i]);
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
  known.reserve(std::size_t(std::count_if(series.begin(), series.end(), [](double v) { return !std::isnan(v); })));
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
