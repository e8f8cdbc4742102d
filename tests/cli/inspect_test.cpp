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

#include <papilio/io/capture_io.hpp>

#include "support/io_fixtures.hpp"

namespace papilio::test {
namespace {

// A QTM TSV whose marker names say nothing about roles: "alpha", "beta", "gamma" (thorax, right, left).
std::string write_anonymous_tsv(const TempDir& dir) {
  Capture c = flapping_capture(60);
  const char* names[] = {"alpha", "beta", "gamma"};
  for (std::size_t m = 0; m < 3; ++m) c.marker(m) = {names[m], Role::other};
  const auto path = dir / "anon.tsv";
  if (!io::write_capture(path, c)) throw std::runtime_error("cannot write fixture");
  return path.string();
}

TEST(CliInspect, MarkersMapFileAndFlagsChooseRoles) {
  TempDir dir;
  const std::string tsv = write_anonymous_tsv(dir);
  write_text(dir / "map.json", R"({"thorax": "alpha", "right_wing": "gamma", "left_wing": "beta"})");
  const CliResult r = run_papilio({"inspect", tsv, "--markers-map", (dir / "map.json").string(), "--right-wing",
                                   "beta", "--left-wing", "gamma", "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["format"], "tsv");
  EXPECT_EQ(json["markers"][0]["role"], "thorax");
  EXPECT_EQ(json["markers"][1]["role"], "right_wing");  // the flag beats the map file
  EXPECT_EQ(json["markers"][2]["role"], "left_wing");
  EXPECT_EQ(r.err.find("swapped"), std::string::npos) << r.err;
}

TEST(CliInspect, GuessedRolesAreReportedOnStderr) {
  TempDir dir;
  const CliResult r = run_papilio({"inspect", write_anonymous_tsv(dir), "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("guessed roles: thorax=alpha (geometry), right_wing=beta (geometry), left_wing=gamma (geometry)"),
            std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["markers"][2]["role"], "left_wing");
}

TEST(CliInspect, SwappedWingsAreWarnedAndUnknownNamesAreUsage) {
  TempDir dir;
  const std::string tsv = write_anonymous_tsv(dir);
  const CliResult swapped = run_papilio({"inspect", tsv, "--thorax", "alpha", "--right-wing", "gamma", "--left-wing", "beta"});
  ASSERT_EQ(swapped.exit_code, 0) << swapped.err;
  EXPECT_NE(swapped.err.find("left and right look swapped"), std::string::npos) << swapped.err;
  const CliResult unknown = run_papilio({"inspect", tsv, "--thorax", "Head"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("no marker named 'Head' for thorax (markers: alpha, beta, gamma)"), std::string::npos) << unknown.err;
}

}  // namespace
}  // namespace papilio::test
