#include <gtest/gtest.h>

#include "support/cli.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

std::string flight(const std::string& name) { return shared_path("data/butterfly-flights/" + name).string(); }

TEST(CliReport, WritesASelfContainedPage) {
  TempDir dir;
  const auto r = run_papilio({"report", flight("flight05.txt"), "-o", (dir / "r.html").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("report: wrote"), std::string::npos);
  EXPECT_NE(r.out.find("9 plots"), std::string::npos) << r.out;
  EXPECT_NE(read_text(dir / "r.html").find("id=\"papilio-data\""), std::string::npos);
}

TEST(CliReport, ProcessDrawsRawAgainstProcessed) {
  TempDir dir;
  const auto r = run_papilio({"report", flight("flight06.txt"), "--process", "-o", (dir / "r.html").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("raw against processed"), std::string::npos);
}

TEST(CliExport, WritesGlbAndBvh) {
  TempDir dir;
  for (const char* name : {"f.glb", "f.bvh"}) {
    const auto r = run_papilio({"export", flight("flight12.txt"), "-o", (dir / name).string(), "--fps", "60"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("at 60 fps"), std::string::npos) << r.out;
  }
}

TEST(CliExport, RejectsAnFpsOutsideTheList) {
  TempDir dir;
  const auto r = run_papilio({"export", flight("flight12.txt"), "-o", (dir / "f.glb").string(), "--fps", "25"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(CliExport, RejectsAnUnknownExtension) {
  TempDir dir;
  const auto r = run_papilio({"export", flight("flight12.txt"), "-o", (dir / "f.fbx").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("use .glb or .bvh"), std::string::npos) << r.err;
}

TEST(CliPlot, DrawsTheSpectrumAsSvg) {
  TempDir dir;
  const auto r = run_papilio({"plot", flight("flight05.txt"), "--figure", "spectrum", "-o", (dir / "s.svg").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_text(dir / "s.svg").find("frequency [Hz]"), std::string::npos);
}

TEST(CliPlot, RejectsAnUnknownFigure) {
  TempDir dir;
  const auto r = run_papilio({"plot", flight("flight05.txt"), "--figure", "wings", "-o", (dir / "s.svg").string()});
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace papilio::test
