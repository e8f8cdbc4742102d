#include <papilio/smooth/savgol.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

#include <Eigen/QR>
#include <fmt/core.h>

#include <papilio/core/parallel.hpp>

namespace papilio::smooth {
namespace {

// Hat matrix Q Q^T of the least-squares polynomial fit of order k over n equally spaced frames:
// row r maps the window's samples to the fitted value at frame r. Positions are centred and
// scaled to [-1, 1] (the hat matrix does not depend on the scale) to keep the QR well conditioned.
Eigen::MatrixXd hat_matrix(std::size_t n, std::size_t k) {
  const Eigen::Index rows = Eigen::Index(n), cols = Eigen::Index(k + 1);
  const double half = double(n / 2);
  Eigen::MatrixXd vandermonde(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const double u = half > 0 ? (double(i) - half) / half : 0.0;
    double power = 1.0;
    for (Eigen::Index p = 0; p < cols; ++p, power *= u) vandermonde(i, p) = power;
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(vandermonde);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(rows, cols);
  return q * q.transpose();
}

// out[i] = sum_j w[j] in[i + j] for the interior outputs, using the kernel's symmetry
// (w[j] = w[n-1-j]) to halve the multiplications. Written as a blocked sum of scaled shifted
// vectors so that the compiler vectorises the inner loop over i.
void convolve_interior(std::span<const double> in, std::span<double> out, std::span<const double> w) {
  const std::size_t n = w.size(), half = n / 2, n_out = in.size() - n + 1;
  constexpr std::size_t k_block = 256;
  for (std::size_t start = 0; start < n_out; start += k_block) {
    const std::size_t len = std::min(k_block, n_out - start);
    double* __restrict dst = out.data() + half + start;
    const double* __restrict src = in.data() + start;
    const double wc = w[half];
    for (std::size_t i = 0; i < len; ++i) dst[i] = wc * src[i + half];
    for (std::size_t j = 0; j < half; ++j) {
      const double wj = w[j];
      const double* __restrict a = src + j;
      const double* __restrict b = src + (n - 1 - j);
      for (std::size_t i = 0; i < len; ++i) dst[i] += wj * (a[i] + b[i]);
    }
  }
}

}  // namespace

Status SavgolOptions::validate() const {
  if (window_frames == 0 || window_frames % 2 == 0)
    return usage_error(fmt::format("--sg-window must be an odd number of frames >= 1 (got {})", window_frames));
  if (order >= window_frames)
    return usage_error(fmt::format("--sg-order {} must be less than --sg-window {}", order, window_frames));
  if (order > k_savgol_max_order)
    return usage_error(fmt::format("--sg-order {} is too high (at most {})", order, k_savgol_max_order));
  return {};
}

SavgolFilter::SavgolFilter(const SavgolOptions& options) : m_window(options.window_frames) {
  assert(options.validate());
  const Eigen::MatrixXd hat = hat_matrix(m_window, options.order);
  const std::size_t half = m_window / 2;
  m_kernel.resize(m_window);
  for (std::size_t j = 0; j < m_window; ++j) m_kernel[j] = hat(Eigen::Index(half), Eigen::Index(j));
  // Exact symmetry, so the interior loop may fold the two halves together.
  for (std::size_t j = 0; j < half; ++j)
    m_kernel[j] = m_kernel[m_window - 1 - j] = 0.5 * (m_kernel[j] + m_kernel[m_window - 1 - j]);
  m_edge.resize(half * m_window);
  for (std::size_t r = 0; r < half; ++r)
    for (std::size_t j = 0; j < m_window; ++j) m_edge[r * m_window + j] = hat(Eigen::Index(r), Eigen::Index(j));
}

void SavgolFilter::apply_edges(std::span<const double> head, std::span<const double> tail,
                               std::span<double> out) const {
  const std::size_t n = m_window, half = n / 2, size = out.size();
  for (std::size_t r = 0; r < half; ++r) {
    const double* row = m_edge.data() + r * n;
    double first = 0.0, last = 0.0;
    // By symmetry the last window's output at size-1-r uses row r on the reversed samples.
    for (std::size_t j = 0; j < n; ++j) {
      first += row[j] * head[j];
      last += row[j] * tail[n - 1 - j];
    }
    out[r] = first;
    out[size - 1 - r] = last;
  }
}

void SavgolFilter::apply(std::span<const double> in, std::span<double> out) const {
  assert(in.size() == out.size() && in.size() >= m_window);
  convolve_interior(in, out, m_kernel);
  apply_edges(in.first(m_window), in.last(m_window), out);
}

void SavgolFilter::apply_in_place(std::span<double> run, std::vector<double>& scratch) const {
  const std::size_t n = m_window, size = run.size();
  assert(size >= n);
  constexpr std::size_t k_chunk = 2048;  // outputs per step: the buffer stays in L1/L2
  scratch.resize(2 * n + k_chunk + n - 1);
  const std::span<double> head(scratch.data(), n), tail(scratch.data() + n, n);
  const std::span<double> window(scratch.data() + 2 * n, k_chunk + n - 1);
  std::copy_n(run.begin(), n, head.begin());
  std::copy_n(run.end() - std::ptrdiff_t(n), n, tail.begin());
  // window[0, len + n - 1) holds the original inputs [s, s + len + n - 1) of the outputs
  // [s + n/2, s + n/2 + len); those inputs from s + n - 1 on are still unwritten in `run`.
  const std::size_t n_out = size - n + 1;
  std::copy_n(run.begin(), n - 1, window.begin());
  for (std::size_t s = 0; s < n_out; s += k_chunk) {
    const std::size_t len = std::min(k_chunk, n_out - s);
    std::copy_n(run.begin() + std::ptrdiff_t(s + n - 1), len, window.begin() + std::ptrdiff_t(n - 1));
    convolve_interior(window.first(len + n - 1), run.subspan(s, len + n - 1), m_kernel);
    std::copy_n(window.begin() + std::ptrdiff_t(len), n - 1, window.begin());  // the next step's first inputs
  }
  apply_edges(head, tail, run);
}

double SavgolFilter::value_at(std::span<const double> run, std::size_t frame) const {
  assert(run.size() >= m_window && frame < run.size());
  const std::size_t n = m_window, half = n / 2, size = run.size();
  double acc = 0.0;
  if (frame < half) {
    for (std::size_t j = 0; j < n; ++j) acc += m_edge[frame * n + j] * run[j];
  } else if (frame >= size - half) {
    const std::size_t r = size - 1 - frame;
    for (std::size_t j = 0; j < n; ++j) acc += m_edge[r * n + j] * run[size - 1 - j];
  } else {
    for (std::size_t j = 0; j < n; ++j) acc += m_kernel[j] * run[frame - half + j];
  }
  return acc;
}

std::vector<ShortRun> smooth_series(std::span<double> series, const SavgolFilter& filter) {
  std::vector<ShortRun> short_runs;
  std::vector<double> scratch;
  std::size_t i = 0;
  while (i < series.size()) {
    if (std::isnan(series[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < series.size() && !std::isnan(series[end])) ++end;
    const std::span<double> run = series.subspan(i, end - i);
    if (run.size() < filter.window_frames()) {
      short_runs.push_back({i, run.size()});
    } else {
      filter.apply_in_place(run, scratch);
    }
    i = end;
  }
  return short_runs;
}

Status smooth_capture(Capture& capture, const SavgolOptions& options, std::vector<std::string>& notes) {
  PAPILIO_CHECK(options.validate());
  if (options.window_frames > capture.n_frames())
    return bad_data(fmt::format("the {}-frame smoothing window is longer than the capture ({} frames); "
                                "use a smaller --sg-window",
                                options.window_frames, capture.n_frames()));
  const SavgolFilter filter(options);
  // Every coordinate series on its own core; the notes come from each marker's x series, in order.
  std::vector<std::vector<ShortRun>> short_runs(capture.n_markers());
  parallel_for(3 * capture.n_markers(), 0, [&](std::size_t job) {
    const std::size_t m = job / 3;
    const int axis = int(job % 3);
    std::vector<ShortRun> runs = smooth_series(capture.series(m, axis), filter);
    if (axis == 0) short_runs[m] = std::move(runs);
  });
  for (std::size_t m = 0; m < capture.n_markers(); ++m) {
    for (const ShortRun& run : short_runs[m])
      notes.push_back(fmt::format("marker '{}': frames {}-{} ({} frames) shorter than the {}-frame window, "
                                  "left unsmoothed",
                                  capture.marker(m).name, run.first_frame, run.first_frame + run.n_frames - 1,
                                  run.n_frames, options.window_frames));
  }
  return {};
}

}  // namespace papilio::smooth
