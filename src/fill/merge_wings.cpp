#include <papilio/fill/merge_wings.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Geometry>
#include <fmt/core.h>

namespace papilio::fill {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double k_min_axis_sine = 0.1;  // wing within ~6 deg of the body axis: no wing frame

// The markers of one wing.
struct WingMarkers {
  Role plain, dorsal, ventral;
  const char* key;  // "right_wing" / "left_wing", metadata and messages
  std::optional<std::size_t> plain_index, dorsal_index, ventral_index;
  bool has_pair() const { return dorsal_index || ventral_index; }
};

Expected<std::optional<std::size_t>> unique_role(const Capture& c, Role role) {
  std::optional<std::size_t> found;
  for (std::size_t m = 0; m < c.n_markers(); ++m) {
    if (c.marker(m).role != role) continue;
    if (found)
      return bad_data(fmt::format("merge: two markers with role {}: '{}' and '{}'", to_string(role),
                                  c.marker(*found).name, c.marker(m).name));
    found = m;
  }
  return found;
}

Expected<WingMarkers> find_wing(const Capture& c, Role plain, Role dorsal, Role ventral, const char* key) {
  WingMarkers w{plain, dorsal, ventral, key, {}, {}, {}};
  PAPILIO_TRY(w.plain_index, unique_role(c, plain));
  PAPILIO_TRY(w.dorsal_index, unique_role(c, dorsal));
  PAPILIO_TRY(w.ventral_index, unique_role(c, ventral));
  if (w.plain_index && w.has_pair())
    return bad_data(fmt::format("merge: the {} has both a plain marker '{}' and dorsal/ventral markers", key,
                                c.marker(*w.plain_index).name));
  return w;
}

// Thorax per frame, linearly interpolated across its gaps and held at the ends (NaN if never seen).
std::vector<Vector3d> thorax_track(const Capture& c) {
  std::vector<Vector3d> track(c.n_frames(), Vector3d::Constant(k_nan));
  const auto thorax = c.find_role(Role::thorax);
  if (!thorax) return track;
  std::optional<std::size_t> previous;
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    if (c.is_missing(f, *thorax)) continue;
    track[f] = c.position(f, *thorax);
    const std::size_t first = previous ? *previous + 1 : 0;
    for (std::size_t g = first; g < f; ++g) {
      const double s = previous ? double(g - *previous) / double(f - *previous) : 1.0;
      track[g] = previous ? Vector3d((1 - s) * track[*previous] + s * track[f]) : track[f];
    }
    previous = f;
  }
  if (previous)
    for (std::size_t g = *previous + 1; g < c.n_frames(); ++g) track[g] = track[*previous];
  return track;
}

// Body axis chord thorax(f + m) - thorax(f), clamped to the last m frames like the fill.
Vector3d body_axis(const std::vector<Vector3d>& track, std::size_t f, std::size_t m) {
  const std::size_t n = track.size();
  if (n <= m) return Vector3d::Constant(k_nan);
  return f + m < n ? Vector3d(track[f + m] - track[f]) : Vector3d(track[n - 1] - track[n - 1 - m]);
}

// Columns u1 (thorax -> wing), u2 (u1 x axis), u3 (u1 x u2); nullopt where degenerate.
std::optional<Matrix3d> wing_frame(const Vector3d& thorax, const Vector3d& axis, const Vector3d& wing) {
  const Vector3d u1 = (wing - thorax).normalized();
  const Vector3d c = u1.cross(axis.normalized());
  if (!c.allFinite() || !u1.allFinite() || c.norm() < k_min_axis_sine) return std::nullopt;
  Matrix3d R;
  R.col(0) = u1;
  R.col(1) = c.normalized();
  R.col(2) = u1.cross(R.col(1));
  return R;
}

// The estimated dorsal-minus-ventral offset of one wing.
struct OffsetModel {
  Vector3d world_mm = Vector3d::Zero();
  Vector3d wing_mm = Vector3d::Zero();
  double scatter_rms_mm = k_nan;
  std::size_t n_both = 0, n_wing_frames = 0;
};

struct Geometry {
  std::vector<Vector3d> thorax;
  std::size_t step_frames;
  std::optional<Matrix3d> frame_at(std::size_t f, const Vector3d& wing) const {
    return wing_frame(thorax[f], body_axis(thorax, f, step_frames), wing);
  }
};

OffsetModel estimate_offset(const Capture& c, std::size_t d, std::size_t v, const Geometry& g, OffsetFrame how) {
  OffsetModel o;
  std::vector<std::pair<Vector3d, std::optional<Matrix3d>>> samples;
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    if (c.is_missing(f, d) || c.is_missing(f, v)) continue;
    const Vector3d delta = c.position(f, d) - c.position(f, v);
    const auto R = g.frame_at(f, 0.5 * (c.position(f, d) + c.position(f, v)));
    samples.emplace_back(delta, R);
    o.world_mm += delta;
    if (R) o.wing_mm += R->transpose() * delta, ++o.n_wing_frames;
  }
  o.n_both = samples.size();
  if (o.n_both == 0) return o;
  o.world_mm /= double(o.n_both);
  if (o.n_wing_frames > 0) o.wing_mm /= double(o.n_wing_frames);
  double sum_sq = 0;
  for (const auto& [delta, R] : samples) {
    const bool use_wing = how == OffsetFrame::wing && R && o.n_wing_frames > 0;
    sum_sq += (delta - (use_wing ? Vector3d(*R * o.wing_mm) : o.world_mm)).squaredNorm();
  }
  o.scatter_rms_mm = std::sqrt(sum_sq / double(o.n_both));
  return o;
}

