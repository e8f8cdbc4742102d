// io::capture_from_array: a frame-major array into the series-major Capture, checked as a file is.
#include <papilio/io/capture_io.hpp>

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace papilio::io {
namespace {

std::vector<double> frame_major(std::size_t n_frames, std::size_t n_markers) {
  std::vector<double> v(n_frames * n_markers * 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = double(i);
  return v;
}

TEST(CaptureFromArray, TransposesFrameMajorIntoSeries) {
  const auto values = frame_major(4, 2);
  const auto c = capture_from_array(values, 4, {"a", "b"}, {"thorax", "other"}, 100, "arr");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_frames(), 4u);
  EXPECT_EQ(c->position(2, 1), Eigen::Vector3d(15, 16, 17));  // (frame 2 * 2 markers + 1) * 3
  EXPECT_EQ(c->marker(0).role, Role::thorax);
  EXPECT_EQ(c->metadata.at("format"), "array");
  EXPECT_EQ(c->fill(0, 0), FillMethod::measured);
}

TEST(CaptureFromArray, RefusesWhatAFileWouldBeRefusedFor) {
  auto values = frame_major(3, 1);
  EXPECT_EQ(capture_from_array(values, 3, {}, {"other"}, std::nan(""), "arr").error().code, ErrorCode::usage);
  EXPECT_EQ(capture_from_array(values, 3, {"a", "b"}, {}, 100, "arr").error().code, ErrorCode::usage);
  EXPECT_EQ(capture_from_array(values, 3, {}, {"wing"}, 100, "arr").error().message, "arr: marker 'marker1': unknown role 'wing'");
  values[4] = INFINITY;
  const auto inf = capture_from_array(values, 3, {}, {"other"}, 100, "arr");
  ASSERT_FALSE(inf);
  EXPECT_NE(inf.error().message.find("frame 2: marker 'marker1' y"), std::string::npos) << inf.error().message;
  auto two = frame_major(3, 2);
  EXPECT_EQ(capture_from_array(two, 3, {"a", "a"}, {}, 100, "arr").error().code, ErrorCode::bad_data);
}

TEST(CaptureFromArray, PartialSamplesBecomeMissingWithAWarning) {
  auto values = frame_major(3, 1);
  values[3 + 1] = NAN;  // frame 1, y
  const auto c = capture_from_array(values, 3, {}, {"other"}, 100, "arr");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_TRUE(c->is_missing(1, 0));
  EXPECT_EQ(c->fill(1, 0), FillMethod::missing);
  ASSERT_FALSE(c->warnings.empty());
  EXPECT_NE(c->warnings.front().find("only some of x, y, z"), std::string::npos);
}

}  // namespace
}  // namespace papilio::io
