#pragma once
// Estimators of a residual series across its gaps, for papilio's own fill (docs/algorithms.md,
// "The papilio fill"). A residual d(f) (3D, mm) is the difference between a wing and a base
// prediction of it (the mirror of the other wing, or the thorax); it is known on some frames and
// wanted on others. Two estimators:
//   interpolation: PCHIP of each coordinate through the known frames (held constant beyond them),
//                  optionally about a fit of the wingbeat's harmonics; this is the fill (`combined`);
//   periodic:      the mean of d one and two wingbeats earlier / later (fractional period, linear
//                  between frames), plus the mismatch at the gap's edges interpolated across it.
// `combined` is the interpolation; the periodic estimate is one of the predictors the cross-check
// weighs (wing_predictors.hpp) and feeds the error estimate through its disagreement with it.
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace papilio::fill {

// One wanted frame: the estimates and what the error model needs.
struct ResidualEstimate {
  Eigen::Vector3d interpolated = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d periodic = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Vector3d combined = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double distance_frames = 0;  // to the nearest known frame (frames)
  double gap_frames = 0;       // length of the run of unknown frames it lies in (frames)
  bool has_periodic = false;
  double residual_scale_mm = 0;  // RMS of d about its mean over the known frames within a wingbeat of the gap
  bool from_mirror = false;      // the base is the mirrored other wing (else the spline of this wing)
};

// A residual d(f) known at the frames with known[f]. Its value at a known frame comes from
// `value(f)`, asked only when an estimate reads it and at most once per frame: the estimators read
// a few wingbeats around the wanted frames, and the local scale (when asked for) every known frame.
// The value must be finite at every known frame.
class ResidualSeries {
 public:
  using Value = std::function<Eigen::Vector3d(std::size_t)>;
  ResidualSeries(std::vector<bool> known, Value value);

  std::size_t size() const { return m_known.size(); }
  bool known(std::size_t f) const { return m_known[f]; }
  // d at a known frame f (mm).
  const Eigen::Vector3d& d(std::size_t f) const;

 private:
  std::vector<bool> m_known;
  Value m_value;
  mutable std::vector<Eigen::Vector3d> m_d;  // memo, valid where m_have
  mutable std::vector<bool> m_have;
};

// Whether estimate_residual computes ResidualEstimate::residual_scale_mm, which reads the residual
// at every known frame; only the error model needs it (NaN when skipped).
enum class LocalScale : bool { skip, compute };

// What estimate_residual computes.
struct ResidualOptions {
  // The wingbeat (frames); NaN or < 4: none, and neither of the two below.
  double period_frames = std::numeric_limits<double>::quiet_NaN();
  bool periodic = true;  // the periodic estimate (else NaN)
  // The interpolation follows the wingbeat's first two harmonics where they explain the residual
  // around a short run (below, and docs/algorithms.md, "Harmonic residual"); else PCHIP alone.
  bool harmonics = false;
  LocalScale scale = LocalScale::compute;
};

// Estimates d at each frame of `wanted` (ascending frame indices, none known). Frames beyond the
// known range get the nearest known value (interpolation) and a one-sided edge correction
// (periodic). A series with no known frame gives NaN estimates.
//
// With options.harmonics, when `wanted` spans at most half a wingbeat and a line plus the
// wingbeat's first two harmonics, fitted by least squares to d over the known frames within a
// wingbeat of it, explains at least 90% of d's variance there, the interpolation is that fit plus
// the PCHIP of d minus the fit: still exact at the known frames, and it follows the residual's
// swing inside the run where PCHIP alone (monotone between its knots) flattens an extremum, as at
// the stroke reversal of an asymmetric flight.
std::vector<ResidualEstimate> estimate_residual(const ResidualSeries& series, const std::vector<std::size_t>& wanted,
                                                const ResidualOptions& options);

// The calibrated error estimate (mm) of a filled sample: about 68% of filled samples with
// estimate e have a true error below e on the benchmark. Grows with the distance to the nearest
// known frame (in wingbeats), the gap length, the residual's local scale and the disagreement of
// the interpolated and periodic estimates (docs/algorithms.md gives the fit).
double estimated_error_mm(const ResidualEstimate& estimate, double period_frames);

// Wingbeat period (frames) of a series from its autocorrelation (Pearson correlation of the series
// with itself shifted, NaN pairs skipped) over lags [min_lag, max_lag]: the local peak nearest
// `guess_frames` within a quarter of it (the guess itself when there is none), or without a guess
// the first local peak at least 0.8 x the highest; refined to a fraction of a frame by a parabola
// through it. NaN when the series is shorter than max_lag + 10 or (without a guess) has no
// positive peak. Beyond 65536 frames each lag uses 65536 evenly spread pairs (the same period, at
// a bounded cost).
double autocorrelation_period(const std::vector<double>& series, std::size_t min_lag, std::size_t max_lag,
                              double guess_frames = std::numeric_limits<double>::quiet_NaN());

// The period (frames, on a 0.5-frame grid over [min_lag, max_lag]) of the sinusoid that best fits
// the series by least squares (NaN samples skipped: gaps need no filling). A wingbeat that varies
// from beat to beat can correlate better with the beat after next than with the next (shared
// flight 1: 0.63 at 45 frames, 0.96 at 90), and one wing's height carries the body's roll as well
// (synthetic strong asymmetry: 20 deg near half the wingbeat); the autocorrelation's highest peak
// then sits at two wingbeats, the best-fitting sinusoid at one. Coarse: the autocorrelation refines
// it. NaN with fewer than 20 finite samples. A series of two blocks of 5 x max_lag frames or more
// is fitted block by block (each its own phase: the beat drifts), at most 32 blocks evenly spread.
double sinusoid_period(const std::vector<double>& series, std::size_t min_lag, std::size_t max_lag);

}  // namespace papilio::fill
