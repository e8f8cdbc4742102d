#include <papilio/tune/protocol.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <utility>

#include <papilio/core/name_table.hpp>

namespace papilio::tune {
namespace {

constexpr std::array<std::pair<Protocol, std::string_view>, 5> k_protocol_names{{
    {Protocol::random30, "random30"},
    {Protocol::random60, "random60"},
    {Protocol::phase, "phase"},
    {Protocol::both_wings, "both-wings"},
    {Protocol::both_wings_long, "both-wings-long"},
}};

struct RandomLayout {
  double fraction = 0.3;
  std::size_t min_frames = 10;
  std::size_t max_frames = 60;
};

RandomLayout layout_of(Protocol protocol) {
  switch (protocol) {
    case Protocol::random60: return {0.6, 10, 60};
    case Protocol::both_wings: return {0.3, 10, 30};
    case Protocol::both_wings_long: return {0.3, 10, 60};
    default: return {0.3, 10, 60};
  }
}

// True when [first, first + length) fits inside the margins and neither overlaps nor touches a
// removed frame.
bool is_free(const std::vector<bool>& removed, std::size_t first, std::size_t length, std::size_t margin) {
  const std::size_t n = removed.size();
  if (first < margin || first + length + margin > n) return false;
  const std::size_t lo = first > 0 ? first - 1 : 0;
  const std::size_t hi = std::min(n, first + length + 1);
  for (std::size_t f = lo; f < hi; ++f)
    if (removed[f]) return false;
  return true;
}

// Places one gap of `length` frames uniformly among the free positions; false when none is free.
bool place_gap(std::vector<bool>& removed, std::size_t length, std::size_t margin, std::mt19937_64& rng) {
  std::vector<std::size_t> starts;
  for (std::size_t s = margin; s + length + margin <= removed.size(); ++s)
    if (is_free(removed, s, length, margin)) starts.push_back(s);
  if (starts.empty()) return false;
  std::uniform_int_distribution<std::size_t> pick(0, starts.size() - 1);
  const std::size_t first = starts[pick(rng)];
  std::fill(removed.begin() + std::ptrdiff_t(first), removed.begin() + std::ptrdiff_t(first + length), true);
  return true;
}

std::vector<bool> random_gaps(std::size_t n_frames, const RandomLayout& layout, std::size_t margin,
                              std::mt19937_64& rng) {
  std::vector<bool> removed(n_frames, false);
  const auto target = std::size_t(std::lround(layout.fraction * double(n_frames)));
  std::uniform_int_distribution<std::size_t> draw(layout.min_frames, layout.max_frames);
  std::size_t count = 0;
  while (count < target) {
    std::size_t length = std::min(draw(rng), std::max(layout.min_frames, target - count));
    while (length >= layout.min_frames && !place_gap(removed, length, margin, rng)) --length;
    if (length < layout.min_frames) break;  // no room left for another gap
    count += length;
  }
  return removed;
}

std::vector<bool> phase_gaps(const std::vector<double>& elevation_sum_rad, std::size_t margin) {
  const std::size_t n = elevation_sum_rad.size();
  std::vector<std::size_t> order;
  for (std::size_t f = margin; f + margin < n; ++f)
    if (std::isfinite(elevation_sum_rad[f])) order.push_back(f);
  // Largest elevation sum first; ties by frame index so the layout is fully determined.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return elevation_sum_rad[a] > elevation_sum_rad[b];
  });
  const auto target = std::min(order.size(), std::size_t(std::lround(0.3 * double(n))));
  std::vector<bool> removed(n, false);
  for (std::size_t i = 0; i < target; ++i) removed[order[i]] = true;
  return removed;
}

double elevation_rad(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d d = to - from;
  return std::atan2(d.z(), std::hypot(d.x(), d.y()));
}

}  // namespace

std::string_view to_string(Protocol protocol) { return name_of(k_protocol_names, protocol); }

std::optional<Protocol> protocol_from_string(std::string_view name) { return key_of(k_protocol_names, name); }

std::string_view protocol_names() {
  static const std::string names = joined_names(k_protocol_names);
  return names;
}

Status GapOptions::validate() const {
  if (margin_frames > 1000) return usage_error("gap margin of " + std::to_string(margin_frames) + " frames is too large");
  return {};
}

std::size_t GapMask::removed_left() const { return std::size_t(std::count(left.begin(), left.end(), true)); }
std::size_t GapMask::removed_right() const { return std::size_t(std::count(right.begin(), right.end(), true)); }

Expected<GapMask> make_gaps(std::size_t n_frames, const std::vector<double>& elevation_sum_rad,
                            const GapOptions& options) {
  PAPILIO_CHECK(options.validate());
  const RandomLayout layout = layout_of(options.protocol);
  if (n_frames < 2 * options.margin_frames + layout.min_frames)
    return bad_data("flight of " + std::to_string(n_frames) + " frames is too short for protocol " +
                    std::string(to_string(options.protocol)));
  GapMask mask{std::vector<bool>(n_frames, false), std::vector<bool>(n_frames, false)};
  std::mt19937_64 rng(options.seed);
  if (options.protocol == Protocol::phase) {
    if (elevation_sum_rad.size() != n_frames) return bad_data("phase protocol: wing elevations missing");
    mask.left = phase_gaps(elevation_sum_rad, options.margin_frames);
  } else {
    mask.left = random_gaps(n_frames, layout, options.margin_frames, rng);
    if (options.protocol == Protocol::both_wings || options.protocol == Protocol::both_wings_long) mask.right = mask.left;
  }
  return mask;
}

std::vector<double> wing_elevation_sum_rad(const Capture& capture, const WingSet& wings) {
  std::vector<double> sum(capture.n_frames(), k_nan);
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    const Eigen::Vector3d t = capture.position(f, wings.thorax);
    sum[f] = elevation_rad(t, capture.position(f, wings.right)) + elevation_rad(t, capture.position(f, wings.left));
  }
  return sum;
}

Capture apply_gaps(const Capture& truth, const WingSet& wings, const GapMask& mask) {
  Capture observed = truth;
  for (std::size_t f = 0; f < truth.n_frames(); ++f) {
    if (mask.left[f]) observed.clear(f, wings.left);
    if (mask.right[f]) observed.clear(f, wings.right);
  }
  return observed;
}

}  // namespace papilio::tune
