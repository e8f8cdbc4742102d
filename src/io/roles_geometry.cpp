#include "io/detail/roles_geometry.hpp"

#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include <papilio/io/roles.hpp>

namespace papilio::io::detail {
namespace {

constexpr double k_inf = std::numeric_limits<double>::infinity();

// Mean squared second difference (mm^2 per frame^4) over frames with three neighbours seen.
double roughness(const Capture& capture, std::size_t m) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t f = 1; f + 1 < capture.n_frames(); ++f) {
    if (capture.is_missing(f - 1, m) || capture.is_missing(f, m) || capture.is_missing(f + 1, m)) continue;
    sum += (capture.position(f + 1, m) - 2 * capture.position(f, m) + capture.position(f - 1, m)).squaredNorm();
    ++n;
  }
  return n ? sum / double(n) : k_inf;
}

// Mean distance between two markers (mm) over frames where both are seen; inf when never.
double mean_distance(const Capture& capture, std::size_t a, std::size_t b) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    if (capture.is_missing(f, a) || capture.is_missing(f, b)) continue;
    sum += (capture.position(f, a) - capture.position(f, b)).norm();
    ++n;
  }
  return n ? sum / double(n) : k_inf;
}

// Mean z of a minus z of b over frames with both seen.
double mean_height_difference(const Capture& capture, std::size_t a, std::size_t b) {
  double sum = 0;
  for (std::size_t f = 0; f < capture.n_frames(); ++f)
    if (!capture.is_missing(f, a) && !capture.is_missing(f, b))
      sum += capture.series(a, 2)[f] - capture.series(b, 2)[f];
  return sum;
}

// Markers without a role that are seen at least once and not solved (a never-seen marker gets no
// guessed role, a solved one never does).
std::vector<std::size_t> free_markers(const Capture& capture) {
  std::vector<std::size_t> out;
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    if (capture.marker(m).role == Role::other && capture.missing_count(m) < capture.n_frames() &&
        is_guessable(capture, m))
      out.push_back(m);
  return out;
}

void set_role(Capture& capture, std::size_t m, Role role, std::vector<std::string>& guesses) {
  capture.marker(m).role = role;
  guesses.push_back(fmt::format("{}={} (geometry)", to_string(role), capture.marker(m).name));
}

void guess_thorax(Capture& capture, std::vector<std::string>& guesses) {
  if (capture.find_role(Role::thorax)) return;
  const auto candidates = free_markers(capture);
  std::size_t best = capture.n_markers();
  double best_roughness = k_inf;
  for (std::size_t m : candidates)
    if (const double r = roughness(capture, m); r < best_roughness) best_roughness = r, best = m;
  if (best < capture.n_markers()) set_role(capture, best, Role::thorax, guesses);
}

// Two wing markers (or pair means) -> which one is left, by the larger left-side fraction.
void guess_sides(Capture& capture, std::size_t thorax, std::vector<std::string>& guesses) {
  const bool has_right = capture.find_role(Role::right_wing).has_value();
  const bool has_left = capture.find_role(Role::left_wing).has_value();
  const auto rest = free_markers(capture);
  if (rest.size() == 1 && has_right != has_left)
    return set_role(capture, rest[0], has_right ? Role::left_wing : Role::right_wing, guesses);
  if (rest.size() != 2 || has_right || has_left) return;
  const double left0 = left_side_fraction(capture, thorax, rest[0]);
  const double left1 = left_side_fraction(capture, thorax, rest[1]);
  const bool first_is_left = !(left1 > left0);
  set_role(capture, rest[first_is_left ? 1 : 0], Role::right_wing, guesses);
  set_role(capture, rest[first_is_left ? 0 : 1], Role::left_wing, guesses);
}

void guess_five(Capture& capture, std::size_t thorax, std::vector<std::string>& guesses) {
  const auto rest = free_markers(capture);
  if (rest.size() != 4) return;
  // The three ways to split four markers into two pairs; the closest pairs are the wings.
  const std::array<std::array<std::size_t, 4>, 3> pairings{{{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}}};
  std::size_t best = 0;
  double best_distance = k_inf;
  for (std::size_t p = 0; p < pairings.size(); ++p) {
    const auto& q = pairings[p];
    const double d = mean_distance(capture, rest[q[0]], rest[q[1]]) + mean_distance(capture, rest[q[2]], rest[q[3]]);
    if (d < best_distance) best_distance = d, best = p;
  }
  const auto& q = pairings[best];
  const std::array<std::array<std::size_t, 2>, 2> pairs{{{rest[q[0]], rest[q[1]]}, {rest[q[2]], rest[q[3]]}}};
  const auto side = [&](const std::array<std::size_t, 2>& pair) {
    return left_side_fraction(capture, thorax, pair[0]) + left_side_fraction(capture, thorax, pair[1]);
  };
  const bool first_is_left = !(side(pairs[1]) > side(pairs[0]));
  for (std::size_t i = 0; i < 2; ++i) {
    const bool is_left = (i == 0) == first_is_left;
    const bool first_is_dorsal = mean_height_difference(capture, pairs[i][0], pairs[i][1]) >= 0;
    set_role(capture, pairs[i][first_is_dorsal ? 0 : 1], is_left ? Role::left_wing_dorsal : Role::right_wing_dorsal,
             guesses);
    set_role(capture, pairs[i][first_is_dorsal ? 1 : 0], is_left ? Role::left_wing_ventral : Role::right_wing_ventral,
             guesses);
  }
}

void warn_pair(Capture& capture, std::size_t thorax, Role right_role, Role left_role) {
  const auto right = capture.find_role(right_role), left = capture.find_role(left_role);
  if (!right || !left) return;
  const double right_left = left_side_fraction(capture, thorax, *right);
  const double left_left = left_side_fraction(capture, thorax, *left);
  if (!(right_left > 0.5 && left_left < 0.5)) return;
  capture.warnings.push_back(fmt::format(
      "{} '{}' lies left of the flight direction in {:.0f}% of frames and {} '{}' in {:.0f}%: left and right look "
      "swapped (+Z up assumed)",
      to_string(right_role), capture.marker(*right).name, 100 * right_left, to_string(left_role),
      capture.marker(*left).name, 100 * left_left));
}

}  // namespace

void guess_by_geometry(Capture& capture, std::vector<std::string>& guesses) {
  std::size_t n = 0;  // the markers a guess may choose from (solved ones never are)
  for (std::size_t m = 0; m < capture.n_markers(); ++m) n += is_guessable(capture, m) ? 1 : 0;
  if (n != 3 && n != 5) return;
  if (free_markers(capture).empty()) return;
  guess_thorax(capture, guesses);
  const auto thorax = capture.find_role(Role::thorax);
  if (!thorax) return;
  if (n == 3) guess_sides(capture, *thorax, guesses);
  else guess_five(capture, *thorax, guesses);
}

void warn_if_swapped(Capture& capture) {
  const auto thorax = capture.find_role(Role::thorax);
  if (!thorax) return;
  warn_pair(capture, *thorax, Role::right_wing, Role::left_wing);
  warn_pair(capture, *thorax, Role::right_wing_dorsal, Role::left_wing_dorsal);
  warn_pair(capture, *thorax, Role::right_wing_ventral, Role::left_wing_ventral);
}

}  // namespace papilio::io::detail