struct MergeCounts {
  std::size_t both = 0, dorsal_only = 0, ventral_only = 0, missing = 0, world_fallback = 0;
};

// The wing spot from one marker seen alone: p - sign * offset / 2 (sign +1 dorsal, -1 ventral).
// The wing frame is taken at the spot itself, found by fixed-point iteration from the world shift.
Vector3d shift_single(const Vector3d& p, double sign, std::size_t f, const OffsetModel& o, const Geometry& g,
                      OffsetFrame how, MergeCounts& counts) {
  const Vector3d world_spot = p - sign * 0.5 * o.world_mm;
  if (how == OffsetFrame::world) return world_spot;
  Vector3d spot = world_spot;
  for (int iteration = 0; iteration < 3; ++iteration) {
    const auto R = g.frame_at(f, spot);
    if (!R || o.n_wing_frames == 0) {
      ++counts.world_fallback;
      return world_spot;
    }
    spot = p - sign * 0.5 * (*R * o.wing_mm);
  }
  return spot;
}

MergeCounts merge_pair(const Capture& in, const WingMarkers& w, const OffsetModel& o, const Geometry& g,
                       OffsetFrame how, Capture& out, std::size_t target) {
  MergeCounts counts;
  const std::size_t d = *w.dorsal_index, v = *w.ventral_index;
  const double shift_error_mm = 0.5 * o.scatter_rms_mm;
  for (std::size_t f = 0; f < in.n_frames(); ++f) {
    const bool has_d = !in.is_missing(f, d), has_v = !in.is_missing(f, v);
    if (has_d && has_v) {
      out.set_position(f, target, 0.5 * (in.position(f, d) + in.position(f, v)), FillMethod::dorsal_ventral);
      ++counts.both;
    } else if (has_d) {
      out.set_position(f, target, shift_single(in.position(f, d), +1, f, o, g, how, counts), FillMethod::dorsal_only,
                       shift_error_mm);
      ++counts.dorsal_only;
    } else if (has_v) {
      out.set_position(f, target, shift_single(in.position(f, v), -1, f, o, g, how, counts), FillMethod::ventral_only,
                       shift_error_mm);
      ++counts.ventral_only;
    } else {
      out.clear(f, target);
      ++counts.missing;
    }
  }
  return counts;
}

void copy_marker(const Capture& in, std::size_t from, Capture& out, std::size_t to) {
  for (std::size_t f = 0; f < in.n_frames(); ++f) {
    out.set_position(f, to, in.position(f, from), in.fill(f, from), in.error_mm(f, from));
    if (in.has_quality()) out.set_quality(f, to, in.residual(f, from), in.camera_mask(f, from));
  }
}

std::string merged_name(const Capture& c, const WingMarkers& w) {
  if (!w.dorsal_index || !w.ventral_index) return c.marker(*(w.dorsal_index ? w.dorsal_index : w.ventral_index)).name;
  const std::string& a = c.marker(*w.dorsal_index).name;
  const std::string& b = c.marker(*w.ventral_index).name;
  std::size_t n = 0;
  while (n < a.size() && n < b.size() && a[n] == b[n]) ++n;
  std::string prefix = a.substr(0, n);
  while (!prefix.empty() && (prefix.back() == '_' || prefix.back() == '-' || prefix.back() == ' ')) prefix.pop_back();
  return prefix.empty() ? std::string(w.key) : prefix;
}

std::string vector_text(const Vector3d& v) { return fmt::format("{:.4f} {:.4f} {:.4f}", v.x(), v.y(), v.z()); }

void record(Capture& out, const WingMarkers& w, const OffsetModel& o, const MergeCounts& n, OffsetFrame how) {
  const std::string k = std::string("merge.") + w.key + ".";
  const Vector3d& used = how == OffsetFrame::wing && o.n_wing_frames > 0 ? o.wing_mm : o.world_mm;
  out.metadata[k + "offset_mm"] = fmt::format("{:.4f}", used.norm());
  out.metadata[k + "offset_wing_frame_mm"] = vector_text(o.wing_mm);
  out.metadata[k + "offset_world_mm"] = vector_text(o.world_mm);
  out.metadata[k + "offset_scatter_rms_mm"] = fmt::format("{:.4f}", o.scatter_rms_mm);
  out.metadata[k + "both_frames"] = std::to_string(n.both);
  out.metadata[k + "dorsal_only_frames"] = std::to_string(n.dorsal_only);
  out.metadata[k + "ventral_only_frames"] = std::to_string(n.ventral_only);
  out.metadata[k + "missing_frames"] = std::to_string(n.missing);
  out.metadata[k + "world_fallback_frames"] = std::to_string(n.world_fallback);
}

}  // namespace

