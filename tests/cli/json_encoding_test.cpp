// Marker names that are not UTF-8 (a Latin-1 export, or bytes the fuzzer found in TRC, Vicon CSV
// and C3D labels): the --json outputs replace the bad bytes by U+FFFD instead of failing with
// nlohmann's "invalid UTF-8" exception (found by scripts/fuzz; tests/fuzz/regressions/).
#include <cstdint>
#include <cstring>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/flights.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

const std::string k_replacement = "\xEF\xBF\xBD";  // U+FFFD in UTF-8

// Flight 6 as a QTM TSV whose left-wing marker is named "L\xE9W" (Latin-1 e-acute).
std::filesystem::path latin1_capture(const TempDir& dir) {
  std::string tsv = "NO_OF_FRAMES\t179\nNO_OF_MARKERS\t3\nFREQUENCY\t500\nMARKER_NAMES\tT\tRW\tL\xE9W\n";
  tsv += read_text(flight_path(6));
  write_text(dir / "latin1.tsv", tsv);
  return dir / "latin1.tsv";
}

TEST(CliJsonEncoding, InspectJsonReplacesBytesThatAreNotUtf8) {
  TempDir dir;
  const CliResult r = run_papilio({"inspect", latin1_capture(dir).string(), "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json["markers"].size(), 3u);
  EXPECT_EQ(json["markers"][2]["name"], "L" + k_replacement + "W");
}

TEST(CliJsonEncoding, ProcessJsonReplacesBytesThatAreNotUtf8) {
  TempDir dir;
  const CliResult r = run_papilio({"process", latin1_capture(dir).string(), "-o", (dir / "out.tsv").string(),
                                   "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json["markers"].size(), 3u);
  EXPECT_EQ(json["markers"][2]["name"], "L" + k_replacement + "W");
}

// A flight whose file name is Latin-1 ("fl\xE9ght12.txt"): analyze puts the name in its JSON, the
// glTF writer the source path in the GLB's JSON chunk.
std::filesystem::path latin1_file_name(const TempDir& dir) {
  const std::filesystem::path path = dir / "fl\xE9ght12.txt";
  write_text(path, read_text(flight_path(12)));
  return path;
}

TEST(CliJsonEncoding, AnalyzeJsonReplacesBytesThatAreNotUtf8) {
  TempDir dir;
  const CliResult r = run_papilio({"analyze", latin1_file_name(dir).string(), "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = nlohmann::json::parse(r.out).dump();
  EXPECT_NE(text.find("fl" + k_replacement + "ght12"), std::string::npos) << text.substr(0, 400);
}

TEST(CliJsonEncoding, GltfJsonChunkReplacesBytesThatAreNotUtf8) {
  TempDir dir;
  const CliResult r = run_papilio({"export", latin1_file_name(dir).string(), "-o", (dir / "f.glb").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string glb = read_text(dir / "f.glb");
  ASSERT_GT(glb.size(), 20u);
  std::uint32_t json_bytes = 0;
  std::memcpy(&json_bytes, glb.data() + 12, 4);  // GLB: 12-byte header, then the JSON chunk's length
  const auto json = nlohmann::json::parse(glb.substr(20, json_bytes));
  EXPECT_NE(json["extras"]["source"].get<std::string>().find("fl" + k_replacement + "ght12"), std::string::npos);
}

}  // namespace
}  // namespace papilio::test
