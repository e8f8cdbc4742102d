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

// phi (rad) across a span from the frames with thorax, other wing and known wing, unwrapped by pi,
// blended cubic/PCHIP, held beyond the ends; empty without samples.
class RollCurve {
 public:
  RollCurve(const WingContext& c, const FrameSpan& s) {
    std::vector<double> x, y;
    x.reserve(span_size(s)), y.reserve(span_size(s));  // one allocation each, not a growth series
    for (std::size_t i = 0; i < span_size(s); ++i) {
      const std::size_t f = s.first + i;
      if (!s.known[i]) continue;
      const double phi = c.raw_roll_rad[f];  // NaN unless thorax and other wing are measured too
      if (std::isnan(phi)) continue;
      // The plane is the same for phi and phi +- pi: keep phi continuous.
      const double v = y.empty() ? phi : phi + std::round((y.back() - phi) / M_PI) * M_PI;
      x.push_back(double(f));
      y.push_back(v);
    }
    if (x.empty()) return;
    m_cubic = make_cubic_spline(x, y), m_monotone = make_pchip(x, y);
    m_first = x.front(), m_last = x.back();
  }
  bool empty() const { return m_cubic.empty(); }

  double at(std::size_t frame) const {
    const double t = std::clamp(double(frame), m_first, m_last);
    const double a = m_cubic(t), b = m_monotone(t);
    const double u = (a - b) / k_roll_blend_rad;
    const double w = std::exp(-u * u);
    return w * a + (1.0 - w) * b;
  }

 private:
  PiecewiseCubic m_cubic, m_monotone;
  double m_first = 0, m_last = 0;
};

// The mirror of the other wing through the plane of roll phi: defined where the other wing is
// measured, the thorax present and the reference plane defined, given a roll curve.
struct MirrorBase {
  const WingContext& c;
  RollCurve roll;

  bool defined(std::size_t f) const {
    return !roll.empty() && c.has(f, WingContext::k_other_measured | WingContext::k_thorax_present | WingContext::k_plane);
  }
  Eigen::Vector3d at(std::size_t f) const {
    const Eigen::Vector3d n = actual_normal(c.planes.axes[f], c.planes.n_zero[f], roll.at(f));
    return mirror_point(c.capture.position(f, c.other), c.capture.position(f, c.thorax), n);
  }
};

// Residual estimates of `wing` - base at `at`, from the span's known frames where the base is
// defined; the base (MirrorBase or ThoraxBase) is computed only at the frames the estimate reads.
template <class Base>
std::vector<ResidualEstimate> residual_at(const Capture& c, std::size_t wing, const FrameSpan& s, const Base& base,
                                          std::span<const std::size_t> at, double period_frames, LocalScale scale) {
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
  return estimate_residual(r, local, period_frames, scale);
}

// The thorax as the base: the template of the wing's neighbouring wingbeats.
struct ThoraxBase {
  const Capture& c;
  std::size_t thorax;
  bool defined(std::size_t f) const { return !c.is_missing(f, thorax); }
  Eigen::Vector3d at(std::size_t f) const { return c.position(f, thorax); }
};

