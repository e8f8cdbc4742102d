#include <papilio/fill/model_fill.hpp>

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include <papilio/core/spline.hpp>
#include <papilio/fill/residual_estimate.hpp>
#include <papilio/fill/spline_fill.hpp>
#include <papilio/fill/symmetric.hpp>

namespace papilio::fill {
namespace {

const Eigen::Vector3d k_nan3 = Eigen::Vector3d::Constant(k_nan);
// phi = w cubic + (1 - w) PCHIP, w = exp(-((cubic - PCHIP) / k)^2): the cubic spline where the two
// agree (smooth roll, as the released mirrored flights), PCHIP where the cubic overshoots (noisy,
// non-mirrored roll). k chosen on the random30 benchmark (docs/algorithms.md).
constexpr double k_roll_blend_rad = 0.25;

// Geometry shared by every step: body axes, reference normals and the interpolated roll.
struct Posture {
  std::vector<Eigen::Vector3d> axes;
  std::vector<Eigen::Vector3d> n_zero;
  std::vector<double> phi_rad;
  std::size_t roll_samples = 0;
};

bool measured(const Capture& c, std::size_t f, std::size_t m) { return is_measured(c.fill(f, m)) && !c.is_missing(f, m); }

// phi on frames with thorax and both wings measured, PCHIP across, held beyond the ends.
Posture build_posture(const Capture& c, const WingSet& ws, const FillOptions& options) {
  Posture p;
  p.axes = body_axes(c, ws.thorax, options.step_m);
  p.n_zero.resize(c.n_frames());
  std::vector<double> x, y;
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    p.n_zero[f] = reference_normal(p.axes[f], options.plane_height_mm);
    if (!measured(c, f, ws.thorax) || !measured(c, f, ws.right) || !measured(c, f, ws.left)) continue;
    const double phi = roll_from_wing_vector(p.axes[f], p.n_zero[f], c.position(f, ws.right), c.position(f, ws.left));
    if (std::isnan(phi)) continue;
    // Keep phi continuous: the plane is the same for phi and phi +- pi.
    double v = phi;
    if (!y.empty()) v += std::round((y.back() - v) / M_PI) * M_PI;
    x.push_back(double(f));
    y.push_back(v);
  }
  p.roll_samples = x.size();
  p.phi_rad.assign(c.n_frames(), k_nan);
  if (x.empty()) return p;
  const PiecewiseCubic cubic = make_cubic_spline(x, y), monotone = make_pchip(x, y);
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    const double t = std::clamp(double(f), x.front(), x.back());
    const double a = cubic(t), b = monotone(t);
    const double w = std::exp(-std::pow((a - b) / k_roll_blend_rad, 2));
    p.phi_rad[f] = w * a + (1.0 - w) * b;
  }
  return p;
}

// Mirror of `from` at frame f, NaN when the plane is undefined there or `from` is not measured.
Eigen::Vector3d mirror_at(const Capture& c, const Posture& p, std::size_t thorax, std::size_t from, std::size_t f) {
  if (!measured(c, f, from) || c.is_missing(f, thorax) || std::isnan(p.phi_rad[f]) || !p.n_zero[f].allFinite())
    return k_nan3;
  const Eigen::Vector3d n = actual_normal(p.axes[f], p.n_zero[f], p.phi_rad[f]);
  return mirror_point(c.position(f, from), c.position(f, thorax), n);
}

// Fills the frames `wanted` of `wing` as base + estimated residual, given the base everywhere.
std::size_t fill_from_base(Capture& c, std::size_t wing, const std::vector<Eigen::Vector3d>& base,
                           const std::vector<std::size_t>& wanted, double period, FillMethod how) {
  if (wanted.empty()) return 0;
  ResidualSeries s{std::vector<bool>(c.n_frames(), false), std::vector<Eigen::Vector3d>(c.n_frames(), k_nan3)};
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    if (!measured(c, f, wing) || !base[f].allFinite()) continue;
    s.known[f] = true;
    s.d[f] = c.position(f, wing) - base[f];
  }
  std::vector<ResidualEstimate> est = estimate_residual(s, wanted, period);
  std::size_t filled = 0;
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    est[i].from_mirror = true;
    if (!est[i].combined.allFinite()) continue;
    c.set_position(wanted[i], wing, base[wanted[i]] + est[i].combined, how, estimated_error_mm(est[i], period));
    ++filled;
  }
  return filled;
}

// One-wing frames of `wing` (missing while `other` is measured): mirror + residual.
std::size_t fill_one_wing(Capture& c, const Posture& p, std::size_t thorax, std::size_t wing, std::size_t other,
                          double period) {
  std::vector<Eigen::Vector3d> base(c.n_frames());
  std::vector<std::size_t> wanted;
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    base[f] = mirror_at(c, p, thorax, other, f);
    if (c.is_missing(f, wing) && base[f].allFinite()) wanted.push_back(f);
  }
  return fill_from_base(c, wing, base, wanted, period, FillMethod::model);
}

