#include <papilio/fill/model_fill.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>

#include <fmt/core.h>

#include <papilio/core/parallel.hpp>
#include <papilio/core/spline.hpp>
#include <papilio/fill/denoise.hpp>
#include <papilio/fill/error_calibration.hpp>
#include <papilio/fill/gap_select.hpp>
#include <papilio/fill/hankel_predictor.hpp>
#include <papilio/fill/residual_estimate.hpp>
#include <papilio/fill/spline_fill.hpp>
#include <papilio/fill/symmetric.hpp>

#include "fill/run_plan.hpp"

namespace papilio::fill {
namespace {

const Eigen::Vector3d k_nan3 = Eigen::Vector3d::Constant(k_nan);

bool measured(const Capture& c, std::size_t f, std::size_t m) { return is_measured_sample(c, f, m); }

// Frames a run [first, last] and its predictors look at: the run plus twice the longer of its length
// and a wingbeat each side, as the cross-check's windows (gap_select.cpp). Every predictor is local
// at that reach: PCHIP and the periodic residual by construction, the cubic splines because a
// knot's influence decays by ~0.27 per knot, so the result equals the whole-capture fit to
// rounding, at a cost that follows the gaps instead of the capture's length.
// `measured(f)`: whether the wing's sample at frame f is measured.
template <class Measured>
FrameSpan span_around(std::size_t n_frames, std::size_t first, std::size_t last, double period, const Measured& measured) {
  const std::size_t length = last - first + 1;
  const std::size_t reach = 2 * std::max(length, std::isfinite(period) ? std::size_t(period) : std::size_t(50));
  FrameSpan span;
  span.first = first > reach ? first - reach : 0;
  span.last = std::min(n_frames - 1, last + reach);
  span.known.resize(span.last - span.first + 1);
  for (std::size_t f = span.first; f <= span.last; ++f) span.known[f - span.first] = measured(f);
  return span;
}
FrameSpan run_span(const Capture& c, std::size_t wing, std::size_t first, std::size_t last, double period) {
  return span_around(c.n_frames(), first, last, period, [&](std::size_t f) { return measured(c, f, wing); });
}
// The same from the context's cached flags (the wing's measured samples never change in the fill).
FrameSpan run_span(const WingContext& ctx, std::size_t first, std::size_t last) {
  return span_around(ctx.capture.n_frames(), first, last, ctx.period_frames,
                     [&](std::size_t f) { return ctx.has(f, WingContext::k_wing_measured); });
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

// The positions of the run frames[0..] of consecutive wanted frames: the predictors of `spec` on
// `ctx` weighted by the cross-check on `check_ctx` (or config.only alone); NaN where left missing.
// Reads measured samples only, so runs can be computed in parallel.
std::vector<Eigen::Vector3d> predict_run(const WingContext& ctx, const WingContext& check_ctx,
                                         std::span<const std::size_t> frames, const CrossCheckSpec& spec,
                                         const ModelFillConfig& config, std::vector<HiddenSample>* hidden) {
  GapWeights w;
  if (config.only) w.weight[std::size_t(*config.only)] = 1.0;
  else {
    CrossCheck check = cross_check(check_ctx, frames.front(), frames.back(), spec, hidden != nullptr);
    w = check.weights;
    if (hidden) *hidden = std::move(check.hidden);
  }
  const FrameSpan span = run_span(ctx, frames.front(), frames.back());
  // Only the predictors with a weight: weighted_prediction ignores the others' values (a gap with
  // too few scored frames takes the default alone: half the gaps of the 1 M-frame benchmark
  // capture).
  PredictorSet weighted = 0;
  for (std::size_t k = 0; k < k_n_predictors; ++k)
    if (w.weight[k] > 0) weighted |= predictor_bit(WingPredictor(k));
  const WingPredictions p = predict_wing(ctx, span, frames, Purpose::predict, weighted);
  std::vector<Eigen::Vector3d> out(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    std::array<Eigen::Vector3d, k_n_predictors> values;
    for (std::size_t k = 0; k < k_n_predictors; ++k) values[k] = p.value[k][i];
    out[i] = weighted_prediction(w, values);
  }
  return out;
}

// The one-wing run frames[0..], predicted from `ctx` and cross-checked on `check_ctx` (the same
// wing, on the capture as measured where ctx reads its denoised view). `other_ctx`: the other
// wing's on the capture, for the cross-check's phase factor (nullptr: none).
std::vector<Eigen::Vector3d> fill_run(const WingContext& ctx, const WingContext& check_ctx, const WingContext* other_ctx,
                                      std::span<const std::size_t> frames, const ModelFillConfig& config,
                                      const RunPlan& plan, std::vector<HiddenSample>* hidden) {
  const CrossCheckSpec spec{k_all_predictors, check_ctx.default_predictor(), true, plan.n_windows(), other_ctx,
                            plan.skip_unscorable()};
  return predict_run(ctx, check_ctx, frames, spec, config, hidden);
}

// Fills one run of consecutive frames; writes the cross-check's hidden samples to `hidden` when
// it is not null.
using RunFill = std::function<std::vector<Eigen::Vector3d>(std::span<const std::size_t>, std::vector<HiddenSample>*)>;

// A both-wing gap of at least this many wingbeats also weighs the neighbouring wingbeats
// (template_beat) in its cross-check: across half a stroke or more the spline cannot follow the
// flap, a neighbouring beat can. Measured on the shared flights, seeds 1-20 and 41-60: both-wings-long
// 0.91 / 0.89 -> 0.81 / 0.79 x the spline; on shorter gaps it was the cross-check's mistake
// (template in every gap: both-wings 0.85 / 0.82 -> 0.89 / 0.85; from 0.4 wingbeats 0.88 / 0.84).
// It costs flight 3 (13.5 Hz, 2.5 wingbeats): 0.87-0.97 -> 0.94-1.07 x the spline over seeds 1-100.
constexpr double k_template_min_beats = 0.6;


// Every run of `wanted` frames of ctx.wing by `fill`: all in parallel (each reads measured
// samples only), then written (FillMethod::model, no error estimate yet; NaN positions stay
// missing). Each run is appended to `records` with its cross-check's errors (and hidden samples,
// as `keep` says). The errors are against `measured_ctx`'s capture (the capture itself, where the
// predictions read its denoised view: the estimate is of the error against what was measured).
void fill_runs(Capture& c, const WingContext& measured_ctx, const std::vector<std::size_t>& wanted,
               const RunPlan& plan, bool one_wing, std::vector<GapRecord>& records, const RunFill& fill) {
  const std::size_t wing = measured_ctx.wing;
  const std::vector<std::pair<std::size_t, std::size_t>> runs = consecutive_runs(wanted);
  std::vector<std::vector<Eigen::Vector3d>> filled(runs.size());
  const std::size_t first_record = records.size();
  records.resize(first_record + runs.size());
  parallel_for(runs.size(), 0, [&](std::size_t r) {
    const auto [i0, i1] = runs[r];
    GapRecord& record = records[first_record + r];
    record = {wing, wanted[i0], wanted[i1], one_wing, {}, {}};
    filled[r] = fill(std::span<const std::size_t>(wanted).subspan(i0, i1 - i0 + 1), &record.hidden);
    record.calibration =
        gap_calibration(measured_ctx, record.first, record.last, record.hidden, r % plan.sample_every == 0);
    if (!plan.keep_hidden) record.hidden = {};
  });
  for (std::size_t r = 0; r < runs.size(); ++r)
    for (std::size_t i = 0; i < filled[r].size(); ++i)
      if (filled[r][i].allFinite()) c.set_position(wanted[runs[r].first + i], wing, filled[r][i], FillMethod::model);
}

bool has_complete_frame(const Capture& c, const WingSet& ws) {
  for (std::size_t f = 0; f < c.n_frames(); ++f)
    if (measured(c, f, ws.thorax) && measured(c, f, ws.right) && measured(c, f, ws.left)) return true;
  return false;
}

// One-wing frames of `wing` (missing while `other` is measured): every predictor over the whole
// capture, weighted per gap by the cross-check.
// Appends each run and its cross-check's hidden samples to `records` (for the Hankel predictor).
// `ctx` may read the denoised view; `measured_ctx` and `measured_other` are ctx.wing's and
// ctx.other's on the capture (the cross-check and its phase factor read them).
void fill_one_wing(Capture& c, const WingContext& ctx, const WingContext& measured_ctx, const WingContext& measured_other,
                   const ModelFillConfig& config, const RunPlan& plan, std::vector<GapRecord>& records) {
  const std::size_t thorax = ctx.thorax, wing = ctx.wing, other = ctx.other;
  std::vector<std::size_t> wanted;
  for (std::size_t f = 0; f < c.n_frames(); ++f)
    if (c.is_missing(f, wing) && measured(c, f, other) && !c.is_missing(f, thorax)) wanted.push_back(f);
  fill_runs(c, measured_ctx, wanted, plan, true, records, [&](std::span<const std::size_t> frames, std::vector<HiddenSample>* hidden) {
    return fill_run(ctx, measured_ctx, plan.phase_factor() ? &measured_other : nullptr, frames, config, plan, hidden);
  });
}

// The residual estimates (wing - thorax) of the run frames[0..], from the span around it.
std::vector<ResidualEstimate> thorax_residual_run(const Capture& c, std::size_t thorax, std::size_t wing,
                                                  std::span<const std::size_t> frames, double period) {
  const FrameSpan span = run_span(c, wing, frames.front(), frames.back(), period);
  return thorax_residual_at(c, thorax, wing, span, frames, period, LocalScale::compute);
}

// Frames where `wing` and `other` are both missing (the thorax present): the predictors that read
// the wing alone (spline, flap spline; the neighbouring wingbeats too in a gap of at least
// k_template_min_beats), weighted per gap by the cross-check (windows of the wing hidden beside
// the gap), the flap spline the default. FillMethod::model.
void fill_both_missing(Capture& c, const WingContext& ctx, const ModelFillConfig& config, const RunPlan& plan,
                       std::vector<GapRecord>& records) {
  const std::size_t thorax = ctx.thorax, wing = ctx.wing, other = ctx.other;
  const double period = ctx.period_frames;
  // Only between the wing's first and last measured frames: beyond them is extrapolation.
  std::size_t first = 0, last = c.n_frames();
  while (first < c.n_frames() && !measured(c, first, wing)) ++first;
  while (last > first && !measured(c, last - 1, wing)) --last;
  std::vector<std::size_t> wanted;
  for (std::size_t f = first; f < last; ++f)
    if (c.is_missing(f, wing) && !measured(c, f, other) && !c.is_missing(f, thorax)) wanted.push_back(f);
  fill_runs(c, ctx, wanted, plan, false, records, [&](std::span<const std::size_t> frames, std::vector<HiddenSample>* hidden) {
    PredictorSet set = k_own_wing_predictors;
    if (std::isfinite(period) && double(frames.back() - frames.front() + 1) >= k_template_min_beats * period)
      set |= predictor_bit(WingPredictor::template_beat);
    const CrossCheckSpec spec{set, WingPredictor::flap_spline, false, plan.n_windows(), nullptr, plan.skip_unscorable()};
    const ModelFillConfig own = config.only && contains(set, *config.only) ? config : ModelFillConfig{};
    return predict_run(ctx, ctx, frames, spec, own, hidden);
  });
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

// The runs' cross-check errors again, after the Hankel predictor changed the predictions of the
// hidden samples of the runs it blended into.
void recalibrate(const WingContext& left, const WingContext& right, std::vector<GapRecord>& records) {
  parallel_for(records.size(), 0, [&](std::size_t r) {
    GapRecord& g = records[r];
    if (!g.hidden.empty()) g.calibration = gap_calibration(g.wing == left.wing ? left : right, g.first, g.last, g.hidden, true);
  });
}

// Distance (frames) from f in the run [first, last] of `wing` to the nearest measured sample.
struct RunEdges {
  long before = -1, after = -1;  // nearest measured frames outside the run (-1: none)
  double distance(std::size_t f) const {
    double d = std::numeric_limits<double>::infinity();
    if (before >= 0) d = std::min(d, double(long(f) - before));
    if (after >= 0) d = std::min(d, double(after - long(f)));
    return d;
  }
};
RunEdges run_edges(const Capture& c, std::size_t wing, std::size_t first, std::size_t last) {
  RunEdges e;
  for (long f = long(first) - 1; f >= 0 && e.before < 0; --f)
    if (measured(c, std::size_t(f), wing)) e.before = f;
  for (std::size_t f = last + 1; f < c.n_frames() && e.after < 0; ++f)
    if (measured(c, f, wing)) e.after = long(f);
  return e;
}

// Every recorded run's filled samples get the estimate calibrated on the capture's own
// cross-check (error_calibration.hpp); a run whose windows scored too few samples takes the
// median RMS of the capture's runs. False (and a note) without enough samples to fit.
bool apply_error_model(Capture& c, const std::vector<GapRecord>& records, FillReport& report) {
  std::vector<const GapCalibration*> calibrations;
  std::vector<std::size_t> lengths;
  std::vector<double> rms;
  for (const GapRecord& r : records) {
    calibrations.push_back(&r.calibration), lengths.push_back(r.last - r.first + 1);
    if (std::isfinite(r.calibration.rms_mm())) rms.push_back(r.calibration.rms_mm());
  }
  const ErrorModel model = fit_error_model(calibrations, lengths);
  if (!model.fitted || rms.empty()) {
    if (!records.empty())
      report.notes.push_back("too few measured windows beside the gaps to calibrate the estimated error on this "
                             "capture: it comes from the synthetic-flight model");
    return false;
  }
  std::nth_element(rms.begin(), rms.begin() + std::ptrdiff_t(rms.size() / 2), rms.end());
  const double median_rms = rms[rms.size() / 2];
  c.metadata["fill.error_model"] =
      fmt::format("scale {:.3f}, window-RMS exponent {:.1f}, distance exponent {:.1f}, {} hidden samples",
                  std::exp(model.log_scale), model.rho_exponent, model.shape_exponent, model.n_samples);
  parallel_for(records.size(), 0, [&](std::size_t i) {
    const GapRecord& r = records[i];
    const double own = r.calibration.rms_mm(), rho = std::isfinite(own) ? own : median_rms;
    const RunEdges edges = run_edges(c, r.wing, r.first, r.last);
    for (std::size_t f = r.first; f <= r.last; ++f)
      if (c.fill(f, r.wing) == FillMethod::model)
        c.set_error_mm(f, r.wing, calibrated_error_mm(model, rho, edges.distance(f), double(r.last - r.first + 1)));
  });
  return true;
}

// The synthetic-flight model's estimates (estimated_error_mm) for every recorded run's filled
// samples, where the capture's own cross-check could not calibrate one: a one-wing run's from the
// mirror residual, a both-wing run's from thorax + residual compared with the fill. Computed only
// then, since they read the residual at every known frame around each run.
void synthetic_error_estimates(Capture& c, const WingContext& left, const WingContext& right,
                               const std::vector<GapRecord>& records) {
  parallel_for(records.size(), 0, [&](std::size_t r) {
    const GapRecord& g = records[r];
    const WingContext& ctx = g.wing == left.wing ? left : right;
    std::vector<std::size_t> frames(g.last - g.first + 1);
    std::iota(frames.begin(), frames.end(), g.first);
    std::vector<ResidualEstimate> est =
        g.one_wing ? predict_wing(ctx, run_span(ctx, g.first, g.last), frames, Purpose::error_estimate,
                                  predictor_bit(WingPredictor::mirror_residual)).mirror
                   : thorax_residual_run(c, ctx.thorax, g.wing, frames, ctx.period_frames);
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const std::size_t f = frames[i];
      if (c.fill(f, g.wing) != FillMethod::model) continue;
      if (g.one_wing) est[i].from_mirror = true;
      else est[i].interpolated = c.position(f, g.wing) - c.position(f, ctx.thorax);
      c.set_error_mm(f, g.wing, estimated_error_mm(est[i], ctx.period_frames));
    }
  });
}

}  // namespace

RunPlan plan_runs(const Capture& c, const WingSet& ws, bool keep_hidden) {
  std::size_t runs = 0;  // runs of missing wing samples
  for (std::size_t wing : {ws.left, ws.right})
    for (std::size_t f = 0; f < c.n_frames(); ++f) runs += c.is_missing(f, wing) && (f == 0 || !c.is_missing(f - 1, wing));
  return {keep_hidden, std::max<std::size_t>(1, runs / k_calibration_runs), runs > k_many_runs};
}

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
  // The best-fitting sinusoid's period, refined by the autocorrelation's peak near it.
  return autocorrelation_period(height, min_lag, max_lag, sinusoid_period(height, min_lag, max_lag));
}

namespace {

// Where the thorax noise made the body axis a fitted one, the outputs say so (metadata and note).
void note_axis_fit(Capture& c, const AxisFit& fit, FillReport& report) {
  if (fit.halfwidth_frames == 0) return;
  const std::string what =
      fmt::format("least squares over {} frames (thorax noise {:.3f} mm; r_t(i+m) - r_t(i) would wobble by {:.2f} deg)",
                  2 * fit.halfwidth_frames + 1, fit.noise_mm, fit.paper_heading_noise_rad * 180.0 / M_PI);
  c.metadata["fill.body_axis"] = what;
  report.notes.push_back("body axis: " + what);
}

// Where the fill read a denoised view, or the capture was noisy enough for one, the outputs say so
// (metadata; a note when it was read).
void note_denoise(Capture& c, const DenoiseChoice& d, FillReport& report) {
  if (d.noisy && !d.used)
    c.metadata["fill.denoise"] =
        d.short_wingbeat
            ? fmt::format("not used: a wingbeat of {:.1f} frames is shorter than {:.0f} (the view would flatten it)",
                          d.period_frames, k_denoise_min_period_frames)
            : fmt::format("not used: more than {} runs of missing wing samples (the cost regime)", k_many_runs);
  if (!d.used) return;
  const std::string what = fmt::format(
      "Savitzky-Golay order {} over {} frames (noise thorax {:.3f}, right wing {:.3f}, left wing {:.3f} mm)",
      k_denoise_order, d.window_frames, d.noise_mm[0], d.noise_mm[1], d.noise_mm[2]);
  c.metadata["fill.denoise"] = what;
  report.notes.push_back("one-wing gaps predicted from a denoised view of the measured samples: " + what);
}

}  // namespace

Expected<FillReport> model_fill(Capture& capture, const FillOptions& options) {
  return model_fill(capture, options, ModelFillConfig{});
}

Expected<FillReport> model_fill(Capture& capture, const FillOptions& options, const ModelFillConfig& config) {
  PAPILIO_TRY(const WingSet ws, require_wing_set(capture));
  PAPILIO_CHECK(check_no_empty_wing_markers(capture));
  FillReport report;
  spline_fill_marker(capture, ws.thorax, options.extrapolate);
  if (!has_complete_frame(capture, ws))
    report.notes.push_back("no frame has the thorax and both wings measured: one-wing gaps filled without the mirror");
  const double period = flap_period_frames(capture, ws);
  if (std::isnan(period))
    report.notes.push_back("no wingbeat period found: gaps filled without the neighbouring-wingbeat estimate");
  else
    capture.metadata["fill.period_frames"] = fmt::format("{:.2f}", period);
  const BodyPlanes planes = body_planes(capture, ws.thorax, options, period);
  note_axis_fit(capture, planes.fit, report);
  // Both wings' one-wing frames are mirrored from the other's measured samples only.
  const bool hankel = options.hankel && !config.only;
  const RunPlan plan = plan_runs(capture, ws, hankel && hankel_applicable(capture.n_frames(), period));
  std::vector<GapRecord> records;
  DenoiseChoice denoise;
  const std::optional<Capture> view = denoised_view(capture, ws, period, config.denoise, !plan.many_runs, denoise);
  note_denoise(capture, denoise, report);
  // Built once: they cache which samples are measured, the measured roll and the wing's flap
  // coordinates, which the fill's own writes (filled samples, never measured ones) do not change.
  const WingContext left{capture, planes, ws.thorax, ws.left, ws.right, period};
  const WingContext right{capture, planes, ws.thorax, ws.right, ws.left, period};
  // The one-wing gaps read the denoised view where the fill chose it (the fill writes into
  // `capture`); the both-wing gaps never do: on the shared flight 6 (its left wing rough, 0.26 mm,
  // though not white) the view took both-wings from 13.30 to 15.79 mm (the spline 13.82), where the
  // noisy synthetic flights gain 3% (4.12 -> 4.01 mm).
  std::optional<WingContext> view_left, view_right;
  if (view) {
    view_left.emplace(*view, planes, ws.thorax, ws.left, ws.right, period);
    view_right.emplace(*view, planes, ws.thorax, ws.right, ws.left, period);
  }
  fill_one_wing(capture, view ? *view_left : left, left, right, config, plan, records);
  fill_one_wing(capture, view ? *view_right : right, right, left, config, plan, records);
  fill_both_missing(capture, left, config, plan, records);
  fill_both_missing(capture, right, config, plan, records);
  fill_rest_by_spline(capture, ws.thorax, ws.left, period, options.extrapolate);
  fill_rest_by_spline(capture, ws.thorax, ws.right, period, options.extrapolate);
  if (hankel) {
    const HankelReport h = apply_hankel_predictor(capture, planes, ws, period, records);
    report.notes.insert(report.notes.end(), h.notes.begin(), h.notes.end());
    if (h.used)
      capture.metadata["fill.hankel"] = fmt::format("window {} frames, rank {}, cross-check rms {:.2f} mm, {} of {} gaps",
                                                    h.window_frames, h.rank, h.cross_check_rms_mm, h.n_gaps_blended,
                                                    records.size());
    if (h.used) recalibrate(left, right, records);
  }
  if (config.only || !apply_error_model(capture, records, report)) synthetic_error_estimates(capture, left, right, records);
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    if (m != ws.thorax) spline_fill_marker(capture, m, options.extrapolate);
  return report;
}

}  // namespace papilio::fill
