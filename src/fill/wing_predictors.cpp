#include <papilio/fill/wing_predictors.hpp>

#include <algorithm>
#include <cmath>

#include <papilio/core/parallel.hpp>
#include <papilio/core/spline.hpp>
#include <papilio/fill/model_fill.hpp>
#include <papilio/fill/symmetric.hpp>

namespace papilio::fill {
namespace {

const Eigen::Vector3d k_nan3 = Eigen::Vector3d::Constant(k_nan);
// phi = w cubic + (1 - w) PCHIP, w = exp(-((cubic - PCHIP) / k)^2): the cubic spline where the two
// agree (smooth roll, as the released mirrored flights), PCHIP where the cubic overshoots (noisy,
// non-mirrored roll). k chosen on the random30 benchmark (docs/algorithms.md).
constexpr double k_roll_blend_rad = 0.25;

std::size_t span_size(const FrameSpan& s) { return s.last - s.first + 1; }

// Knots each side of the frames a spline is read at: a knot's influence on a cubic spline decays
// by ~0.27 per (evenly spaced) knot, 0.27^16 ~ 1e-9 of the data's scale, so farther ones change
// nothing but the cost (as core's fill_gaps).
constexpr std::size_t k_window_knots = 16;

// Widens the span offsets [lo, hi] by k_window_knots offsets where `knot` holds on each side, or
// to the span's ends (0 and n - 1).
template <class Knot>
void widen_by_knots(std::size_t& lo, std::size_t& hi, std::size_t n, const Knot& knot) {
  for (std::size_t k = 0; k < k_window_knots && lo > 0;) k += knot(--lo) ? 1 : 0;
  for (std::size_t k = 0; k < k_window_knots && hi + 1 < n;) k += knot(++hi) ? 1 : 0;
}

// Where a mirror of the other wing is defined: the other wing measured, the thorax present, the
// reference plane defined.
constexpr std::uint8_t k_mirror_defined = WingContext::k_other_measured | WingContext::k_thorax_present | WingContext::k_plane;

// phi (rad) across a span from the frames with thorax, other wing and known wing, unwrapped by pi,
// held beyond the ends; empty without samples. Two interpolants across a run of unknown frames:
//   blended:  w cubic + (1 - w) PCHIP (below);
//   two-line: the lines through the last two known samples before and the first two after the
//             run, continued into it up to where they cross (exact for a piecewise-linear roll
//             with one kink inside the run, as the released mirrored flights have:
//             docs/algorithms.md); the blend where the lines do not cross inside the run.
class RollCurve {
 public:
  RollCurve() = default;
  // The curve where a mirror reads it: at the frames `at` (ascending, in the span) and at the
  // span's known frames without a measured roll (a filled thorax). Through the span's known roll
  // samples, at most k_window_knots beyond those frames each side: a knot's influence on the cubic
  // decays by ~0.27 per (evenly spaced) knot and a PCHIP piece reads two samples each side, so
  // there this is the curve through every sample of the span within about 1e-6 mm of the mirror
  // (measured: 5e-7 mm at most on the 1 M-frame capture), at a cost that follows them, not the span.
  RollCurve(const WingContext& c, const FrameSpan& s, std::span<const std::size_t> at) {
    if (at.empty()) return;
    const auto has_roll = [&](std::size_t i) { return s.known[i] && !std::isnan(c.raw_roll_rad[s.first + i]); };
    const auto reads_curve = [&](std::size_t i) {
      return s.known[i] && !has_roll(i) && c.has(s.first + i, k_mirror_defined);
    };
    std::size_t lo = at.front() - s.first, hi = at.back() - s.first;
    for (std::size_t i = lo; i <= hi; ++i) m_read_at_known = m_read_at_known || reads_curve(i);
    for (std::size_t i = 0; i < lo; ++i)
      if (reads_curve(i)) lo = i, m_read_at_known = true;
    for (std::size_t i = span_size(s); i-- > hi + 1;)
      if (reads_curve(i)) hi = i, m_read_at_known = true;
    widen_by_knots(lo, hi, span_size(s), has_roll);
    m_x.reserve(hi + 1 - lo), m_y.reserve(hi + 1 - lo);  // one allocation each, not a growth series
    for (std::size_t i = lo; i <= hi; ++i) {
      if (!has_roll(i)) continue;  // NaN unless thorax and other wing are measured too
      const double phi = c.raw_roll_rad[s.first + i];
      // The plane is the same for phi and phi +- pi: keep phi continuous.
      const double v = m_y.empty() ? phi : phi + std::round((m_y.back() - phi) / M_PI) * M_PI;
      m_x.push_back(double(s.first + i));
      m_y.push_back(v);
    }
    if (m_x.empty()) return;
    m_cubic = make_cubic_spline(m_x, m_y), m_monotone = make_pchip(m_x, m_y);
  }
  bool empty() const { return m_cubic.empty(); }
  // Whether a mirror reads the curve at a known frame of the span (one without a measured roll).
  // If not, a mirror's residual at the known frames does not depend on the interpolant.
  bool read_at_known_frames() const { return m_read_at_known; }