// Not-a-knot spline of the wing through its known frames; NaN outside them. Only 32 knots each side
// of the queried frames: a knot's influence on a cubic spline decays by ~0.27 per knot, so farther
// ones change nothing but the cost (as core's fill_gaps).
std::vector<Eigen::Vector3d> spline_at(const WingContext& c, const FrameSpan& s, std::span<const std::size_t> at) {
  std::vector<Eigen::Vector3d> out(at.size(), k_nan3);
  const std::size_t n = span_size(s);
  std::size_t first_known = 0, last_known = n;  // the span's first and last known frames (offsets)
  while (first_known < n && !s.known[first_known]) ++first_known;
  while (last_known > first_known && !s.known[last_known - 1]) --last_known;
  if (first_known == n || last_known - 1 == first_known) return out;  // fewer than two knots
  --last_known;
  constexpr std::size_t k_window_knots = 32;
  std::size_t lo = at.front() - s.first, hi = at.back() - s.first;
  for (std::size_t k = 0; k < k_window_knots && lo > first_known; ++k)
    do --lo;
    while (!s.known[lo]);
  for (std::size_t k = 0; k < k_window_knots && hi < last_known; ++k)
    do ++hi;
    while (!s.known[hi]);
  std::vector<double> x;
  std::array<std::vector<double>, 3> y;
  const std::size_t most = std::min(hi, last_known) + 1 - std::max(lo, first_known);
  x.reserve(most);
  for (auto& axis : y) axis.reserve(most);
  for (std::size_t i = std::max(lo, first_known); i <= std::min(hi, last_known); ++i) {
    if (!s.known[i]) continue;
    const Eigen::Vector3d p = c.capture.position(s.first + i, c.wing);
    x.push_back(double(s.first + i));
    for (int a = 0; a < 3; ++a) y[a].push_back(p[a]);
  }
  std::vector<double> t(at.size()), v(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) t[i] = double(at[i]);
  const double x_first = double(s.first + first_known), x_last = double(s.first + last_known);
  const std::array<std::span<const double>, 3> ys{y[0], y[1], y[2]};
  const std::vector<PiecewiseCubic> splines = make_cubic_splines(x, ys);  // one elimination, three axes
  for (int a = 0; a < 3; ++a) {
    splines[std::size_t(a)].evaluate_sorted(t, v);
    for (std::size_t i = 0; i < at.size(); ++i)
      if (t[i] > x_first && t[i] < x_last) out[i][a] = v[i];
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

}  // namespace

bool is_measured_sample(const Capture& capture, std::size_t frame, std::size_t marker) {
  return is_measured(capture.fill(frame, marker)) && !capture.is_missing(frame, marker);
}

WingContext::WingContext(const Capture& capture_, const BodyPlanes& planes_, std::size_t thorax_, std::size_t wing_,
                         std::size_t other_, double period_frames_)
    : capture(capture_), planes(planes_), thorax(thorax_), wing(wing_), other(other_), period_frames(period_frames_),
      flags(capture_.n_frames(), 0), raw_roll_rad(capture_.n_frames(), k_nan) {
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
    }
  });
}

BodyPlanes body_planes(const Capture& capture, std::size_t thorax, const FillOptions& options) {
  BodyPlanes p{body_axes(capture, thorax, options.step_m), {}};
  p.n_zero.resize(p.axes.size());
  parallel_blocks(p.axes.size(), k_frames_per_block, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t f = lo; f < hi; ++f) p.n_zero[f] = reference_normal(p.axes[f], options.plane_height_mm);
  });
  return p;
}

std::vector<ResidualEstimate> thorax_residual_at(const Capture& capture, std::size_t thorax, std::size_t wing,
                                                const FrameSpan& span, std::span<const std::size_t> at,
                                                double period_frames, LocalScale scale) {
  return residual_at(capture, wing, span, ThoraxBase{capture, thorax}, at, period_frames, scale);
}

WingPredictions predict_wing(const WingContext& context, const FrameSpan& span, std::span<const std::size_t> at,
                             Purpose purpose) {
  WingPredictions out;
  const MirrorBase mirror{context, RollCurve(context, span)};
  const LocalScale scale = purpose == Purpose::fill ? LocalScale::compute : LocalScale::skip;
  out.mirror = residual_at(context.capture, context.wing, span, mirror, at, context.period_frames, scale);
  using enum WingPredictor;
  out.value[std::size_t(mirror_residual)] = add_residual(mirror, out.mirror, at, false);
  out.value[std::size_t(mirror_periodic)] = add_residual(mirror, out.mirror, at, true);
  out.value[std::size_t(spline)] = spline_at(context, span, at);
  const ThoraxBase thorax{context.capture, context.thorax};
  out.value[std::size_t(template_beat)] = add_residual(
      thorax, thorax_residual_at(context.capture, context.thorax, context.wing, span, at, context.period_frames,
                                 LocalScale::skip),
      at, true);
  return out;
}

}  // namespace papilio::fill
