#include <papilio/synth/faults.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <random>

#include <fmt/format.h>

namespace papilio::synth {
namespace {

using Eigen::Vector3d;

constexpr std::size_t k_clap_half_window = 12;  // a clap is the closest approach within +-12 frames
constexpr std::size_t k_min_fragment_frames = 5;
constexpr int k_attempts = 200;
constexpr std::size_t k_fault_spacing = 5;  // frames between two faults, at least

Status check_rate(double rate, const char* what) {
  if (!(std::isfinite(rate) && rate >= 0 && rate <= 0.2))
    return usage_error(fmt::format("faults: {} must be in [0, 0.2], got {}", what, rate));
  return {};
}

// Frames where the wings are closest within +-k_clap_half_window (both seen there), the whole
// window inside the capture.
std::vector<std::size_t> clap_frames(const Capture& c, const WingSet& w) {
  std::vector<double> d(c.n_frames());
  for (std::size_t f = 0; f < c.n_frames(); ++f) d[f] = (c.position(f, w.right) - c.position(f, w.left)).norm();
  std::vector<std::size_t> claps;
  for (std::size_t f = k_clap_half_window; f + k_clap_half_window < c.n_frames(); ++f) {
    if (!std::isfinite(d[f])) continue;
    bool is_min = true;
    for (std::size_t g = f > k_clap_half_window ? f - k_clap_half_window : 0;
         g < std::min(c.n_frames(), f + k_clap_half_window + 1) && is_min; ++g)
      is_min = !(std::isfinite(d[g]) && (d[g] < d[f] || (d[g] == d[f] && g < f)));
    if (is_min) claps.push_back(f);
  }
  return claps;
}

// The capture with `names` appended as markers of role other, all missing.
Capture with_markers(const Capture& c, const std::vector<std::string>& names) {
  std::vector<Marker> markers = c.markers();
  for (const std::string& n : names) markers.push_back({n, Role::other});
  Capture out(c.n_frames(), markers, c.rate_hz());
  if (c.has_quality()) out.enable_quality();
  for (std::size_t m = 0; m < c.n_markers(); ++m)
    for (std::size_t f = 0; f < c.n_frames(); ++f) {
      out.set_position(f, m, c.position(f, m), c.fill(f, m), c.error_mm(f, m));
      if (c.has_quality()) out.set_quality(f, m, c.residual(f, m), c.camera_mask(f, m));
    }
  out.metadata = c.metadata;
  out.warnings = c.warnings;
  out.events = c.events;
  out.clean = c.clean;
  return out;
}

struct Injector {
  Capture& capture;
  WingSet wings;
  std::vector<char> blocked;
  std::mt19937_64 rng;