  double at(std::size_t frame) const {
    const double t = std::clamp(double(frame), m_x.front(), m_x.back());
    const double a = m_cubic(t), b = m_monotone(t);
    const double u = (a - b) / k_roll_blend_rad;
    const double w = std::exp(-u * u);
    return w * a + (1.0 - w) * b;
  }

  double two_line_at(std::size_t frame) const {
    const double t = double(frame);
    const auto next = std::size_t(std::lower_bound(m_x.begin(), m_x.end(), t) - m_x.begin());
    if (next < 2 || next + 1 >= m_x.size() || m_x[next] == t) return at(frame);
    const std::size_t a = next - 1, b = next;  // the known samples either side
    if (m_x[a] - m_x[a - 1] != 1.0 || m_x[b + 1] - m_x[b] != 1.0) return at(frame);
    const double slope_a = m_y[a] - m_y[a - 1], slope_b = m_y[b + 1] - m_y[b];
    if (slope_a == slope_b) return m_y[a] + slope_a * (t - m_x[a]);
    // The lines phi_a + slope_a (x - x_a) and phi_b + slope_b (x - x_b) cross at x_cross.
    const double x_cross = (m_y[b] - m_y[a] + slope_a * m_x[a] - slope_b * m_x[b]) / (slope_a - slope_b);
    if (!(x_cross >= m_x[a] && x_cross <= m_x[b])) return m_y[a] + (m_y[b] - m_y[a]) * (t - m_x[a]) / (m_x[b] - m_x[a]);
    return t <= x_cross ? m_y[a] + slope_a * (t - m_x[a]) : m_y[b] + slope_b * (t - m_x[b]);
  }

 private:
  std::vector<double> m_x, m_y;
  PiecewiseCubic m_cubic, m_monotone;
  bool m_read_at_known = false;
};

// The other wing at `frame` mirrored through the plane of roll phi (rad) about the thorax.
Eigen::Vector3d mirror_through(const WingContext& c, std::size_t frame, double phi) {
  const Eigen::Vector3d n = actual_normal(c.planes.axes[frame], c.planes.n_zero[frame], phi);
  return mirror_point(c.capture.position(frame, c.other), c.capture.position(frame, c.thorax), n);
}

// The mirror of the other wing through the plane of roll phi: defined where the other wing is
// measured, the thorax present and the reference plane defined, given a roll curve. At the span's
// known frames phi is the measured roll, the curve's own knot there (the same plane to rounding:
// phi and phi + pi give one plane); the curve gives it at the others.
struct MirrorBase {
  const WingContext& c;
  const FrameSpan& s;
  const RollCurve& roll;
  bool two_line = false;  // RollCurve::two_line_at instead of the blend

