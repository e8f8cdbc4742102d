// `papilio process --max-gap-frames N` and the params file's max_gap_frames (issue 7, long gaps).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <papilio/io/capture_io.hpp>

#include "support/cli.hpp"
#include "support/mirror_flight.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Interior gaps: left wing frames 50-79 (30 frames), right wing 120-139 (20), thorax 200-211 (12).
std::string write_flight(const TempDir& dir) {
  Capture c = mirrored_flight();
  cut(c, 2, 50, 30);
  cut(c, 1, 120, 20);
  cut(c, 0, 200, 12);
  const std::string path = (dir / "gaps.txt").string();
  if (!io::write_capture(path, c)) throw std::runtime_error("cannot write the fixture");
  return path;
}

// Frames of `marker` missing in the processed output.
std::vector<std::size_t> missing_frames(const std::string& path, std::size_t marker) {
  const auto c = io::read_capture(path);
  if (!c) throw std::runtime_error(c.error().message);
  std::vector<std::size_t> out;
  for (std::size_t f = 0; f < c->n_frames(); ++f)
    if (c->is_missing(f, marker)) out.push_back(f);
  return out;
}

std::vector<std::size_t> frames(std::size_t first, std::size_t count) {
  std::vector<std::size_t> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = first + i;
  return out;
}

TEST(CliProcessGapPolicy, LeavesExactlyTheLongerGapsMissingAndListsThem) {
  TempDir dir;
  const std::string out = (dir / "out.txt").string();
  const CliResult r = run_papilio({"process", write_flight(dir), "-o", out, "--max-gap-frames", "20", "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(missing_frames(out, 2), frames(50, 30));  // 30 > 20: left missing, all of it
  EXPECT_TRUE(missing_frames(out, 1).empty());        // 20 is not longer than 20: filled
  EXPECT_TRUE(missing_frames(out, 0).empty());
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["parameters"]["max_gap_frames"], 20);
  EXPECT_EQ(json["markers"][2]["still_missing"], 30);
  EXPECT_EQ(json["markers"][1]["still_missing"], 0);
  const std::string notes = json["notes"].dump();
  EXPECT_TRUE(contains(notes, "marker 'lwing': gap at frames 50-79 (30 frames) left missing")) << notes;
  EXPECT_FALSE(contains(notes, "frames 120-139 (20 frames) left missing")) << notes;
  EXPECT_TRUE(contains(r.err, "gap at frames 50-79")) << r.err;  // the human summary lists it too
}

TEST(CliProcessGapPolicy, ThresholdBelowEveryGapLeavesAllOfThemMissing) {
  TempDir dir;
  const std::string out = (dir / "out.txt").string();
  const CliResult r = run_papilio({"process", write_flight(dir), "-o", out, "--max-gap-frames", "11"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(missing_frames(out, 2), frames(50, 30));
  EXPECT_EQ(missing_frames(out, 1), frames(120, 20));
  EXPECT_EQ(missing_frames(out, 0), frames(200, 12));
  EXPECT_TRUE(contains(r.out, "gap at frames 200-211 (12 frames) left missing")) << r.out;
}

TEST(CliProcessGapPolicy, DefaultFillsEveryGap) {
  TempDir dir;
  const std::string out = (dir / "out.txt").string();
  const CliResult r = run_papilio({"process", write_flight(dir), "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (std::size_t m = 0; m < 3; ++m) EXPECT_TRUE(missing_frames(out, m).empty()) << "marker " << m;
  EXPECT_FALSE(contains(r.out, "left missing")) << r.out;
}

TEST(CliProcessGapPolicy, ParamsFileSetsMaxGapFramesAndTheFlagOverridesIt) {
  TempDir dir;
  const std::string in = write_flight(dir), out = (dir / "out.txt").string();
  write_text(dir / "p.json", R"({"max_gap_frames": 20})");
  const std::string params = (dir / "p.json").string();
  ASSERT_EQ(run_papilio({"process", in, "-o", out, "--params", params}).exit_code, 0);
  EXPECT_EQ(missing_frames(out, 2), frames(50, 30));
  const CliResult r = run_papilio({"process", in, "-o", out, "--params", params, "--max-gap-frames", "30"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(missing_frames(out, 2).empty());
}

}  // namespace
}  // namespace papilio::test
