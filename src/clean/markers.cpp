#include "clean/markers.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace papilio::clean::detail {
namespace {

std::optional<std::size_t> unique_role(const Capture& capture, Role role) {
  std::optional<std::size_t> found;
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    if (capture.marker(m).role == role) {
      if (found) return std::nullopt;  // two markers claim it: the role is ambiguous, leave it alone
      found = m;
    }
  return found;
}

void add_pair(std::vector<MarkerPair>& pairs, const std::optional<std::size_t>& a, const std::optional<std::size_t>& b) {
  if (a && b) pairs.push_back({*a, *b});
}

struct Sample {
  Eigen::Vector3d p;
  FillMethod fill;
  double error_mm;
  float residual;
  std::uint16_t mask;
};

Sample take(const Capture& c, std::size_t f, std::size_t m) {
  return {c.position(f, m), c.fill(f, m), c.error_mm(f, m), c.has_quality() ? c.residual(f, m) : 0.0f,
          c.has_quality() ? c.camera_mask(f, m) : std::uint16_t(0)};
}

void put(Capture& c, std::size_t f, std::size_t m, const Sample& s) {
  c.set_position(f, m, s.p, s.fill, s.error_mm);
  if (c.has_quality()) c.set_quality(f, m, s.residual, s.mask);
}

}  // namespace

RoleSet find_roles(const Capture& capture, const std::vector<std::string>& fragment_names) {
  RoleSet roles;
  roles.thorax = unique_role(capture, Role::thorax);
  const auto rw = unique_role(capture, Role::right_wing), lw = unique_role(capture, Role::left_wing);
  const auto rd = unique_role(capture, Role::right_wing_dorsal), rv = unique_role(capture, Role::right_wing_ventral);
  const auto ld = unique_role(capture, Role::left_wing_dorsal), lv = unique_role(capture, Role::left_wing_ventral);
  add_pair(roles.right_left, rw, lw);
  add_pair(roles.right_left, rd, ld);
  add_pair(roles.right_left, rv, lv);
  add_pair(roles.dorsal_ventral, rd, rv);
  add_pair(roles.dorsal_ventral, ld, lv);
  for (std::size_t m = 0; m < capture.n_markers(); ++m) {
    const Marker& marker = capture.marker(m);
    const bool listed = std::find(fragment_names.begin(), fragment_names.end(), marker.name) != fragment_names.end();
    if (listed || (marker.role == Role::other && is_fragment_name(marker.name)))
      roles.fragments.push_back(m);
    else if (marker.role != Role::other)
      roles.labelled.push_back(m);
  }
  return roles;
}

namespace {

bool has_samples(const Capture& c, std::size_t m) {
  for (std::size_t f = 0; f < c.n_frames(); ++f)
    if (!c.is_missing(f, m)) return true;
  return false;
}

// The median over frames of the thorax distance of every wing marker in the pairs (NaN if none).
double median_wing_distance(const Capture& c, const RoleSet& roles) {
  std::vector<double> d;
  const std::size_t stride = c.n_frames() > 4096 ? c.n_frames() / 4096 : 1;
  for (const MarkerPair& p : roles.right_left)
    for (std::size_t f = 0; f < c.n_frames(); f += stride)
      for (std::size_t w : {p.first, p.second}) {
        const double distance = (c.position(f, w) - c.position(f, *roles.thorax)).norm();
        if (std::isfinite(distance)) d.push_back(distance);
      }
  if (d.empty()) return k_nan;
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
  return d[d.size() / 2];
}

void drop_pairs_with(std::vector<MarkerPair>& pairs, std::size_t m) {
  pairs.erase(std::remove_if(pairs.begin(), pairs.end(), [m](const MarkerPair& p) { return p.first == m || p.second == m; }),
              pairs.end());
}

}  // namespace

bool screen_roles(const Capture& capture, RoleSet& roles, std::vector<std::string>& warnings) {
  for (std::size_t m : std::vector<std::size_t>(roles.labelled)) {
    if (has_samples(capture, m)) continue;
    warnings.push_back("'" + capture.marker(m).name + "' has no samples: the checks that need it are skipped");
    drop_pairs_with(roles.right_left, m);
    drop_pairs_with(roles.dorsal_ventral, m);
    roles.labelled.erase(std::find(roles.labelled.begin(), roles.labelled.end(), m));
    if (roles.thorax == m) roles.thorax.reset();
  }
  if (!roles.thorax || roles.right_left.empty()) return true;
  const double d = median_wing_distance(capture, roles);
  if (!(d < 1.0)) return true;
  warnings.push_back(fmt::format("the wings sit on the thorax (median distance {:.3f} mm): the swap and fragment "
                                 "checks cannot tell the markers apart and are skipped", d));
  roles.right_left.clear();
  roles.dorsal_ventral.clear();
  return false;
}

std::size_t exchange_samples(Capture& capture, std::size_t frame, std::size_t a, std::size_t b) {
  const Sample sa = take(capture, frame, a), sb = take(capture, frame, b);
  const bool a_seen = sa.p.allFinite(), b_seen = sb.p.allFinite();
  if (!a_seen && !b_seen) return 0;
  put(capture, frame, a, sb);  // the fill record travels with its sample
  put(capture, frame, b, sa);
  capture.clean.set(frame, a, CleanKind::relabelled, capture.marker(b).name, sa.p);
  capture.clean.set(frame, b, CleanKind::relabelled, capture.marker(a).name, sb.p);
  return 2;
}

void reject_sample(Capture& capture, std::size_t frame, std::size_t marker, const std::string& reason) {
  capture.clean.set(frame, marker, CleanKind::rejected, reason, capture.position(frame, marker));
  capture.clear(frame, marker);
}

void add_runs(CleanReport& report, const std::string& marker, const std::vector<std::size_t>& frames, CleanKind kind,
              const std::string& detail, const std::string& evidence) {
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t j = i + 1;
    while (j < frames.size() && frames[j] == frames[j - 1] + 1) ++j;
    report.changes.push_back({marker, frames[i], frames[j - 1], kind, detail, evidence});
    i = j;
  }
}

}  // namespace papilio::clean::detail
