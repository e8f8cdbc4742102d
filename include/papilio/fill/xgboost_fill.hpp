#pragma once
// The XGBoost baseline of the paper's comparison (Section 5.1): gradient-boosted regression trees
// (XGBoost C API, Debian's libxgboost-dev) that learn one wing from the other on the frames where
// both are measured, then predict the missing one.
//
// Features per frame, in the body frame at the thorax (x: horizontal heading from the thorax over
// +-heading_step_m frames, z: up, y = z x x): time (s) and the known wing's three body-frame
// coordinates (mm). Targets: the missing wing's three body-frame coordinates (one booster each),
// mapped back to the world frame. Deterministic: exact tree method, one thread, fixed seed.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/fill/registry.hpp>

namespace papilio::fill {

struct XgboostOptions {
  int n_rounds = 200;           // boosting rounds per target
  int max_depth = 4;
  double learning_rate = 0.1;   // XGBoost eta
  std::uint64_t seed = 1;
  int heading_step_m = 8;       // frames either side for the thorax heading of the body frame
  std::size_t min_training_frames = 10;  // fewer frames with both wings: the fill fails
  Status validate() const;
};

// Fits one booster per column of `y_train` on the rows of `x_train` and predicts the rows of
// `x_query`. Rows of x and y must match; values must be finite. Fails (bad_data) with XGBoost's
// message if it reports an error. Results are rounded through float (XGBoost's precision).
Expected<Eigen::MatrixXd> xgboost_fit_predict(const Eigen::MatrixXd& x_train, const Eigen::MatrixXd& y_train,
                                              const Eigen::MatrixXd& x_query, const XgboostOptions& options);

// Fills the frames where exactly one wing is missing and the thorax is present, predicting that wing
// from the other (fill record `xgboost`; error_mm NaN). Other samples are left unchanged (frames
// with both wings missing stay missing: the caller's spline handles them, as Section 4.1 does).
// Fails (bad_data) when the roles are absent or fewer than min_training_frames have both wings.
Expected<Capture> fill_xgboost(const Capture& observed, const XgboostOptions& options = {});

// The `xgboost` fill method of the registry: thorax gaps by spline (the body frame needs the
// thorax), one-wing gaps by fill_xgboost with default XgboostOptions (seed 1), then what is still
// missing (both wings missing) by spline, as Section 4.1 does. Fails (bad_data) as fill_xgboost does
// or when a thorax / wing marker is missing in every frame.
Expected<FillReport> xgboost_method(Capture& capture, const FillOptions& options);

}  // namespace papilio::fill
