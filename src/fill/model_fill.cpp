#include <papilio/fill/model_fill.hpp>

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/core.h>

#include <papilio/core/parallel.hpp>
#include <papilio/core/spline.hpp>
#include <papilio/fill/gap_select.hpp>
#include <papilio/fill/residual_estimate.hpp>
#include <papilio/fill/spline_fill.hpp>
#include <papilio/fill/symmetric.hpp>

namespace papilio::fill {
namespace {

const Eigen::Vector3d k_nan3 = Eigen::Vector3d::Constant(k_nan);

bool measured(const Capture& c, std::size_t f, std::size_t m) { return is_measured_sample(c, f, m); }

// Frames a run [first, last] and its predictors look at: the run plus twice the longer of its length
// and a wingbeat each side, as the cross-check's windows (gap_select.cpp). Every predictor is local
// at that reach: PCHIP and the periodic residual by construction, the cubic splines because a
// knot's influence decays by ~0.27 per knot, so the result equals the whole-capture fit to
// rounding, at a cost that follows the gaps instead of the capture's length.
FrameSpan run_span(const Capture& c, std::size_t wing, std::size_t first, std::size_t last, double period) {
  const std::size_t length = last - first + 1;
  const std::size_t reach = 2 * std::max(length, std::isfinite(period) ? std::size_t(period) : std::size_t(50));
  FrameSpan span;
  span.first = first > reach ? first - reach : 0;
  span.last = std::min(c.n_frames() - 1, last + reach);
  span.known.resize(span.last - span.first + 1);
  for (std::size_t f = span.first; f <= span.last; ++f) span.known[f - span.first] = measured(c, f, wing);
  return span;
}

// [i0, i1] index ranges of the runs of consecutive frames in `frames` (ascending).
std::vector<std::pair<std::size_t, std::size_t>> consecutive_runs(const std::vector<std::size_t>& frames) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t i0 = 0; i0 < frames.size();) {
    std::size_t i1 = i0;
    while (i1 + 1 < frames.size() && frames[i1 + 1] == frames[i1] + 1) ++i1;
    runs.emplace_back(i0, i1);
    i0 = i1 + 1;
  }
  return runs;
}

// One filled sample: position (mm) and estimated error (mm); NaN position = left missing.
struct FilledSample {
  Eigen::Vector3d position;
  double error_mm = k_nan;
};

// The run frames[0..] of consecutive wanted frames, filled by the predictors weighted by the
// cross-check. Reads measured samples only, so runs can be computed in parallel.
std::vector<FilledSample> fill_run(const WingContext& ctx, std::span<const std::size_t> frames,
                                   const ModelFillConfig& config) {
  GapWeights w;
  if (config.only) w.weight[std::size_t(*config.only)] = 1.0;
  else w = cross_check_weights(ctx, frames.front(), frames.back());
  const FrameSpan span = run_span(ctx.capture, ctx.wing, frames.front(), frames.back(), ctx.period_frames);
  WingPredictions p = predict_wing(ctx, span, frames, Purpose::fill);
  std::vector<FilledSample> out(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    std::array<Eigen::Vector3d, k_n_predictors> values;
    for (std::size_t k = 0; k < k_n_predictors; ++k) values[k] = p.value[k][i];
    out[i].position = weighted_prediction(w, values);
    p.mirror[i].from_mirror = true;
    out[i].error_mm = estimated_error_mm(p.mirror[i], ctx.period_frames);
  }
  return out;
}

bool has_complete_frame(const Capture& c, const WingSet& ws) {
  for (std::size_t f = 0; f < c.n_frames(); ++f)
    if (measured(c, f, ws.thorax) && measured(c, f, ws.right) && measured(c, f, ws.left)) return true;
  return false;
}

