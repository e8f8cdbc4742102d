#include <papilio/io/capture_io.hpp>

#include <filesystem>

#include <gtest/gtest.h>

#include "support/io_fixtures.hpp"
#include "support/paths.hpp"

namespace papilio::io {
namespace {

using test::TempDir;
using test::write_text;

constexpr const char* k_row = "1 2 3 4 5 6 7 8 9\n";

TEST(CaptureIo, FillRecordSurvivesTxtViaSidecar) {
  TempDir dir;
  Capture c = test::flapping_capture(30);
  c.set_position(4, 1, c.position(4, 1), FillMethod::symmetry, 0.75);
  c.set_fill(5, 0, FillMethod::spline);
  c.clear(6, 2);
  ASSERT_TRUE(write_capture(dir / "out.txt", c));
  ASSERT_TRUE(std::filesystem::exists(dir / "out.txt.fill.tsv"));
  const auto back = read_capture(dir / "out.txt");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_TRUE(test::same_missing_and_fill(c, *back));
  EXPECT_FLOAT_EQ(float(back->error_mm(4, 1)), 0.75f);
  EXPECT_TRUE(std::isnan(back->error_mm(5, 0)));
}

TEST(CaptureIo, NoSidecarForAPlainCaptureAndStaleOneRemoved) {
  TempDir dir;
  write_text(dir / "out.txt.fill.tsv", "frame\tT_fill\tT_error_mm\n0\tspline\tnan\n");
  ASSERT_TRUE(write_capture(dir / "out.txt", test::flapping_capture(10)));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.txt.fill.tsv"));
}

TEST(CaptureIo, SidecarOfOtherLengthIsIgnoredWithWarning) {
  TempDir dir;
  write_text(dir / "a.txt", std::string(k_row) + k_row);
  write_text(dir / "a.txt.fill.tsv", "frame\tthorax_fill\tthorax_error_mm\n0\tspline\t1\n");
  const auto c = read_capture(dir / "a.txt");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->fill(0, 0), FillMethod::measured);
  ASSERT_FALSE(c->warnings.empty());
  EXPECT_NE(c->warnings.back().find("does not match"), std::string::npos);
}

TEST(CaptureIo, EmptyFileIsAnErrorNamingIt) {
  TempDir dir;
  write_text(dir / "e.txt", "");
  const auto c = read_capture(dir / "e.txt");
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::bad_data);
  EXPECT_NE(c.error().message.find("e.txt: empty file"), std::string::npos);
}

TEST(CaptureIo, DirectoryAndMissingFileAreIoErrors) {
  TempDir dir;
  const auto d = read_capture(dir.path());
  ASSERT_FALSE(d);
  EXPECT_EQ(d.error().code, ErrorCode::io);
  EXPECT_NE(d.error().message.find("directory"), std::string::npos);
  const auto m = read_capture(dir / "nope.txt");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().code, ErrorCode::io);
}

TEST(CaptureIo, UnknownExtensionIsAUsageError) {
  TempDir dir;
  write_text(dir / "a.xyz", k_row);
  const auto c = read_capture(dir / "a.xyz");
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::usage);
  EXPECT_NE(c.error().message.find("unknown extension '.xyz'"), std::string::npos) << c.error().message;
  ReadOptions as_txt;
  as_txt.format = "txt";
  EXPECT_TRUE(read_capture(dir / "a.xyz", as_txt));
}

TEST(CaptureIo, RoleMarkerMissingEverywhereIsAnErrorNamingIt) {
  TempDir dir;
  write_text(dir / "a.txt", "1 2 3 nan nan nan 7 8 9\n1 2 3 nan nan nan 7 8 9\n");
  const auto c = read_capture(dir / "a.txt");
  ASSERT_FALSE(c);
  std::string expected = (dir / "a.txt").string();
  expected += ": marker 'right_wing' (right_wing) is missing in every frame";
  EXPECT_EQ(c.error().message, expected);
}

TEST(CaptureIo, BadRateOptionIsUsage) {
  TempDir dir;
  write_text(dir / "a.txt", k_row);
  ReadOptions options;
  options.rate_hz = -5;
  const auto c = read_capture(dir / "a.txt", options);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::usage);
}

TEST(CaptureIo, MarkerMapFromJson) {
  TempDir dir;
  write_text(dir / "map.json", R"({"thorax": "T", "right-wing": "RW", "left_wing_dorsal": "LD"})");
  const auto map = MarkerMap::from_json_file(dir / "map.json");
  ASSERT_TRUE(map) << map.error().message;
  EXPECT_EQ(map->thorax, "T");
  EXPECT_EQ(map->right_wing, "RW");
  EXPECT_EQ(map->left_wing_dorsal, "LD");
  write_text(dir / "bad.json", R"({"head": "H"})");
  const auto bad = MarkerMap::from_json_file(dir / "bad.json");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("unknown role key 'head'"), std::string::npos);
}

TEST(CaptureIo, WriterNeverLeavesAPartialFileOnFailure) {
  TempDir dir;
  const auto status = write_capture(dir / "five.txt", test::five_marker_capture(10));
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::bad_data);
  EXPECT_FALSE(std::filesystem::exists(dir / "five.txt"));
}

}  // namespace
}  // namespace papilio::io

namespace papilio::io {
namespace {

TEST(CaptureIo, SharedFlightRoundTripsBitExactThroughEveryWriter) {
  const auto flight = read_capture(test::shared_path("data/butterfly-flights/flight06.txt"));
  ASSERT_TRUE(flight);
  for (const char* name : {"out.txt", "out.tsv", "out.csv", "out.trc", "out.vicon.csv"}) {
    TempDir dir;
    WriteOptions options;
    options.numbers = k_exact_numbers;
    if (std::string(name) == "out.vicon.csv") options.format = "vicon";
    ASSERT_TRUE(write_capture(dir / name, *flight, options)) << name;
    const auto back = read_capture(dir / name);
    ASSERT_TRUE(back) << name << ": " << back.error().message;
    EXPECT_EQ(test::max_abs_difference(*flight, *back), 0.0) << name;
    EXPECT_EQ(back->missing_count(1), 11u) << name;
    EXPECT_EQ(back->find_role(Role::right_wing), 1u) << name;
    EXPECT_EQ(back->rate_hz(), 500.0) << name;
  }
}

}  // namespace
}  // namespace papilio::io
