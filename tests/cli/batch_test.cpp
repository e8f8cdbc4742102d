#include <gtest/gtest.h>

#include <filesystem>

#include "support/batch_fixture.hpp"
#include "support/cli.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CliBatch, ExitsOneAndListsTheCorruptFile) {
  TempDir dir, out;
  make_batch_folder(dir, {1, 6});
  const CliResult r = run_papilio({"batch", dir.path().string(), "-o", out.path().string(), "-j", "2"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.out, "failed: " + (dir / "corrupt.txt").string())) << r.out;
  EXPECT_TRUE(contains(r.err, "1 of 3 files failed")) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "summary.csv"));
}

TEST(CliBatch, PrintsPlainProgressLinesWhenNotATerminal) {
  TempDir dir, out;
  make_batch_folder(dir, {1});
  const CliResult r = run_papilio({"batch", dir.path().string(), "-o", out.path().string()});
  EXPECT_TRUE(contains(r.err, "[1/2]")) << r.err;
  EXPECT_TRUE(contains(r.err, "[2/2]")) << r.err;
  EXPECT_FALSE(contains(r.err, "\r")) << r.err;
}

TEST(CliBatch, SucceedsOnGoodFilesAndWritesReports) {
  TempDir dir, out;
  const auto inputs = make_batch_folder(dir, {1, 6});
  const CliResult r = run_papilio({"batch", inputs[0].string(), inputs[1].string(), "-o", out.path().string(),
                                   "--report"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "2 files: 2 ok, 0 skipped")) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out / "flight01.html"));
  EXPECT_TRUE(std::filesystem::exists(out / "flight06.html"));
}

TEST(CliBatch, RejectsAMissingInputAsUsage) {
  TempDir out;
  const CliResult r = run_papilio({"batch", (out / "absent.txt").string(), "-o", out.path().string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "absent.txt")) << r.err;
}

}  // namespace
}  // namespace papilio::test
