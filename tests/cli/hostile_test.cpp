// The hostile input catalogue (issue 8) through the CLI: each input gets a clear outcome, an exit
// status and a message naming what was wrong; none may crash. See docs/robustness.md.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

#include "support/cli.hpp"
#include "support/flights.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

CliResult process(const std::filesystem::path& in, const TempDir& dir, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"process", in.string(), "-o", (dir / "out.txt").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_papilio(args);
}

TEST(CliHostile, EmptyFileIsBadData) {
  TempDir dir;
  write_text(dir / "empty.txt", "");
  const auto r = process(dir / "empty.txt", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "empty.txt: empty file")) << r.err;
}

TEST(CliHostile, BinaryGarbageIsBadDataNamingTheLine) {
  TempDir dir;
  std::string garbage(3000, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = char((i * 197 + 3) % 256);
  write_text(dir / "garbage.txt", garbage);
  const auto r = process(dir / "garbage.txt", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "garbage.txt: line 1")) << r.err;
}

TEST(CliHostile, ADirectoryAsInputIsAnIoError) {
  TempDir dir;
  const auto r = process(dir.path(), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "is a directory")) << r.err;
}

TEST(CliHostile, AnOutputBelowARegularFileFailsEvenForRoot) {
  TempDir dir;
  write_text(dir / "plain", "a file, not a folder");
  const auto r = run_papilio({"process", flight_path(6).string(), "-o", (dir / "plain" / "out.txt").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "plain")) << r.err;
}

TEST(CliHostile, RateZeroNegativeAndNanAreUsageErrors) {
  TempDir dir;
  for (const std::string rate : {"0", "-5", "nan"}) {
    const auto r = process(flight_path(6), dir, {"--rate", rate});
    EXPECT_EQ(r.exit_code, 2) << rate;
    EXPECT_TRUE(contains(r.err, "--rate")) << r.err;
  }
}

TEST(CliHostile, WindowLongerThanTheCaptureSuggestsASmallerOne) {
  TempDir dir;
  const auto r = process(flight_path(6), dir, {"--sg-window", "401"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "longer than the capture (179 frames)")) << r.err;
}

TEST(CliHostile, OrderNotBelowTheWindowIsAUsageError) {
  TempDir dir;
  const auto r = process(flight_path(6), dir, {"--sg-window", "11", "--sg-order", "11"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--sg-order 11 must be less than --sg-window 11")) << r.err;
}

TEST(CliHostile, AWindowOfOneFrameLeavesTheDataAsIs) {
  TempDir dir;
  const auto r = process(flight_path(6), dir, {"--sg-window", "1", "--sg-order", "0"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(CliHostile, OneFrameOnlyIsBadDataWithTheDefaultWindow) {
  TempDir dir;
  std::ifstream in(flight_path(6));
  std::string first;
  std::getline(in, first);
  write_text(dir / "one.txt", first + "\n");
  const auto r = process(dir / "one.txt", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "(1 frames)")) << r.err;
}

TEST(CliHostile, EveryMarkerMissingNamesTheThorax) {
  TempDir dir;
  std::string text;
  for (int i = 0; i < 50; ++i) text += "nan\tnan\tnan\tnan\tnan\tnan\tnan\tnan\tnan\n";
  write_text(dir / "allnan.txt", text);
  const auto r = process(dir / "allnan.txt", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "missing in every frame")) << r.err;
}

TEST(CliHostile, InfinityInATextCaptureIsRejectedNamingTheLine) {
  TempDir dir;
  write_text(dir / "inf.txt", "inf\t1\t2\t3\t4\t5\t6\t7\t8\n");
  const auto r = process(dir / "inf.txt", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "inf.txt: line 1: column 1")) << r.err;
}

TEST(CliHostile, TsvFrameCountDisagreeingWithRowsReadsTheRowsWithAWarning) {
  TempDir dir;
  std::string tsv = "NO_OF_FRAMES\t50\nNO_OF_MARKERS\t3\nFREQUENCY\t500\nMARKER_NAMES\tT\tRW\tLW\n";
  tsv += read_text(flight_path(6));
  write_text(dir / "m.tsv", tsv);
  const auto r = process(dir / "m.tsv", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "NO_OF_FRAMES says 50 but 179 frames are present")) << r.err;
}

// Sets the int16 value of the scalar C3D parameter `name` (first match after the header block).
void patch_c3d_parameter(std::string& bytes, const std::string& name, std::uint16_t value) {
  const std::size_t at = bytes.find(name, 512);
  ASSERT_NE(at, std::string::npos) << name;
  const std::size_t data = at + name.size() + 4;  // offset (2), type (1), ndims (1)
  bytes[data] = char(value & 0xff);
  bytes[data + 1] = char(value >> 8);
}

TEST(CliHostile, AC3dClaimingGigabytesFailsCleanlyWithoutAllocatingThem) {
  TempDir dir;
  ASSERT_EQ(run_papilio({"process", flight_path(6).string(), "-o", (dir / "small.c3d").string()}).exit_code, 0);
  std::string bytes = read_text(dir / "small.c3d");
  patch_c3d_parameter(bytes, "FRAMES", 32767);
  patch_c3d_parameter(bytes, "USED", 32767);  // 32767 points x 32767 frames x 16 bytes = 17 GB
  write_text(dir / "claim.c3d", bytes);
  const auto r = process(dir / "claim.c3d", dir);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "frames of 32767 points are declared")) << r.err;
  EXPECT_TRUE(contains(r.err, "corrupt")) << r.err;
}

TEST(CliHostile, AHugeCoordinateIsRejectedNamingFrameAndMarker) {
  TempDir dir;
  write_text(dir / "huge.txt", "1\t2\t3\t4\t5\t6\t7\t8\t9\n1\t2\t3\t4\t1e308\t6\t7\t8\t9\n");
  const auto r = process(dir / "huge.txt", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "huge.txt: frame 2: marker 'right_wing' y: coordinate 1e+308 mm is not a position"))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.txt"));
}

TEST(CliHostile, DuplicateMarkerNamesAreRejected) {
  TempDir dir;
  ASSERT_EQ(run_papilio({"process", flight_path(6).string(), "-o", (dir / "a.csv").string()}).exit_code, 0);
  std::string text = read_text(dir / "a.csv");
  const std::size_t header_end = text.find('\n');
  for (std::size_t at = text.find("left_wing_"); at < header_end; at = text.find("left_wing_", at))
    text.replace(at, 9, "thorax");
  write_text(dir / "dup.csv", text);
  const auto r = process(dir / "dup.csv", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "dup.csv: marker name 'thorax' is used twice (markers 1 and 3)")) << r.err;
}

}  // namespace
}  // namespace papilio::test