  // No fault within k_fault_spacing frames of another (two swaps one frame apart would make that
  // frame a swap of its own).
  bool free(std::size_t first, std::size_t n) const {
    if (first + n > blocked.size()) return false;
    const std::size_t lo = first > k_fault_spacing ? first - k_fault_spacing : 0;
    const std::size_t hi = std::min(blocked.size(), first + n + k_fault_spacing);
    return std::none_of(blocked.begin() + std::ptrdiff_t(lo), blocked.begin() + std::ptrdiff_t(hi),
                        [](char b) { return b != 0; });
  }
  void block(std::size_t first, std::size_t n) { std::fill_n(blocked.begin() + std::ptrdiff_t(first), n, char(1)); }
  std::size_t uniform(std::size_t lo, std::size_t hi) { return std::uniform_int_distribution<std::size_t>(lo, hi)(rng); }
};

// Runs of a wing's samples that start right after a missing sample (the tracker found it again).
std::vector<InjectedFragment> fragment_candidates(const Capture& c, std::size_t wing) {
  std::vector<InjectedFragment> out;
  for (std::size_t f = 1; f < c.n_frames(); ++f) {
    if (c.is_missing(f, wing) || !c.is_missing(f - 1, wing)) continue;
    std::size_t e = f;
    while (e < c.n_frames() && !c.is_missing(e, wing)) ++e;
    if (e - f >= k_min_fragment_frames) out.push_back({"", c.marker(wing).name, f, e - f});
  }
  return out;
}

void inject_fragments(Injector& in, const FaultOptions& o, FaultLog& log) {
  std::vector<InjectedFragment> chosen;
  for (std::size_t i = 0; i < o.fragments; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < k_attempts && !placed; ++attempt) {
      const std::size_t wing = in.uniform(0, 1) ? in.wings.right : in.wings.left;
      std::vector<InjectedFragment> candidates = fragment_candidates(in.capture, wing);
      if (candidates.empty()) continue;
      InjectedFragment frag = candidates[in.uniform(0, candidates.size() - 1)];
      if (!in.free(frag.first_frame, frag.n_frames)) continue;
      frag.name = fmt::format("Unlabeled {}", 1000 + chosen.size());
      in.block(frag.first_frame, frag.n_frames);
      chosen.push_back(frag);
      placed = true;
    }
    if (!placed) log.notes.push_back(fmt::format("fragment {}: no free wing stretch after a gap", i + 1));
  }
  std::vector<std::string> names;
  for (const InjectedFragment& f : chosen) names.push_back(f.name);
  if (!names.empty()) in.capture = with_markers(in.capture, names);
  for (const InjectedFragment& frag : chosen) {
    const std::size_t source = *in.capture.find_name(frag.source), target = *in.capture.find_name(frag.name);
    for (std::size_t f = frag.first_frame; f < frag.first_frame + frag.n_frames; ++f) {
      in.capture.set_position(f, target, in.capture.position(f, source), FillMethod::measured);
      in.capture.clear(f, source);
    }
  }
  log.fragments = chosen;
}

void exchange(Capture& c, std::size_t f, std::size_t a, std::size_t b) {
  const Vector3d pa = c.position(f, a), pb = c.position(f, b);
  const FillMethod fa = c.fill(f, a), fb = c.fill(f, b);
  const double ea = c.error_mm(f, a), eb = c.error_mm(f, b);
  c.set_position(f, a, pb, fb, eb);
  c.set_position(f, b, pa, fa, ea);
}

void inject_swaps(Injector& in, const FaultOptions& o, FaultLog& log) {
  const std::vector<std::size_t> claps = clap_frames(in.capture, in.wings);
  for (std::size_t i = 0; i < o.swaps; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < k_attempts && !placed && !claps.empty(); ++attempt) {
      const std::size_t start = claps[in.uniform(0, claps.size() - 1)];
      const std::size_t n = in.uniform(o.min_swap_frames, o.max_swap_frames);
      if (!in.free(start, n)) continue;
      in.block(start, n);
      for (std::size_t f = start; f < start + n; ++f) exchange(in.capture, f, in.wings.right, in.wings.left);
      log.swaps.push_back({in.capture.marker(in.wings.right).name, in.capture.marker(in.wings.left).name, start, n});
      placed = true;
    }
    if (!placed) log.notes.push_back(fmt::format("swap {}: no free stretch starting at a clap", i + 1));
  }
}

Vector3d random_offset(Injector& in, const FaultOptions& o) {
  std::normal_distribution<double> normal;
  // One by one, z first: a call's argument order is unspecified (g++ evaluated these right to left).
  const double z = normal(in.rng), y = normal(in.rng), x = normal(in.rng);
  const Vector3d d(x, y, z);
  const double length = std::uniform_real_distribution<double>(o.min_spike_mm, o.max_spike_mm)(in.rng);
  return d.normalized() * length;
}

void inject_spikes_on(Injector& in, std::size_t marker, double rate, const FaultOptions& o, FaultLog& log) {
  std::bernoulli_distribution starts(rate);
  for (std::size_t f = 0; f < in.capture.n_frames(); ++f) {
    if (!starts(in.rng) || in.capture.is_missing(f, marker)) continue;
    std::size_t n = in.uniform(1, o.max_spike_frames);
    while (n > 1 && (!in.free(f, n) || in.capture.is_missing(f + n - 1, marker))) --n;
    if (!in.free(f, n)) continue;
    const Vector3d offset = random_offset(in, o);
    for (std::size_t g = f; g < f + n; ++g)
      in.capture.set_position(g, marker, in.capture.position(g, marker) + offset, in.capture.fill(g, marker),
                              in.capture.error_mm(g, marker));
    in.block(f, n);
    log.spikes.push_back({in.capture.marker(marker).name, f, n, offset});
  }
}

