// The README's main job: `papilio demo` on the embedded synthetic default.
#include <filesystem>
#include <regex>

#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>

#include "support/cli.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

TEST(CliDemo, WritesCaptureTruthResultAndReport) {
  TempDir dir;
  const CliResult r = run_papilio({"demo", "--out-dir", (dir / "demo").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"synthetic.txt", "synthetic.truth.txt", "synthetic.processed.txt", "synthetic.report.html"})
    EXPECT_TRUE(std::filesystem::exists(dir / "demo" / name)) << name;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex(R"(([0-9.]+)% of frames miss)"))) << r.out;
  EXPECT_NEAR(std::stod(m[1]), 79.0, 3.0);
  EXPECT_NE(r.out.find("error against the ground truth"), std::string::npos);
}

TEST(CliDemo, ResultHasNoInteriorGaps) {
  TempDir dir;
  ASSERT_EQ(run_papilio({"demo", "--out-dir", dir.path().string()}).exit_code, 0);
  auto processed = io::read_capture(dir / "synthetic.processed.txt");
  ASSERT_TRUE(processed) << processed.error().message;
  for (std::size_t m = 0; m < processed->n_markers(); ++m) EXPECT_EQ(processed->missing_count(m), 0u);
}

TEST(CliDemo, SameSeedSameOutput) {
  TempDir a, b;
  ASSERT_EQ(run_papilio({"demo", "--out-dir", a.path().string(), "--seed", "7"}).exit_code, 0);
  ASSERT_EQ(run_papilio({"demo", "--out-dir", b.path().string(), "--seed", "7"}).exit_code, 0);
  EXPECT_EQ(read_text(a / "synthetic.processed.txt"), read_text(b / "synthetic.processed.txt"));
}

TEST(CliDemo, UnwritableFolderIsAnIoError) {
  TempDir dir;
  write_text(dir / "file", "x");
  const CliResult r = run_papilio({"demo", "--out-dir", (dir / "file" / "sub").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot create"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace papilio::test
