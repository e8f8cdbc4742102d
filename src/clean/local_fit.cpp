#include "clean/local_fit.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "clean/body_frame.hpp"

namespace papilio::clean::detail {
namespace {

using Eigen::Vector3d;

// Least-squares weights predicting the centre from the neighbours a mask selects: a quadratic
// through all of them when both sides have two or more, else a line through the nearest three.
struct Kernel {
  std::array<double, 2 * k_half> w{};
  double gain = 0.0;  // sqrt(1 + sum w^2): noise of the residual over the noise of one sample
  bool valid = false;
  bool one_sided = false;
};

constexpr int neighbour_offset(int bit) { return bit < k_half ? bit - k_half : bit - k_half + 1; }
constexpr unsigned k_next_bit = 1u << k_half, k_previous_bit = 1u << (k_half - 1);
constexpr double k_pair_prefilter = 0.5;  // x floor: below it neither sample can be half a pair

// Weights of a degree-`degree` least-squares fit through the offsets `bits`, evaluated at 0.
Kernel fit_kernel(const std::vector<int>& bits, int degree) {
  Kernel k;
  Eigen::MatrixXd a(Eigen::Index(bits.size()), degree + 1);
  for (std::size_t i = 0; i < bits.size(); ++i)
    for (int p = 0; p <= degree; ++p) a(Eigen::Index(i), p) = std::pow(double(neighbour_offset(bits[i])), p);
  const Eigen::MatrixXd pinv = (a.transpose() * a).ldlt().solve(a.transpose());
  double sum2 = 0.0;
  for (std::size_t i = 0; i < bits.size(); ++i) {
    k.w[std::size_t(bits[i])] = pinv(0, Eigen::Index(i));
    sum2 += k.w[std::size_t(bits[i])] * k.w[std::size_t(bits[i])];
  }
  k.gain = std::sqrt(1.0 + sum2);
  k.valid = true;
  return k;
}

Kernel make_kernel(unsigned mask) {
  std::vector<int> bits;
  int n_left = 0;
  for (int b = 0; b < 2 * k_half; ++b)
    if (mask & (1u << b)) {
      bits.push_back(b);
      n_left += b < k_half;
    }
  const int n_right = int(bits.size()) - n_left;
  if (n_left >= 2 && n_right >= 2) return fit_kernel(bits, 2);
  std::sort(bits.begin(), bits.end(), [](int a, int b) { return std::abs(neighbour_offset(a)) < std::abs(neighbour_offset(b)); });
  if (bits.size() > 3) bits.resize(3);
  if (bits.size() < 2) return {};
  Kernel k = fit_kernel(bits, 1);
  k.one_sided = true;
  return k;
}

const std::vector<Kernel>& kernels() {
  static const std::vector<Kernel> table = [] {
    std::vector<Kernel> t(1u << (2 * k_half));
    for (unsigned m = 0; m < t.size(); ++m) t[m] = make_kernel(m);
    return t;
  }();
  return table;
}

Vector3d predict(const Track& t, std::size_t f, const Kernel& k) {
  Vector3d prediction = Vector3d::Zero();
  for (int b = 0; b < 2 * k_half; ++b)
    if (k.w[std::size_t(b)] != 0.0) prediction += k.w[std::size_t(b)] * t.x(std::size_t(std::ptrdiff_t(f) + neighbour_offset(b)));
  return prediction;
}

// The usable neighbours of frame f as kept in an 11-frame window (bit i = frame f - k_half + i):
// the mask without the centre bit.
constexpr unsigned mask_of_window(unsigned window) {
  return (window & ((1u << k_half) - 1)) | ((window >> (k_half + 1)) << k_half);
}

unsigned window_at(const Track& t, std::size_t f) {
  unsigned w = 0;
  for (int i = 0; i <= 2 * k_half; ++i)
    if (t.usable(std::ptrdiff_t(f) - k_half + i)) w |= 1u << i;
  return w;
}

void residual_at(Track& t, std::size_t f, unsigned mask) {
  t.residual_mm[f] = float(k_nan);
  if (!t.seen[f]) return;
  const Kernel& k = kernels()[mask];
  if (!k.valid) return;
  t.residual_mm[f] = float((t.x(f) - predict(t, f, k)).norm());
  t.gain[f] = float(k.gain);
  t.one_sided[f] = k.one_sided;
}

void pair_at(Track& t, std::size_t f, double prefilter_mm) {
  t.pair_mm[f] = float(k_nan);
  if (f + 1 >= t.n_frames() || !t.usable(std::ptrdiff_t(f)) || !t.usable(std::ptrdiff_t(f + 1))) return;
  if (!(std::max(t.residual_mm[f], t.residual_mm[f + 1]) > prefilter_mm)) return;
  const Kernel& a = kernels()[mask_of_window(window_at(t, f)) & ~k_next_bit];
  const Kernel& b = kernels()[mask_of_window(window_at(t, f + 1)) & ~k_previous_bit];
  if (!a.valid || !b.valid) return;
  const double ra = (t.x(f) - predict(t, f, a)).norm(), rb = (t.x(f + 1) - predict(t, f + 1, b)).norm();
  const bool a_smaller = ra / a.gain < rb / b.gain;
  t.pair_mm[f] = float(a_smaller ? ra : rb);
  t.pair_gain[f] = float(a_smaller ? a.gain : b.gain);
  t.pair_one_sided[f] = a.one_sided || b.one_sided;
}

void block_scale_at(Track& t, std::size_t b, std::vector<double>& values) {
  values.clear();
  for (std::size_t f = b * k_scale_block; f < std::min(t.n_frames(), (b + 1) * k_scale_block); ++f)
    if (!t.flagged[f] && std::isfinite(t.residual_mm[f])) values.push_back(double(t.residual_mm[f]) / t.gain[f]);
  t.block_scale[b] = median(values);
}

void local_scale_at(Track& t, std::size_t b) {
  double near[3];
  std::size_t n = 0;
  for (std::size_t i = b > 0 ? b - 1 : 0; i <= std::min(t.block_scale.size() - 1, b + 1); ++i)
    if (std::isfinite(t.block_scale[i])) near[n++] = t.block_scale[i];
  std::sort(near, near + n);
  t.block_local_scale[b] = n == 0 ? 0.0 : n == 2 ? 0.5 * (near[0] + near[1]) : near[n / 2];
}

double over(double r, double gain, bool one_sided, double scale, const Thresholds& th) {
  const double floor = th.floor_mm * (one_sided ? th.one_sided_floor : 1.0);
  if (!(std::isfinite(r) && r > floor && r / gain > th.scales * scale)) return 0.0;
  return r / gain / std::max(scale, 1e-9);
}

// Excess of frames [first, last): each sample's own test, then each pair's for both its samples.
void excess_over(Track& t, std::size_t first, std::size_t last, const Thresholds& th) {
  for (std::size_t f = first; f < last; ++f)
    t.excess[f] = float(over(t.residual_mm[f], t.gain[f], t.one_sided[f], local_scale(t, f), th));
  for (std::size_t f = first > 0 ? first - 1 : 0; f < last; ++f) {
    if (!std::isfinite(t.pair_mm[f])) continue;
    const auto z = float(over(t.pair_mm[f], t.pair_gain[f], t.pair_one_sided[f], local_scale(t, f), th));
    if (z <= 0) continue;
    if (f >= first) t.excess[f] = std::max(t.excess[f], z);
    if (f + 1 < last) t.excess[f + 1] = std::max(t.excess[f + 1], z);
  }
}

}  // namespace

Track load_track(const Capture& capture, std::size_t marker) {
  const std::size_t n = capture.n_frames();
  Track t;
  t.size = n;
  for (int axis = 0; axis < 3; ++axis) t.series[std::size_t(axis)] = capture.series(marker, axis).data();
  t.seen.resize(n);
  for (std::size_t f = 0; f < n; ++f) t.seen[f] = !capture.is_missing(f, marker);
  t.flagged.assign(n, 0);
  t.residual_mm.assign(n, float(k_nan));
  t.gain.assign(n, 1.0f);
  t.one_sided.assign(n, 0);
  t.pair_mm.assign(n, float(k_nan));
  t.pair_gain.assign(n, 1.0f);
  t.pair_one_sided.assign(n, 0);
  t.block_scale.assign((n + k_scale_block - 1) / k_scale_block, k_nan);
  t.block_local_scale.assign(t.block_scale.size(), 0.0);
  t.excess.assign(n, 0.0f);
  return t;
}

void update(Track& t, std::size_t first, std::size_t last, const Thresholds& th) {
  const std::size_t n = t.n_frames();
  last = std::min(last, n);
  if (first >= last) return;
  unsigned window = window_at(t, first);
  for (std::size_t f = first; f < last; ++f) {
    residual_at(t, f, mask_of_window(window));
    window = (window >> 1) | (t.usable(std::ptrdiff_t(f) + k_half + 1) ? 1u << (2 * k_half) : 0u);
  }
  const std::size_t pair_first = first > 0 ? first - 1 : 0;
  for (std::size_t f = pair_first; f < last; ++f) pair_at(t, f, k_pair_prefilter * th.floor_mm);
  const std::size_t b0 = pair_first / k_scale_block, b1 = (last - 1) / k_scale_block;
  std::vector<double> values;
  for (std::size_t b = b0; b <= b1; ++b) block_scale_at(t, b, values);
  // Local scales reach one block further each way, and a pair marks the frame after it.
  const std::size_t l0 = b0 > 0 ? b0 - 1 : 0, l1 = std::min(t.block_scale.size() - 1, b1 + 1);
  for (std::size_t b = l0; b <= l1; ++b) local_scale_at(t, b);
  excess_over(t, l0 * k_scale_block, std::min(n, (l1 + 1) * k_scale_block), th);
}

}  // namespace papilio::clean::detail
