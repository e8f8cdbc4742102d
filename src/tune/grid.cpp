#include <papilio/tune/grid.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <optional>

#include <fmt/core.h>

#include <papilio/fill/registry.hpp>
#include <papilio/smooth/savgol.hpp>
#include <papilio/core/parallel.hpp>
#include <papilio/tune/smoother_bank.hpp>

namespace papilio::tune {
namespace {

using Series3 = std::array<std::vector<double>, 3>;  // x, y, z series of one wing

// Fill error (filled - truth) of one wing, dense over frames; empty when the wing had no gap.
struct CaseFill {
  Series3 left, right;
};

struct Interval {
  std::size_t first = 0, end = 0;  // [first, end)
};

struct FlightWork {
  const TruthFlight* flight = nullptr;
  WingSet wings;
  std::vector<GapMask> masks;               // per seed
  std::vector<std::vector<CaseFill>> fills;  // [seed][m - 1]
  std::string method;                        // fill method (GridOptions::method)
};

// SG(truth) - truth of one wing for one operator, its per-frame norm and their sum.
struct BaseError {
  Series3 b;
  std::vector<double> norm;
  double sum = 0.0;
};

std::vector<std::size_t> masked_frames(const std::vector<bool>& mask) {
  std::vector<std::size_t> frames;
  for (std::size_t f = 0; f < mask.size(); ++f)
    if (mask[f]) frames.push_back(f);
  return frames;
}

Series3 wing_series(const Capture& c, std::size_t marker) {
  Series3 s;
  for (int a = 0; a < 3; ++a) s[std::size_t(a)].assign(c.series(marker, a).begin(), c.series(marker, a).end());
  return s;
}

BaseError base_error(const Capture& truth, std::size_t marker, const SmootherOperator& op) {
  const std::size_t n = truth.n_frames();
  BaseError e{wing_series(truth, marker), std::vector<double>(n, 0.0), 0.0};
  std::vector<double> out(n);
  for (int a = 0; a < 3; ++a) {
    auto& b = e.b[std::size_t(a)];
    op.filter.apply(b, out);
    for (std::size_t f = 0; f < n; ++f) b[f] = out[f] - b[f];
  }
  for (std::size_t f = 0; f < n; ++f) {
    e.norm[f] = std::sqrt(e.b[0][f] * e.b[0][f] + e.b[1][f] * e.b[1][f] + e.b[2][f] * e.b[2][f]);
    e.sum += e.norm[f];
  }
  return e;
}

// Frames whose smoothed value a fill error at `frames` can change, for window n: the interior
// rows within n/2 of a gap, plus the head / tail rows when a gap lies in the first / last window.
std::vector<Interval> reached_frames(const std::vector<std::size_t>& frames, std::size_t n_frames, std::size_t n) {
  std::vector<Interval> out;
  const std::size_t h = n / 2;
  if (frames.empty()) return out;
  if (frames.front() < n) out.push_back({0, h});
  for (std::size_t j : frames) {
    const std::size_t lo = std::max(h, j >= h ? j - h : 0), end = std::min(n_frames - h, j + h + 1);
    if (lo >= end) continue;
    if (!out.empty() && lo <= out.back().end) out.back().end = std::max(out.back().end, end);
    else out.push_back({lo, end});
  }
  if (frames.back() + n >= n_frames) {
    if (!out.empty() && out.back().end >= n_frames - h) out.back().end = n_frames;
    else out.push_back({n_frames - h, n_frames});
  }
  return out;
}

// The hot loops are built for AVX2 too where the CPU has them (ifunc dispatch at load time);
// the default clone is plain x86-64.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define PAPILIO_HOT __attribute__((target_clones("avx2", "default")))
#else
#define PAPILIO_HOT
#endif

// acc += interior rows of W * delta, scattering from each gap frame.
PAPILIO_HOT void scatter_interior(const std::vector<double>& kernel, const std::vector<std::size_t>& frames,
                      const Series3& delta, Series3& acc) {
  const std::size_t n = kernel.size(), h = n / 2, n_frames = acc[0].size();
  for (std::size_t j : frames) {
    const std::size_t lo = std::max(h, j >= h ? j - h : 0), hi = std::min(n_frames - h, j + h + 1);
    if (lo >= hi) continue;
    const double* k = kernel.data() + (lo + h - j);
    for (std::size_t a = 0; a < 3; ++a) {
      const double d = delta[a][j];
      double* __restrict out = acc[a].data() + lo;
      for (std::size_t i = 0; i < hi - lo; ++i) out[i] += k[i] * d;
    }
  }
}

// Gap frames inside the first / last window of n frames (the only ones the edge rows see).
struct EdgeFrames {
  std::vector<std::size_t> head, tail;
};

EdgeFrames edge_frames(const std::vector<std::size_t>& frames, std::size_t n_frames, std::size_t n) {
  EdgeFrames e;
  for (std::size_t j : frames) {
    if (j < n) e.head.push_back(j);
    if (j + n >= n_frames) e.tail.push_back(j);
  }
  return e;
}

// acc's head and tail rows = W * delta there (overwritten).
PAPILIO_HOT void set_edges(const SmootherOperator& op, const EdgeFrames& edges, const Series3& delta, Series3& acc) {
  const std::size_t n = op.kernel.size(), h = n / 2, n_frames = acc[0].size();
  for (std::size_t a = 0; a < 3; ++a) {
    double* __restrict head = acc[a].data();
    double* __restrict tail = acc[a].data() + (n_frames - h);  // tail[h - 1 - r] is output N - 1 - r
    std::fill(head, head + h, 0.0);
    std::fill(tail, tail + h, 0.0);
    for (std::size_t j : edges.head) {
      const double d = delta[a][j];
      const double* w = op.head.data() + j * h;
      for (std::size_t r = 0; r < h; ++r) head[r] += w[r] * d;
    }
    for (std::size_t j : edges.tail) {
      const double d = delta[a][j];
      const double* w = op.tail.data() + (j + n - n_frames) * h;
      for (std::size_t r = 0; r < h; ++r) tail[h - 1 - r] += w[r] * d;
    }
  }
}

// Change of the wing's eps sum over the reached frames, and its error sum over gap frames.
PAPILIO_HOT std::pair<double, double> wing_pass(const BaseError& base, const Series3& acc, const std::vector<Interval>& reached,
                                    const std::vector<bool>& mask) {
  double eps_change = 0.0, gap_sum = 0.0;
  for (const Interval& iv : reached) {
    for (std::size_t i = iv.first; i < iv.end; ++i) {
      const double x = base.b[0][i] + acc[0][i], y = base.b[1][i] + acc[1][i], z = base.b[2][i] + acc[2][i];
      const double e = std::sqrt(x * x + y * y + z * z);
      eps_change += e - base.norm[i];
      if (mask[i]) gap_sum += e;
    }
  }
  return {eps_change, gap_sum};
}

void zero(Series3& acc, const std::vector<Interval>& reached) {
  for (auto& s : acc)
    for (const Interval& iv : reached) std::fill(s.begin() + std::ptrdiff_t(iv.first), s.begin() + std::ptrdiff_t(iv.end), 0.0);
}

Expected<FlightWork> prepare_flight(const TruthFlight& flight, const GridOptions& options) {
  FlightWork work{&flight, {}, {}, {}, options.method};
  const Capture& c = flight.truth;
  auto wings = require_wing_set(c);
  if (!wings) return bad_data(flight.name + ": " + wings.error().message);
  work.wings = *wings;
  for (std::size_t m : {work.wings.thorax, work.wings.right, work.wings.left})
    if (c.missing_count(m) > 0)
      return bad_data(fmt::format("{}: marker '{}' has {} missing frames; tuning needs complete flights",
                                  flight.name, c.marker(m).name, c.missing_count(m)));
  if (c.n_frames() < options.space.max_window_frames)
    return bad_data(fmt::format("{}: {} frames is shorter than the largest window ({} frames)", flight.name,
                                c.n_frames(), options.space.max_window_frames));
  for (std::uint64_t seed : options.seeds) {
    auto mask = case_gaps(c, work.wings, options.protocol, seed);
    if (!mask) return bad_data(flight.name + ": " + mask.error().message);
    work.masks.push_back(std::move(*mask));
  }
  return work;
}

Series3 delta_of(const Capture& filled, const Capture& truth, std::size_t marker, const std::vector<bool>& mask) {
  Series3 d;
  if (std::find(mask.begin(), mask.end(), true) == mask.end()) return d;
  for (int a = 0; a < 3; ++a) {
    auto& s = d[std::size_t(a)];
    s.assign(truth.n_frames(), 0.0);
    for (std::size_t f = 0; f < s.size(); ++f)
      if (mask[f]) s[f] = filled.series(marker, a)[f] - truth.series(marker, a)[f];
  }
  return d;
}

Status fill_case(FlightWork& work, std::size_t seed, std::size_t step_m) {
  const Capture& truth = work.flight->truth;
  Capture observed = apply_gaps(truth, work.wings, work.masks[seed]);
  auto filled = fill::run_fill(observed, fill::FillOptions{.method = work.method, .step_m = step_m});
  if (!filled) return bad_data(fmt::format("{}: m = {}: {}", work.flight->name, step_m, filled.error().message));
  CaseFill& out = work.fills[seed][step_m - 1];
  out.left = delta_of(observed, truth, work.wings.left, work.masks[seed].left);
  out.right = delta_of(observed, truth, work.wings.right, work.masks[seed].right);
  return {};
}

}  // namespace

Status GridOptions::validate() const {
  PAPILIO_CHECK(space.validate());
  if (seeds.empty()) return usage_error("at least one seed is needed");
  if (!fill::find_fill_method(method))
    return usage_error(fmt::format("--method '{}' is not a fill method (known: {})", method, fill::fill_method_names()));
  if (space.max_order > smooth::k_savgol_max_order)
    return usage_error(fmt::format("search space: order up to {} exceeds the filter's {}", space.max_order,
                                   smooth::k_savgol_max_order));
  return {};
}

Expected<GapMask> case_gaps(const Capture& truth, const WingSet& wings, Protocol protocol, std::uint64_t seed) {
  const std::vector<double> elevation =
      protocol == Protocol::phase ? wing_elevation_sum_rad(truth, wings) : std::vector<double>{};
  return make_gaps(truth.n_frames(), elevation, GapOptions{protocol, seed});
}

ScoreTable::ScoreTable(SearchSpace space, std::size_t n_flights, std::size_t n_seeds)
    : m_space(space), m_configs(space.configs()), m_index(space), m_n_flights(n_flights), m_n_seeds(n_seeds),
      m_scores(n_flights * n_seeds * m_configs.size()) {}

FlightScore& ScoreTable::at(std::size_t flight, std::size_t seed, std::size_t config) {
  return m_scores[(flight * m_n_seeds + seed) * m_configs.size() + config];
}

const FlightScore& ScoreTable::at(std::size_t flight, std::size_t seed, std::size_t config) const {
  return m_scores[(flight * m_n_seeds + seed) * m_configs.size() + config];
}

FlightScore ScoreTable::pooled(std::size_t config, const std::vector<std::size_t>& flights) const {
  FlightScore sum;
  for (std::size_t f : flights)
    for (std::size_t s = 0; s < m_n_seeds; ++s) sum += at(f, s, config);
  return sum;
}

namespace {

// One wing's view of a case: gap frames, their fill error and the working accumulator.
struct WingCase {
  const std::vector<std::size_t>* frames = nullptr;
  EdgeFrames edges;
  const Series3* delta = nullptr;
  const BaseError* base = nullptr;
  Series3 acc;
};

// Scores every (m, k) of window n on one flight and seed into the table.
void score_window_seed(const FlightWork& work, std::size_t flight, std::size_t seed, const std::vector<SmootherOperator>& ops,
                       const std::vector<BaseError>& base_l, const std::vector<BaseError>& base_r, ScoreTable& table) {
  const std::size_t n_frames = work.flight->truth.n_frames(), n = ops.front().options.window_frames;
  const GapMask& mask = work.masks[seed];
  const auto frames_l = masked_frames(mask.left), frames_r = masked_frames(mask.right);
  std::vector<bool> any(n_frames);
  for (std::size_t f = 0; f < n_frames; ++f) any[f] = mask.left[f] || mask.right[f];
  const std::vector<Interval> reached = reached_frames(masked_frames(any), n_frames, n);
  std::array<WingCase, 2> wings{WingCase{&frames_l, edge_frames(frames_l, n_frames, n), nullptr, nullptr, {}},
                                WingCase{&frames_r, edge_frames(frames_r, n_frames, n), nullptr, nullptr, {}}};
  for (auto& w : wings) w.acc.fill(std::vector<double>(n_frames, 0.0));
  for (std::size_t m = 1; m <= table.space().max_step_m; ++m) {
    const CaseFill& fill = work.fills[seed][m - 1];
    wings[0].delta = &fill.left, wings[1].delta = &fill.right;
    for (std::size_t k = 0; k < ops.size(); ++k) {
      wings[0].base = &base_l[k], wings[1].base = &base_r[k];
      FlightScore score{0.0, frames_l.size(), base_l[k].sum + base_r[k].sum, n_frames};
      for (std::size_t w = 0; w < 2; ++w) {
        WingCase& wc = wings[w];
        if (wc.frames->empty()) continue;
        if (k == 0 || ops[k].kernel_group != ops[k - 1].kernel_group) {
          zero(wc.acc, reached);
          scatter_interior(ops[k].kernel, *wc.frames, *wc.delta, wc.acc);
        }
        set_edges(ops[k], wc.edges, *wc.delta, wc.acc);
        const auto [eps_change, gap_sum] = wing_pass(*wc.base, wc.acc, reached, w == 0 ? mask.left : mask.right);
        score.eps_sum_mm += eps_change;
        if (w == 0) score.gap_error_sum_mm = gap_sum;
      }
      table.at(flight, seed, table.index({m, n, k + 1})) = score;
    }
  }
}

void score_window(const FlightWork& work, std::size_t flight, const std::vector<SmootherOperator>& ops, ScoreTable& table) {
  std::vector<BaseError> base_l, base_r;
  for (const auto& op : ops) {
    base_l.push_back(base_error(work.flight->truth, work.wings.left, op));
    base_r.push_back(base_error(work.flight->truth, work.wings.right, op));
  }
  for (std::size_t s = 0; s < work.masks.size(); ++s) score_window_seed(work, flight, s, ops, base_l, base_r, table);
}

}  // namespace

Expected<ScoreTable> evaluate_grid(const std::vector<TruthFlight>& flights, const GridOptions& options) {
  PAPILIO_CHECK(options.validate());
  if (flights.empty()) return usage_error("no flights to tune on");
  std::vector<FlightWork> work;
  for (const auto& flight : flights) {
    PAPILIO_TRY(FlightWork w, prepare_flight(flight, options));
    w.fills.assign(options.seeds.size(), std::vector<CaseFill>(options.space.max_step_m));
    work.push_back(std::move(w));
  }
  const std::size_t n_seeds = options.seeds.size(), n_steps = options.space.max_step_m;
  const std::size_t threads = thread_count(options.n_threads);
  std::mutex failure_lock;
  std::optional<Error> failure;
  parallel_for(flights.size() * n_seeds * n_steps, threads, [&](std::size_t job) {
    const std::size_t f = job / (n_seeds * n_steps), s = job / n_steps % n_seeds, m = job % n_steps + 1;
    if (Status st = fill_case(work[f], s, m); !st) {
      const std::lock_guard lock(failure_lock);
      if (!failure) failure = st.error();
    }
  });
  if (failure) return *failure;
  const SmootherBank bank(options.space);
  ScoreTable table(options.space, flights.size(), n_seeds);
  const std::size_t n_windows = options.space.n_windows();
  parallel_for(flights.size() * n_windows, threads, [&](std::size_t job) {
    const std::size_t f = job / n_windows, n = options.space.min_window_frames + 2 * (job % n_windows);
    score_window(work[f], f, bank.window(n), table);
  });
  return table;
}

Expected<FlightScore> evaluate_config_directly(const Capture& truth, const GapMask& mask, const TuneConfig& config,
                                               const std::string& method) {
  PAPILIO_TRY(const WingSet wings, require_wing_set(truth));
  Capture estimate = apply_gaps(truth, wings, mask);
  PAPILIO_TRY(const auto report, fill::run_fill(estimate, fill::FillOptions{.method = method, .step_m = config.step_m}));
  std::vector<std::string> notes;
  PAPILIO_CHECK(smooth::smooth_capture(estimate, smooth::SavgolOptions{config.window_frames, config.order}, notes));
  return score_flight(truth, estimate, wings, mask);
}

}  // namespace papilio::tune
