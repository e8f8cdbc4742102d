#include <papilio/tune/metrics.hpp>

#include <gtest/gtest.h>

namespace papilio::tune {
namespace {

Capture two_frames() {
  Capture c(2, {{"thorax", Role::thorax}, {"rwing", Role::right_wing}, {"lwing", Role::left_wing}}, 500.0);
  for (std::size_t f = 0; f < 2; ++f) {
    c.set_position(f, 0, {0, 0, 0}, FillMethod::measured);
    c.set_position(f, 1, {0, -10, 0}, FillMethod::measured);
    c.set_position(f, 2, {0, 10, 0}, FillMethod::measured);
  }
  return c;
}

TEST(TuneMetrics, HandComputedEpsGapErrorAndQ) {
  const Capture truth = two_frames();
  Capture estimate = truth;
  estimate.set_position(0, 2, {3, 14, 0}, FillMethod::symmetry);   // left off by 5 (3-4-5)
  estimate.set_position(1, 1, {0, -10, 2}, FillMethod::measured);  // right off by 2
  const GapMask mask{{true, false}, {false, false}};
  const FlightScore s = score_flight(truth, estimate, WingSet{0, 1, 2}, mask);
  EXPECT_DOUBLE_EQ(s.gap_error_mm(), 5.0);          // one removed frame, error 5
  EXPECT_DOUBLE_EQ(s.eps_mm(), (5.0 + 2.0) / 2.0);  // eps_0 = 5, eps_1 = 2
  EXPECT_DOUBLE_EQ(s.q(), 1.0 / 3.5);
}

TEST(TuneMetrics, PoolingIsFrameWeighted) {
  FlightScore a{10.0, 2, 30.0, 10};
  const FlightScore b{2.0, 2, 10.0, 30};
  a += b;
  EXPECT_DOUBLE_EQ(a.gap_error_mm(), 3.0);
  EXPECT_DOUBLE_EQ(a.eps_mm(), 1.0);
}

TEST(TuneMetrics, PerfectEstimateHasInfiniteQ) {
  const Capture truth = two_frames();
  const FlightScore s = score_flight(truth, truth, WingSet{0, 1, 2}, GapMask{{false, false}, {false, false}});
  EXPECT_EQ(s.eps_mm(), 0.0);
  EXPECT_TRUE(std::isinf(s.q()));
  EXPECT_TRUE(std::isnan(s.gap_error_mm()));
}

}  // namespace
}  // namespace papilio::tune
