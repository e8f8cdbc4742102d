#include <papilio/io/roles.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "io/detail/roles_geometry.hpp"
#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

constexpr std::array<Role, 7> k_roles{Role::thorax, Role::right_wing, Role::left_wing, Role::right_wing_dorsal,
                                      Role::right_wing_ventral, Role::left_wing_dorsal, Role::left_wing_ventral};

// "Subject:R_Wing-D" -> "rwingd": the part after the last ':', lower case, letters and digits only.
std::string normalize_name(std::string_view name) {
  const std::size_t colon = name.rfind(':');
  if (colon != std::string_view::npos) name.remove_prefix(colon + 1);
  std::string out;
  for (char c : detail::lower(name))
    if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) out.push_back(c);
  return out;
}

std::optional<bool> strip_side(std::string_view& s) {  // true = right
  for (std::string_view side : {"right", "left", "r", "l"})
    if (s.substr(0, side.size()) == side) {
      s.remove_prefix(side.size());
      return side.front() == 'r';
    }
  return std::nullopt;
}

bool strip_wing(std::string_view& s) {
  for (std::string_view wing : {"forewing", "wing", "fw", "w"})
    if (s.substr(0, wing.size()) == wing) {
      s.remove_prefix(wing.size());
      return true;
    }
  return false;
}

// Surface suffix: 0 none, 1 dorsal, 2 ventral; -1 not a surface word.
int surface_of(std::string_view s) {
  if (s.empty()) return 0;
  if (s == "d" || s == "dorsal" || s == "dor") return 1;
  if (s == "v" || s == "ventral" || s == "ven") return 2;
  return -1;
}

Role wing_role(bool is_right, int surface) {
  if (surface == 0) return is_right ? Role::right_wing : Role::left_wing;
  if (surface == 1) return is_right ? Role::right_wing_dorsal : Role::left_wing_dorsal;
  return is_right ? Role::right_wing_ventral : Role::left_wing_ventral;
}

Status apply_explicit(Capture& capture, const MarkerMap& map) {
  std::vector<bool> named(capture.n_markers(), false);
  for (Role role : k_roles) {
    const auto& name = map.get(role);
    if (!name) continue;
    const auto index = capture.find_name(*name);
    if (!index) {
      std::string present;
      for (const Marker& m : capture.markers()) present += (present.empty() ? "" : ", ") + m.name;
      return usage_error(fmt::format("marker map: no marker named '{}' for {} (markers: {})", *name, to_string(role),
                                     present));
    }
    if (named[*index])
      return usage_error(fmt::format("marker map: marker '{}' is named for two roles", *name));
    for (std::size_t m = 0; m < capture.n_markers(); ++m)
      if (capture.marker(m).role == role) capture.marker(m).role = Role::other;
    capture.marker(*index).role = role;
    named[*index] = true;
  }
  return {};
}

void guess_by_name(Capture& capture, std::vector<std::string>& guesses) {
  for (std::size_t m = 0; m < capture.n_markers(); ++m) {
    Marker& marker = capture.marker(m);
    if (marker.role != Role::other || !is_guessable(capture, m)) continue;
    const Role role = role_from_marker_name(marker.name);
    if (role == Role::other || capture.find_role(role)) continue;
    marker.role = role;
    guesses.push_back(fmt::format("{}={} (name)", to_string(role), marker.name));
  }
}

}  // namespace

bool is_guessable(const Capture& capture, std::size_t marker) {
  return capture.count_fill(marker, FillMethod::solved) == 0;
}

std::string describe_roles(const Capture& capture) {
  std::string list;
  constexpr std::size_t k_max_listed = 12;
  for (std::size_t m = 0; m < capture.n_markers() && m < k_max_listed; ++m) {
    const Marker& marker = capture.marker(m);
    const std::string role = marker.role != Role::other ? std::string(to_string(marker.role))
                             : is_guessable(capture, m) ? "none"
                                                        : "none, solved: never guessed";
    list += fmt::format("{}'{}' ({})", list.empty() ? "" : ", ", marker.name, role);
  }
  if (capture.n_markers() > k_max_listed) list += fmt::format(", ... ({} markers)", capture.n_markers());
  return "markers: " + list + "; name them with --thorax NAME --right-wing NAME --left-wing NAME (or --markers-map "
         "FILE.json)";
}

Role role_from_marker_name(std::string_view name) {
  const std::string normalized = normalize_name(name);
  std::string_view s = normalized;
  for (std::string_view thorax : {"thorax", "body", "t", "th", "thx", "torso"})
    if (s == thorax) return Role::thorax;
  const bool starts_with_wing = strip_wing(s);
  const auto side = strip_side(s);
  if (!side) return Role::other;
  if (!starts_with_wing) strip_wing(s);
  const int surface = surface_of(s);
  if (surface < 0) return Role::other;
  return wing_role(*side, surface);
}

double left_side_fraction(const Capture& capture, std::size_t thorax, std::size_t wing) {
  constexpr std::ptrdiff_t k_half_window_frames = 10;
  const auto n = std::ptrdiff_t(capture.n_frames());
  std::size_t n_left = 0, n_used = 0;
  for (std::ptrdiff_t f = 0; f < n; ++f) {
    const auto a = std::size_t(std::max<std::ptrdiff_t>(0, f - k_half_window_frames));
    const auto b = std::size_t(std::min<std::ptrdiff_t>(n - 1, f + k_half_window_frames));
    const auto i = std::size_t(f);
    if (capture.is_missing(a, thorax) || capture.is_missing(b, thorax) || capture.is_missing(i, thorax) ||
        capture.is_missing(i, wing))
      continue;
    const Eigen::Vector3d forward = capture.position(b, thorax) - capture.position(a, thorax);
    const Eigen::Vector3d left_dir(-forward.y(), forward.x(), 0.0);  // z x forward
    if (left_dir.norm() < 1e-9) continue;
    const Eigen::Vector3d offset = capture.position(i, wing) - capture.position(i, thorax);
    ++n_used;
    n_left += offset.dot(left_dir) > 0 ? 1 : 0;
  }
  return n_used ? double(n_left) / double(n_used) : std::numeric_limits<double>::quiet_NaN();
}

Status assign_roles(Capture& capture, const MarkerMap& map, bool guess) {
  PAPILIO_CHECK(apply_explicit(capture, map));
  if (guess) {
    std::vector<std::string> guesses;
    guess_by_name(capture, guesses);
    detail::guess_by_geometry(capture, guesses);
    if (!guesses.empty()) {
      std::string text;
      for (const auto& g : guesses) text += (text.empty() ? "" : ", ") + g;
      capture.warnings.push_back("guessed roles: " + text + " (name them with --thorax/--right-wing/--left-wing)");
    }
  }
  detail::warn_if_swapped(capture);
  return {};
}

}  // namespace papilio::io
