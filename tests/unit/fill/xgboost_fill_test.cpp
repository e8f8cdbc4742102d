#include <papilio/fill/xgboost_fill.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include "support/toy_flights.hpp"

namespace papilio::fill {
namespace {

TEST(FillXgboost, LearnsAKnownFunction) {
  // y = sin(x) + x / 2 on [0, 6]: train on even steps, predict the points between.
  const int n = 121;
  Eigen::MatrixXd x(n, 1), y(n, 1), q(n - 1, 1);
  for (int i = 0; i < n; ++i) x(i, 0) = 0.05 * i, y(i, 0) = std::sin(x(i, 0)) + x(i, 0) / 2;
  for (int i = 0; i + 1 < n; ++i) q(i, 0) = 0.05 * i + 0.025;
  const auto p = xgboost_fit_predict(x, y, q, XgboostOptions{});
  ASSERT_TRUE(p) << p.error().message;
  double worst = 0.0;
  for (int i = 0; i + 1 < n; ++i) worst = std::max(worst, std::abs((*p)(i, 0) - (std::sin(q(i, 0)) + q(i, 0) / 2)));
  EXPECT_LT(worst, 0.05);
}

TEST(FillXgboost, IsDeterministic) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Random(80, 3), y = x.rowwise().sum();
  const auto a = xgboost_fit_predict(x, y, x, XgboostOptions{});
  const auto b = xgboost_fit_predict(x, y, x, XgboostOptions{});
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
}

TEST(FillXgboost, FillsTheMissingWingCloseToTruth) {
  const Capture truth = test::toy_flight({.n_frames = 300, .mirror_step_m = 0});
  Capture observed = truth;
  for (std::size_t f = 100; f < 130; ++f) observed.clear(f, 2);
  const auto filled = fill_xgboost(observed);
  ASSERT_TRUE(filled) << filled.error().message;
  double sum = 0.0;
  for (std::size_t f = 100; f < 130; ++f) {
    EXPECT_EQ(filled->fill(f, 2), FillMethod::xgboost);
    sum += (filled->position(f, 2) - truth.position(f, 2)).norm();
  }
  EXPECT_LT(sum / 30.0, 12.0);  // the wing sweeps +-40 mm; a wrong body frame gives > 40 mm
  EXPECT_EQ(filled->position(50, 2), truth.position(50, 2));  // measured samples untouched
}

TEST(FillXgboost, BadOptionsAreUsageErrors) {
  const auto r = fill_xgboost(test::toy_flight(), XgboostOptions{.n_rounds = 0});
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code, ErrorCode::usage);
}

}  // namespace
}  // namespace papilio::fill
