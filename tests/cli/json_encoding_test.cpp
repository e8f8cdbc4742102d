// Marker names that are not UTF-8 (a Latin-1 export, or bytes the fuzzer found in TRC, Vicon CSV
// and C3D labels): the --json outputs replace the bad bytes by U+FFFD instead of failing with
// nlohmann's "invalid UTF-8" exception (found by scripts/fuzz; tests/fuzz/regressions/).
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

}  // namespace
}  // namespace papilio::test
