#include <papilio/io/format_registry.hpp>

#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>

#include "support/io_fixtures.hpp"
#include "support/paths.hpp"

namespace papilio::io {
namespace {

using test::TempDir;

TEST(FormatRegistry, CsvIsToldApartByItsFirstLine) {
  EXPECT_EQ((*choose_reader("a.csv", "csv", "Trajectories,,\n100\n", std::nullopt))->name, "vicon");
  EXPECT_EQ((*choose_reader("a.csv", "csv", "frame,time,a_x\n", std::nullopt))->name, "csv");
  EXPECT_EQ((*choose_reader("a.csv", "CSV", "frame,time,a_x\n", std::string("csv")))->name, "csv");
  const auto other = choose_reader("a.csv", "csv", "x,y,z\n1,2,3\n", std::nullopt);
  ASSERT_FALSE(other);
  EXPECT_EQ(other.error().code, ErrorCode::bad_data);
  EXPECT_NE(other.error().message.find("Vicon Nexus CSV (first line 'Trajectories')"), std::string::npos);
  EXPECT_NE(other.error().message.find("papilio CSV"), std::string::npos);
}

TEST(FormatRegistry, UnknownExtensionFallsBackToContent) {
  EXPECT_EQ((*choose_reader("a.dat", "dat", "PathFileType\t4\n", std::nullopt))->name, "trc");
  EXPECT_EQ((*choose_reader("a.dat", "dat", "NO_OF_FRAMES\t3\n", std::nullopt))->name, "tsv");
  EXPECT_FALSE(choose_reader("a.dat", "dat", "1 2 3\n", std::nullopt));
  EXPECT_EQ(choose_reader("a.txt", "txt", "", std::string("bogus")).error().code, ErrorCode::usage);
}

TEST(FormatRegistry, EveryWriterRoundTripsThroughTheFileApi) {
  Capture c = test::flapping_capture(30, 200.0);
  c.set_position(10, 2, c.position(10, 2), FillMethod::spline, 0.5);
  c.clear(11, 1);
  for (const char* ext : {"txt", "tsv", "csv", "trc"}) {
    TempDir dir;
    const auto path = dir / (std::string("out.") + ext);
    ASSERT_TRUE(write_capture(path, c, WriteOptions{std::nullopt, k_exact_numbers})) << ext;
    const auto back = read_capture(path);
    ASSERT_TRUE(back) << ext << ": " << back.error().message;
    EXPECT_EQ(back->metadata.at("format"), ext);
    EXPECT_EQ(test::max_abs_difference(c, *back), 0.0) << ext;
    EXPECT_TRUE(test::same_missing_and_fill(c, *back)) << ext;
    EXPECT_FLOAT_EQ(float(back->error_mm(10, 2)), 0.5f) << ext;
    EXPECT_EQ(back->find_role(Role::left_wing), 2u) << ext;
  }
}

TEST(FormatRegistry, ViconWriterChosenByFormatName) {
  TempDir dir;
  WriteOptions vicon;
  vicon.format = "vicon";
  ASSERT_TRUE(write_capture(dir / "v.csv", test::flapping_capture(10), vicon));
  const auto back = read_capture(dir / "v.csv");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->metadata.at("format"), "vicon");
}

}  // namespace
}  // namespace papilio::io
