#pragma once
// The periodic low-rank predictor of papilio's fill (docs/algorithms.md, "The Hankel predictor").
// Both wings relative to the thorax in the heading frame (x the horizontal heading of the body
// axis, z up: six channels) are completed at low rank by iterative singular-spectrum analysis
// (hankel_ssa.hpp), started from the fill of the local predictors (the ensemble of
// wing_predictors.hpp). It reads every measured sample of both wings and of every wingbeat, so it
// predicts frames where both wings are missing too.
//   - window and rank are chosen among a few candidates (one to two wingbeats; ranks 8..16) by the
//     fill's own cross-check: the measured windows hidden beside every gap (gap_select.hpp) are
//     hidden again, a window of each gap at a time (four rounds), and predicted;
//   - it is used only when, over all the capture's hidden samples, its RMS counted as rms (1 + 20%)
//     + 1 mm (as every non-default predictor's) is below the local ensemble's;
//   - then each gap takes the Hankel prediction with the weight its own windows give it against the
//     local ensemble (rms^-4, the same penalty).
// A capture shorter than two windows of one wingbeat, longer than 50,000 frames (the cost),
// without a wingbeat period, or with less than half of its wings' samples measured (both wings
// and the thorax, over every frame) is left as it is, with a note. Measured samples are never changed.
#include <cstddef>
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/fill/error_calibration.hpp>
#include <papilio/fill/gap_select.hpp>
#include <papilio/fill/wing_predictors.hpp>

namespace papilio::fill {

// A run of frames [first, last] of marker `wing` filled by the local predictors, and its
// cross-check's hidden samples (the local ensemble's predictions there; empty when the Hankel
// predictor will not run) and their errors.
struct GapRecord {
  std::size_t wing = 0;
  std::size_t first = 0, last = 0;
  bool one_wing = false;  // the other wing measured across the run (else both wings missing)
  std::vector<HiddenSample> hidden;
  GapCalibration calibration;
};

// Whether apply_hankel_predictor can run on a capture of `n_frames` with this wingbeat period (the
// measured fraction is checked when it runs).
bool hankel_applicable(std::size_t n_frames, double period_frames);

struct HankelReport {
  bool used = false;
  std::size_t window_frames = 0;
  std::size_t rank = 0;
  double cross_check_rms_mm = k_nan;  // the chosen candidate's RMS over every hidden sample
  double local_rms_mm = k_nan;        // the local predictors' over the same samples
  std::size_t n_gaps_blended = 0;      // gaps that took a weight > 1% from it
  std::vector<std::string> notes;
};

// Blends the Hankel prediction into every recorded gap of `capture`, which must hold the local
// fill there (FillMethod::model) and the thorax everywhere it is present. `gaps` are of the
// wings of `wings`; the predictions of the hidden samples of a gap that takes a weight become the
// blend's, as its fill (their calibration is left to the caller).
HankelReport apply_hankel_predictor(Capture& capture, const BodyPlanes& planes, const WingSet& wings,
                                    double period_frames, std::vector<GapRecord>& gaps);

}  // namespace papilio::fill
