#include "clean/permutation_viterbi.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace papilio::clean::detail {
namespace {

using Eigen::Vector3d;

// State 0 is the identity; for K = 2 the first two rows restricted to {0, 1} are its permutations.
constexpr std::array<std::array<std::uint8_t, 3>, 6> k_permutations{{
    {0, 1, 2}, {1, 0, 2}, {0, 2, 1}, {2, 1, 0}, {1, 2, 0}, {2, 0, 1}}};

constexpr int k_max_states = 6;
constexpr std::size_t k_max_columns = 3;

// A track seen at f but not at f - 1 starts afresh: it costs as much as a capped jump, so no
// labelling can hide a sample in a track that is missing around it.
double continuity(const Vector3d& x0, const Vector3d& x1, const Vector3d& x2, double accel_mm, double step_mm,
                  double cap) {
  if (!x0.allFinite()) return 0.0;
  if (!x1.allFinite()) return cap;
  const double r = x2.allFinite() ? (x0 - 2 * x1 + x2).norm() / accel_mm : (x0 - x1).norm() / step_mm;
  return std::min(0.5 * r * r, cap);
}

// The three most recent frames' samples of each column.
struct Window {
  std::array<Vector3d, k_max_columns> cur, prev, prev2;
  void advance(const Capture& capture, const std::vector<std::size_t>& columns, std::size_t frame) {
    prev2 = prev;
    prev = cur;
    for (std::size_t c = 0; c < columns.size(); ++c) cur[c] = capture.position(frame, columns[c]);
  }
};

}  // namespace

int n_states(std::size_t k) { return k == 3 ? 6 : 2; }

const std::array<std::uint8_t, 3>& permutation(int state) { return k_permutations[std::size_t(state)]; }

std::vector<std::uint8_t> decode_labels(const Capture& capture, const LabelProblem& problem, std::size_t first,
                                        std::size_t last) {
  const std::size_t k = problem.columns.size(), n = last - first;
  const int s_count = n_states(k);
  assert(k == 2 || k == 3);
  assert(problem.emission.size() == n * k * k);
  std::vector<std::uint8_t> back(n * std::size_t(s_count), 0);
  std::array<double, k_max_states> cost{}, next{};
  Window w;
  w.cur.fill(Vector3d::Constant(k_nan));
  w.prev = w.cur;
  for (std::size_t i = 0; i < n; ++i) {
    w.advance(capture, problem.columns, first + i);
    const float* e = problem.emission.data() + i * k * k;
    for (int s = 0; s < s_count; ++s) {
      const auto& ps = permutation(s);
      double best = std::numeric_limits<double>::infinity();
      int best_from = 0;
      for (int from = 0; from < s_count; ++from) {
        if (i == 0 && from != 0) break;
        const auto& pf = permutation(from);
        const auto& pb = permutation(i >= 2 ? back[(i - 1) * std::size_t(s_count) + std::size_t(from)] : from);
        double c = (i == 0 ? 0.0 : cost[std::size_t(from)]) + (s != from ? problem.switch_cost : 0.0);
        for (std::size_t t = 0; t < k && i > 0; ++t)
          c += continuity(w.cur[ps[t]], w.prev[pf[t]], i >= 2 ? w.prev2[pb[t]] : Vector3d::Constant(k_nan),
                          problem.accel_mm[t], problem.step_mm[t], problem.continuity_cap);
        if (c < best) {
          best = c;
          best_from = from;
        }
      }
      double emit = 0.0;
      for (std::size_t t = 0; t < k; ++t) emit += e[t * k + ps[t]];
      next[std::size_t(s)] = best + emit;
      back[i * std::size_t(s_count) + std::size_t(s)] = std::uint8_t(best_from);
    }
    cost = next;
  }
  std::vector<std::uint8_t> states(n, 0);
  if (n == 0) return states;
  int s = int(std::min_element(cost.begin(), cost.begin() + s_count) - cost.begin());
  for (std::size_t i = n; i-- > 0;) {
    states[i] = std::uint8_t(s);
    s = back[i * std::size_t(s_count) + std::size_t(s)];
  }
  return states;
}

double path_emission(const LabelProblem& problem, const std::vector<std::uint8_t>& states, std::size_t begin,
                     std::size_t end, int forced_state) {
  const std::size_t k = problem.columns.size();
  double sum = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const auto& p = permutation(forced_state >= 0 ? forced_state : states[i]);
    for (std::size_t t = 0; t < k; ++t) sum += problem.emission[i * k * k + t * k + p[t]];
  }
  return sum;
}

}  // namespace papilio::clean::detail