Status MergeOptions::validate() const {
  if (axis_step_frames < 1)
    return usage_error(fmt::format("merge: axis_step_frames must be >= 1, got {}", axis_step_frames));
  return {};
}

namespace {

void merge_wing(const Capture& in, const WingMarkers& w, const Geometry& g, OffsetFrame how, Capture& out,
                std::size_t target) {
  if (!w.dorsal_index || !w.ventral_index) {
    const std::size_t only = *(w.dorsal_index ? w.dorsal_index : w.ventral_index);
    copy_marker(in, only, out, target);
    out.warnings.push_back(fmt::format("merge: the {} has only marker '{}' of its dorsal/ventral pair; used unshifted",
                                       w.key, in.marker(only).name));
    return;
  }
  const OffsetModel o = estimate_offset(in, *w.dorsal_index, *w.ventral_index, g, how);
  if (o.n_both == 0)
    out.warnings.push_back(fmt::format("merge: markers '{}' and '{}' are never seen together; the {} is merged with a "
                                       "zero dorsal-ventral offset", in.marker(*w.dorsal_index).name,
                                       in.marker(*w.ventral_index).name, w.key));
  const MergeCounts counts = merge_pair(in, w, o, g, how, out, target);
  record(out, w, o, counts, how);
}

bool is_pair_role(const WingMarkers& w, Role role) { return role == w.dorsal || role == w.ventral; }

// The clean record of marker `from` onto `to`; an entry already there (the pair's other member at
// the same frame) is kept, and counted.
std::size_t carry_clean(const Capture& in, std::size_t from, Capture& out, std::size_t to) {
  std::size_t n_kept_other = 0;
  for (const auto& [frame, entry] : in.clean.marker_entries(from)) {
    if (out.clean.find(frame, to)) {
      ++n_kept_other;
      continue;
    }
    out.clean.set(frame, to, entry.kind, in.clean.detail(entry), entry.raw_mm);
  }
  return n_kept_other;
}

// Every marker's clean record into the merged layout (a pair's goes to its wing marker).
void carry_clean_records(const Capture& in, const std::vector<const WingMarkers*>& merged_from,
                         const std::vector<std::size_t>& source, Capture& out) {
  for (std::size_t k = 0; k < merged_from.size(); ++k) {
    if (!merged_from[k]) {
      carry_clean(in, source[k], out, k);
      continue;
    }
    std::size_t collisions = 0;
    for (const auto& index : {merged_from[k]->dorsal_index, merged_from[k]->ventral_index})
      if (index) collisions += carry_clean(in, *index, out, k);
    if (collisions > 0)
      out.warnings.push_back(fmt::format("merge: the {}'s dorsal and ventral markers were both cleaned in {} frames; "
                                         "the merged record keeps the dorsal's", merged_from[k]->key, collisions));
  }
}

}  // namespace

Expected<Capture> merge_dorsal_ventral(const Capture& five, const MergeOptions& options) {
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const WingMarkers right,
              find_wing(five, Role::right_wing, Role::right_wing_dorsal, Role::right_wing_ventral, "right_wing"));
  PAPILIO_TRY(const WingMarkers left,
              find_wing(five, Role::left_wing, Role::left_wing_dorsal, Role::left_wing_ventral, "left_wing"));
  if (!right.has_pair() && !left.has_pair()) return five;

  // Output layout: each pair collapses into one wing marker where its first member was.
  std::vector<Marker> markers;
  std::vector<const WingMarkers*> merged_from;  // nullptr: copied from source[k]
  std::vector<std::size_t> source;
  for (std::size_t m = 0; m < five.n_markers(); ++m) {
    const Role role = five.marker(m).role;
    const WingMarkers* w = is_pair_role(right, role) ? &right : is_pair_role(left, role) ? &left : nullptr;
    if (w && std::find(merged_from.begin(), merged_from.end(), w) != merged_from.end()) continue;
    markers.push_back(w ? Marker{merged_name(five, *w), w->plain} : five.marker(m));
    merged_from.push_back(w);
    source.push_back(m);
  }
  Capture out(five.n_frames(), markers, five.rate_hz());
  out.metadata = five.metadata;
  out.warnings = five.warnings;
  out.events = five.events;
  const Geometry geometry{thorax_track(five), std::size_t(options.axis_step_frames)};
  for (std::size_t k = 0; k < markers.size(); ++k) {
    if (merged_from[k]) merge_wing(five, *merged_from[k], geometry, options.offset_frame, out, k);
    else copy_marker(five, source[k], out, k);
  }
  carry_clean_records(five, merged_from, source, out);
  out.metadata["merge.offset_frame"] = options.offset_frame == OffsetFrame::wing ? "wing" : "world";
  out.metadata["merge.axis_step_frames"] = std::to_string(options.axis_step_frames);
  return out;
}

}  // namespace papilio::fill
