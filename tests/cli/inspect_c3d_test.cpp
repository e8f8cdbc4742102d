// `papilio inspect` on C3D files: processor and storage are reported with the usual summary.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

TEST(CliInspectC3d, JsonReportsProcessorAndStorage) {
  const auto path = shared_path("data/c3d/c3d.org/sample01/Eb015vi.c3d").string();
  const CliResult r = run_papilio({"inspect", path, "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["format"], "c3d");
  EXPECT_EQ(json["rate_hz"], 50.0);
  EXPECT_EQ(json["frames"], 450);
  EXPECT_EQ(json["markers"].size(), 26u);
  EXPECT_EQ(json["metadata"]["processor"], "dec");
  EXPECT_EQ(json["metadata"]["storage"], "integer");
  std::size_t missing = 0;
  for (const auto& m : json["markers"]) missing += m["missing_frames"].get<std::size_t>();
  EXPECT_EQ(missing, 226u);
}

TEST(CliInspectC3d, TextShowsUnitsAndWarnings) {
  const auto path = shared_path("data/c3d/c3d.org/sample13/Dance.c3d").string();
  const CliResult r = run_papilio({"inspect", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("c3d format"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("499 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("storage: float"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("the file ends after 499 of 500 frames"), std::string::npos) << r.err;
}

TEST(CliInspectC3d, TruncatedHeaderExitsOneNamingTheFile) {
  TempDir dir;
  write_text(dir / "short.c3d", std::string(100, '\x02'));
  const CliResult r = run_papilio({"inspect", (dir / "short.c3d").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("short.c3d: 100 bytes, shorter than the 512-byte C3D header"), std::string::npos) << r.err;
}

TEST(CliInspectC3d, EmptyFileExitsOne) {
  // read_capture refuses an empty file before the C3D reader sees it.
  const auto path = shared_path("data/c3d/others/Empty.c3d").string();
  const CliResult r = run_papilio({"inspect", path});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("Empty.c3d: empty file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace papilio::test