Status parse_item(std::string_view item, FaultOptions& o) {
  const std::size_t eq = item.find('=');
  const std::string_view key = item.substr(0, eq), value = eq == std::string_view::npos ? "" : item.substr(eq + 1);
  double number = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), number);
  if (value.empty() || ec != std::errc() || end != value.data() + value.size() || !std::isfinite(number) || number < 0)
    return usage_error(fmt::format("--faults: '{}': expected NAME=NUMBER (swaps=N, spikes=RATE, fragments=N)", item));
  if (key == "swaps" || key == "fragments") {
    if (number != std::floor(number) || number > 1000)
      return usage_error(fmt::format("--faults: '{}': {} must be a whole number up to 1000", item, key));
    (key == "swaps" ? o.swaps : o.fragments) = std::size_t(number);
  } else if (key == "spikes") {
    o.wing_spike_rate = number;
    o.thorax_spike_rate = 0.3 * number;
  } else {
    return usage_error(fmt::format("--faults: unknown fault '{}' (known: swaps, spikes, fragments)", key));
  }
  return {};
}

}  // namespace

Status FaultOptions::validate() const {
  PAPILIO_CHECK(check_rate(wing_spike_rate, "the wing spike rate"));
  PAPILIO_CHECK(check_rate(thorax_spike_rate, "the thorax spike rate"));
  if (min_swap_frames == 0 || min_swap_frames > max_swap_frames)
    return usage_error("faults: swap lengths must satisfy 1 <= min <= max");
  if (!(min_spike_mm > 0 && min_spike_mm <= max_spike_mm && std::isfinite(max_spike_mm)))
    return usage_error("faults: spike offsets must satisfy 0 < min <= max");
  if (max_spike_frames == 0) return usage_error("faults: spikes last at least one frame");
  return {};
}

Expected<FaultOptions> parse_fault_spec(std::string_view spec, FaultOptions base) {
  if (spec.empty()) return usage_error("--faults: empty (expected e.g. swaps=2,spikes=0.01,fragments=1)");
  for (std::size_t at = 0; at <= spec.size();) {
    const std::size_t comma = std::min(spec.find(',', at), spec.size());
    PAPILIO_CHECK(parse_item(spec.substr(at, comma - at), base));
    at = comma + 1;
  }
  PAPILIO_CHECK(base.validate());
  return base;
}

Expected<FaultLog> inject_faults(Capture& capture, const FaultOptions& options) {
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const WingSet wings, require_wing_set(capture));
  Injector in{capture, wings, std::vector<char>(capture.n_frames(), 0), std::mt19937_64(options.seed)};
  FaultLog log;
  log.seed = options.seed;
  inject_fragments(in, options, log);
  inject_swaps(in, options, log);
  inject_spikes_on(in, wings.thorax, options.thorax_spike_rate, options, log);
  inject_spikes_on(in, wings.right, options.wing_spike_rate, options, log);
  inject_spikes_on(in, wings.left, options.wing_spike_rate, options, log);
  capture.metadata["faults.seed"] = std::to_string(options.seed);
  capture.metadata["faults.swaps"] = std::to_string(log.swaps.size());
  capture.metadata["faults.spikes"] = std::to_string(log.spikes.size());
  capture.metadata["faults.fragments"] = std::to_string(log.fragments.size());
  return log;
}

nlohmann::json to_json(const FaultLog& log) {
  nlohmann::json swaps = nlohmann::json::array(), spikes = nlohmann::json::array(), fragments = nlohmann::json::array();
  for (const InjectedSwap& s : log.swaps)
    swaps.push_back({{"markers", {s.first_marker, s.second_marker}}, {"first_frame", s.first_frame}, {"n_frames", s.n_frames}});
  for (const InjectedSpike& s : log.spikes)
    spikes.push_back({{"marker", s.marker}, {"first_frame", s.first_frame}, {"n_frames", s.n_frames},
                      {"offset_mm", {s.offset_mm.x(), s.offset_mm.y(), s.offset_mm.z()}}});
  for (const InjectedFragment& f : log.fragments)
    fragments.push_back({{"name", f.name}, {"source", f.source}, {"first_frame", f.first_frame}, {"n_frames", f.n_frames}});
  return {{"seed", log.seed}, {"swaps", swaps}, {"spikes", spikes}, {"fragments", fragments}, {"notes", log.notes}};
}

}  // namespace papilio::synth
