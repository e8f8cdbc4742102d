// The hostile-input catalogue (issue 8) at the library level, for every format that can carry the
// defect: a corrupt coordinate and duplicate marker names are refused by read_capture with one
// line naming the file, and what was wrong. The CLI side is tests/cli/hostile_test.cpp.
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>

#include "support/io_fixtures.hpp"
#include "support/paths.hpp"

namespace papilio::io {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class HostileFormat : public ::testing::TestWithParam<std::string> {};

// Writes `capture` as PARAM and reads it back; the read must fail with a message containing `part`.
void expect_read_refused(const Capture& capture, const std::string& extension, const std::string& part) {
  test::TempDir dir;
  const auto path = dir / ("hostile." + extension);
  ASSERT_TRUE(write_capture(path, capture)) << extension;
  const auto back = read_capture(path);
  ASSERT_FALSE(back) << extension << " accepted it";
  EXPECT_TRUE(contains(back.error().message, path.string() + ": ")) << back.error().message;
  EXPECT_TRUE(contains(back.error().message, part)) << back.error().message;
  EXPECT_EQ(back.error().message.find('\n'), std::string::npos);
}

TEST_P(HostileFormat, AnImplausiblyLargeCoordinateIsRefusedNamingFrameAndMarker) {
  Capture capture = test::flapping_capture(50);
  capture.series(1, 2)[9] = 5e12;  // representable in a C3D float too
  expect_read_refused(capture, GetParam(), "frame 10: marker '" + capture.marker(1).name + "' z: coordinate");
}

// Either the writer refuses inf or the reader refuses what was written; it never comes back as data.
TEST_P(HostileFormat, AnInfiniteCoordinateNeverRoundTrips) {
  Capture capture = test::flapping_capture(50);
  capture.series(0, 0)[3] = std::numeric_limits<double>::infinity();
  test::TempDir dir;
  const auto path = dir / ("inf." + GetParam());
  if (write_capture(path, capture)) {
    EXPECT_FALSE(read_capture(path)) << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(EveryFormat, HostileFormat, ::testing::Values("txt", "tsv", "csv", "trc", "c3d"),
                         [](const auto& p) { return p.param; });

class DuplicateNames : public ::testing::TestWithParam<std::string> {};

TEST_P(DuplicateNames, AreRefusedNamingBothMarkers) {
  Capture capture = test::flapping_capture(50);
  capture.marker(2).name = capture.marker(0).name;
  expect_read_refused(capture, GetParam(), "marker name '" + capture.marker(0).name + "' is used twice (markers 1 and 3)");
}

// txt names its three markers by role in the header, so it cannot carry a duplicate; C3D renames
// repeated labels instead (vendor files repeat them; see the next test).
INSTANTIATE_TEST_SUITE_P(NamedFormats, DuplicateNames, ::testing::Values("tsv", "csv", "trc"),
                         [](const auto& p) { return p.param; });

TEST(HostileC3d, RepeatedPointLabelsAreRenamedWithAWarning) {
  Capture capture = test::flapping_capture(50);
  const std::string name = capture.marker(0).name;
  capture.marker(2).name = name;
  test::TempDir dir;
  ASSERT_TRUE(write_capture(dir / "dup.c3d", capture));
  const auto back = read_capture(dir / "dup.c3d");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->marker(2).name, name + "_2");
  bool warned = false;
  for (const std::string& w : back->warnings) warned |= contains(w, "repeated point labels renamed");
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace papilio::io