// What is still missing of `wing` (both wings missing, or no mirror there): the spline through
// its known samples (measured on the benchmark: better than thorax + residual over both-wing gaps),
// with the error estimate of thorax + residual compared with it. Frames beyond the wing's known
// range only with `extrapolate`.
void fill_rest_by_spline(Capture& c, std::size_t thorax, std::size_t wing, double period, bool extrapolate) {
  std::vector<Eigen::Vector3d> base(c.n_frames());
  std::vector<std::size_t> wanted;
  ResidualSeries s{std::vector<bool>(c.n_frames(), false), std::vector<Eigen::Vector3d>(c.n_frames(), k_nan3)};
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    base[f] = c.position(f, thorax);
    if (c.is_missing(f, wing) && base[f].allFinite()) wanted.push_back(f);
    if (!measured(c, f, wing) || !base[f].allFinite()) continue;
    s.known[f] = true;
    s.d[f] = c.position(f, wing) - base[f];
  }
  std::vector<ResidualEstimate> est = estimate_residual(s, wanted, period);
  spline_fill_marker(c, wing, extrapolate);
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    const std::size_t f = wanted[i];
    if (c.is_missing(f, wing)) continue;
    est[i].interpolated = c.position(f, wing) - base[f];
    c.set_error_mm(f, wing, estimated_error_mm(est[i], period));
  }
}

}  // namespace

double roll_from_wing_vector(const Eigen::Vector3d& axis, const Eigen::Vector3d& n_zero, const Eigen::Vector3d& r_r,
                             const Eigen::Vector3d& r_l) {
  if (!axis.allFinite() || !n_zero.allFinite() || !r_r.allFinite() || !r_l.allFinite()) return k_nan;
  const Eigen::Vector3d a = axis.normalized();
  const Eigen::Vector3d w = r_r - r_l;
  Eigen::Vector3d n = w - w.dot(a) * a;
  if (!(n.norm() > 1e-9 * (1.0 + w.norm()))) return k_nan;
  n.normalize();
  if (n.dot(n_zero) < 0.0) n = -n;
  return std::atan2(n_zero.cross(n).dot(a), n_zero.dot(n));
}

double flap_period_frames(const Capture& c, const WingSet& ws) {
  if (!(c.rate_hz() > 0.0)) return k_nan;
  const std::size_t wing = c.missing_count(ws.right) <= c.missing_count(ws.left) ? ws.right : ws.left;
  std::vector<double> height(c.n_frames(), k_nan);
  std::size_t finite = 0;
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    height[f] = c.series(wing, 2)[f] - c.series(ws.thorax, 2)[f];
    finite += std::isfinite(height[f]) ? 1 : 0;
  }
  const auto min_lag = std::size_t(std::max(2.0, std::floor(c.rate_hz() / 25.0)));
  auto max_lag = std::size_t(std::ceil(c.rate_hz() / 5.0));
  if (finite < min_lag * 2 + 20) return k_nan;
  max_lag = std::min(max_lag, c.n_frames() - 20);  // at least 20 pairs at the longest lag
  if (max_lag <= min_lag) return k_nan;
  return autocorrelation_period(height, min_lag, max_lag);
}

Expected<FillReport> model_fill(Capture& capture, const FillOptions& options) {
  PAPILIO_TRY(const WingSet ws, require_wing_set(capture));
  PAPILIO_CHECK(check_no_empty_wing_markers(capture));
  FillReport report;
  spline_fill_marker(capture, ws.thorax, options.extrapolate);
  const Posture posture = build_posture(capture, ws, options);
  const double period = flap_period_frames(capture, ws);
  if (std::isnan(period))
    report.notes.push_back("no wingbeat period found: gaps filled without the neighbouring-wingbeat estimate");
  else
    capture.metadata["fill.period_frames"] = fmt::format("{:.2f}", period);
  if (posture.roll_samples == 0)
    report.notes.push_back("no frame has the thorax and both wings measured: one-wing gaps filled from the thorax");
  // Both wings' one-wing frames are mirrored from the other's measured samples only.
  fill_one_wing(capture, posture, ws.thorax, ws.left, ws.right, period);
  fill_one_wing(capture, posture, ws.thorax, ws.right, ws.left, period);
  fill_rest_by_spline(capture, ws.thorax, ws.left, period, options.extrapolate);
  fill_rest_by_spline(capture, ws.thorax, ws.right, period, options.extrapolate);
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    if (m != ws.thorax) spline_fill_marker(capture, m, options.extrapolate);
  return report;
}

}  // namespace papilio::fill