  bool defined(std::size_t f) const {
    return !roll.empty() && c.has(f, k_mirror_defined);
  }
  Eigen::Vector3d at(std::size_t f) const {
    const double measured = s.known[f - s.first] ? c.raw_roll_rad[f] : k_nan;
    return mirror_through(c, f, !std::isnan(measured) ? measured : two_line ? roll.two_line_at(f) : roll.at(f));
  }
};

// Residual estimates of `wing` - base at `at`, from the span's known frames where the base is
// defined; the base (MirrorBase or ThoraxBase) is computed only at the frames the estimate reads.
template <class Base>
std::vector<ResidualEstimate> residual_at(const Capture& c, std::size_t wing, const FrameSpan& s, const Base& base,
                                          std::span<const std::size_t> at, const ResidualOptions& options) {
  std::vector<bool> known(span_size(s), false);
  for (std::size_t i = 0; i < span_size(s); ++i) known[i] = s.known[i] && base.defined(s.first + i);
  // One pointer captured, so std::function keeps the callable inline instead of allocating it.
  const struct {
    const Capture& c;
    std::size_t wing;
    const FrameSpan& s;
    const Base& base;
  } from{c, wing, s, base};
  const ResidualSeries r(std::move(known), [p = &from](std::size_t i) {
    const std::size_t f = p->s.first + i;
    return Eigen::Vector3d(p->c.position(f, p->wing) - p->base.at(f));
  });
  std::vector<std::size_t> local(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) local[i] = at[i] - s.first;
  return estimate_residual(r, local, options);
}

// The thorax as the base: the template of the wing's neighbouring wingbeats.
struct ThoraxBase {
  const Capture& c;
  std::size_t thorax;
  bool defined(std::size_t f) const { return !c.is_missing(f, thorax); }
  Eigen::Vector3d at(std::size_t f) const { return c.position(f, thorax); }
};

// The knots that decide a spline at the frames `at`: the span's known frames, k_window_knots each
// side of `at`, and the span's first and last known frames.
// Empty with fewer than two known frames.
struct KnotWindow {
  std::vector<std::size_t> frames;
  double first_known = 0, last_known = 0;
};

KnotWindow knot_window(const FrameSpan& s, std::span<const std::size_t> at) {
  KnotWindow w;
  const std::size_t n = span_size(s);
  std::size_t first_known = 0, last_known = n;  // offsets
  while (first_known < n && !s.known[first_known]) ++first_known;
  while (last_known > first_known && !s.known[last_known - 1]) --last_known;
  if (first_known == n || last_known - 1 == first_known) return w;  // fewer than two knots
  --last_known;
  std::size_t lo = at.front() - s.first, hi = at.back() - s.first;
  widen_by_knots(lo, hi, n, [&](std::size_t i) { return bool(s.known[i]); });
  lo = std::max(lo, first_known), hi = std::min(hi, last_known);
  w.frames.reserve(hi + 1 - lo);
  for (std::size_t i = lo; i <= hi; ++i)
    if (s.known[i]) w.frames.push_back(s.first + i);
  w.first_known = double(s.first + first_known), w.last_known = double(s.first + last_known);
  return w;
}

// Not-a-knot splines of three series y[a] through the knots x (one elimination), at `at`; NaN
// outside (first, last).
std::vector<Eigen::Vector3d> splines_at(const std::vector<double>& x, const std::array<std::vector<double>, 3>& y,
                                        std::span<const std::size_t> at, double first, double last) {
  std::vector<Eigen::Vector3d> out(at.size(), k_nan3);
  std::vector<double> t(at.size()), v(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) t[i] = double(at[i]);
  const std::array<std::span<const double>, 3> ys{y[0], y[1], y[2]};
  const std::vector<PiecewiseCubic> splines = make_cubic_splines(x, ys);
  for (int a = 0; a < 3; ++a) {
    splines[std::size_t(a)].evaluate_sorted(t, v);
    for (std::size_t i = 0; i < at.size(); ++i)
      if (t[i] > first && t[i] < last) out[i][a] = v[i];
  }
  return out;
}

// Not-a-knot spline of the wing through its known frames; NaN outside them.
std::vector<Eigen::Vector3d> spline_at(const WingContext& c, const FrameSpan& s, std::span<const std::size_t> at) {
  const KnotWindow k = knot_window(s, at);
  if (k.frames.empty()) return std::vector<Eigen::Vector3d>(at.size(), k_nan3);
  std::vector<double> x;
  std::array<std::vector<double>, 3> y;
  x.reserve(k.frames.size());
  for (auto& axis : y) axis.reserve(k.frames.size());
  for (std::size_t f : k.frames) {
    const Eigen::Vector3d p = c.capture.position(f, c.wing);
    x.push_back(double(f));
    for (int a = 0; a < 3; ++a) y[a].push_back(p[a]);
  }
  return splines_at(x, y, at, k.first_known, k.last_known);
}

// The wing-to-thorax vector v (body frame) as (radius, sweep = asin(v_x / r), flap = atan2(v_z, v_y)):
// the flap angle about the body axis, the sweep along it. And back.
Eigen::Vector3d flap_coordinates(const Eigen::Vector3d& v) {
  const double r = v.norm();
  return {r, std::asin(std::clamp(v.x() / r, -1.0, 1.0)), std::atan2(v.z(), v.y())};
}
Eigen::Vector3d from_flap_coordinates(const Eigen::Vector3d& q) {
  const double across = q[0] * std::cos(q[1]);
  return {q[0] * std::sin(q[1]), across * std::cos(q[2]), across * std::sin(q[2])};
}

// The wing's not-a-knot spline in flap coordinates about the thorax (heading frame), through the
// known frames where the thorax and heading are defined: the wing sweeps an arc about its hinge,
// which a spline of x, y, z cuts short (docs/algorithms.md). NaN outside the known frames.
std::vector<Eigen::Vector3d> flap_spline_at(const WingContext& c, const FrameSpan& s, std::span<const std::size_t> at) {
  std::vector<Eigen::Vector3d> out(at.size(), k_nan3);
  const KnotWindow k = knot_window(s, at);
  std::vector<double> x;
  std::array<std::vector<double>, 3> y;
  x.reserve(k.frames.size());
  for (auto& axis : y) axis.reserve(k.frames.size());
  for (std::size_t f : k.frames) {
    const Eigen::Vector3d& q = c.flap_q[f];  // a knot is a known, so measured, sample
    if (!q.allFinite()) continue;
    const double flap = y[2].empty() ? q[2] : q[2] + std::round((y[2].back() - q[2]) / (2 * M_PI)) * 2 * M_PI;
    x.push_back(double(f));
    y[0].push_back(q[0]), y[1].push_back(q[1]), y[2].push_back(flap);
  }
  if (x.size() < 2) return out;
  const std::vector<Eigen::Vector3d> q = splines_at(x, y, at, k.first_known, k.last_known);
  for (std::size_t i = 0; i < at.size(); ++i) {
    if (!q[i].allFinite() || !c.has(at[i], WingContext::k_thorax_present)) continue;
    out[i] = c.capture.position(at[i], c.thorax) + heading_frame(c.planes.axes[at[i]]) * from_flap_coordinates(q[i]);
  }
  return out;
}

// base + residual (`periodic` or interpolated) at `at`; NaN where either is undefined.
template <class Base>
std::vector<Eigen::Vector3d> add_residual(const Base& base, const std::vector<ResidualEstimate>& est,
                                          std::span<const std::size_t> at, bool periodic) {
  std::vector<Eigen::Vector3d> out(at.size(), k_nan3);
  for (std::size_t i = 0; i < at.size(); ++i) {
    const Eigen::Vector3d& d = periodic ? est[i].periodic : est[i].interpolated;
    if (base.defined(at[i]) && d.allFinite()) out[i] = base.at(at[i]) + d;
  }
  return out;
}

// Share of measured roll samples whose two neighbours are measured too and lie on one line with it.
bool piecewise_linear(const std::vector<double>& roll_rad) {
  constexpr double k_tolerance_rad = 1e-6;
  std::size_t triples = 0, straight = 0;
  for (std::size_t f = 1; f + 1 < roll_rad.size(); ++f) {
    const double a = roll_rad[f - 1], b = roll_rad[f], c = roll_rad[f + 1];
    if (std::isnan(a) || std::isnan(b) || std::isnan(c)) continue;
    ++triples;
    // phi is defined modulo pi: the second difference of the unwrapped samples.
    const double ab = b - a - std::round((b - a) / M_PI) * M_PI, bc = c - b - std::round((c - b) / M_PI) * M_PI;
    straight += std::abs(bc - ab) < k_tolerance_rad ? 1 : 0;
  }
  return triples >= 10 && 2 * straight > triples;
}

}  // namespace

Eigen::Matrix3d heading_frame(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d x = Eigen::Vector3d(axis.x(), axis.y(), 0.0);
  Eigen::Matrix3d r = Eigen::Matrix3d::Constant(k_nan);
  if (!(x.norm() > 1e-9)) return r;
  r.col(0) = x.normalized();
  r.col(2) = Eigen::Vector3d::UnitZ();
  r.col(1) = r.col(2).cross(r.col(0));
  return r;
}

bool is_measured_sample(const Capture& capture, std::size_t frame, std::size_t marker) {
  return is_measured(capture.fill(frame, marker)) && !capture.is_missing(frame, marker);
}

WingContext::WingContext(const Capture& capture_, const BodyPlanes& planes_, std::size_t thorax_, std::size_t wing_,
                         std::size_t other_, double period_frames_)
    : capture(capture_), planes(planes_), thorax(thorax_), wing(wing_), other(other_), period_frames(period_frames_),
      flags(capture_.n_frames(), 0), raw_roll_rad(capture_.n_frames(), k_nan), flap_q(capture_.n_frames(), k_nan3) {
  parallel_blocks(capture.n_frames(), k_frames_per_block, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t f = lo; f < hi; ++f) {
      std::uint8_t bits = 0;
      if (is_measured_sample(capture, f, wing)) bits |= k_wing_measured;
      if (is_measured_sample(capture, f, other)) bits |= k_other_measured;
      if (is_measured_sample(capture, f, thorax)) bits |= k_thorax_measured;
      if (!capture.is_missing(f, thorax)) bits |= k_thorax_present;
      if (planes.n_zero[f].allFinite()) bits |= k_plane;
      flags[f] = bits;
      if (has(f, k_wing_measured | k_other_measured | k_thorax_measured))
        raw_roll_rad[f] = roll_from_wing_vector(planes.axes[f], planes.n_zero[f], capture.position(f, wing),
                                                capture.position(f, other));
      if (has(f, k_wing_measured | k_thorax_present)) {
        const Eigen::Matrix3d r = heading_frame(planes.axes[f]);
        const Eigen::Vector3d q =
            flap_coordinates(r.transpose() * (capture.position(f, wing) - capture.position(f, thorax)));
        if (q.allFinite() && q[0] > 0.0) flap_q[f] = q;
      }
    }
  });
  roll_is_piecewise_linear = piecewise_linear(raw_roll_rad);
}

