#include <papilio/fill/xgboost_fill.hpp>

#include <memory>
#include <string>

#include <Eigen/Geometry>
#include <fmt/core.h>
#include <xgboost/c_api.h>

#include <papilio/fill/spline_fill.hpp>

namespace papilio::fill {
namespace {

// RAII owners of XGBoost handles.
struct MatrixFree { void operator()(void* h) const { XGDMatrixFree(h); } };
struct BoosterFree { void operator()(void* h) const { XGBoosterFree(h); } };
using MatrixPtr = std::unique_ptr<void, MatrixFree>;
using BoosterPtr = std::unique_ptr<void, BoosterFree>;

Error xgb_error(const char* what) { return bad_data(fmt::format("xgboost: {}: {}", what, XGBGetLastError())); }

Expected<MatrixPtr> make_matrix(const Eigen::MatrixXd& x) {
  // XGBoost wants row-major floats.
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = x.cast<float>();
  DMatrixHandle handle = nullptr;
  if (XGDMatrixCreateFromMat(rows.data(), bst_ulong(x.rows()), bst_ulong(x.cols()), k_nan, &handle) != 0)
    return xgb_error("creating a matrix");
  return MatrixPtr(handle);
}

Status set_params(BoosterHandle booster, const XgboostOptions& o, double base_score) {
  const std::pair<const char*, std::string> params[] = {
      {"objective", "reg:squarederror"}, {"tree_method", "exact"}, {"nthread", "1"},
      {"verbosity", "0"}, {"max_depth", std::to_string(o.max_depth)},
      {"eta", fmt::format("{}", o.learning_rate)}, {"seed", std::to_string(o.seed)},
      {"base_score", fmt::format("{}", base_score)},
  };
  for (const auto& [name, value] : params)
    if (XGBoosterSetParam(booster, name, value.c_str()) != 0) return xgb_error("setting parameters");
  return {};
}

// Trains one booster on `train` with labels `y` and returns its predictions for `query`.
Expected<Eigen::VectorXd> fit_one(DMatrixHandle train, const Eigen::VectorXd& y, DMatrixHandle query,
                                  const XgboostOptions& options) {
  const Eigen::VectorXf labels = y.cast<float>();
  if (XGDMatrixSetFloatInfo(train, "label", labels.data(), bst_ulong(labels.size())) != 0)
    return xgb_error("setting labels");
  BoosterHandle raw = nullptr;
  if (XGBoosterCreate(&train, 1, &raw) != 0) return xgb_error("creating a booster");
  BoosterPtr booster(raw);
  PAPILIO_CHECK(set_params(raw, options, y.mean()));
  for (int iter = 0; iter < options.n_rounds; ++iter)
    if (XGBoosterUpdateOneIter(raw, iter, train) != 0) return xgb_error("training");
  bst_ulong n = 0;
  const float* out = nullptr;
  if (XGBoosterPredict(raw, query, 0, 0, 0, &n, &out) != 0) return xgb_error("predicting");
  return Eigen::Map<const Eigen::VectorXf>(out, Eigen::Index(n)).cast<double>().eval();
}

// World-from-body rotation per frame: x the horizontal heading, z up.
std::vector<Eigen::Matrix3d> body_frames(const Capture& c, std::size_t thorax, int step_m) {
  const std::size_t n = c.n_frames(), s = std::size_t(step_m);
  std::vector<Eigen::Matrix3d> frames(n);
  Eigen::Vector3d heading = Eigen::Vector3d::UnitX();
  for (std::size_t f = 0; f < n; ++f) {
    std::size_t lo = f > s ? f - s : 0, hi = std::min(n - 1, f + s);
    while (lo < f && c.is_missing(lo, thorax)) ++lo;
    while (hi > f && c.is_missing(hi, thorax)) --hi;
    Eigen::Vector3d a = c.position(hi, thorax) - c.position(lo, thorax);
    a.z() = 0.0;
    if (a.allFinite() && a.norm() > 1e-9) heading = a.normalized();
    frames[f].col(0) = heading;
    frames[f].col(2) = Eigen::Vector3d::UnitZ();
    frames[f].col(1) = Eigen::Vector3d::UnitZ().cross(heading);
  }
  return frames;
}

struct Rows {
  std::vector<std::size_t> train, query;
};

// Training frames: thorax and both wings present; query frames: thorax and `from` present, `to` missing.
Rows split_rows(const Capture& c, const WingSet& w, std::size_t from, std::size_t to) {
  Rows rows;
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    if (c.is_missing(f, w.thorax) || c.is_missing(f, from)) continue;
    (c.is_missing(f, to) ? rows.query : rows.train).push_back(f);
  }
  return rows;
}

// Feature rows (time, known wing in body frame) or target rows (wing in body frame).
Eigen::MatrixXd body_rows(const Capture& c, const std::vector<Eigen::Matrix3d>& R, std::size_t thorax,
                          std::size_t marker, const std::vector<std::size_t>& frames, bool with_time) {
  const Eigen::Index off = with_time ? 1 : 0;
  Eigen::MatrixXd x(Eigen::Index(frames.size()), 3 + off);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::size_t f = frames[i];
    if (with_time) x(Eigen::Index(i), 0) = double(f) / (c.rate_hz() > 0 ? c.rate_hz() : 1.0);
    x.row(Eigen::Index(i)).tail<3>() = R[f].transpose() * (c.position(f, marker) - c.position(f, thorax));
  }
  return x;
}

