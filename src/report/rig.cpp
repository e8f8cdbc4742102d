#include <papilio/report/rig.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace papilio::report {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double k_tiny = 1e-9;

// Part of v orthogonal to the unit vector axis, normalised; `fallback` when that part vanishes.
Vector3d orthogonal_unit(const Vector3d& v, const Vector3d& axis, const Vector3d& fallback) {
  const Vector3d w = v - v.dot(axis) * axis;
  return w.norm() > k_tiny ? Vector3d(w.normalized()) : fallback;
}

// Forward direction of the body at frame i (world, +Y up): r_t(i+m) - r_t(i), the last m frames
// clamped to r_t(N-1) - r_t(N-1-m), as analyze::Kinematics::body_axis (and the fill) define it.
// With fewer than m + 1 frames the whole capture's first-to-last direction is used.
Vector3d forward_at(const Capture& c, std::size_t thorax, std::size_t i, std::size_t m, const Vector3d& previous) {
  const std::size_t n = c.n_frames();
  const std::size_t step = std::min(m, n - 1);
  const std::size_t a = i + step < n ? i : n - 1 - step;
  const Vector3d d = to_y_up(c.position(a + step, thorax) - c.position(a, thorax));
  return d.norm() > k_tiny ? Vector3d(d.normalized()) : previous;
}

// Body axes (columns X left, Y up, Z forward) into the world.
Matrix3d body_frame(const Vector3d& forward, const Vector3d& right_mm, const Vector3d& left_mm) {
  const Vector3d world_up(0, 1, 0);
  const Vector3d fallback_left = orthogonal_unit(world_up.cross(forward), forward, Vector3d(1, 0, 0));
  const Vector3d left = orthogonal_unit(left_mm - right_mm, forward, fallback_left);
  Matrix3d r;
  r.col(0) = left;
  r.col(1) = forward.cross(left);
  r.col(2) = forward;
  return r;
}

// Wing axes into the body: the rest span maps to `span_body`, the chord (+Z) stays nearest to
// the body's forward axis, the normal completes a right-handed frame.
Quaterniond wing_rotation(Wing wing, const Vector3d& span_body) {
  const Vector3d rest = rest_span(wing);
  if (span_body.norm() < k_tiny) return Quaterniond::Identity();
  const Vector3d span = span_body.normalized();
  const Vector3d chord = orthogonal_unit(Vector3d(0, 0, 1), span, Vector3d(0, 1, 0));
  Matrix3d w;
  // Columns are the images of +X, +Y, +Z. rest = -X (right) or +X (left).
  w.col(0) = rest.x() < 0 ? Vector3d(-span) : span;
  w.col(2) = chord;
  w.col(1) = w.col(2).cross(w.col(0));
  return Quaterniond(w).normalized();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Keeps successive quaternions in one hemisphere so that interpolation takes the short way.
void make_continuous(Quaterniond& q, const Quaterniond& previous) {
  if (q.dot(previous) < 0) q.coeffs() = -q.coeffs();
}

RigPose pose_at(const Capture& c, const WingSet& set, std::size_t i, const RigOptions& o, Vector3d& forward) {
  forward = forward_at(c, set.thorax, i, o.step_frames, forward);
  const Vector3d thorax = to_y_up(c.position(i, set.thorax));
  const Vector3d right = to_y_up(c.position(i, set.right));
  const Vector3d left = to_y_up(c.position(i, set.left));
  const Matrix3d r_world_body = body_frame(forward, right, left);
  RigPose pose;
  pose.p_world_thorax_mm = thorax;
  pose.q_world_body = Quaterniond(r_world_body).normalized();
  const Quaterniond fr = wing_rotation(Wing::forewing_right, r_world_body.transpose() * (right - thorax));
  const Quaterniond fl = wing_rotation(Wing::forewing_left, r_world_body.transpose() * (left - thorax));
  pose.q_body_wing = {fr, fl, Quaterniond::Identity().slerp(o.hindwing_follow, fr),
                      Quaterniond::Identity().slerp(o.hindwing_follow, fl)};
  return pose;
}

}  // namespace

Status RigOptions::validate() const {
  if (step_frames < 1) return usage_error("rig: step must be at least 1 frame");
  if (!(hindwing_follow >= 0.0 && hindwing_follow <= 1.0))
    return usage_error("rig: hindwing follow fraction must be in [0, 1]");
  return {};
}

const char* wing_name(Wing wing) {
  static const char* const k_names[] = {"forewing_right", "forewing_left", "hindwing_right", "hindwing_left"};
  return k_names[std::size_t(wing)];
}

Vector3d rest_span(Wing wing) {
  const bool is_right = wing == Wing::forewing_right || wing == Wing::hindwing_right;
  return is_right ? Vector3d(-1, 0, 0) : Vector3d(1, 0, 0);
}

Expected<std::size_t> bridge_gaps(Capture& capture, std::size_t marker) {
  const std::size_t n = capture.n_frames();
  std::vector<std::size_t> present;
  for (std::size_t f = 0; f < n; ++f)
    if (!capture.is_missing(f, marker)) present.push_back(f);
  if (present.empty()) return bad_data("marker '" + capture.marker(marker).name + "' has no sample at all");
  std::size_t bridged = 0;
  std::size_t k = 0;  // present[k] is the first present frame >= f
  for (std::size_t f = 0; f < n; ++f) {
    while (k < present.size() && present[k] < f) ++k;
    if (k < present.size() && present[k] == f) continue;
    const std::size_t a = k == 0 ? present.front() : present[k - 1];
    const std::size_t b = k == present.size() ? present.back() : present[k];
    const double t = a == b ? 0.0 : double(f - a) / double(b - a);
    const Vector3d p = (1 - t) * capture.position(a, marker) + t * capture.position(b, marker);
    capture.set_position(f, marker, p, capture.fill(f, marker), capture.error_mm(f, marker));
    ++bridged;
  }
  return bridged;
}

Expected<Rig> compute_rig(const Capture& capture, const RigOptions& options) {
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const WingSet set, require_wing_set(capture));
  if (capture.n_frames() < 2) return bad_data("the capture needs at least 2 frames to animate");
  Capture c = capture;
  Rig rig;
  rig.rate_hz = capture.rate_hz();
  for (std::size_t m : {set.thorax, set.right, set.left}) {
    PAPILIO_TRY(const std::size_t bridged, bridge_gaps(c, m));
    rig.bridged_samples += bridged;
  }
  Vector3d forward(0, 0, 1);
  std::vector<double> lengths;
  for (std::size_t i = 0; i < c.n_frames(); ++i) {
    RigPose pose = pose_at(c, set, i, options, forward);
    if (!rig.poses.empty()) {
      make_continuous(pose.q_world_body, rig.poses.back().q_world_body);
      for (std::size_t w = 0; w < k_wing_count; ++w) make_continuous(pose.q_body_wing[w], rig.poses.back().q_body_wing[w]);
    }
    rig.poses.push_back(pose);
    lengths.push_back((c.position(i, set.right) - c.position(i, set.thorax)).norm());
    lengths.push_back((c.position(i, set.left) - c.position(i, set.thorax)).norm());
  }
  rig.forewing_length_mm = median(std::move(lengths));
  return rig;
}

}  // namespace papilio::report
