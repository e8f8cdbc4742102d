#include "synth/dropouts.hpp"

#include <algorithm>
#include <cmath>

namespace papilio::synth::detail {
namespace {

constexpr double k_jitter_cycles = 0.04;  // window centre jitter per beat (std. deviation)
constexpr double k_width_min = 0.6;       // per-beat window width factor range
constexpr double k_width_max = 1.4;
constexpr double k_scale_max = 4.0;       // windows wider than a whole beat

}  // namespace

DropoutPlan::DropoutPlan(std::vector<DropoutChannel> channels, std::size_t n_frames, double rate_hz,
                         std::mt19937_64& rng)
    : m_channels(std::move(channels)), m_draws(m_channels.size()), m_n_frames(n_frames) {
  std::normal_distribution<double> jitter(0.0, k_jitter_cycles);
  std::uniform_real_distribution<double> width(k_width_min, k_width_max);
  const double duration_s = double(n_frames) / rate_hz;
  for (std::size_t c = 0; c < m_channels.size(); ++c) {
    const DropoutChannel& ch = m_channels[c];
    ChannelDraws& d = m_draws[c];
    if (ch.phase_cycles && !ch.phase_cycles->empty()) {
      const auto [lo, hi] = std::minmax_element(ch.phase_cycles->begin(), ch.phase_cycles->end());
      d.first_beat = long(std::floor(*lo)) - 2;
      const long last_beat = long(std::ceil(*hi)) + 2;
      for (long k = d.first_beat; k <= last_beat; ++k) d.windows.push_back({jitter(rng), width(rng)});
    }
    std::poisson_distribution<int> count(ch.gap_rate_hz * duration_s);
    std::uniform_int_distribution<std::size_t> start(0, n_frames - 1);
    std::uniform_int_distribution<int> length(ch.gap_min_frames, ch.gap_max_frames);
    const int n_gaps = ch.gap_rate_hz > 0 ? count(rng) : 0;
    for (int g = 0; g < n_gaps; ++g) {
      const std::size_t first = start(rng);
      d.gaps.push_back({first, length(rng)});
    }
  }
}

void DropoutPlan::mark_windows(std::size_t c, double scale, std::vector<std::uint8_t>& out) const {
  const DropoutChannel& ch = m_channels[c];
  const ChannelDraws& d = m_draws[c];
  if (!ch.phase_cycles || d.windows.empty()) return;
  for (std::size_t i = 0; i < m_n_frames; ++i) {
    const double p = (*ch.phase_cycles)[i] - ch.center_cycles;
    const long nearest = long(std::lround(p));
    for (long k = nearest - 2; k <= nearest + 2; ++k) {
      const long index = k - d.first_beat;
      if (index < 0 || index >= long(d.windows.size())) continue;
      const Window& w = d.windows[std::size_t(index)];
      if (std::abs(p - (double(k) + w.center_cycles)) <= 0.5 * scale * ch.width_cycles * w.width_factor) out[i] = 1;
    }
  }
}

void DropoutPlan::mark_gaps(std::size_t c, double scale, std::vector<std::uint8_t>& out) const {
  const double gap_scale = std::min(scale, 1.0);
  for (const Gap& g : m_draws[c].gaps) {
    const auto length = std::size_t(std::lround(gap_scale * g.length_frames));
    for (std::size_t i = g.first; i < std::min(m_n_frames, g.first + length); ++i) out[i] = 1;
  }
}

std::vector<std::vector<std::uint8_t>> DropoutPlan::mask(double scale, bool keep_ends) const {
  std::vector<std::vector<std::uint8_t>> out(m_channels.size(), std::vector<std::uint8_t>(m_n_frames, 0));
  for (std::size_t c = 0; c < m_channels.size(); ++c) {
    mark_windows(c, scale, out[c]);
    mark_gaps(c, scale, out[c]);
    if (keep_ends && m_n_frames > 0) out[c].front() = out[c].back() = 0;
  }
  return out;
}

double DropoutPlan::any_missing_fraction(const std::vector<std::vector<std::uint8_t>>& mask) {
  if (mask.empty() || mask.front().empty()) return 0.0;
  std::size_t n_any = 0;
  for (std::size_t i = 0; i < mask.front().size(); ++i) {
    bool any = false;
    for (const auto& channel : mask) any = any || channel[i] != 0;
    n_any += any ? 1 : 0;
  }
  return double(n_any) / double(mask.front().size());
}

double DropoutPlan::calibrate(double target_fraction, bool keep_ends) const {
  if (target_fraction <= 0) return 0.0;
  double lo = 0.0, hi = k_scale_max;
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (any_missing_fraction(mask(mid, keep_ends)) >= target_fraction ? hi : lo) = mid;
  }
  const double below = any_missing_fraction(mask(lo, keep_ends));
  const double above = any_missing_fraction(mask(hi, keep_ends));
  return target_fraction - below < above - target_fraction ? lo : hi;
}

}  // namespace papilio::synth::detail
