// The hand-written fixtures of tests/data (tests/data/README.md): each file read through
// read_capture with its known counts, units, up axis and a value.
#include <filesystem>

#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>

namespace papilio::io {
namespace {

const std::filesystem::path k_data = std::filesystem::path(PAPILIO_SOURCE_DIR) / "tests" / "data";

struct Fixture {
  const char* file;
  const char* format;
  std::size_t markers, frames;
  double rate_hz;  // 0: the file states none, read with --rate 250
  const char* units;
  const char* up_axis;
};

const Fixture k_fixtures[] = {
    {"motive/marker_take.csv", "motive", 4, 23, 240, "m", "+y"},
    {"motive/rigid_body_take.csv", "motive", 5, 4, 100, "mm", "+y"},
    {"motive/skeleton_no_key_line.csv", "motive", 2, 3, 200, "m", "+y"},
    {"dltdv/trial01xyzpts.csv", "dltdv", 3, 6, 0, "mm", "+z"},
    {"dltdv/trial02xyzpts.csv", "dltdv", 3, 6, 0, "mm", "+z"},
    {"anipose/pose3d.csv", "anipose", 2, 6, 0, "mm", "+z"},
    {"anipose/pose3d_no_axes.csv", "anipose", 1, 2, 0, "mm", "+z"},
    {"dlc3d/single.csv", "dlc3d", 2, 3, 0, "mm", "-y"},
    {"dlc3d/multi.csv", "dlc3d", 2, 2, 0, "mm", "-y"},
};

TEST(FixtureFiles, EachReadsWithItsKnownCounts) {
  for (const Fixture& f : k_fixtures) {
    ReadOptions options;
    if (f.rate_hz == 0) options.rate_hz = 250.0;
    options.guess_roles = false;
    const auto c = read_capture(k_data / f.file, options);
    ASSERT_TRUE(c) << f.file << ": " << c.error().message;
    EXPECT_EQ(c->metadata.at("format"), f.format) << f.file;
    EXPECT_EQ(c->n_markers(), f.markers) << f.file;
    EXPECT_EQ(c->n_frames(), f.frames) << f.file;
    EXPECT_NEAR(c->rate_hz(), f.rate_hz == 0 ? 250.0 : f.rate_hz, 1e-6) << f.file;
    EXPECT_EQ(c->metadata.at("units"), f.units) << f.file;
    EXPECT_EQ(c->metadata.at("up_axis"), f.up_axis) << f.file;
  }
}

TEST(FixtureFiles, MotiveMarkerTakeKeepsItsFrameGapAndFragment) {
  const auto c = read_capture(k_data / "motive/marker_take.csv");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->marker(3).name, "Unlabeled 2012");
  EXPECT_EQ(c->marker(3).role, Role::other);
  EXPECT_EQ(c->find_role(Role::thorax), 0u);  // Butterfly:T by name
  for (std::size_t f = 10; f < 13; ++f) EXPECT_TRUE(c->is_missing(f, 0)) << f;
  EXPECT_TRUE(c->is_missing(5, 2));
  EXPECT_NEAR(c->position(0, 0).x(), 100.0, 1e-9);   // 0.1 m
  EXPECT_NEAR(c->position(0, 0).z(), 200.0, 1e-9);   // Motive's y: 0.2 m up
  EXPECT_NEAR(c->position(0, 0).y(), -300.0, 1e-9);  // Motive's z
  EXPECT_EQ(c->metadata.at("motive_capture_start_frame"), "5280");
}

TEST(FixtureFiles, MotiveRigidBodyTakeHasSolvedPositionsAndResiduals) {
  const auto c = read_capture(k_data / "motive/rigid_body_take.csv");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->marker(1).name, "Body:A (rigid body marker)");
  EXPECT_EQ(c->marker(3).name, "Body:A");
  EXPECT_EQ(c->count_fill(0, FillMethod::solved), 4u);
  EXPECT_EQ(c->count_fill(3, FillMethod::measured), 3u);  // missing in frame 2
  EXPECT_FLOAT_EQ(c->residual(3, 0), 0.4f);
}

TEST(FixtureFiles, DltdvResidualOnlyBesideTrial01) {
  ReadOptions options;
  options.rate_hz = 1000.0;
  const auto with = read_capture(k_data / "dltdv/trial01xyzpts.csv", options);
  const auto without = read_capture(k_data / "dltdv/trial02xyzpts.csv", options);
  ASSERT_TRUE(with && without);
  ASSERT_TRUE(with->has_quality());
  EXPECT_FLOAT_EQ(with->residual(0, 1), 0.731f);
  EXPECT_FALSE(without->has_quality());
  EXPECT_TRUE(with->is_missing(3, 1));
}

TEST(FixtureFiles, LabTableThroughItsLayout) {
  ReadOptions options;
  options.layout = k_data / "layout/lab_table.layout.json";
  const auto c = read_capture(k_data / "layout/lab_table.csv", options);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->metadata.at("format"), "layout");
  EXPECT_EQ(c->n_frames(), 3u);
  EXPECT_NEAR(c->rate_hz(), 500.0, 1e-6);
  EXPECT_EQ(c->find_role(Role::left_wing), 2u);
  EXPECT_TRUE(c->is_missing(1, 1));
  EXPECT_DOUBLE_EQ(c->position(0, 0).z(), 2000.0);  // T_y = 2 m, +Y up
}

}  // namespace
}  // namespace papilio::io
