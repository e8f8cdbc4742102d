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
    ASSERT_TRUE(write_capture(path, c)) << ext;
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

namespace papilio::io {
namespace {

TEST(FormatRegistry, EveryCsvLayoutIsToldApartByItsFirstLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"Format Version,1.23,Take Name,a\n", "motive"},
      {",Type,Marker,Marker,Marker\n", "motive"},
      {"pt1_X,pt1_Y,pt1_Z,\n", "dltdv"},
      {"a_x,a_y,a_z,a_error,a_ncams,a_score,fnum\n", "anipose"},
      {"scorer,DLC,DLC,DLC\n", "dlc3d"},
      {"frame,time,a_x,a_y,a_z,a_fill,a_error_mm\n", "csv"},
      {"Trajectories\n100\n", "vicon"},
  };
  for (const auto& [head, name] : cases) {
    const auto chosen = choose_reader("a.csv", "csv", head, std::nullopt);
    ASSERT_TRUE(chosen) << head;
    EXPECT_EQ((*chosen)->name, name) << head;
  }
  const auto unknown = choose_reader("a.csv", "csv", "x;y;z\n", std::nullopt);
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().message.find("OptiTrack Motive CSV"), std::string::npos);
  EXPECT_NE(unknown.error().message.find("papilio inspect FILE prints a guessed layout"), std::string::npos);
}

TEST(FormatRegistry, FormatsReadOnlyAreRefusedAsOutputs) {
  const auto motive = choose_writer("out.csv", "csv", std::string("motive"));
  ASSERT_FALSE(motive);
  EXPECT_EQ(motive.error().code, ErrorCode::usage);
  EXPECT_NE(motive.error().message.find("reads this format but does not write it"), std::string::npos);
  EXPECT_EQ((*choose_writer("out.csv", "csv", std::nullopt))->name, "csv");  // still papilio CSV
}

TEST(FormatRegistry, SolvedSamplesSurviveEveryFillRecord) {
  Capture c = test::flapping_capture(20, 100.0);
  for (std::size_t f = 0; f < 20; ++f) c.set_fill(f, 0, FillMethod::solved);
  for (const char* ext : {"csv", "txt", "c3d"}) {
    TempDir dir;
    const auto path = dir / (std::string("out.") + ext);
    ASSERT_TRUE(write_capture(path, c)) << ext;
    const auto back = read_capture(path);
    ASSERT_TRUE(back) << ext << ": " << back.error().message;
    EXPECT_EQ(back->fill(5, 0), FillMethod::solved) << ext;
    EXPECT_EQ(back->fill(5, 1), FillMethod::measured) << ext;
  }
}

TEST(FormatRegistry, ReadOptionsRejectBadAxesUnitsAndLayoutWithFormat) {
  ReadOptions o;
  o.up_axis = "+w";
  EXPECT_EQ(o.validate().error().code, ErrorCode::usage);
  o = {};
  o.units = "furlong";
  EXPECT_EQ(o.validate().error().code, ErrorCode::usage);
  o = {};
  o.layout = "l.json";
  o.format = "csv";
  EXPECT_EQ(o.validate().error().code, ErrorCode::usage);
  o.format = "layout";
  EXPECT_TRUE(o.validate());
}

}  // namespace
}  // namespace papilio::io