// Predicts marker `to` from marker `from` wherever only `to` is missing; writes into `out`.
Status predict_wing(const Capture& observed, const WingSet& w, std::size_t from, std::size_t to,
                    const XgboostOptions& options, const std::vector<Eigen::Matrix3d>& R, Capture& out) {
  const Rows rows = split_rows(observed, w, from, to);
  if (rows.query.empty()) return {};
  if (rows.train.size() < options.min_training_frames)
    return bad_data(fmt::format("xgboost fill: only {} frames with both wings to learn from (need {})",
                                rows.train.size(), options.min_training_frames));
  const Eigen::MatrixXd x_train = body_rows(observed, R, w.thorax, from, rows.train, true);
  const Eigen::MatrixXd y_train = body_rows(observed, R, w.thorax, to, rows.train, false);
  const Eigen::MatrixXd x_query = body_rows(observed, R, w.thorax, from, rows.query, true);
  PAPILIO_TRY(const Eigen::MatrixXd y, xgboost_fit_predict(x_train, y_train, x_query, options));
  for (std::size_t i = 0; i < rows.query.size(); ++i) {
    const std::size_t f = rows.query[i];
    const Eigen::Vector3d body = y.row(Eigen::Index(i)).transpose();
    out.set_position(f, to, observed.position(f, w.thorax) + R[f] * body, FillMethod::xgboost);
  }
  return {};
}

}  // namespace

Status XgboostOptions::validate() const {
  if (n_rounds < 1 || n_rounds > 100000) return usage_error(fmt::format("xgboost rounds must be 1..100000, got {}", n_rounds));
  if (max_depth < 1 || max_depth > 20) return usage_error(fmt::format("xgboost depth must be 1..20, got {}", max_depth));
  if (!(learning_rate > 0.0 && learning_rate <= 1.0))
    return usage_error(fmt::format("xgboost learning rate must be in (0, 1], got {}", learning_rate));
  if (heading_step_m < 1) return usage_error(fmt::format("heading step must be >= 1 frame, got {}", heading_step_m));
  return {};
}

Expected<Eigen::MatrixXd> xgboost_fit_predict(const Eigen::MatrixXd& x_train, const Eigen::MatrixXd& y_train,
                                              const Eigen::MatrixXd& x_query, const XgboostOptions& options) {
  PAPILIO_CHECK(options.validate());
  if (x_train.rows() != y_train.rows() || x_train.rows() == 0 || x_train.cols() != x_query.cols())
    return bad_data("xgboost: training rows, labels and query columns do not match");
  if (!x_train.allFinite() || !y_train.allFinite() || !x_query.allFinite())
    return bad_data("xgboost: non-finite training or query values");
  Eigen::MatrixXd result(x_query.rows(), y_train.cols());
  if (x_query.rows() == 0) return result;
  PAPILIO_TRY(MatrixPtr train, make_matrix(x_train));
  PAPILIO_TRY(MatrixPtr query, make_matrix(x_query));
  for (Eigen::Index j = 0; j < y_train.cols(); ++j) {
    PAPILIO_TRY(const Eigen::VectorXd column, fit_one(train.get(), y_train.col(j), query.get(), options));
    result.col(j) = column;
  }
  return result;
}

Expected<Capture> fill_xgboost(const Capture& observed, const XgboostOptions& options) {
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const WingSet wings, require_wing_set(observed));
  const auto R = body_frames(observed, wings.thorax, options.heading_step_m);
  Capture out = observed;
  PAPILIO_CHECK(predict_wing(observed, wings, wings.right, wings.left, options, R, out));
  PAPILIO_CHECK(predict_wing(observed, wings, wings.left, wings.right, options, R, out));
  return out;
}

Expected<FillReport> xgboost_method(Capture& capture, const FillOptions& options) {
  PAPILIO_CHECK(check_no_empty_wing_markers(capture));
  PAPILIO_TRY(const WingSet wings, require_wing_set(capture));
  spline_fill_marker(capture, wings.thorax, options.extrapolate);
  PAPILIO_TRY(capture, fill_xgboost(capture, XgboostOptions{.heading_step_m = int(options.step_m)}));
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    if (m != wings.thorax) spline_fill_marker(capture, m, options.extrapolate);
  return FillReport{};
}

}  // namespace papilio::fill