// One-wing frames of `wing` (missing while `other` is measured): every predictor over the whole
// capture, weighted per gap by the cross-check.
void fill_one_wing(Capture& c, const BodyPlanes& planes, std::size_t thorax, std::size_t wing, std::size_t other,
                   double period, const ModelFillConfig& config) {
  const WingContext ctx{c, planes, thorax, wing, other, period};
  std::vector<std::size_t> wanted;
  for (std::size_t f = 0; f < c.n_frames(); ++f)
    if (c.is_missing(f, wing) && measured(c, f, other) && !c.is_missing(f, thorax)) wanted.push_back(f);
  const std::vector<std::pair<std::size_t, std::size_t>> runs = consecutive_runs(wanted);
  // Every run reads measured samples only: all are computed in parallel, then written.
  std::vector<std::vector<FilledSample>> filled(runs.size());
  parallel_for(runs.size(), 0, [&](std::size_t r) {
    const auto [i0, i1] = runs[r];
    filled[r] = fill_run(ctx, std::span<const std::size_t>(wanted).subspan(i0, i1 - i0 + 1), config);
  });
  for (std::size_t r = 0; r < runs.size(); ++r)
    for (std::size_t i = 0; i < filled[r].size(); ++i)
      if (filled[r][i].position.allFinite())
        c.set_position(wanted[runs[r].first + i], wing, filled[r][i].position, FillMethod::model, filled[r][i].error_mm);
}

// The residual estimates (wing - thorax) of the run frames[0..], from the span around it.
std::vector<ResidualEstimate> thorax_residual_run(const Capture& c, std::size_t thorax, std::size_t wing,
                                                  std::span<const std::size_t> frames, double period) {
  const FrameSpan span = run_span(c, wing, frames.front(), frames.back(), period);
  return thorax_residual_at(c, thorax, wing, span, frames, period, LocalScale::compute);
}

// What is still missing of `wing` (both wings missing, or no mirror there): the spline through
// its known samples (measured on the benchmark: better than thorax + residual over both-wing gaps),
// with the error estimate of thorax + residual compared with it. Frames beyond the wing's known
// range only with `extrapolate`.
void fill_rest_by_spline(Capture& c, std::size_t thorax, std::size_t wing, double period, bool extrapolate) {
  std::vector<std::size_t> wanted;
  for (std::size_t f = 0; f < c.n_frames(); ++f)
    if (c.is_missing(f, wing) && !c.is_missing(f, thorax)) wanted.push_back(f);
  const std::vector<std::pair<std::size_t, std::size_t>> runs = consecutive_runs(wanted);
  spline_fill_marker(c, wing, extrapolate);  // the fill record keeps the known set: measured only
  std::vector<double> error_mm(wanted.size(), k_nan);
  parallel_for(runs.size(), 0, [&](std::size_t r) {
    const auto [i0, i1] = runs[r];
    const auto frames = std::span<const std::size_t>(wanted).subspan(i0, i1 - i0 + 1);
    std::vector<ResidualEstimate> est = thorax_residual_run(c, thorax, wing, frames, period);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (c.is_missing(frames[i], wing)) continue;
      est[i].interpolated = c.position(frames[i], wing) - c.position(frames[i], thorax);
      error_mm[i0 + i] = estimated_error_mm(est[i], period);
    }
  });
  for (std::size_t i = 0; i < wanted.size(); ++i)
    if (!c.is_missing(wanted[i], wing)) c.set_error_mm(wanted[i], wing, error_mm[i]);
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
  return model_fill(capture, options, ModelFillConfig{});
}

Expected<FillReport> model_fill(Capture& capture, const FillOptions& options, const ModelFillConfig& config) {
  PAPILIO_TRY(const WingSet ws, require_wing_set(capture));
  PAPILIO_CHECK(check_no_empty_wing_markers(capture));
  FillReport report;
  spline_fill_marker(capture, ws.thorax, options.extrapolate);
  const BodyPlanes planes = body_planes(capture, ws.thorax, options);
  if (!has_complete_frame(capture, ws))
    report.notes.push_back("no frame has the thorax and both wings measured: one-wing gaps filled without the mirror");
  const double period = flap_period_frames(capture, ws);
  if (std::isnan(period))
    report.notes.push_back("no wingbeat period found: gaps filled without the neighbouring-wingbeat estimate");
  else
    capture.metadata["fill.period_frames"] = fmt::format("{:.2f}", period);
  // Both wings' one-wing frames are mirrored from the other's measured samples only.
  fill_one_wing(capture, planes, ws.thorax, ws.left, ws.right, period, config);
  fill_one_wing(capture, planes, ws.thorax, ws.right, ws.left, period, config);
  fill_rest_by_spline(capture, ws.thorax, ws.left, period, options.extrapolate);
  fill_rest_by_spline(capture, ws.thorax, ws.right, period, options.extrapolate);
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    if (m != ws.thorax) spline_fill_marker(capture, m, options.extrapolate);
  return report;
}

}  // namespace papilio::fill