BodyPlanes body_planes(const Capture& capture, std::size_t thorax, const FillOptions& options, double period_frames) {
  const AxisFit fit = choose_axis_fit(capture, thorax, options.step_m, period_frames);
  BodyPlanes p{fitted_body_axes(capture, thorax, options.step_m, fit.halfwidth_frames), {}, fit};
  p.n_zero.resize(p.axes.size());
  parallel_blocks(p.axes.size(), k_frames_per_block, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t f = lo; f < hi; ++f) p.n_zero[f] = reference_normal(p.axes[f], options.plane_height_mm);
  });
  return p;
}

std::vector<ResidualEstimate> thorax_residual_at(const Capture& capture, std::size_t thorax, std::size_t wing,
                                                const FrameSpan& span, std::span<const std::size_t> at,
                                                double period_frames, LocalScale scale) {
  return residual_at(capture, wing, span, ThoraxBase{capture, thorax}, at,
                     ResidualOptions{.period_frames = period_frames, .scale = scale});
}

WingPredictions predict_wing(const WingContext& context, const FrameSpan& span, std::span<const std::size_t> at,
                             Purpose purpose, PredictorSet predictors) {
  using enum WingPredictor;
  WingPredictions out;
  for (auto& v : out.value) v.assign(at.size(), k_nan3);
  const bool mirrors = contains(predictors, mirror_residual) || contains(predictors, mirror_periodic) ||
                       contains(predictors, mirror_two_line);
  const RollCurve roll = mirrors ? RollCurve(context, span, at) : RollCurve();
  if (contains(predictors, mirror_residual) || contains(predictors, mirror_periodic)) {
    const MirrorBase mirror{context, span, roll};
    // The periodic estimate only where it is read: by mirror_periodic, or by the error estimate.
    const ResidualOptions options{
        .period_frames = context.period_frames,
        .periodic = contains(predictors, mirror_periodic) || purpose == Purpose::error_estimate,
        .harmonics = true,
        .scale = purpose == Purpose::error_estimate ? LocalScale::compute : LocalScale::skip};
    out.mirror = residual_at(context.capture, context.wing, span, mirror, at, options);
    if (contains(predictors, mirror_residual)) out.value[std::size_t(mirror_residual)] = add_residual(mirror, out.mirror, at, false);
    if (contains(predictors, mirror_periodic)) out.value[std::size_t(mirror_periodic)] = add_residual(mirror, out.mirror, at, true);
  }
  if (contains(predictors, mirror_two_line)) {
    const MirrorBase kinked{context, span, roll, true};
    // The kinked mirror differs from the blended one only where it reads the roll curve. Unless
    // that is at a known frame, both residuals agree at every known frame of the span, and so do
    // their interpolated estimates: the blend's is reused.
    const bool same_residual = !out.mirror.empty() && !roll.read_at_known_frames();
    const ResidualOptions options{.period_frames = context.period_frames, .periodic = false, .harmonics = true,
                                  .scale = LocalScale::skip};
    out.value[std::size_t(mirror_two_line)] = add_residual(
        kinked, same_residual ? out.mirror : residual_at(context.capture, context.wing, span, kinked, at, options), at,
        false);
  }
  if (contains(predictors, spline)) out.value[std::size_t(spline)] = spline_at(context, span, at);
  if (contains(predictors, flap_spline)) out.value[std::size_t(flap_spline)] = flap_spline_at(context, span, at);
  if (contains(predictors, template_beat)) {
    const ThoraxBase thorax{context.capture, context.thorax};
    out.value[std::size_t(template_beat)] = add_residual(
        thorax, thorax_residual_at(context.capture, context.thorax, context.wing, span, at, context.period_frames,
                                   LocalScale::skip),
        at, true);
  }
  return out;
}

}  // namespace papilio::fill
