#include <papilio/fill/symmetric.hpp>

#include <cmath>

#include <fmt/core.h>

#include <papilio/core/parallel.hpp>
#include <papilio/core/spline.hpp>
#include <papilio/fill/spline_fill.hpp>

namespace papilio::fill {
namespace {

const Eigen::Vector3d k_nan3 = Eigen::Vector3d::Constant(k_nan);

bool is_finite(const Eigen::Vector3d& v) { return v.allFinite(); }

// Frames where the thorax and both wings were measured, with their roll angle.
struct RollSamples {
  std::vector<double> frames;
  std::vector<double> phi_rad;
};

RollSamples measure_roll(const Capture& c, const WingSet& ws, const std::vector<Eigen::Vector3d>& axes,
                         double plane_height_mm) {
  RollSamples samples;
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    if (!is_measured(c.fill(f, ws.thorax)) || !is_measured(c.fill(f, ws.right)) || !is_measured(c.fill(f, ws.left)))
      continue;
    const Eigen::Vector3d n_zero = reference_normal(axes[f], plane_height_mm);
    const double phi = roll_angle(axes[f], n_zero, c.position(f, ws.thorax), c.position(f, ws.right),
                                  c.position(f, ws.left));
    if (std::isnan(phi)) continue;
    samples.frames.push_back(double(f));
    samples.phi_rad.push_back(phi);
  }
  return samples;
}

// phi at every frame: spline through the measured samples, held at the nearest one outside them.
std::vector<double> roll_everywhere(const RollSamples& samples, std::size_t n_frames) {
  std::vector<double> phi(n_frames, k_nan);
  if (samples.frames.empty()) return phi;
  const PiecewiseCubic spline = make_cubic_spline(samples.frames, samples.phi_rad);
  std::vector<double> t(n_frames);
  for (std::size_t f = 0; f < n_frames; ++f)
    t[f] = std::clamp(double(f), samples.frames.front(), samples.frames.back());
  spline.evaluate_sorted(t, phi);
  return phi;
}

// Mirrors `from` into the missing `to` at every frame where exactly that one is missing.
std::size_t mirror_wing(Capture& c, std::size_t thorax, std::size_t from, std::size_t to,
                        const std::vector<Eigen::Vector3d>& axes, const std::vector<double>& phi,
                        double plane_height_mm) {
  std::size_t filled = 0;
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    if (!c.is_missing(f, to) || c.is_missing(f, from) || c.is_missing(f, thorax) || std::isnan(phi[f])) continue;
    const Eigen::Vector3d n_zero = reference_normal(axes[f], plane_height_mm);
    if (!is_finite(n_zero)) continue;
    const Eigen::Vector3d n = actual_normal(axes[f], n_zero, phi[f]);
    c.set_position(f, to, mirror_point(c.position(f, from), c.position(f, thorax), n), FillMethod::symmetry);
    ++filled;
  }
  return filled;
}

// Frames where `wing` is missing while `other` is not: those mirroring should fill. Kept instead of a
// copy of the capture (which doubled --method paper's peak memory).
std::vector<std::size_t> one_wing_frames(const Capture& c, std::size_t wing, std::size_t other) {
  std::vector<std::size_t> frames;
  for (std::size_t f = 0; f < c.n_frames(); ++f)
    if (c.is_missing(f, wing) && !c.is_missing(f, other)) frames.push_back(f);
  return frames;
}

// How many of `frames` are still missing in `wing`: the one-wing frames that could not be mirrored.
std::size_t count_unmirrored(const Capture& after, const std::vector<std::size_t>& frames, std::size_t wing) {
  std::size_t n = 0;
  for (const std::size_t f : frames) n += after.is_missing(f, wing) ? 1 : 0;
  return n;
}

}  // namespace

std::vector<Eigen::Vector3d> body_axes(const Capture& capture, std::size_t thorax, std::size_t step_m) {
  std::vector<Eigen::Vector3d> axes(capture.n_frames(), k_nan3);
  const FiniteRange known = finite_range(capture.series(thorax, 0));
  if (known.empty()) return axes;
  parallel_blocks(known.last - known.first + 1, k_frames_per_block, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t f = known.first + lo; f < known.first + hi; ++f) {
      if (capture.is_missing(f, thorax)) continue;
      std::size_t start = f;
      if (start + step_m > known.last) start = known.last >= known.first + step_m ? known.last - step_m : known.first;
      const std::size_t end = std::min(start + step_m, known.last);
      const Eigen::Vector3d axis = capture.position(end, thorax) - capture.position(start, thorax);
      if (is_finite(axis) && axis.squaredNorm() > 0.0) axes[f] = axis;
    }
  });
  return axes;
}

