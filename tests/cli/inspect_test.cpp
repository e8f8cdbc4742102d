#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

TEST(CliInspect, JsonOnStdoutDescribesASharedFlight) {
  const auto path = shared_path("data/butterfly-flights/flight06.txt").string();
  const CliResult r = run_papilio({"inspect", path, "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);  // throws (fails) if anything else is on stdout
  EXPECT_EQ(json["format"], "txt");
  EXPECT_EQ(json["rate_hz"], 500.0);
  EXPECT_EQ(json["frames"], 179);
  ASSERT_EQ(json["markers"].size(), 3u);
  EXPECT_EQ(json["markers"][1]["role"], "right_wing");
  EXPECT_EQ(json["markers"][1]["missing_frames"], 11);
  EXPECT_EQ(json["markers"][1]["gaps"], 1);
  EXPECT_EQ(json["markers"][1]["longest_gap_frames"], 11);
  EXPECT_EQ(json["markers"][0]["missing_frames"], 0);
  EXPECT_TRUE(json["warnings"].is_array());
}

TEST(CliInspect, TextSummaryNamesRolesAndRate) {
  const auto path = shared_path("data/butterfly-flights/flight01.txt").string();
  const CliResult r = run_papilio({"inspect", path, "--rate", "250"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("txt format, 250 Hz, 140 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("left_wing"), std::string::npos);
}

TEST(CliInspect, BadDataExitsOneWithFileAndLine) {
  TempDir dir;
  write_text(dir / "bad.txt", "1 2 3 4 5 6 7 8 9\n1 2 3\n");
  const CliResult r = run_papilio({"inspect", (dir / "bad.txt").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.txt: line 2: expected 9 columns"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CliInspect, UsageErrorsExitTwo) {
  const auto path = shared_path("data/butterfly-flights/flight01.txt").string();
  EXPECT_EQ(run_papilio({"inspect", path, "--rate", "0"}).exit_code, 2);
  EXPECT_EQ(run_papilio({"inspect", path, "--rate", "fast"}).exit_code, 2);
  EXPECT_EQ(run_papilio({"inspect", path, "--format", "xls"}).exit_code, 2);
  EXPECT_EQ(run_papilio({"inspect"}).exit_code, 2);
}

TEST(CliInspect, MissingFileAndDirectoryExitOne) {
  TempDir dir;
  EXPECT_EQ(run_papilio({"inspect", (dir / "none.txt").string()}).exit_code, 1);
  const CliResult r = run_papilio({"inspect", dir.path().string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
}

TEST(CliInspect, JsonToAFileKeepsTextOnStdout) {
  TempDir dir;
  const auto path = shared_path("data/butterfly-flights/flight02.txt").string();
  const CliResult r = run_papilio({"inspect", path, "--json", (dir / "s.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("244 frames"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "s.json"))["frames"], 244);
}

}  // namespace
}  // namespace papilio::test

namespace papilio::test {
namespace {

TEST(CliInspect, C3dThroughTheFormatTable) {
  const auto path = shared_path("data/c3d/c3d.org/sample01/Eb015pi.c3d").string();
  const CliResult r = run_papilio({"inspect", path, "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["format"], "c3d");
  EXPECT_EQ(json["frames"], 450);
  EXPECT_EQ(json["markers"].size(), 26u);
  EXPECT_EQ(json["rate_hz"], 50.0);
  std::size_t missing = 0;
  for (const auto& m : json["markers"]) missing += m["missing_frames"].get<std::size_t>();
  EXPECT_EQ(missing, 226u);
}

TEST(CliInspect, TrcWithoutMarkersWarnsOnStderrOnly) {
  const auto path = shared_path("data/trc/btk/10002-20130626160334-Unnamed.trc").string();
  const CliResult r = run_papilio({"inspect", path, "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("papilio: warning:"), std::string::npos);
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["frames"], 882);
  EXPECT_FALSE(json["warnings"].empty());
}

}  // namespace
}  // namespace papilio::test