Eigen::Vector3d reference_normal(const Eigen::Vector3d& axis, double plane_height_mm) {
  const Eigen::Vector3d n = axis.cross(plane_height_mm * k_up);
  const double norm = n.norm();
  // A vertical axis (or NaN) leaves the vertical plane undefined.
  if (!(norm > 1e-12 * axis.norm() * plane_height_mm)) return k_nan3;
  return n / norm;
}

double roll_angle(const Eigen::Vector3d& axis, const Eigen::Vector3d& n_zero, const Eigen::Vector3d& r_t,
                  const Eigen::Vector3d& r_r, const Eigen::Vector3d& r_l) {
  const Eigen::Vector3d mid = 0.5 * (r_r + r_l) - r_t;
  Eigen::Vector3d n_actual = axis.cross(mid);
  const double norm = n_actual.norm();
  if (!(norm > 1e-9 * axis.norm() * (1.0 + mid.norm())) || !is_finite(n_zero)) return k_nan;
  n_actual /= norm;
  if (n_actual.dot(n_zero) < 0.0) n_actual = -n_actual;  // same side as n_zero: phi in (-pi/2, pi/2)
  const Eigen::Vector3d a = axis.normalized();
  return std::atan2(n_zero.cross(n_actual).dot(a), n_zero.dot(n_actual));
}

Eigen::Vector3d actual_normal(const Eigen::Vector3d& axis, const Eigen::Vector3d& n_zero, double phi_rad) {
  // Rodrigues' rotation of n_zero about the unit body axis; n_zero is perpendicular to the axis,
  // so the axial term vanishes.
  const Eigen::Vector3d a = axis.normalized();
  return std::cos(phi_rad) * n_zero + std::sin(phi_rad) * a.cross(n_zero);
}

Eigen::Vector3d mirror_point(const Eigen::Vector3d& p, const Eigen::Vector3d& r_t, const Eigen::Vector3d& n) {
  const double d = (p - r_t).dot(n);  // Eq. 3: signed distance of p from the plane
  return p - 2.0 * d * n;             // Eq. 2, with the sign that makes it a reflection
}

Expected<FillReport> paper_fill(Capture& capture, const FillOptions& options) {
  PAPILIO_TRY(const WingSet ws, require_wing_set(capture));
  PAPILIO_CHECK(check_no_empty_wing_markers(capture));
  FillReport report;
  const std::vector<std::size_t> one_wing_left = one_wing_frames(capture, ws.left, ws.right);
  const std::vector<std::size_t> one_wing_right = one_wing_frames(capture, ws.right, ws.left);
  spline_fill_marker(capture, ws.thorax, options.extrapolate);
  const std::vector<Eigen::Vector3d> axes = body_axes(capture, ws.thorax, options.step_m);
  const RollSamples roll = measure_roll(capture, ws, axes, options.plane_height_mm);
  if (roll.frames.empty())
    report.notes.push_back("no frame has the thorax and both wings measured: roll angle unknown, "
                           "one-wing gaps filled by spline instead of mirroring");
  const std::vector<double> phi = roll_everywhere(roll, capture.n_frames());
  mirror_wing(capture, ws.thorax, ws.right, ws.left, axes, phi, options.plane_height_mm);
  mirror_wing(capture, ws.thorax, ws.left, ws.right, axes, phi, options.plane_height_mm);
  for (std::size_t wing : {ws.left, ws.right}) {
    const std::vector<std::size_t>& frames = wing == ws.left ? one_wing_left : one_wing_right;
    if (const std::size_t n = count_unmirrored(capture, frames, wing); n > 0 && !roll.frames.empty())
      report.notes.push_back(fmt::format("marker '{}': {} one-wing frames could not be mirrored (no thorax or "
                                         "body axis there)", capture.marker(wing).name, n));
  }
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    if (m != ws.thorax) spline_fill_marker(capture, m, options.extrapolate);
  return report;
}

}  // namespace papilio::fill
